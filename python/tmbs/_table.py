"""What every tmbs result shares: read-only fields, the command's CSV columns and a short repr."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Any, TypeVar, Union

import numpy as np
import numpy.typing as npt

AnyArray = npt.NDArray[Any]
FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
StrArray = npt.NDArray[np.str_]

POSE = ("EUx", "EUy", "EUz", "X", "Y", "Z")
RATES = ("WX", "WY", "WZ", "VX", "VY", "VZ")
ACCELERATIONS = ("WDX", "WDY", "WDZ", "AX", "AY", "AZ")


def numbered(prefix: str, count: int = 6) -> tuple[str, ...]:
    """prefix1 .. prefix<count>: the columns of one quantity a actuator (L1 .. L6)."""
    return tuple(f"{prefix}{i}" for i in range(1, count + 1))


def stack(columns: Mapping[str, Any], names: Sequence[str]) -> FloatArray:
    """The named columns side by side, (N, len(names)), float64."""
    return np.column_stack([np.asarray(columns[name], dtype=np.float64) for name in names])


def strings(values: Union[Sequence[str], str, npt.NDArray[Any]]) -> StrArray:
    """Texts as a NumPy array of str (one element for one text); "" where a cell is empty."""
    if isinstance(values, str):
        values = [values]
    return np.array(["" if value is None else str(value) for value in values], dtype=np.str_)


def text_column(value: Any) -> list[str]:
    """A core's text column as the command's texts. A column without rows, or whose cells are
    all empty, comes from the core as numbers (an empty or an all-NaN array): "" each."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, np.ndarray):
        return [""] * len(value)
    return ["" if item is None else str(item) for item in value]


_R = TypeVar("_R", bound="Result")


def texts(value: Union[str, Sequence[str]]) -> Union[StrArray, str]:
    """A core's per-row texts: a str stays one (a (6,) input), a list becomes an array of str."""
    return value if isinstance(value, str) else strings(value)


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Result:
    """The base of the tmbs results: read-only fields (NumPy arrays shaped for the data) and
    columns(), the table of the tmbs command of the same name."""

    _columns: dict[str, Any] = dataclasses.field(repr=False)

    @classmethod
    def _build(cls: type[_R], **fields: Any) -> _R:
        """An instance from its fields by name, without the frozen dataclass's __init__ (one
        object.__setattr__ a field): for the results of the calls made a row at a time."""
        result = object.__new__(cls)
        result.__dict__.update(fields)
        return result

    def columns(self) -> dict[str, Any]:
        """The command's CSV columns, keyed by their names without units, in the command's
        order: the numbers as float64 arrays bit for bit, the texts as lists of str (so that
        ``pandas.DataFrame(result.columns())`` is the command's table)."""
        return dict(self._columns)

    def __repr__(self) -> str:
        shown = []
        for field in dataclasses.fields(self):
            if field.name.startswith("_"):
                continue
            value = getattr(self, field.name)
            if isinstance(value, np.ndarray):
                shown.append(f"{field.name}{list(value.shape)}")
            elif isinstance(value, (Result, list)):
                shown.append(field.name)
            else:
                shown.append(f"{field.name}={value!r}")
        return f"<tmbs.{type(self).__name__} {', '.join(shown)}>"


def columns_of(result: Mapping[str, Any], leave_out: Sequence[str] = ()) -> dict[str, Any]:
    """A core result's table columns: the entries that are not run-level values."""
    return {name: value for name, value in result.items() if name not in leave_out}
