"""Texture coordinate generation entry points (spec 2.11.4): glTexGen*, glGetTexGen*.

They act on the active texture unit.  Validation follows Mesa texgen.c:

* ``coord`` other than GL_S, GL_T, GL_R, GL_Q: INVALID_ENUM;
* ``pname`` other than GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE:
  INVALID_ENUM;
* a mode that is not OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, REFLECTION_MAP
  or NORMAL_MAP, SPHERE_MAP on R or Q, REFLECTION_MAP or NORMAL_MAP on Q:
  INVALID_ENUM.

A failing call changes nothing.  GL_EYE_PLANE is stored (and returned) as
p M^-1, with M the modelview matrix current at the call (spec 2.11.4).

Deviation kept from Mesa: the scalar forms (glTexGeni/f/d) also accept
GL_OBJECT_PLANE and GL_EYE_PLANE, setting the plane (param, 0, 0, 0); the
spec lists only GL_TEXTURE_GEN_MODE for them.
"""

from __future__ import annotations

import numpy as np

from ..pipeline.modes import TexGenMode
from ..pipeline.linalg import safe_inverse
from . import _context as C
from . import constants as K
from ._arrays import _flat

_COORDS = {int(K.GL_S): 0, int(K.GL_T): 1, int(K.GL_R): 2, int(K.GL_Q): 3}
_MODES = {int(K.GL_OBJECT_LINEAR): TexGenMode.OBJECT_LINEAR,
          int(K.GL_EYE_LINEAR): TexGenMode.EYE_LINEAR,
          int(K.GL_SPHERE_MAP): TexGenMode.SPHERE_MAP,
          int(K.GL_REFLECTION_MAP): TexGenMode.REFLECTION_MAP,
          int(K.GL_NORMAL_MAP): TexGenMode.NORMAL_MAP}
_MODE_ENUM = {v: k for k, v in _MODES.items()}
_MODE_P = int(K.GL_TEXTURE_GEN_MODE)
_OBJECT_P = int(K.GL_OBJECT_PLANE)
_EYE_P = int(K.GL_EYE_PLANE)


def _mode_allowed(mode: TexGenMode, j: int) -> bool:
    """Spec 2.11.4: SPHERE_MAP only on s, t; REFLECTION_MAP, NORMAL_MAP not on q."""
    if mode == TexGenMode.SPHERE_MAP:
        return j < 2
    if mode in (TexGenMode.REFLECTION_MAP, TexGenMode.NORMAL_MAP):
        return j < 3
    return True


def _tex_gen(op, coord, pname, values):
    args = (coord, pname, values if len(values) != 1 else values[0])
    if not C.outside_begin_end(op, args):
        return
    j = _COORDS.get(int(coord))
    if j is None:
        return C.invalid_enum(op, *args, hint="coord must be GL_S, GL_T, GL_R or GL_Q")
    p = int(pname)
    if p not in (_MODE_P, _OBJECT_P, _EYE_P):
        return C.invalid_enum(op, *args, hint="bad pname")
    if not values:
        return C.invalid_value(op, *args, hint="no value given")
    st = C.current().state
    unit = st.texture.unit
    if p == _MODE_P:
        mode = _MODES.get(int(values[0]))       # Mesa: (GLenum)(GLint) param
        if mode is None or not _mode_allowed(mode, j):
            return C.invalid_enum(op, *args, hint="bad mode for this coordinate")
        unit.texgen_mode[j] = mode
        return
    plane = np.zeros(4, np.float64)
    vals = np.asarray(values[:4], np.float64)
    plane[:vals.size] = vals
    # Mesa stores planes as float32.
    plane = plane.astype(np.float32).astype(np.float64)
    # The unit's plane arrays are replaced, not written into: the assignment
    # is what tells the draw path the state changed (texgl.state.versioned).
    if p == _OBJECT_P:
        planes = unit.object_plane.copy()
        planes[j] = plane
        unit.object_plane = planes
    else:
        # p' = p M^-1 (spec 2.11.4), with the modelview current now.
        inv = safe_inverse(st.transform.modelview.top)
        planes = unit.eye_plane.copy()
        planes[j] = (plane @ inv).astype(np.float32).astype(np.float64)
        unit.eye_plane = planes


def glTexGeni(coord, pname, param):
    """Set a texture coordinate generation mode (spec 2.11.4)."""
    _tex_gen("glTexGeni", coord, pname, [int(param)])


def glTexGenf(coord, pname, param):
    """Set a texture coordinate generation mode (spec 2.11.4); float form."""
    _tex_gen("glTexGenf", coord, pname, [float(param)])


def glTexGend(coord, pname, param):
    """Set a texture coordinate generation mode (spec 2.11.4); double form."""
    _tex_gen("glTexGend", coord, pname, [float(param)])


def glTexGeniv(coord, pname, params):
    """Set a generation mode or an OBJECT_PLANE / EYE_PLANE from integers (spec 2.11.4)."""
    _tex_gen("glTexGeniv", coord, pname, [int(v) for v in _flat(params)])


def glTexGenfv(coord, pname, params):
    """Set a generation mode or an OBJECT_PLANE / EYE_PLANE from floats (spec 2.11.4).

    An EYE_PLANE is multiplied by the inverse of the current modelview matrix.
    """
    _tex_gen("glTexGenfv", coord, pname, [float(v) for v in _flat(params)])


def glTexGendv(coord, pname, params):
    """Set a generation mode or an OBJECT_PLANE / EYE_PLANE from doubles (spec 2.11.4)."""
    _tex_gen("glTexGendv", coord, pname, [float(v) for v in _flat(params)])


def _get_tex_gen(op, coord, pname, dtype):
    args = (coord, pname)
    if not C.outside_begin_end(op, args):
        return None
    j = _COORDS.get(int(coord))
    if j is None:
        return C.invalid_enum(op, *args, hint="coord must be GL_S, GL_T, GL_R or GL_Q")
    unit = C.current().state.texture.unit
    p = int(pname)
    if p == _MODE_P:
        return dtype(_MODE_ENUM[unit.texgen_mode[j]])
    if p == _OBJECT_P:
        plane = unit.object_plane[j]
    elif p == _EYE_P:
        plane = unit.eye_plane[j]
    else:
        return C.invalid_enum(op, *args, hint="bad pname")
    if dtype is np.int32:
        # Mesa converts with a C cast: truncation toward zero.
        return np.trunc(plane).astype(np.int32)
    return np.array(plane, dtype)


def glGetTexGeniv(coord, pname):
    """GL_TEXTURE_GEN_MODE (an int32 enum) or a plane (int32 (4,), truncated)."""
    return _get_tex_gen("glGetTexGeniv", coord, pname, np.int32)


def glGetTexGenfv(coord, pname):
    """GL_TEXTURE_GEN_MODE (float32) or a plane (float32 (4,))."""
    return _get_tex_gen("glGetTexGenfv", coord, pname, np.float32)


def glGetTexGendv(coord, pname):
    """GL_TEXTURE_GEN_MODE (float64) or a plane (float64 (4,))."""
    return _get_tex_gen("glGetTexGendv", coord, pname, np.float64)
