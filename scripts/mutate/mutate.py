#!/usr/bin/env python3
"""tmbs's mutation check: does the test suite fail when the code is wrong?

Each mutant of scripts/mutate/mutants.txt is one small, plausible bug (a sign, a factor, an
index, a comparison, a dropped term, a format) given as a file, an exact snippet of it that
occurs exactly once, and its replacement. For every mutant in turn the driver

  1. applies it to a copy of the sources (build/mutate/tree: the working tree itself is never
     touched, so an interrupted run leaves nothing mutated; the copy is restored on Ctrl-C too),
  2. rebuilds the copy incrementally (build/mutate/tree/build/default, through ccache if any),
  3. runs the tests the mutant names `first`, if any (only their executables are rebuilt), and
     when they pass rebuilds everything and runs the whole suite with `ctest --stop-on-failure`
     (so that a killed mutant is quick),

and reports it `killed` (with the test that failed), `survived` (the whole suite passed),
`stale` (its snippet is not found exactly once: the code moved on and the mutant must be
rewritten; not counted as killed), `no-build` (the mutant does not compile: rewrite it) or
`equivalent` (the list explains why no test can fail; not run unless --all). The kill ratio is
killed / (killed + survived).

Usage: scripts/mutate/mutate.py [--list FILE] [--all] [--every-killer] [--no-baseline] [PATTERN ...]
       scripts/mutate/mutate.py --check   (only: is every mutant's snippet in the sources exactly
       once, and every test executable its `first` names a test source? No build; the test suite runs it as layout.mutants_apply, so the list cannot go stale)
  PATTERN selects mutants by name (shell wildcards: `core.*`); none selects them all.
  `make mutate MUTANTS='core.* menu.e10'` runs this with those patterns.
The unmutated suite is run first (once per state of the sources) to make sure it passes.
A report is written to build/mutate/report.txt. A full run takes hours on two cores.
"""

import argparse
import fnmatch
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WORK = os.path.join(ROOT, "build", "mutate")
TREE = os.path.join(WORK, "tree")
BUILD = os.path.join(TREE, "build", "default")
JOBS = os.environ.get("MUTATE_JOBS", "2")
TEST_TIMEOUT = os.environ.get("MUTATE_TEST_TIMEOUT", "300")  # [s] a test that hangs is a kill


def parse_mutants(path):
    """The mutants of the list: blocks `[name]` followed by `key = value` lines."""
    mutants = []
    current = None
    with open(path, encoding="utf-8") as stream:
        for number, raw in enumerate(stream, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            if line.startswith("[") and line.rstrip().endswith("]"):
                current = {"name": line.strip()[1:-1], "line": number}
                mutants.append(current)
                continue
            key, sep, value = line.partition(" = ")
            key = key.strip()
            if not sep or current is None or key not in (
                "file", "from", "to", "what", "first", "equivalent"
            ):
                sys.exit(f"{path}:{number}: expected [name] or key = value, got {line!r}")
            # \n and \\ in a snippet stand for a newline and a backslash.
            if key in ("from", "to"):
                value = value.replace("\\\\", "\0").replace("\\n", "\n").replace("\0", "\\")
            current[key] = value
    names = set()
    for mutant in mutants:
        for key in ("file", "from", "to", "what"):
            if key not in mutant:
                sys.exit(f"{path}:{mutant['line']}: mutant {mutant['name']} has no {key}")
        if mutant["name"] in names:
            sys.exit(f"{path}:{mutant['line']}: mutant {mutant['name']} is listed twice")
        names.add(mutant["name"])
    return mutants


def source_files():
    out = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"],
        cwd=ROOT, check=True, capture_output=True,
    ).stdout.decode()
    return sorted(f for f in out.split("\0") if f and not f.startswith("build/"))


def sync_tree():
    """Copies the working tree into TREE (changed files only, so the build stays incremental)
    and returns a hash of the sources."""
    files = source_files()
    digest = hashlib.sha256()
    wanted = set()
    for relative in files:
        source = os.path.join(ROOT, relative)
        if not os.path.isfile(source):
            continue  # deleted but not yet staged
        wanted.add(relative)
        target = os.path.join(TREE, relative)
        with open(source, "rb") as stream:
            data = stream.read()
        digest.update(relative.encode() + b"\0" + data + b"\0")
        try:
            with open(target, "rb") as stream:
                same = stream.read() == data
        except FileNotFoundError:
            same = False
        if not same:
            os.makedirs(os.path.dirname(target), exist_ok=True)
            shutil.copy2(source, target)
    for directory, subdirs, names in os.walk(TREE):
        relative_dir = os.path.relpath(directory, TREE)
        if relative_dir == ".":
            subdirs[:] = [d for d in subdirs if d != "build"]
        for name in names:
            relative = os.path.normpath(os.path.join(relative_dir, name))
            if relative not in wanted:
                os.remove(os.path.join(directory, name))
    return digest.hexdigest()


CHILD = None  # the command running now, in a process group of its own (ended on a signal)


def run(command, log, cwd=TREE, timeout=None):
    """Runs a command with its output appended to the log; returns its exit status (None when
    it timed out: its process group is then ended)."""
    global CHILD
    with open(log, "a", encoding="utf-8") as stream:
        stream.write(f"$ {' '.join(command)}\n")
        stream.flush()
        CHILD = subprocess.Popen(command, cwd=cwd, stdout=stream, stderr=subprocess.STDOUT,
                                 start_new_session=True)
        try:
            return CHILD.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            end_child()
            return None
        finally:
            CHILD = None


def end_child():
    if CHILD is not None and CHILD.poll() is None:
        try:
            os.killpg(CHILD.pid, signal.SIGTERM)
            CHILD.wait(timeout=30)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(CHILD.pid, signal.SIGKILL)


def configure(log):
    if os.path.exists(os.path.join(BUILD, "build.ninja")):
        return True
    launcher = []
    if shutil.which("ccache"):
        launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    return run(["cmake", "--preset", "default", *launcher], log) == 0


def build(log):
    return run(["cmake", "--build", BUILD, "-j", JOBS], log) == 0


def failed_tests():
    path = os.path.join(BUILD, "Testing", "Temporary", "LastTestsFailed.log")
    try:
        with open(path, encoding="utf-8") as stream:
            return [line.strip().split(":", 1)[-1] for line in stream if line.strip()]
    except FileNotFoundError:
        return []


def find_executable(target):
    for directory, _subdirs, names in os.walk(BUILD):
        if target in names:
            path = os.path.join(directory, target)
            if os.access(path, os.X_OK):
                return path
    return None


def test_source_exists(name):
    """Whether a GoogleTest executable of that name is built: tests/<subject>/<name>.cpp."""
    tests = os.path.join(ROOT, "tests")
    return any(os.path.isfile(os.path.join(tests, subject, name + ".cpp"))
               for subject in os.listdir(tests))


def quick_tests(first, log, every_killer=False):
    """The mutant's `first` tests: GoogleTest executables (names ending in _test: built and
    run directly, with the tmbs executable) and ctest regexes (run after building tmbs).
    Returns the failed tests, or None when they could not be built (then the whole suite
    decides)."""
    executables = [item for item in first.split() if item.endswith("_test")]
    regexes = [item for item in first.split() if not item.endswith("_test")]
    if run(["cmake", "--build", BUILD, "-j", JOBS, "--target", "tmbs", *executables], log) != 0:
        return None
    failed = []
    for target in executables:
        path = find_executable(target)
        if path is None:
            return None
        output = os.path.join(WORK, "test_output.txt")
        status = run([path, "--gtest_brief=1"], output, cwd=os.path.dirname(path),
                     timeout=float(TEST_TIMEOUT))
        with open(output, encoding="utf-8", errors="replace") as stream:
            text = stream.read()
        os.remove(output)
        with open(log, "a", encoding="utf-8") as stream:
            stream.write(text)
        if status is None:
            failed.append(f"{target} (timed out)")
            if not every_killer:
                break
        elif status != 0:
            names = [line.split("]", 1)[1].strip().split(" ")[0]
                     for line in text.splitlines() if line.startswith("[  FAILED  ]")]
            failed += sorted(set(n for n in names if n and not n[0].isdigit())) or [target]
            if not every_killer:
                break
    if not failed and regexes:
        failed = ctest(log, include="|".join(regexes), every_killer=every_killer)
    return failed


def ctest(log, include=None, exclude=None, every_killer=False):
    """Runs the suite (or the tests matching include), stopping at the first failure unless
    every_killer; returns the failed tests (empty when all passed)."""
    command = ["ctest", "--test-dir", BUILD, "-j", JOBS, "--timeout", TEST_TIMEOUT,
               "--output-on-failure"]
    if not every_killer:
        command.append("--stop-on-failure")
    if include:
        command += ["-R", include]
    if exclude:
        command += ["-E", exclude]
    failed_log = os.path.join(BUILD, "Testing", "Temporary", "LastTestsFailed.log")
    if os.path.exists(failed_log):
        os.remove(failed_log)
    status = run(command, log)
    failed = failed_tests()
    if status != 0 and not failed:
        failed = ["(ctest failed: see the log)"]
    return failed


class Mutation:
    """One mutant applied to the copy; undone by restore() (also from a signal handler)."""

    active = None

    def __init__(self, mutant):
        self.path = os.path.join(TREE, mutant["file"])
        self.original = None
        self.mutant = mutant

    def count(self):
        try:
            with open(self.path, encoding="utf-8") as stream:
                text = stream.read()
        except FileNotFoundError:
            return 0
        return text.count(self.mutant["from"])

    def apply(self):
        with open(self.path, encoding="utf-8") as stream:
            self.original = stream.read()
        Mutation.active = self
        with open(self.path, "w", encoding="utf-8") as stream:
            stream.write(self.original.replace(self.mutant["from"], self.mutant["to"], 1))

    def restore(self):
        if self.original is not None:
            with open(self.path, "w", encoding="utf-8") as stream:
                stream.write(self.original)
            self.original = None
        Mutation.active = None


def on_signal(signum, _frame):
    end_child()
    if Mutation.active is not None:
        Mutation.active.restore()
    print(f"\nmutate: interrupted (signal {signum}); the copy of the sources is restored",
          file=sys.stderr)
    sys.exit(130)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("patterns", nargs="*", help="mutant names (shell wildcards)")
    parser.add_argument("--list", default=os.path.join(ROOT, "scripts", "mutate", "mutants.txt"))
    parser.add_argument("--all", action="store_true", help="run the equivalent mutants too")
    parser.add_argument("--every-killer", action="store_true",
                        help="run the whole suite on every mutant, without stopping at the first "
                        "failure, and list every test that fails (to see which rules are checked "
                        "by more than one test)")
    parser.add_argument("--first-only", action="store_true",
                        help="run only each mutant's `first` tests (a quick look: a mutant they "
                        "do not kill is reported `not-first`, neither killed nor survived)")
    parser.add_argument("--no-baseline", action="store_true",
                        help="skip the check that the unmutated suite passes")
    parser.add_argument("--check", action="store_true",
                        help="only check that each mutant's snippet occurs exactly once in the "
                        "sources (no copy, no build); exit status 1 if any is stale")
    args = parser.parse_args()
    mutants = parse_mutants(args.list)
    if args.check:
        stale = []
        for mutant in mutants:
            try:
                with open(os.path.join(ROOT, mutant["file"]), encoding="utf-8") as stream:
                    count = stream.read().count(mutant["from"])
            except FileNotFoundError:
                count = 0
            if count != 1:
                stale.append(f"{mutant['name']}: snippet found {count} times in {mutant['file']}")
            for item in mutant.get("first", "").split():
                if item.endswith("_test") and not test_source_exists(item):
                    stale.append(f"{mutant['name']}: first names {item}, no tests/*/{item}.cpp")
        for line in stale:
            print(f"mutate: stale: {line}")
        print(f"mutate: {len(mutants)} mutants, {len(stale)} stale")
        return 1 if stale else 0
    patterns = [p for arg in args.patterns for p in arg.split()]
    if patterns:
        # In the order of the patterns (the first that matches), so that a run can put the
        # mutants of interest first: `sim.sine_* '*'`.
        mutants = sorted(
            (m for m in mutants if any(fnmatch.fnmatchcase(m["name"], p) for p in patterns)),
            key=lambda m: next(i for i, p in enumerate(patterns)
                               if fnmatch.fnmatchcase(m["name"], p)))
        if not mutants:
            sys.exit(f"mutate: no mutant matches {' '.join(patterns)}")
    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, on_signal)
    os.makedirs(WORK, exist_ok=True)
    log = os.path.join(WORK, "log.txt")
    open(log, "w", encoding="utf-8").close()
    print(f"mutate: {len(mutants)} mutants; sources copied to {TREE}; log in {log}", flush=True)
    state = sync_tree()
    if not configure(log) or not build(log):
        sys.exit(f"mutate: the unmutated sources do not build (see {log})")
    baseline_mark = os.path.join(WORK, "baseline.ok")
    baseline_done = os.path.exists(baseline_mark) and open(baseline_mark).read() == state
    if not args.no_baseline and not baseline_done:
        print("mutate: running the unmutated suite first", flush=True)
        failed = ctest(log)
        if failed:
            sys.exit(f"mutate: the unmutated suite fails ({', '.join(failed)}): fix it first")
        with open(baseline_mark, "w") as stream:
            stream.write(state)

    rows = []
    for index, mutant in enumerate(mutants, 1):
        start = time.monotonic()
        name = mutant["name"]
        mutation = Mutation(mutant)
        killer = ""
        if mutation.count() != 1:
            status = "stale"
            killer = f"snippet found {mutation.count()} times in {mutant['file']}"
        elif "equivalent" in mutant and not args.all:
            status = "equivalent"
            killer = mutant["equivalent"]
        else:
            with open(log, "a", encoding="utf-8") as stream:
                stream.write(f"\n=== {name}: {mutant['what']}\n")
            try:
                mutation.apply()
                failed = None
                if mutant.get("first") and (args.first_only or not args.every_killer):
                    failed = quick_tests(mutant["first"], log, args.every_killer)
                if failed:
                    status = "killed"
                elif args.first_only:
                    status = "not-first"
                elif not build(log):
                    status = "no-build"
                else:
                    failed = ctest(log, every_killer=args.every_killer)
                    status = "killed" if failed else "survived"
                killer = ", ".join(failed or [])
            finally:
                mutation.restore()
            if status == "survived" and "equivalent" in mutant:
                killer = "listed as equivalent: " + mutant["equivalent"]
        seconds = time.monotonic() - start
        rows.append((name, mutant["file"], status, killer, seconds))
        print(f"[{index}/{len(mutants)}] {name:38} {status:10} {seconds:6.0f} s  {killer}",
              flush=True)
    if any(status in ("killed", "survived", "no-build") for _, _, status, _, _ in rows):
        build(log)  # leave the copy's build unmutated

    killed = sum(1 for row in rows if row[2] == "killed")
    survived = sum(1 for row in rows if row[2] == "survived")
    lines = [f"{'mutant':38} {'file':36} {'status':10} killed by / why"]
    for name, path, status, killer, _ in rows:
        lines.append(f"{name:38} {path:36} {status:10} {killer}")
    counts = {s: sum(1 for row in rows if row[2] == s)
              for s in ("killed", "survived", "equivalent", "stale", "no-build", "not-first")}
    summary = ", ".join(f"{n} {s}" for s, n in counts.items() if n)
    ratio = f"{100.0 * killed / (killed + survived):.1f} %" if killed + survived else "n/a"
    lines.append(f"\nkill ratio {ratio} ({killed} of {killed + survived} run); {summary}")
    report = "\n".join(lines) + "\n"
    with open(os.path.join(WORK, "report.txt"), "w", encoding="utf-8") as stream:
        stream.write(report)
    print("\n" + report, end="")
    return 1 if survived or counts["stale"] or counts["no-build"] else 0


if __name__ == "__main__":
    sys.exit(main())
