"""The package's signatures, stubs, docstrings and version, checked against what runs: mypy
--strict over the package and the example, mypy's stubtest of the package and of the compiled
core's stub, the core's signatures against its stub, numpydoc docstrings that document every
parameter, and tmbs.__version__ against `tmbs --version`."""

import ast
import inspect
import os
import subprocess
import sys

import pytest

import tmbs
from tmbs import _core
from conftest import EXECUTABLE, SOURCE_DIR

PACKAGE_DIR = os.path.dirname(tmbs.__file__)
CORE_FUNCTIONS = ["lengths", "forward", "assemblies", "wrench", "rates", "jacobian", "hold",
                  "simulate", "trajectory", "workspace", "servo", "replay", "hydraulics",
                  "sine_limits", "envelope", "size", "workspace_modes"]
# tmbs.sweep is the core's servo with a sweep; tmbs.hydraulics(workspace=True) is the core's
# workspace_modes.
FUNCTIONS = [name for name in CORE_FUNCTIONS if name != "workspace_modes"] + ["sweep"]


def run_python(args, cwd):
    """Runs the interpreter of the tests with args, the package on its path."""
    environment = dict(os.environ, PYTHONPATH=os.path.dirname(PACKAGE_DIR),
                       MYPY_CACHE_DIR=os.devnull)
    return subprocess.run([sys.executable, *args], cwd=cwd, env=environment,
                          capture_output=True, text=True, check=False)


def test_mypy_strict_passes_on_the_package_and_the_example(tmp_path):
    example = os.path.join(SOURCE_DIR, "python", "examples", "check_a_motion.py")
    completed = run_python(["-m", "mypy", "--strict", "--no-incremental", PACKAGE_DIR,
                            example], tmp_path)
    assert completed.returncode == 0, completed.stdout + completed.stderr


def test_stubtest_finds_no_drift(tmp_path):
    allowlist = os.path.join(SOURCE_DIR, "python", "stubtest-allowlist.txt")
    completed = run_python(["-m", "mypy.stubtest", "tmbs", "--allowlist", allowlist], tmp_path)
    assert completed.returncode == 0, completed.stdout + completed.stderr


def signature_of(definition):
    """(name, kind, default) of each parameter of an ast function definition."""
    arguments = definition.args
    positional = arguments.posonlyargs + arguments.args
    defaults = [None] * (len(positional) - len(arguments.defaults)) + arguments.defaults
    described = [(a.arg, "positional", None if d is None else ast.literal_eval(d))
                 for a, d in zip(positional, defaults)]
    described += [(a.arg, "keyword", None if d is None else ast.literal_eval(d))
                  for a, d in zip(arguments.kwonlyargs, arguments.kw_defaults)]
    return described


def test_the_core_stub_has_the_cores_signatures():
    # pybind11 writes each function's signature as the first line of its docstring; the stub
    # must name the same parameters, of the same kinds, with the same defaults.
    with open(os.path.join(PACKAGE_DIR, "_core.pyi"), encoding="utf-8") as stub_file:
        stub = {node.name: node for node in ast.parse(stub_file.read()).body
                if isinstance(node, ast.FunctionDef)}
    assert sorted(stub) == sorted(CORE_FUNCTIONS)
    for name in CORE_FUNCTIONS:
        first_line = getattr(_core, name).__doc__.splitlines()[0]
        runtime = ast.parse(f"def {first_line}: pass").body[0]
        assert signature_of(stub[name]) == signature_of(runtime), name


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_function_has_a_typed_signature_and_documents_each_parameter(name):
    function = getattr(tmbs, name)
    signature = inspect.signature(function)
    assert signature.return_annotation is not inspect.Signature.empty
    doc = inspect.getdoc(function)
    assert "Parameters\n----------" in doc and "Returns\n-------" in doc
    parameters_text = doc.split("Parameters\n----------")[1].split("Returns\n-------")[0]
    documented = set()
    for line in parameters_text.splitlines():
        if line and not line.startswith(" ") and " : " in line:
            documented.update(part.strip() for part in line.split(" : ")[0].split(","))
    for parameter in signature.parameters.values():
        assert parameter.annotation is not inspect.Parameter.empty, (name, parameter.name)
        assert parameter.name in documented, (name, parameter.name)
    # Everything after the data is a keyword: no option can be given by position by mistake.
    kinds = [p.kind for p in signature.parameters.values()]
    assert inspect.Parameter.VAR_KEYWORD not in kinds


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_result_type_documents_its_fields(name):
    result_type = inspect.signature(getattr(tmbs, name)).return_annotation
    names = [part.strip() for part in str(result_type).replace("Union[", "").rstrip("]")
             .split("|" if "|" in str(result_type) else ",")]
    for type_name in names:
        cls = getattr(tmbs, type_name)
        doc = inspect.getdoc(cls)
        assert "Attributes\n----------" in doc, type_name
        attributes = doc.split("Attributes\n----------")[1]
        for field in cls.__dataclass_fields__:
            if not field.startswith("_"):
                assert field in attributes, (type_name, field)


def test_version_is_the_commands():
    printed = subprocess.run([EXECUTABLE, "--version"], capture_output=True, text=True,
                             check=True).stdout.split()
    assert printed == ["tmbs", tmbs.__version__]
    assert tmbs.__version__.count(".") == 2
