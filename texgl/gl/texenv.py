"""Texture environment entry points (spec 3.8.13-3.8.14): glTexEnv*, glGetTexEnv*.

Targets: GL_TEXTURE_ENV (mode, colour, the ARB/EXT_texture_env_combine
state, with the ARB_texture_env_crossbar TEXTUREn sources) and
GL_TEXTURE_FILTER_CONTROL (GL_TEXTURE_LOD_BIAS, EXT_texture_lod_bias).  The
_ARB/_EXT token aliases share their values, so they need no extra code.
GL_POINT_SPRITE takes GL_COORD_REPLACE (ARB_point_sprite).

Validation follows Mesa texenv.c: an unknown target, pname or enum value
is INVALID_ENUM; RGB_SCALE / ALPHA_SCALE other than 1, 2, 4 is
INVALID_VALUE; alpha operands must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA and
COMBINE_ALPHA cannot be a DOT3 function (INVALID_ENUM).
"""

from __future__ import annotations

import numpy as np

from ..pipeline.modes import CombineFunc, CombineOperand, CombineSource, EnvMode
from ..state import limits
from . import _context as C
from ._arrays import pad_params
from . import constants as K
from ._arrays import _flat

_ENV = int(K.GL_TEXTURE_ENV)
_POINT_SPRITE = int(K.GL_POINT_SPRITE)
_COORD_REPLACE = int(K.GL_COORD_REPLACE)
_FILTER_CONTROL = int(K.GL_TEXTURE_FILTER_CONTROL)

_MODES = {int(K.GL_REPLACE): EnvMode.REPLACE, int(K.GL_MODULATE): EnvMode.MODULATE,
          int(K.GL_DECAL): EnvMode.DECAL, int(K.GL_BLEND): EnvMode.BLEND,
          int(K.GL_ADD): EnvMode.ADD, int(K.GL_COMBINE): EnvMode.COMBINE,
          int(K.GL_NORMAL_MAP_TEXGL): EnvMode.NORMAL_MAP}
_MODE_ENUM = {v: k for k, v in _MODES.items()}

_FUNCS = {int(K.GL_REPLACE): CombineFunc.REPLACE, int(K.GL_MODULATE): CombineFunc.MODULATE,
          int(K.GL_ADD): CombineFunc.ADD, int(K.GL_ADD_SIGNED): CombineFunc.ADD_SIGNED,
          int(K.GL_INTERPOLATE): CombineFunc.INTERPOLATE, int(K.GL_SUBTRACT): CombineFunc.SUBTRACT,
          int(K.GL_DOT3_RGB): CombineFunc.DOT3_RGB, int(K.GL_DOT3_RGBA): CombineFunc.DOT3_RGBA,
          int(K.GL_DOT3_RGB_EXT): CombineFunc.DOT3_RGB_EXT,
          int(K.GL_DOT3_RGBA_EXT): CombineFunc.DOT3_RGBA_EXT}
_FUNC_ENUM = {v: k for k, v in _FUNCS.items()}
_DOT3 = {CombineFunc.DOT3_RGB, CombineFunc.DOT3_RGBA, CombineFunc.DOT3_RGB_EXT,
         CombineFunc.DOT3_RGBA_EXT}

_SOURCES = {int(K.GL_TEXTURE): CombineSource.TEXTURE, int(K.GL_CONSTANT): CombineSource.CONSTANT,
            int(K.GL_PRIMARY_COLOR): CombineSource.PRIMARY_COLOR,
            int(K.GL_PREVIOUS): CombineSource.PREVIOUS}
_SOURCE_ENUM = {v: k for k, v in _SOURCES.items()}

_OPERANDS = {int(K.GL_SRC_COLOR): CombineOperand.SRC_COLOR,
             int(K.GL_ONE_MINUS_SRC_COLOR): CombineOperand.ONE_MINUS_SRC_COLOR,
             int(K.GL_SRC_ALPHA): CombineOperand.SRC_ALPHA,
             int(K.GL_ONE_MINUS_SRC_ALPHA): CombineOperand.ONE_MINUS_SRC_ALPHA}
_OPERAND_ENUM = {v: k for k, v in _OPERANDS.items()}

_SOURCE_PNAMES = {}
_OPERAND_PNAMES = {}
for _i in range(3):
    _SOURCE_PNAMES[int(getattr(K, f"GL_SOURCE{_i}_RGB"))] = ("source_rgb", _i)
    _SOURCE_PNAMES[int(getattr(K, f"GL_SOURCE{_i}_ALPHA"))] = ("source_alpha", _i)
    _OPERAND_PNAMES[int(getattr(K, f"GL_OPERAND{_i}_RGB"))] = ("operand_rgb", _i)
    _OPERAND_PNAMES[int(getattr(K, f"GL_OPERAND{_i}_ALPHA"))] = ("operand_alpha", _i)

_MODE_P = int(K.GL_TEXTURE_ENV_MODE)
_COLOR_P = int(K.GL_TEXTURE_ENV_COLOR)
_COMBINE_RGB = int(K.GL_COMBINE_RGB)
_COMBINE_ALPHA = int(K.GL_COMBINE_ALPHA)
_RGB_SCALE = int(K.GL_RGB_SCALE)
_ALPHA_SCALE = int(K.GL_ALPHA_SCALE)
_LOD_BIAS = int(K.GL_TEXTURE_LOD_BIAS)


def _decode_source(v: int):
    s = _SOURCES.get(v)
    if s is not None:
        return s
    n = v - int(K.GL_TEXTURE0)
    if 0 <= n < limits.MAX_TEXTURE_UNITS:
        return int(CombineSource.TEXTURE0) + n   # ARB_texture_env_crossbar
    return None


def _encode_source(s) -> int:
    if isinstance(s, CombineSource) and s in _SOURCE_ENUM:
        return _SOURCE_ENUM[s]
    return int(K.GL_TEXTURE0) + int(s) - int(CombineSource.TEXTURE0)


def _clamp01(v):
    v = float(v)
    return 0.0 if v < 0.0 else 1.0 if v > 1.0 else v


def _set(unit, attr, value, index=None):
    """Set an env attribute; bump the unit's env version only on a change."""
    if index is None:
        if getattr(unit, attr) != value:
            setattr(unit, attr, value)
            unit.touch_env()
    else:
        lst = getattr(unit, attr)
        if lst[index] != value:
            lst[index] = value
            unit.touch_env()


def _tex_env(op, target, pname, values, from_ints):
    args = (target, pname, values if len(values) != 1 else values[0])
    if not C.outside_begin_end(op, args):
        return
    if not values:
        return C.invalid_value(op, *args, hint="no value given")
    unit = C.current().state.texture.unit
    t, p = int(target), int(pname)
    if t == _FILTER_CONTROL:
        if p != _LOD_BIAS:
            return C.invalid_enum(op, *args, hint="bad pname")
        _set(unit, "lod_bias", float(values[0]))
        return
    if t == _POINT_SPRITE:
        if p != _COORD_REPLACE:
            return C.invalid_enum(op, *args, hint="GL_POINT_SPRITE takes GL_COORD_REPLACE")
        _set(unit, "coord_replace", bool(values[0]))
        return
    if t != _ENV:
        return C.invalid_enum(op, *args, hint="bad target")
    if p == _COLOR_P:
        values = pad_params(values, 4)
        if len(values) < 4:
            return C.invalid_value(op, *args, hint="GL_TEXTURE_ENV_COLOR needs 4 values")
        if from_ints:
            vals = [(2.0 * float(v) + 1.0) / 4294967295.0 for v in values[:4]]
        else:
            vals = [float(v) for v in values[:4]]
        _set(unit, "env_color", tuple(_clamp01(v) for v in vals))
        return
    v = values[0]
    if p in (_RGB_SCALE, _ALPHA_SCALE):
        s = float(v)
        if s not in (1.0, 2.0, 4.0):
            return C.invalid_value(op, *args, hint="scale must be 1, 2 or 4")
        _set(unit, "rgb_scale" if p == _RGB_SCALE else "alpha_scale", s)
        return
    iv = int(v)
    if p == _MODE_P:
        m = _MODES.get(iv)
        if m is None:
            return C.invalid_enum(op, *args, hint="bad mode")
        _set(unit, "env_mode", m)
    elif p in (_COMBINE_RGB, _COMBINE_ALPHA):
        f = _FUNCS.get(iv)
        if f is None or (p == _COMBINE_ALPHA and f in _DOT3):
            return C.invalid_enum(op, *args, hint="bad combine function")
        _set(unit, "combine_rgb" if p == _COMBINE_RGB else "combine_alpha", f)
    elif p in _SOURCE_PNAMES:
        s = _decode_source(iv)
        if s is None:
            return C.invalid_enum(op, *args, hint="bad source")
        attr, i = _SOURCE_PNAMES[p]
        _set(unit, attr, s, i)
    elif p in _OPERAND_PNAMES:
        o = _OPERANDS.get(iv)
        attr, i = _OPERAND_PNAMES[p]
        if o is None or (attr == "operand_alpha" and o not in (
                CombineOperand.SRC_ALPHA, CombineOperand.ONE_MINUS_SRC_ALPHA)):
            return C.invalid_enum(op, *args, hint="bad operand")
        _set(unit, attr, o, i)
    else:
        return C.invalid_enum(op, *args, hint="bad pname")


def glTexEnvi(target, pname, param):
    """Set texture environment state (spec 3.8.13)."""
    _tex_env("glTexEnvi", target, pname, [int(param)], True)


def glTexEnvf(target, pname, param):
    """Set texture environment state (spec 3.8.13)."""
    _tex_env("glTexEnvf", target, pname, [float(param)], False)


def glTexEnviv(target, pname, params):
    """Set texture environment state from a vector (colour integers map to [-1, 1])."""
    _tex_env("glTexEnviv", target, pname, [int(v) for v in _flat(params)], True)


def glTexEnvfv(target, pname, params):
    """Set texture environment state from a vector of floats."""
    _tex_env("glTexEnvfv", target, pname, [float(v) for v in _flat(params)], False)


def glTexEnv(target, pname, param):
    """PyOpenGL's glTexEnv: a scalar or a sequence."""
    if isinstance(param, (list, tuple, np.ndarray)):
        return glTexEnvfv(target, pname, param)
    if isinstance(param, float):
        return glTexEnvf(target, pname, param)
    return glTexEnvi(target, pname, param)


def _env_value(unit, t, p):
    """(value, kind) with kind 'enum', 'float' or 'color'; (None, None) if invalid."""
    if t == _FILTER_CONTROL:
        return (unit.lod_bias, "float") if p == _LOD_BIAS else (None, None)
    if t == _POINT_SPRITE:
        return (int(unit.coord_replace), "enum") if p == _COORD_REPLACE else (None, None)
    if t != _ENV:
        return None, "target"
    if p == _MODE_P:
        return _MODE_ENUM[unit.env_mode], "enum"
    if p == _COLOR_P:
        return unit.env_color, "color"
    if p == _COMBINE_RGB:
        return _FUNC_ENUM[unit.combine_rgb], "enum"
    if p == _COMBINE_ALPHA:
        return _FUNC_ENUM[unit.combine_alpha], "enum"
    if p == _RGB_SCALE:
        return unit.rgb_scale, "float"
    if p == _ALPHA_SCALE:
        return unit.alpha_scale, "float"
    if p in _SOURCE_PNAMES:
        attr, i = _SOURCE_PNAMES[p]
        return _encode_source(getattr(unit, attr)[i]), "enum"
    if p in _OPERAND_PNAMES:
        attr, i = _OPERAND_PNAMES[p]
        return _OPERAND_ENUM[getattr(unit, attr)[i]], "enum"
    return None, None


def _get_tex_env(op, target, pname, as_int):
    args = (target, pname)
    if not C.outside_begin_end(op, args):
        return None
    unit = C.current().state.texture.unit
    v, kind = _env_value(unit, int(target), int(pname))
    if v is None:
        return C.invalid_enum(op, *args, hint="bad target" if kind == "target" else "bad pname")
    if kind == "color":
        if as_int:
            return np.array([int(2147483647.0 * c) for c in v], np.int32)
        return np.array(v, np.float32)
    if as_int:
        return np.int32(int(np.floor(float(v) + 0.5)) if kind == "float" else int(v))
    return np.float32(v)


def glGetTexEnviv(target, pname):
    """Texture environment state as int32 (enums as GL values, the colour scaled to int)."""
    return _get_tex_env("glGetTexEnviv", target, pname, True)


def glGetTexEnvfv(target, pname):
    """Texture environment state as float32."""
    return _get_tex_env("glGetTexEnvfv", target, pname, False)
