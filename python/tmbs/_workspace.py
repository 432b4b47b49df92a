"""tmbs.workspace: the motion base's data sheet at a pose, and its slices, as `tmbs workspace`."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Any, Optional, Union

import numpy as np

from . import _arguments as check
from . import _core
from ._arguments import ArrayLike, Pair
from ._core import Platform
from ._table import FloatArray, IntArray, Result, StrArray, strings, text_column

_TEXTS = ("dof", "unit", "min_limit", "max_limit", "speed_unit", "speed_limit", "force_unit",
          "force_min_limit", "force_max_limit", "status")
_NUMBERS = ("min", "max", "speed", "force_min", "force_max", "force_min_no_weight",
            "force_max_no_weight")
_ANGULAR_UNITS = ("rad", "deg")


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class Slices(Result):
    """The constant-orientation slices and the volume (the table of `tmbs workspace --slices`);
    the last row is the volume [in^3].

    Attributes
    ----------
    plane : ndarray of str, (K,)
    level : ndarray, (K,)
        The slice's height or offset [in].
    size, size_error : ndarray, (K,)
        The slice's area [in^2] (the volume's [in^3]) and its error bound.
    size_unit : ndarray of str, (K,)
    min_cond_S, min_cond_X, min_cond_Y, min_cond_Z : ndarray, (K,)
        The smallest cond S on the slice and where [in].
    samples : ndarray of int64, (K,)
    status : ndarray of str, (K,)
    boundary : list of ndarray, (rays, 2)
        Per slice (not the volume), the traced boundary in the plane's two coordinates [in].
    u, v : list of ndarray
        Per slice, the grid's coordinates [in].
    condition : list of ndarray, (len(v), len(u))
        Per slice, cond S on the grid, NaN outside.
    """

    plane: StrArray
    level: FloatArray
    size: FloatArray
    size_error: FloatArray
    size_unit: StrArray
    min_cond_S: FloatArray  # noqa: N815
    min_cond_X: FloatArray  # noqa: N815
    min_cond_Y: FloatArray  # noqa: N815
    min_cond_Z: FloatArray  # noqa: N815
    samples: IntArray
    status: StrArray
    boundary: list[FloatArray]
    u: list[FloatArray]
    v: list[FloatArray]
    condition: list[FloatArray]


@dataclasses.dataclass(frozen=True, repr=False, eq=False)
class DataSheet(Result):
    """The data sheet (tmbs.workspace; the table of `tmbs workspace`): one row per degree of
    freedom EUx, EUy, EUz, X, Y, Z and the payload row, always (NaN, with the reason in status,
    where a limit it needs was not given).

    Attributes
    ----------
    dof : ndarray of str, (7,)
        "EUx" .. "Z", "payload".
    unit : ndarray of str, (7,)
        "rad" (or "deg"), "in", "lb".
    min, max : ndarray, (7,)
        The excursion within the stroke [rad or in] (NaN without stroke limits).
    min_limit, max_limit : ndarray of str, (7,)
        What stops each, e.g. "L3 max_length".
    speed : ndarray, (7,)
        The speed the actuator rate limit allows [rad/s or in/s].
    speed_unit, speed_limit : ndarray of str, (7,)
    force_min, force_max : ndarray, (7,)
        The largest pure torques [in lb] and forces [lb] with the platform's weight held; the
        payload [lb] in force_max.
    force_unit, force_min_limit, force_max_limit : ndarray of str, (7,)
    force_min_no_weight, force_max_no_weight : ndarray, (7,)
        The same about zero force.
    status : ndarray of str, (7,)
    slices : Slices or None
        With slices=True.
    """

    dof: StrArray
    unit: StrArray
    min: FloatArray
    max: FloatArray
    min_limit: StrArray
    max_limit: StrArray
    speed: FloatArray
    speed_unit: StrArray
    speed_limit: StrArray
    force_min: FloatArray
    force_max: FloatArray
    force_unit: StrArray
    force_min_limit: StrArray
    force_max_limit: StrArray
    force_min_no_weight: FloatArray
    force_max_no_weight: FloatArray
    status: StrArray
    slices: Optional[Slices]


def _sheet_fields(table: Mapping[str, Any]) -> dict[str, Any]:
    columns: dict[str, list[Any]] = {name: text_column(table[name]) for name in _TEXTS}
    for name in _NUMBERS:
        columns[name] = list(np.asarray(table[name], dtype=np.float64))
    angular = [unit in _ANGULAR_UNITS for unit in columns["unit"]]
    # The payload row has no speed, so no speed unit.
    columns["speed_unit"] = [given or ("" if dof == "payload" else f"{unit}/s") for given, unit, dof
                             in zip(columns["speed_unit"], columns["unit"], columns["dof"])]
    columns["force_unit"] = [given or ("in lb" if is_angular else "lb") for given, is_angular
                             in zip(columns["force_unit"], angular)]
    if "payload" not in columns["dof"]:
        for name in _TEXTS:
            columns[name].append("")
        for name in _NUMBERS:
            columns[name].append(float("nan"))
        columns["dof"][-1], columns["unit"][-1], columns["force_unit"][-1] = ("payload", "lb",
                                                                              "lb")
        columns["status"][-1] = "not computed: no force limits (force=(MIN, MAX)) were given"
    fields: dict[str, Any] = {name: strings(columns[name]) for name in _TEXTS}
    fields.update({name: np.array(columns[name], dtype=np.float64) for name in _NUMBERS})
    return fields


def _slices(table: Mapping[str, Any]) -> Slices:
    fields: dict[str, Any] = {}
    for field in dataclasses.fields(Slices):
        if field.name.startswith("_"):
            continue
        value = table[field.name]
        if field.name in ("boundary", "u", "v", "condition"):
            fields[field.name] = list(value)
        else:
            fields[field.name] = strings(value) if isinstance(value, list) else np.asarray(value)
    columns = {name: value for name, value in table.items()
               if name not in ("boundary", "u", "v", "condition")}
    return Slices(columns, **fields)


def workspace(*, pose: Optional[ArrayLike] = None, stroke: Optional[Pair] = None,
              max_speed: Optional[float] = None, force: Optional[Pair] = None,
              slices: bool = False, levels: Optional[Union[Sequence[float], str]] = None,
              rays: Optional[int] = None, grid: Optional[int] = None,
              cells: Optional[int] = None, platform: Optional[Platform] = None,
              degrees: bool = False) -> DataSheet:
    """The motion base's data sheet at a pose, as `tmbs workspace`: the excursion of each
    degree of freedom within the stroke, the speed the actuator rate limit allows (from S,
    Eq 35-38), the largest pure forces and torques within the actuator force limits (the
    wrench map, Eq 11-15) and the payload; with slices=True the constant-orientation slices
    and the volume. At least one limit is needed (given or in the platform's [limits]).

    Parameters
    ----------
    pose : array_like (6,), optional
        EUx, EUy, EUz [rad], X, Y, Z [in] (default: neutral).
    stroke : (float, float) or str, optional
        (MIN, MAX) actuator length [in].
    max_speed : float, optional
        The largest |LD| [in/s].
    force : (float, float) or str, optional
        (MIN, MAX) actuator force [lb] (positive pushes: the actuator extends against the
        load).
    slices : bool
        The slices and the volume (needs stroke limits).
    levels : sequence of float or str, optional
        The heights Z1, Z2, ... of the X-Y slices [in] (default: 5 across the heave
        excursion).
    rays, grid, cells : int, optional
        Rays per slice (256), grid nodes per side of a slice (41), cells per face of the
        volume's cube (32).
    platform : tmbs.Platform, optional
        The motion base; its [limits] apply under the options.
    degrees : bool
        The pose's angles and the rows EUx..EUz (min, max, speed) in deg and deg/s.

    Returns
    -------
    DataSheet
    """
    name = "workspace"
    settings: dict[str, Any] = dict(
        pose=None if pose is None else check.one_row6(pose, name, "pose"),
        stroke=check.pair(stroke, name, "stroke"),
        max_speed=check.optional_number(max_speed, name, "max_speed"),
        force=check.pair(force, name, "force"), slices=check.boolean(slices, name, "slices"),
        levels=check.numbers_list(levels, name, "levels"),
        rays=check.optional_integer(rays, name, "rays"),
        grid=check.optional_integer(grid, name, "grid"),
        cells=check.optional_integer(cells, name, "cells"),
        platform=check.platform(platform, name), degrees=check.boolean(degrees, name, "degrees"))
    answer = _core.workspace(**settings)
    table = {key: value for key, value in answer.items() if key != "slices"}
    # The command's text columns as text: "" where the command leaves a cell empty.
    table.update({key: text_column(table[key]) for key in _TEXTS if key in table})
    sliced = _slices(answer["slices"]) if "slices" in answer else None
    return DataSheet(table, slices=sliced, **_sheet_fields(table))
