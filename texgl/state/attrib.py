"""Attribute stacks (spec 6.1.14): what glPushAttrib / glPushClientAttrib save.

The groups follow the "Attribute" column of the spec's state tables (spec
6.2).  They are described by *where their state lives*, not field by field,
so state added later joins its group without changes here:

* whole objects (lighting, evaluators, fog, the current values, a texture
  unit) are copied with :func:`copy.deepcopy` of their public attributes;
* the fields of :class:`~texgl.state.gl_state.RasterState`,
  :class:`~texgl.state.gl_state.FragmentState` and
  :class:`~texgl.state.gl_state.TransformState` are split among groups by
  name (``point_*`` -> POINT, ``stencil_*`` -> STENCIL_BUFFER, ...);
* private attributes (``_cache``...), version counters and matrix stacks are
  never saved: they are derived state, or not attribute state at all (the
  matrices, spec table 6.x "—").  After a restore the objects' invalidation
  hooks (``changed``, ``touch_env``) run and texture object parameters go
  through ``set_param`` (which bumps the object's version).

Capability flags stored outside these objects (``stored_enables``) are
restored by the API layer (``texgl.gl.attrib``) through glEnable, so this
module sees no GL enums.

Deviations from Mesa 22 (texgl follows the spec's tables): FOG_BIT and
ENABLE_BIT restore GL_COLOR_SUM, FOG_BIT restores GL_FOG_COORD_SRC and
HINT_BIT restores GL_GENERATE_MIPMAP_HINT; Mesa restores none of them.
"""

from __future__ import annotations

import copy
import enum

import numpy as np

from .lists import list_state
from .matrix_stack import MatrixStack
from .texture import TextureObject

__all__ = ["SERVER_GROUPS", "CLIENT_GROUPS", "AttribStacks", "attrib_stacks", "snapshot",
           "restore", "client_snapshot", "client_restore"]

SERVER_GROUPS = ("current", "point", "line", "polygon", "polygon_stipple", "pixel_mode",
                 "lighting", "fog", "depth_buffer", "accum_buffer", "stencil_buffer",
                 "viewport", "transform", "enable", "color_buffer", "hint", "eval", "list",
                 "texture", "scissor", "multisample")
CLIENT_GROUPS = ("pixel_store", "vertex_array")


class AttribStacks:
    """The server and client attribute stacks of one context (spec 6.1.14).

    Attributes
    ----------
    server, client : list
        Saved entries, innermost last.
    max_depth, max_client_depth : int
        GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
    """

    def __init__(self, max_depth: int = 16, max_client_depth: int = 16):
        self.server: list = []
        self.client: list = []
        self.max_depth = max_depth
        self.max_client_depth = max_client_depth


def attrib_stacks(st) -> AttribStacks:
    """The :class:`AttribStacks` of a GLState."""
    return st.attrib


# --- which attributes are saved ---------------------------------------------------------

_names_cache: dict = {}


def _saved_names(obj) -> list:
    """Public attributes of ``obj`` that are attribute state (no caches, versions, stacks)."""
    key = (type(obj), tuple(vars(obj)))
    got = _names_cache.get(key)
    if got is None:
        got = _names_cache[key] = _find_saved_names(obj)
    return got


def _find_saved_names(obj) -> list:
    out = []
    for name, v in vars(obj).items():
        if name.startswith("_") or name == "version" or name.endswith("_version"):
            continue
        if isinstance(v, MatrixStack):
            continue
        out.append(name)
    return out


def _raster_group(name: str) -> str:
    if name.startswith("point_"):
        return "point"
    if name.startswith("line_"):
        return "line"
    if name.startswith("polygon_stipple"):
        return "polygon_stipple"
    if name == "shade_model":
        return "lighting"
    return "polygon"       # cull face, front face, polygon mode, offsets, smooth


def _fragment_group(name: str) -> str:
    if name.startswith("scissor_"):
        return "scissor"
    if name.startswith("stencil_") or name == "clear_stencil":
        return "stencil_buffer"
    if name.startswith("depth_") or name == "clear_depth":
        return "depth_buffer"
    if name.startswith("accum_") or name == "clear_accum":
        return "accum_buffer"
    if name.startswith("read_"):
        return "pixel_mode"
    if name == "query_slot":
        return "none"      # the active query is no attribute group's (spec 6.1.14)
    return "color_buffer"  # alpha test, blend, dither, logic op, masks, clear colour


def _transform_group(name: str) -> str:
    return "viewport" if name in ("viewport", "depth_range") else "transform"


# GLState attributes (if present) saved whole by one group.
_WHOLE = {
    "current": ("current", "raster_pos", "raster_position"),
    "lighting": ("lighting",),
    "fog": ("fog",),
    "eval": ("evaluator", "eval"),
    "pixel_mode": ("pixel_transfer", "pixel_maps", "pixel_zoom", "pixel_mode"),
    "multisample": ("multisample",),
}
# Attributes of those objects that belong to another group (spec tables).
_MOVED = {
    ("lighting", "color_sum"): "fog",        # GL_COLOR_SUM is "fog/enable" (table 6.10)
    ("fog", "hint"): "hint",
}


def _fields(st, group: str) -> list:
    """[(object, [attribute names])] holding ``group``'s state."""
    parts = []
    for attr in _WHOLE.get(group, ()):
        obj = getattr(st, attr, None)
        if obj is None:
            continue
        names = [n for n in _saved_names(obj) if (attr, n) not in _MOVED]
        parts.append((obj, names))
    for (attr, n), g in _MOVED.items():
        obj = getattr(st, attr, None)
        if g == group and obj is not None and hasattr(obj, n):
            parts.append((obj, [n]))
    for attr, split in (("raster", _raster_group), ("fragment", _fragment_group),
                        ("transform", _transform_group)):
        obj = getattr(st, attr, None)
        if obj is not None:
            names = [n for n in _saved_names(obj) if split(n) == group]
            if names:
                parts.append((obj, names))
    if group == "hint":
        parts.append((st, ["hints"]))
    return parts


def _keep_memo(st) -> dict:
    """A deepcopy memo that keeps texture objects (and the state groups) by reference."""
    memo = {}
    ts = getattr(st, "texture", None)
    if ts is not None:
        for obj in (*ts.defaults.values(), *ts.proxies.values(), *ts.objects.values()):
            memo[id(obj)] = obj
    for v in vars(st).values():
        if not isinstance(v, (int, float, str, bool, type(None), dict, list, tuple)):
            memo[id(v)] = v
    return memo


_SCALARS = (int, float, bool, str, bytes, type(None), enum.Enum, np.generic)


def _copy_value(v, memo):
    """A deep copy, skipping the common immutable cases (enums, numbers, tuples of them)."""
    if isinstance(v, _SCALARS):
        return v
    if type(v) is tuple and all(isinstance(x, _SCALARS) for x in v):
        return v
    return copy.deepcopy(v, memo)


def _copy_fields(obj, names, memo) -> tuple:
    return (obj, {n: _copy_value(getattr(obj, n), memo) for n in names})


def _restore_fields(obj, values: dict) -> None:
    for n, v in values.items():
        setattr(obj, n, v)
    for hook in ("changed", "touch_env", "invalidate"):
        fn = getattr(obj, hook, None)
        if callable(fn):
            fn()


# --- texture group (spec 6.1.14: bindings and the bound objects' parameters) ----------

_OBJECT_SKIP = {"name", "target", "faces"}


def _object_params(obj: TextureObject, memo) -> dict:
    return {n: _copy_value(getattr(obj, n), memo) for n in _saved_names(obj)
            if n not in _OBJECT_SKIP}


def _texture_snapshot(st, memo):
    ts = st.texture
    units = []
    seen = {}              # the default objects are bound on every unit: copy them once

    def params(obj):
        got = seen.get(id(obj))
        if got is None:
            got = seen[id(obj)] = _object_params(obj, memo)
        return got

    for u in ts.units:
        names = [n for n in _saved_names(u) if n != "bindings"]
        fields = _copy_fields(u, names, memo)
        bindings = {t: (obj.name, params(obj)) for t, obj in u.bindings.items()}
        units.append((fields, bindings))
    return (ts.active_unit, units)


def _texture_restore(st, saved) -> None:
    ts = st.texture
    active, units = saved
    for u, ((obj, values), bindings) in zip(ts.units, units):
        _restore_fields(obj, values)
        for t, (name, params) in bindings.items():
            if name == 0:
                tex = ts.defaults[t]
            else:
                tex = ts.objects.get(name)
                if tex is None:
                    # Deleted since the push: like Mesa, glBindTexture(name) makes a
                    # new (empty) object, which then gets the saved parameters.
                    tex = TextureObject(name, t)
                    ts.objects[name] = tex
                    ts.reserved.add(name)
                elif tex.target is not None and tex.target != t:
                    continue   # the name now belongs to another target
            u.bindings[t] = tex
            for p, v in params.items():
                tex.set_param(p, v)
    ts.active_unit = active


# --- public ---------------------------------------------------------------------------

def snapshot(st, groups) -> list:
    """Save the server attribute ``groups`` (names from :data:`SERVER_GROUPS`).

    Returns
    -------
    list
        Opaque entries for :func:`restore`.
    """
    memo = _keep_memo(st)
    lighting = getattr(st, "lighting", None)
    if lighting is not None and hasattr(lighting, "sync_color_material"):
        lighting.sync_color_material()   # lazily tracked materials must be current
    out = []
    for g in groups:
        if g == "texture":
            out.append(("texture", _texture_snapshot(st, memo)))
        elif g == "list":
            out.append(("list", list_state(st).base))
        else:
            for obj, names in _fields(st, g):
                out.append(("fields", _copy_fields(obj, names, memo)))
    return out


def restore(st, saved: list) -> None:
    """Restore what :func:`snapshot` saved."""
    for kind, data in saved:
        if kind == "fields":
            _restore_fields(*data)
        elif kind == "texture":
            _texture_restore(st, data)
        elif kind == "list":
            list_state(st).base = data


def client_snapshot(st, groups) -> list:
    """Save client attribute ``groups`` ("pixel_store", "vertex_array").

    Vertex arrays keep their data by reference: GL saves the pointers, not
    the memory they point to.
    """
    from .gl_state import ClientArray
    out = []
    if "pixel_store" in groups:
        ps = st.pixel_store
        out.append(("fields", (ps, {n: getattr(ps, n) for n in _saved_names(ps)})))
    if "vertex_array" in groups:
        arrays = st.arrays
        for name, v in vars(arrays).items():
            if isinstance(v, ClientArray):
                out.append(("array", (v, v.snapshot())))
            elif isinstance(v, list) and v and all(isinstance(a, ClientArray) for a in v):
                out.extend(("array", (a, a.snapshot())) for a in v)
            elif not name.startswith("_"):
                out.append(("fields", (arrays, {name: copy.copy(v)})))
    return out


def client_restore(st, saved: list) -> None:
    """Restore what :func:`client_snapshot` saved."""
    for kind, data in saved:
        if kind == "array":
            arr, snap = data
            arr.restore(snap)
        else:
            obj, values = data
            for n, v in values.items():
                setattr(obj, n, v)
