"""Every argument of every tmbs function given a value it cannot use: a str where a number goes,
a complex number, a complex array, an object array, a bool or a float where an int goes, a str
platform, a wrong shape, a NaN. Each is a TypeError or a ValueError whose message names the
argument as Python spells it, in Python's words (no command-line "--" option, no pybind11
"Unable to cast"), short (no array dump)."""

import re

import numpy as np
import pytest

import tmbs

NAN = float("nan")
ROWS = np.zeros((2, 6))
LENGTHS = np.full((2, 6), 160.0)
T = np.arange(5) * 0.01
MOTION = np.zeros((5, 6))
MOTION[:, 5] = np.linspace(0.0, 0.4, 5)

# The valid calls that each case changes one argument of.
CALLS = {
    "lengths": (tmbs.lengths, {"poses": ROWS}),
    "forward": (tmbs.forward, {"lengths": LENGTHS}),
    "assemblies": (tmbs.assemblies, {"lengths": LENGTHS[0]}),
    "wrench": (tmbs.wrench, {"poses": ROWS, "forces": ROWS}),
    "rates": (tmbs.rates, {"poses": ROWS, "rates": ROWS}),
    "jacobian": (tmbs.jacobian, {"pose": ROWS}),
    "hold": (tmbs.hold, {"pose": np.zeros(6)}),
    "simulate": (tmbs.simulate, {"end_time": 0.01}),
    "servo": (tmbs.servo, {"step": ("Z", 1.0), "end_time": 0.01, "interval": 0.01}),
    "sweep": (tmbs.sweep, {"dof": "Z", "points": 1, "from_hz": 5.0, "to_hz": 5.0}),
    "trajectory": (tmbs.trajectory, {"T": T, "poses": MOTION}),
    "workspace": (tmbs.workspace, {"stroke": (130, 190)}),
}

# The arguments of each function by kind.
ARGUMENTS = {
    "lengths": {"poses": "rows", "platform": "platform", "degrees": "flag", "stroke": "pair"},
    "forward": {"lengths": "rows", "platform": "platform", "warm": "flag",
                "tolerance": "tolerance", "max_iterations": "integer", "iterations": "integer",
                "solver": "word", "initial_guess": "six", "certify": "flag", "degrees": "flag"},
    "assemblies": {"lengths": "rows", "platform": "platform", "degrees": "flag"},
    "wrench": {"poses": "rows", "forces": "rows", "platform": "platform", "weight": "flag",
               "degrees": "flag"},
    "rates": {"poses": "rows", "rates": "rows", "platform": "platform", "degrees": "flag"},
    "jacobian": {"pose": "rows", "platform": "platform", "degrees": "flag"},
    "hold": {"pose": "rows", "platform": "platform", "degrees": "flag"},
    "simulate": {"forces": "six", "end_time": "number", "interval": "number", "pose": "six",
                 "rates": "six", "gyroscopic": "flag", "integrator": "word", "step": "number",
                 "rtol": "number", "atol": "number", "max_euy": "number", "stroke": "pair",
                 "d_matrix": "flag", "platform": "platform", "degrees": "flag"},
    "trajectory": {"T": "times", "poses": "motion", "rates": "motion",
                   "accelerations": "motion", "platform": "platform", "stroke": "pair",
                   "max_speed": "number", "max_acceleration": "number", "force": "pair",
                   "smooth": "integer", "from_poses": "flag", "gyroscopic": "flag",
                   "degrees": "flag"},
    "workspace": {"pose": "six", "stroke": "pair", "max_speed": "number", "force": "pair",
                  "slices": "flag", "levels": "levels", "rays": "integer", "grid": "integer",
                  "cells": "integer", "platform": "platform", "degrees": "flag"},
}
LOOP = {"control": "word", "feedforward": "word", "integral": "flag", "frequency": "number",
        "damping": "number", "actuator": "word", "actuator_bandwidth": "number",
        "force": "pair", "rtol": "number", "atol": "number", "config": "path",
        "platform": "platform", "degrees": "flag"}
ARGUMENTS["servo"] = {"step": "step", "sine": "sine", "command": "command",
                      "end_time": "number", "interval": "number", **LOOP}
ARGUMENTS["sweep"] = {"dof": "word", "from_hz": "number", "to_hz": "number",
                      "points": "integer", "amplitude": "number", **LOOP}

# The wrong values of each kind of argument. Rows of poses or lengths may hold NaN (a row
# without numbers, its status says why): their NaN case is test_a_nan_row_is_a_status's.
OBJECTS = np.array([1.0, None] * 3, dtype=object)
WRONG = {
    "rows": {"str": "abcdef", "complex": 1j, "complex array": np.zeros((2, 6), complex),
             "object array": OBJECTS.reshape(1, 6), "wrong shape": np.zeros((2, 5)),
             "str platform": "tmbs.toml"},
    "motion": {"str": "abcdef", "complex": 1j, "complex array": np.zeros((5, 6), complex),
               "object array": np.tile(OBJECTS, (5, 1)), "wrong shape": np.zeros((5, 5)),
               "nan": np.where(MOTION == 0.0, NAN, MOTION)},
    "times": {"str": "0,1,2", "complex": 1j, "complex array": T + 0j,
              "object array": OBJECTS[:5], "wrong shape": np.zeros((5, 2)),
              "nan": np.array([0.0, 0.01, NAN, 0.03, 0.04])},
    "six": {"str": "0,0,0,0,0,0", "complex": 1j, "complex array": np.zeros(6, complex),
            "object array": OBJECTS, "wrong shape": np.zeros(5),
            "nan": [0, 0, 0, 0, 0, NAN]},
    "number": {"str": "1.0", "complex": 1j, "complex array": np.array([1j]),
               "object array": OBJECTS[:1], "bool": True, "wrong shape": np.array([1.0, 2.0]),
               "nan": NAN},
    "integer": {"str": "3", "complex": 3j, "complex array": np.array([3j]),
                "object array": np.array([3], dtype=object), "bool": True, "float": 3.0,
                "wrong shape": np.array([3, 4]), "nan": NAN},
    "flag": {"str": "yes", "complex": 1j, "complex array": np.array([1j]),
             "object array": np.array([True], dtype=object), "int": 1,
             "wrong shape": np.array([True, False]), "nan": NAN},
    "pair": {"str": ("130", "190"), "complex": (130j, 190j), "complex array": np.array([1j, 2j]),
             "object array": np.array([130, None], dtype=object), "bool": (True, False),
             "wrong shape": (130, 150, 190), "number": 130.0, "nan": (NAN, 190)},
    "tolerance": {"str": "tight", "complex": 1e-9j, "complex array": np.full(6, 1e-9j),
                  "object array": OBJECTS, "wrong shape": [1e-9] * 5, "nan": NAN},
    "word": {"number": 5, "complex": 1j, "complex array": np.array([1j]),
             "object array": np.array(["decoupled"], dtype=object), "bool": True},
    "path": {"number": 5, "complex": 1j, "object array": np.array(["a.toml"], dtype=object)},
    "platform": {"str platform": "data/tmbs.toml", "number": 5, "complex": 1j},
    "step": {"str": ("Z", "1"), "complex": ("Z", 1j), "complex array": np.array([1j]),
             "object array": np.array(["Z", 1.0], dtype=object), "float dof": (1.0, 2.0),
             "wrong shape": ("Z",), "nan": ("Z", NAN)},
    "sine": {"str": ("Z", 1.0, "1"), "complex": ("Z", 1j, 1.0), "complex array": np.array([1j]),
             "object array": np.array(["Z", 1.0, 1.0], dtype=object),
             "float dof": (1.0, 2.0, 1.0), "wrong shape": ("Z", 1.0), "nan": ("Z", 1.0, NAN)},
    "command": {"number": 5, "complex": 1j, "complex array": (T, np.zeros((5, 6), complex)),
                "object array": (T, np.tile(OBJECTS, (5, 1))), "wrong shape": (T, ROWS),
                "nan": (T, np.where(MOTION == 0.0, NAN, MOTION))},
    "levels": {"str in a list": ["a"], "complex": [1j], "complex array": np.array([1j]),
               "object array": np.array([0.0, None], dtype=object), "number": 5.0,
               "wrong shape": [[0.0, 1.0]], "nan": [NAN], "empty": []},
}
# A large array where it does not belong: the message shows its kind and shape, not its numbers.
# (A long 1-D array is a valid T or levels.)
for kind in set(WRONG) - {"times", "levels"}:
    WRONG[kind]["large array"] = np.zeros(900)  # NumPy summarizes from 1000 on

# The arguments whose case needs another to be read (levels: only with slices).
NEEDS = {("workspace", "levels"): {"slices": True}, ("servo", "sine"): {"step": None},
         ("servo", "command"): {"step": None}}

CASES = [(function, argument, label)
         for function, arguments in ARGUMENTS.items()
         for argument, kind in arguments.items()
         for label in WRONG[kind]]


def message_of(function, argument, value):
    call, given = CALLS[function]
    keywords = {**given, **NEEDS.get((function, argument), {}), argument: value}
    with pytest.raises((TypeError, ValueError)) as raised:
        call(**{name: v for name, v in keywords.items() if v is not None or name == argument})
    return raised.value


@pytest.mark.parametrize("function, argument, label", CASES)
def test_a_wrong_argument_is_named_in_pythons_words(function, argument, label):
    value = WRONG[ARGUMENTS[function][argument]][label]
    error = message_of(function, argument, value)
    message = str(error)
    assert message.startswith(f"tmbs.{function}: "), message
    assert re.search(rf"\b{argument}\b", message.split(": ", 1)[1]), message
    assert "--" not in message and "Unable to cast" not in message, message
    assert len(message) < 300, message
    # A value of the wrong kind is a TypeError (a NaN where an int or a bool goes is a
    # float); a real number or array that cannot be used, a ValueError.
    kind = ARGUMENTS[function][argument]
    if label == "empty" or (label == "nan" and kind not in ("integer", "flag")):
        assert isinstance(error, ValueError), (type(error), message)
    elif label in ("complex", "complex array", "object array", "bool", "int", "float",
                   "str platform", "nan"):
        assert isinstance(error, TypeError), (type(error), message)


@pytest.mark.parametrize("function", sorted(CALLS))
def test_a_misspelled_keyword_is_pythons_type_error(function):
    call, given = CALLS[function]
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'strok'"):
        call(**given, strok=(130, 190))


def test_levels_empty_and_a_number():
    with pytest.raises(ValueError, match="^tmbs.workspace: levels must hold at least one"):
        tmbs.workspace(stroke=(130, 190), slices=True, levels=[])
    with pytest.raises(TypeError, match="^tmbs.workspace: levels must be a sequence of numbers"):
        tmbs.workspace(stroke=(130, 190), slices=True, levels=5.0)


@pytest.mark.parametrize("function", ["lengths", "forward", "wrench", "rates", "jacobian"])
def test_a_nan_row_is_a_status(function):
    # A NaN in rows of poses or lengths is a row without numbers, not an error: its status
    # says why, the other rows are computed.
    call, given = CALLS[function]
    first = next(iter(given))
    rows = np.array(given[first], dtype=float)
    rows[1, 2] = NAN
    got = call(**{**given, first: rows})
    assert got.status[0] == "ok" and got.status[1] != "ok"
    assert "finite" in got.status[1]
