# Set-up helpers: `make run` starts the menu, `make test` runs every test. Both install what
# is missing from Debian's packages first (as root) and build with the CMake presets.
# `make bench` builds the benchmark suite in Release (build/bench) and runs it; BENCH_ARGS
# passes further Google Benchmark options, e.g. BENCH_ARGS=--benchmark_filter=Lengths.
.PHONY: deps build run test test-sanitize bench fuzz mutate format tidy clean

deps:
	@./scripts/install-deps.sh

build: deps
	cmake --preset default
	cmake --build --preset default

run: build
	@./build/default/tmbs

# Both test presets run two tests at a time (the machines have two cores; each test has a
# scratch folder of its own).
test: deps
	cmake --workflow --preset default

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it).
# The sanitizer builds (asan, fuzz) compile at -O1 with line tables only: the level the
# sanitizers are documented for, with the file:line stack traces they print, in half the
# compile time of -O2 -g.
test-sanitize: deps
	cmake --workflow --preset asan

BENCH_ARGS ?=
bench: deps
	cmake --preset bench
	cmake --build --preset bench -j2
	./build/bench/bench/tmbs_bench --benchmark_repetitions=5 \
	  --benchmark_report_aggregates_only=true $(BENCH_ARGS)

# The libFuzzer targets (clang, ASan + UBSan), each run for a bounded time (CI runs it).
fuzz: deps
	cmake --preset fuzz
	cmake --build --preset fuzz
	./fuzz/run.sh $(FUZZ_SECONDS)

FUZZ_SECONDS ?= 30

# The mutation check (scripts/mutate/mutate.py): each mutant of scripts/mutate/mutants.txt
# applied in turn to a copy of the sources (build/mutate), rebuilt and tested; a table of the
# mutants killed and survived and the kill ratio. Slow (hours), not in CI. MUTANTS selects
# some by name, e.g. make mutate MUTANTS='core.limit_* menu.*'.
MUTANTS ?=
mutate: deps
	./scripts/mutate/mutate.py $(MUTANTS)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

# clang-tidy (.clang-tidy: bugprone, modernize, performance) over the sources of src/, with the
# compile commands of the default build (configured first). Not part of `make test`.
TIDY_JOBS ?= 2
tidy: deps
	cmake --preset default
	run-clang-tidy -quiet -j $(TIDY_JOBS) -p build/default \
	  -extra-arg=-Wno-unknown-warning-option '$(CURDIR)/src/'

clean:
	rm -rf build
