"""Lighting entry points (spec 2.14): glLight, glLightModel, glMaterial,
glColorMaterial and their queries.

Conventions taken from Mesa (``src/mesa/main/light.c``):

* GL_POSITION is transformed by the modelview matrix current at the call,
  GL_SPOT_DIRECTION by its upper-left 3x3; both are stored (and returned by
  glGetLight) in eye coordinates.
* Integer colours (glLightiv, glLightModeliv, glMaterialiv) map the full
  integer range onto [-1, 1] with (2c + 1) / (2^32 - 1); other integer
  parameters convert as plain numbers.
* glGetLightiv truncates positions, directions and scalars to integers and
  returns colours as trunc(c * (2^31 - 1)); glGetMaterialiv rounds the
  shininess and colour indexes.
* glMaterial is allowed between glBegin and glEnd (spec 2.14.2).  texgl
  applies it to the whole batch (the material at glEnd is used for every
  vertex of the batch): a deliberate approximation of per-vertex materials.

Deliberate deviation: the scalar forms (glLightf, glLightModelf, glMaterialf
and their i versions) reject vector parameters with GL_INVALID_ENUM, as the
spec and the man pages say; Mesa silently accepts them and pads the vector.
"""

from __future__ import annotations

import math

import numpy as np

from ..pipeline.modes import Face
from ..state import limits
from . import _context as C
from ._arrays import pad_params
from . import _decode as D
from . import constants as K
from ._get_registry import getters

_LIGHT_VECTORS = {int(K.GL_AMBIENT): 4, int(K.GL_DIFFUSE): 4, int(K.GL_SPECULAR): 4,
                  int(K.GL_POSITION): 4, int(K.GL_SPOT_DIRECTION): 3}
_LIGHT_SCALARS = {int(K.GL_SPOT_EXPONENT), int(K.GL_SPOT_CUTOFF), int(K.GL_CONSTANT_ATTENUATION),
                  int(K.GL_LINEAR_ATTENUATION), int(K.GL_QUADRATIC_ATTENUATION)}
_LIGHT_COLORS = {int(K.GL_AMBIENT): "ambient", int(K.GL_DIFFUSE): "diffuse",
                 int(K.GL_SPECULAR): "specular"}
_LIGHT_FIELDS = {**_LIGHT_COLORS, int(K.GL_POSITION): "position",
                 int(K.GL_SPOT_DIRECTION): "spot_direction",
                 int(K.GL_SPOT_EXPONENT): "spot_exponent", int(K.GL_SPOT_CUTOFF): "spot_cutoff",
                 int(K.GL_CONSTANT_ATTENUATION): "constant_attenuation",
                 int(K.GL_LINEAR_ATTENUATION): "linear_attenuation",
                 int(K.GL_QUADRATIC_ATTENUATION): "quadratic_attenuation"}

_MATERIAL_VECTORS = {int(K.GL_AMBIENT): 4, int(K.GL_DIFFUSE): 4, int(K.GL_SPECULAR): 4,
                     int(K.GL_EMISSION): 4, int(K.GL_AMBIENT_AND_DIFFUSE): 4,
                     int(K.GL_COLOR_INDEXES): 3}
_MATERIAL_COLORS = {int(K.GL_AMBIENT): ("ambient",), int(K.GL_DIFFUSE): ("diffuse",),
                    int(K.GL_SPECULAR): ("specular",), int(K.GL_EMISSION): ("emission",),
                    int(K.GL_AMBIENT_AND_DIFFUSE): ("ambient", "diffuse")}

_COLOR_MATERIAL_MODES = {int(K.GL_EMISSION): "emission", int(K.GL_AMBIENT): "ambient",
                         int(K.GL_DIFFUSE): "diffuse", int(K.GL_SPECULAR): "specular",
                         int(K.GL_AMBIENT_AND_DIFFUSE): "ambient_and_diffuse"}
_COLOR_MATERIAL_ENUM = {v: k for k, v in _COLOR_MATERIAL_MODES.items()}

_COLOR_CONTROL = {int(K.GL_SINGLE_COLOR): False, int(K.GL_SEPARATE_SPECULAR_COLOR): True}

_MAX_SHININESS = 128.0            # Mesa's MaxShininess (spec: at least 128)
_MAX_SPOT_EXPONENT = 128.0        # Mesa's MaxSpotExponent


def _lighting():
    return C.current().state.lighting


def _values(op, params, n):
    """``params`` (scalar or sequence) as a list of at least ``n`` numbers."""
    try:
        vals = np.asarray(params, dtype=np.float64).reshape(-1)
    except Exception:
        raise TypeError(f"{op} expects a sequence of {n} numbers") from None
    if vals.size == 0:
        raise ValueError(f"{op} expects {n} values, got none")
    return pad_params(vals[:n].tolist(), n)


def _int_color(c) -> float:
    """Integer colour component to float (spec 2.7, table 2.9, GL <= 4.1 rule)."""
    return (2.0 * float(int(c)) + 1.0) / 4294967295.0


def _float_to_int_color(c) -> int:
    """Mesa's FLOAT_TO_INT for colour queries (of the float32 it stores), clamped to int32."""
    v = float(np.float32(c)) * 2147483647.0
    if math.isnan(v):
        return 0
    return int(max(-2147483648.0, min(2147483647.0, math.trunc(v))))


def _trunc_int(v) -> int:
    v = float(np.float32(v))
    if math.isnan(v):
        return 0
    return int(max(-2147483648.0, min(2147483647.0, math.trunc(v))))


def _light_index(light):
    i = int(light) - int(K.GL_LIGHT0)
    return i if 0 <= i < limits.MAX_LIGHTS else None


# --- glLight -------------------------------------------------------------------

def _light(op, light, pname, params, scalar, integer):
    args = (light, pname, params)
    if not C.outside_begin_end(op, args):
        return
    i = _light_index(light)
    key = int(pname)
    if i is None or key not in _LIGHT_FIELDS or (scalar and key not in _LIGHT_SCALARS):
        return C.invalid_enum(op, *args)
    n = _LIGHT_VECTORS.get(key, 1)
    vals = _values(op, params, n)
    if integer:
        vals = [_int_color(v) for v in vals] if key in _LIGHT_COLORS else [float(int(v)) for v in vals]
    v0 = vals[0]
    if key == int(K.GL_SPOT_EXPONENT) and not 0.0 <= v0 <= _MAX_SPOT_EXPONENT:
        return C.invalid_value(op, *args, hint="spot exponent outside [0, 128]")
    if key == int(K.GL_SPOT_CUTOFF) and not (0.0 <= v0 <= 90.0 or v0 == 180.0):
        return C.invalid_value(op, *args, hint="spot cutoff outside [0, 90] and not 180")
    if key in (int(K.GL_CONSTANT_ATTENUATION), int(K.GL_LINEAR_ATTENUATION),
               int(K.GL_QUADRATIC_ATTENUATION)) and not v0 >= 0.0:
        return C.invalid_value(op, *args, hint="negative attenuation")
    st = C.current().state
    lt = st.lighting.lights[i]
    mv = np.asarray(st.transform.modelview.top, np.float64)
    if key == int(K.GL_POSITION):
        # Spec 2.14.2: the position is transformed by the current modelview.
        value = tuple(float(c) for c in mv @ np.asarray(vals, np.float64))
    elif key == int(K.GL_SPOT_DIRECTION):
        # ... and the spot direction by its upper leftmost 3x3.
        value = tuple(float(c) for c in mv[:3, :3] @ np.asarray(vals, np.float64))
    elif n == 4:
        value = tuple(float(c) for c in vals)
    else:
        value = float(v0)
    setattr(lt, _LIGHT_FIELDS[key], value)


def glLightf(light, pname, param):
    _light("glLightf", light, pname, param, True, False)


def glLighti(light, pname, param):
    _light("glLighti", light, pname, param, True, True)


def glLightfv(light, pname, params):
    _light("glLightfv", light, pname, params, False, False)


def glLightiv(light, pname, params):
    _light("glLightiv", light, pname, params, False, True)


glLight = glLightfv          # PyOpenGL's alias


def _get_light(op, light, pname, integer):
    if not C.outside_begin_end(op, (light, pname)):
        return None
    i = _light_index(light)
    key = int(pname)
    if i is None or key not in _LIGHT_FIELDS:
        C.invalid_enum(op, light, pname)
        return None
    value = getattr(_lighting().lights[i], _LIGHT_FIELDS[key])
    if not integer:
        a = np.asarray(value, np.float32)
        return np.float32(a) if a.ndim == 0 else a
    if key in _LIGHT_COLORS:
        return np.array([_float_to_int_color(c) for c in value], np.int32)
    if isinstance(value, tuple):
        return np.array([_trunc_int(c) for c in value], np.int32)
    return np.int32(_trunc_int(value))


def glGetLightfv(light, pname, params=None):
    """Light parameter (spec 6.1.3); colours and vectors as arrays, scalars as np.float32."""
    return _get_light("glGetLightfv", light, pname, False)


def glGetLightiv(light, pname, params=None):
    return _get_light("glGetLightiv", light, pname, True)


# --- glLightModel ----------------------------------------------------------------

_LM_AMBIENT = int(K.GL_LIGHT_MODEL_AMBIENT)
_LM_SCALARS = {int(K.GL_LIGHT_MODEL_LOCAL_VIEWER), int(K.GL_LIGHT_MODEL_TWO_SIDE),
               int(K.GL_LIGHT_MODEL_COLOR_CONTROL)}


def _light_model(op, pname, params, scalar, integer):
    args = (pname, params)
    if not C.outside_begin_end(op, args):
        return
    key = int(pname)
    if key not in _LM_SCALARS and (scalar or key != _LM_AMBIENT):
        return C.invalid_enum(op, *args)
    lt = _lighting()
    if key == _LM_AMBIENT:
        vals = _values(op, params, 4)
        lt.model_ambient = tuple(_int_color(v) if integer else float(v) for v in vals)
        return
    v = _values(op, params, 1)[0]
    if integer:
        v = float(int(v))
    if key == int(K.GL_LIGHT_MODEL_COLOR_CONTROL):
        sep = next((s for e, s in _COLOR_CONTROL.items() if float(e) == v), None)
        if sep is None:
            return C.invalid_enum(op, *args)
        lt.separate_specular = sep
    elif key == int(K.GL_LIGHT_MODEL_LOCAL_VIEWER):
        lt.local_viewer = v != 0.0
    else:
        lt.two_side = v != 0.0


def glLightModelf(pname, param):
    _light_model("glLightModelf", pname, param, True, False)


def glLightModeli(pname, param):
    _light_model("glLightModeli", pname, param, True, True)


def glLightModelfv(pname, params):
    _light_model("glLightModelfv", pname, params, False, False)


def glLightModeliv(pname, params):
    _light_model("glLightModeliv", pname, params, False, True)


# --- glMaterial ------------------------------------------------------------------

def _material(op, face, pname, params, scalar, integer):
    """glMaterial: allowed between glBegin and glEnd (spec 2.14.2)."""
    args = (face, pname, params)
    f = D.FACE.get(int(face))
    key = int(pname)
    valid = key == int(K.GL_SHININESS) or (not scalar and key in _MATERIAL_VECTORS)
    if f is None or not valid:
        return C.invalid_enum(op, *args)
    lt = _lighting()
    faces = (Face.FRONT, Face.BACK) if f == Face.FRONT_AND_BACK else (f,)
    if key == int(K.GL_SHININESS):
        v = _values(op, params, 1)[0]
        v = float(int(v)) if integer else float(v)
        if not 0.0 <= v <= _MAX_SHININESS:
            return C.invalid_value(op, *args, hint="shininess outside [0, 128]")
        for fc in faces:
            lt.materials[fc].shininess = v
        return
    vals = _values(op, params, _MATERIAL_VECTORS[key])
    if key == int(K.GL_COLOR_INDEXES):
        value = tuple(float(int(v)) if integer else float(v) for v in vals)
        for fc in faces:
            lt.materials[fc].color_indexes = value
        return
    value = tuple(_int_color(v) if integer else float(v) for v in vals)
    for fc in faces:
        for name in _MATERIAL_COLORS[key]:
            setattr(lt.materials[fc], name, value)
    # Tracked properties keep following the current colour (Mesa ignores the call).
    lt.sync_color_material()


def glMaterialf(face, pname, param):
    _material("glMaterialf", face, pname, param, True, False)


def glMateriali(face, pname, param):
    _material("glMateriali", face, pname, param, True, True)


def glMaterialfv(face, pname, params):
    _material("glMaterialfv", face, pname, params, False, False)


def glMaterialiv(face, pname, params):
    _material("glMaterialiv", face, pname, params, False, True)


def glMaterial(face, pname, *args):
    """PyOpenGL's convenience form: one argument -> glMaterialfv, else glMaterialf."""
    if len(args) == 1:
        return glMaterialfv(face, pname, args[0])
    return glMaterialf(face, pname, *args)


def _get_material(op, face, pname, integer):
    if not C.outside_begin_end(op, (face, pname)):
        return None
    f = D.FACE.get(int(face))
    key = int(pname)
    if f not in (Face.FRONT, Face.BACK) or key == int(K.GL_AMBIENT_AND_DIFFUSE) or (
            key != int(K.GL_SHININESS) and key not in _MATERIAL_VECTORS):
        C.invalid_enum(op, face, pname)
        return None
    lt = _lighting()
    lt.sync_color_material()
    mat = lt.materials[f]
    if key == int(K.GL_SHININESS):
        return np.int32(round(mat.shininess)) if integer else np.float32(mat.shininess)
    if key == int(K.GL_COLOR_INDEXES):
        vals = mat.color_indexes
        if integer:
            return np.array([int(round(v)) for v in vals], np.int32)
        return np.array(vals, np.float32)
    vals = getattr(mat, _MATERIAL_COLORS[key][0])
    if integer:
        return np.array([_float_to_int_color(c) for c in vals], np.int32)
    return np.array(vals, np.float32)


def glGetMaterialfv(face, pname, params=None):
    """Material parameter of GL_FRONT or GL_BACK (spec 6.1.3)."""
    return _get_material("glGetMaterialfv", face, pname, False)


def glGetMaterialiv(face, pname, params=None):
    return _get_material("glGetMaterialiv", face, pname, True)


# --- glColorMaterial ------------------------------------------------------------------

def glColorMaterial(face, mode):
    """Choose the material property that follows the current colour (spec 2.14.3)."""
    if not C.outside_begin_end("glColorMaterial", (face, mode)):
        return
    f = D.FACE.get(int(face))
    m = _COLOR_MATERIAL_MODES.get(int(mode))
    if f is None or m is None:
        return C.invalid_enum("glColorMaterial", face, mode)
    _lighting().set_color_material(f, m)


getters({
    K.GL_MAX_LIGHTS: lambda st: limits.MAX_LIGHTS,
    K.GL_LIGHT_MODEL_AMBIENT: lambda st: tuple(st.lighting.model_ambient),
    K.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda st: st.lighting.local_viewer,
    K.GL_LIGHT_MODEL_TWO_SIDE: lambda st: st.lighting.two_side,
    K.GL_LIGHT_MODEL_COLOR_CONTROL: lambda st: int(K.GL_SEPARATE_SPECULAR_COLOR
                                                   if st.lighting.separate_specular
                                                   else K.GL_SINGLE_COLOR),
    K.GL_COLOR_MATERIAL_FACE: lambda st: int(D.FACE_ENUM[st.lighting.color_material_face]),
    K.GL_COLOR_MATERIAL_PARAMETER: lambda st: int(_COLOR_MATERIAL_ENUM[st.lighting.color_material_mode]),
})
