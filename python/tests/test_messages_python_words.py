"""The messages of bad settings name each setting as the Python module spells it (its keyword
argument: stroke, max_speed, from_hz, ...), never as a command-line option (--stroke): every
function called with every setting out of range, as a wrong text, of the wrong kind, and with
a limit missing."""

import os

import numpy as np
import pytest

import tmbs

from conftest import SOURCE_DIR

T = np.arange(20) * 0.01  # [s]
POSES = np.zeros((20, 6))
DIETMAIER = os.path.join(SOURCE_DIR, "data", "dietmaier.toml")  # a platform without limits

# Each function with the settings that make a run valid, so that one bad setting is the problem.
CALLS = {
    "lengths": lambda **kw: tmbs.lengths(np.zeros(6), **kw),
    "forward": lambda **kw: tmbs.forward(np.full(6, 160.0), **kw),
    "trajectory": lambda **kw: tmbs.trajectory(T, POSES, **kw),
    "workspace": lambda **kw: tmbs.workspace(**({"stroke": (130, 190)} | kw)),
    "simulate": lambda **kw: tmbs.simulate(**({"end_time": 0.01} | kw)),
    "servo": lambda **kw: tmbs.servo(**({"end_time": 0.01} | kw)),
    "sweep": lambda **kw: tmbs.sweep(**({"dof": "Z"} | kw)),
}

PAIR = [(190, 130), "1,x", (1, 2, 3), (np.nan, 1.0)]  # out of order, a wrong text, 3, not finite
SIX = [(0, 0, 0, 0, 0), "a,b", (0, 0, 0, 0, 0, np.inf)]
DOF = [("Q", 1), "Q,1", ("Z",), "Z,x", (1, 2)]

# Out of range, a wrong text, the wrong count or kind, per function and keyword argument.
BAD = {
    "lengths": {"stroke": PAIR + [(0, 10)]},
    "forward": {"tolerance": [0, -1, np.inf], "max_iterations": [0], "iterations": [-1],
                "solver": ["quick"]},
    "trajectory": {"stroke": PAIR[1:], "force": ["a,b", (1,)], "max_speed": [-1, "fast"],
                   "max_acceleration": [-1], "smooth": [-1, 1, 1000]},
    "workspace": {"stroke": PAIR + [(0, 10)], "force": [(1, 2), "a,1", (1,)],
                  "max_speed": [-1, 0, "fast"], "pose": SIX, "levels": ["x"],
                  "rays": ["many"]},
    "simulate": {"stroke": PAIR, "forces": SIX, "pose": SIX, "rates": SIX,
                 "integrator": ["euler"], "max_euy": [95, 0, np.nan], "end_time": [-1],
                 "interval": [0, -1], "rtol": [0], "atol": [-1]},
    "servo": {"step": DOF + [("Z", 1, 2)], "sine": [("Z", 1), "Z,1,x", ("Y", 1, 0)],
              "control": ["ideal"], "feedforward": ["x"],
              "actuator": ["x", "hydraulic"], "force": [(5, 1), "x,1", (1,)],
              "end_time": [-1], "interval": [0], "rtol": [0], "atol": [0],
              "frequency": [0], "damping": [0], "command": ["/nonexistent/motion.csv"]},
    "sweep": {"dof": ["Q", "Z,1"], "from_hz": [0], "force": [(5, 1)]},
}

# Settings checked together with others, or by a check that names the limit they give: the bad
# setting with the settings it needs, and the words its message must hold.
WITH = {
    ("trajectory", "stroke"): ({"stroke": (190, 130)}, "min_length"),
    ("trajectory", "force"): ({"force": (5, 1)}, "min_force"),
    ("simulate", "step"): ({"integrator": "rk4", "step": 0}, "Runge-Kutta step"),
    ("servo", "actuator_bandwidth"): ({"actuator": "lag", "actuator_bandwidth": 1e12,
                                       "end_time": 100}, "actuator_bandwidth"),
    ("simulate", "end_time"): ({"end_time": np.inf}, "end_time"),
    ("sweep", "to_hz"): ({"from_hz": 5, "to_hz": 1}, "to_hz"),
    ("sweep", "points"): ({"points": 0}, "sweep points"),
    ("sweep", "amplitude"): ({"amplitude": 0}, "sweep amplitude"),
    ("servo", "too many"): ({"step": ("Z", 1), "sine": ("Z", 1, 1)}, "sine"),
    ("sweep", "reports"): ({"from_hz": 100, "to_hz": 1e5, "points": 1000}, "to_hz"),
    ("workspace", "slices"): ({"stroke": None, "max_speed": 5, "slices": True}, "slices"),
    ("workspace", "rays"): ({"slices": True, "rays": 7}, "rays"),
    ("workspace", "grid"): ({"slices": True, "grid": 1}, "grid"),
    ("workspace", "cells"): ({"slices": True, "cells": 3}, "cells"),
    ("workspace", "levels"): ({"slices": True, "levels": list(range(51))}, "levels"),
    ("workspace", "levels alone"): ({"levels": [0.0]}, "levels"),
    ("workspace", "rays alone"): ({"rays": 64}, "rays"),
    ("workspace", "no limit"): ({"stroke": None, "platform": tmbs.Platform.from_toml(DIETMAIER)},
                                "stroke"),
    ("workspace", "force overflows"): ({"force": (-1e308, 1e308)}, "force"),
    ("workspace", "speed overflows"): ({"stroke": None, "max_speed": 1e308,
                                        "pose": (0, 0, 0, 1e200, 0, 0)},
                                       "max_speed"),
}

# The numbers whose checks (in the simulation, where no front end is named) name the quantity in
# words.
WORDS = {
    ("simulate", "end_time"): "end time", ("servo", "end_time"): "end time",
    ("simulate", "interval"): "communication interval",
    ("servo", "interval"): "communication interval",
    ("simulate", "rtol"): "relative tolerance", ("servo", "rtol"): "relative tolerance",
    ("simulate", "atol"): "absolute tolerance", ("servo", "atol"): "absolute tolerance",
    ("servo", "frequency"): "loop frequency", ("servo", "damping"): "damping ratio",
}

def generated_cases():
    """(function, settings, the words the message must hold)."""
    for function, settings in BAD.items():
        for keyword, values in settings.items():
            for value in values:
                words = keyword
                if not isinstance(value, (str, tuple)):
                    words = WORDS.get((function, keyword), keyword)
                yield function, {keyword: value}, words
    for (function, _), (settings, words) in WITH.items():
        yield function, settings, words


CASES = list(generated_cases())


def case_id(case):
    function, settings, _ = case
    return f"{function}-" + "-".join(f"{k}={v!r}"[:30] for k, v in settings.items())


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_a_bad_setting_is_named_as_python_spells_it(case):
    # Breaks when a message of the Python module names a command-line option, or loses the
    # setting it is about.
    function, settings, words = case
    with pytest.raises((ValueError, TypeError, RuntimeError)) as raised:
        CALLS[function](**settings)
    message = str(raised.value)
    assert "--" not in message, message
    if raised.type is not TypeError:  # pybind11's own: the signature with every keyword
        assert message.startswith(f"tmbs.{function}: "), message
    assert words in message, message


def test_the_usage_of_a_setting_is_written_as_a_keyword_argument():
    # Breaks when a message tells Python users how to give a setting in the command line's form.
    with pytest.raises(ValueError) as raised:
        tmbs.workspace(platform=tmbs.Platform.from_toml(DIETMAIER))
    assert ("use stroke=(MIN, MAX) [in], max_speed=V [in/s] or force=(MIN, MAX) [lb]"
            in str(raised.value))
    with pytest.raises(ValueError, match=r"slices=True needs stroke limits \(stroke=\(MIN, M"):
        tmbs.workspace(max_speed=5, slices=True)
    with pytest.raises(ValueError, match=r"\(config=FILE; "):
        tmbs.servo(actuator="hydraulic")
    with pytest.raises(ValueError, match=r"got \(190, 130\)"):
        tmbs.simulate(stroke=(190, 130))
    summary = tmbs.sweep("Z", points=1).summary
    assert "give points=2 or more and from_hz below to_hz" in summary
