"""The checks of the arguments of the tmbs functions, before the core sees them.

Each check names the argument as the function spells it and raises TypeError for a value of the
wrong kind (a string for a number, a complex or object array, a bool for a count) and ValueError
for a value of the right kind that cannot be used (a NaN, a wrong shape, an empty sequence). The
ranges of the settings (a stroke with MIN >= MAX, a negative speed) are the core's checks: the
same as the commands', worded for Python.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _core
from ._table import POSE, AnyArray


ArrayLike = Union[npt.ArrayLike, Sequence[float], Sequence[Sequence[float]]]
Pair = Union[Tuple[float, float], Sequence[float], str]

# NumPy's kinds of real numbers: float, signed and unsigned integer.
_REAL_KINDS = "fiu"
_DOFS = ", ".join(f'"{name}"' for name in POSE)


def kind_name(value: object) -> str:
    """The name of a value's type, for a message (numpy.ndarray's with its dtype)."""
    if isinstance(value, np.ndarray):
        return f"an array of dtype {value.dtype}"
    return type(value).__name__


def shown(value: object) -> str:
    """A value for a message: its kind, and its repr where short (never an array's numbers)."""
    if isinstance(value, np.ndarray):
        return f"an array of dtype {value.dtype} and shape {value.shape}"
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 60 else text[:56] + ' ...'}"


def real_array(value: object, function: str, argument: str) -> AnyArray:
    """The value as a NumPy array of real numbers, without a copy where it is one already."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"tmbs.{function}: {argument} must be an array of real numbers, "
                        f"got {kind_name(value)}")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as error:  # ragged sequences
        raise ValueError(f"tmbs.{function}: {argument} must be an array of real numbers "
                         f"({error})") from None
    if array.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"tmbs.{function}: {argument} must hold real numbers (float64), got "
                        f"dtype {array.dtype}")
    return array


def rows6(value: object, function: str, argument: str) -> AnyArray:
    """An (N, 6) or (6,) array of real numbers (NaN allowed: it gives NaN rows)."""
    array = real_array(value, function, argument)
    if not (array.ndim == 1 and array.shape[0] == 6) and not (array.ndim == 2
                                                              and array.shape[1] == 6):
        raise ValueError(f"tmbs.{function}: {argument} must have shape (N, 6) or (6,), got "
                         f"{array.shape}")
    return array


def finite_rows(value: object, function: str, argument: str, columns: Sequence[str]) -> AnyArray:
    """(N, 6) or (6,) rows whose numbers are all finite (the samples of a motion); the first
    that is not is named by the argument, its row and its column."""
    array = rows6(value, function, argument)
    if array.ndim == 2 and not np.isfinite(array).all():
        row, column = (int(k) for k in np.argwhere(~np.isfinite(array))[0])
        raise ValueError(f"tmbs.{function}: {argument}, row {row}: {columns[column]} = "
                         f"{float(array[row, column])} is not a finite number")
    return array


def optional_finite_rows(value: object, function: str, argument: str,
                         columns: Sequence[str]) -> Optional[AnyArray]:
    return None if value is None else finite_rows(value, function, argument, columns)


def optional_rows6(value: object, function: str, argument: str) -> Optional[AnyArray]:
    return None if value is None else rows6(value, function, argument)


def pose6(value: object, function: str, argument: str) -> AnyArray:
    """Six real numbers, shape (6,) (NaN allowed: the status says why there is no result)."""
    array = real_array(value, function, argument)
    if array.shape != (6,):
        raise ValueError(f"tmbs.{function}: {argument} must be six numbers, shape (6,), got "
                         f"{array.shape}")
    return array


def one_row6(value: object, function: str, argument: str) -> AnyArray:
    """Six finite real numbers, shape (6,)."""
    array = real_array(value, function, argument)
    if array.shape != (6,):
        raise ValueError(f"tmbs.{function}: {argument} must be six numbers, shape (6,), got "
                         f"{array.shape}")
    if not all(map(math.isfinite, array.tolist())):  # six numbers: faster than np.isfinite
        raise ValueError(f"tmbs.{function}: {argument} must be finite, got {array.tolist()}")
    return array


def times(value: object, function: str, argument: str = "T") -> AnyArray:
    """A 1-D array of sample times [s]."""
    array = real_array(value, function, argument)
    if array.ndim != 1:
        raise ValueError(f"tmbs.{function}: {argument} must be a 1-D array of sample times [s], "
                         f"got shape {array.shape}")
    return array


def boolean(value: object, function: str, argument: str) -> bool:
    """True or False (a NumPy bool too); not a number or a string."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"tmbs.{function}: {argument} must be True or False, got "
                    f"{shown(value)}")


def integer(value: object, function: str, argument: str) -> int:
    """An integer (a NumPy integer too); not a bool, a float or a string."""
    if type(value) is int:
        return value
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
        return int(value)
    raise TypeError(f"tmbs.{function}: {argument} must be an integer, got {shown(value)}")


def optional_integer(value: object, function: str, argument: str) -> Optional[int]:
    return None if value is None else integer(value, function, argument)


def number(value: object, function: str, argument: str) -> float:
    """A finite real number; not a bool, a complex or a string."""
    if type(value) is float and math.isfinite(value):  # the common case, without the ABCs
        return value
    if (not isinstance(value, numbers.Real)) or isinstance(value, (bool, np.bool_)):
        raise TypeError(f"tmbs.{function}: {argument} must be a real number, got "
                        f"{shown(value)}")
    result = float(value)
    if not math.isfinite(result):
        raise ValueError(f"tmbs.{function}: {argument} must be a finite number, got {result}")
    return result


def optional_number(value: object, function: str, argument: str) -> Optional[float]:
    return None if value is None else number(value, function, argument)


def text(value: object, function: str, argument: str) -> str:
    if isinstance(value, str):
        return value
    raise TypeError(f"tmbs.{function}: {argument} must be a string, got {shown(value)}")


def choice(value: object, function: str, argument: str, allowed: Sequence[str]) -> str:
    """One of the allowed words."""
    word = text(value, function, argument)
    if word not in allowed:
        listing = ", ".join(f'"{name}"' for name in allowed)
        raise ValueError(f"tmbs.{function}: {argument} must be one of {listing}, got {word!r}")
    return word


def optional_choice(value: object, function: str, argument: str,
                    allowed: Sequence[str]) -> Optional[str]:
    return None if value is None else choice(value, function, argument, allowed)


def pair(value: object, function: str, argument: str) -> Union[Tuple[float, float], str, None]:
    """(MIN, MAX): two finite real numbers, or the command's text "MIN,MAX" (the core reads it
    and says what is wrong with it); None: not given."""
    if value is None or isinstance(value, str):
        return value
    array = real_array(value, function, argument)
    if array.shape != (2,):
        raise ValueError(f"tmbs.{function}: {argument} must be two numbers (MIN, MAX), got "
                         f"shape {array.shape}")
    low, high = (number(v.item(), function, argument) for v in array)
    return (low, high)


def platform(value: object, function: str) -> Optional[_core.Platform]:
    """A tmbs.Platform or None (the report's TMBS)."""
    if value is None or isinstance(value, _core.Platform):
        return value
    hint = (" (a configuration file: tmbs.Platform.from_toml(path))"
            if isinstance(value, str) else "")
    raise TypeError(f"tmbs.{function}: platform must be a tmbs.Platform{hint}, got "
                    f"{kind_name(value)}")


def numbers_list(value: object, function: str, argument: str) -> Union[list[float], str, None]:
    """One or more finite real numbers (a sequence, or the command's text "Z1,Z2")."""
    if value is None or isinstance(value, str):
        return value
    array = real_array(value, function, argument)
    if array.ndim != 1:
        raise TypeError(f"tmbs.{function}: {argument} must be a sequence of numbers, got "
                        f"{'a number' if array.ndim == 0 else 'shape ' + str(array.shape)}")
    if array.size == 0:
        raise ValueError(f"tmbs.{function}: {argument} must hold at least one number, got an "
                         f"empty sequence (leave it out for the default)")
    return [number(v.item(), function, argument) for v in array]


def dof_command(value: object, function: str, argument: str,
                count: int) -> Union[Tuple[Any, ...], str, None]:
    """(DOF, number, ...): a degree of freedom and `count` finite numbers, or the text."""
    if value is None or isinstance(value, str):
        return value
    if not isinstance(value, (tuple, list)) or len(value) != count + 1:
        numbers_named = "AMPLITUDE" if count == 1 else "AMPLITUDE, FREQUENCY"
        raise TypeError(f"tmbs.{function}: {argument} must be a tuple (DOF, {numbers_named}) "
                        f"with DOF one of {_DOFS}, got {shown(value)}")
    dof = text(value[0], function, f"{argument}'s DOF")
    return (dof, *(number(v, function, argument) for v in value[1:]))
