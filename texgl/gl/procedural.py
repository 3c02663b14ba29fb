"""GL_TEXGL_procedural_texture: texgl's extension binding a texture to a procedural function.

A texture object of target TEXTURE_1D, 2D or 3D can hold a pattern of
:mod:`texgl.procedural` instead of images.  It is then complete whatever
its images, and every fragment that samples it evaluates the pattern at
its (s, t, r) / q, after texgen and the texture matrix, band limited by the
fragment's footprint when the minification filter is a mipmap filter
(texgl/pipeline/kernels/procedural.py; docs/procedural_and_bump.md).

The entry points follow GL's texture-parameter style:

* ``glTexParameteri(target, GL_TEXTURE_PROCEDURAL_TEXGL, pattern)`` with a
  pattern of :data:`PATTERN_ENUMS` (``GL_PROCEDURAL_WOOD_TEXGL``, ...) binds
  the function; ``GL_NONE`` (the initial value) goes back to the images.
* ``glTexParameterf(target, pname, value)`` with the ``GL_PROCEDURAL_*_TEXGL``
  option names sets the pattern's options (frequency, noise amount, scale,
  octaves, lacunarity, gain, seed).  An option never set takes the current
  pattern's default (:func:`texgl.procedural.pattern_options`); options the
  pattern does not take are kept for later patterns.
* ``glProceduralColormapTEXGL(target, positions, colors)`` sets the colour
  map: k increasing positions and (k, c) colours, c = 1..4 channels, which
  also decides the base format (LUMINANCE, LUMINANCE_ALPHA, RGB, RGBA).
  ``None`` removes it (the value is then a luminance).

Errors as GL reports them: a target that is not a texture target, or a cube
map, is INVALID_ENUM; a pattern that is not one of the enums is
INVALID_ENUM; an option value out of its range is INVALID_VALUE; within
glBegin/glEnd, INVALID_OPERATION.  The state is unchanged by a call that
sets an error.
"""

from __future__ import annotations

import math

import numpy as np

from ..pipeline.modes import TextureTarget
from ..procedural import colormap_stops, pattern_options
from . import _context as C
from . import constants as K

#: Pattern enums and the texgl.procedural names they bind.
PATTERN_ENUMS = {int(K.GL_PROCEDURAL_NOISE_TEXGL): "noise", int(K.GL_PROCEDURAL_FBM_TEXGL): "fbm",
                 int(K.GL_PROCEDURAL_TURBULENCE_TEXGL): "turbulence",
                 int(K.GL_PROCEDURAL_WOOD_TEXGL): "wood", int(K.GL_PROCEDURAL_BLOCK_TEXGL): "block",
                 int(K.GL_PROCEDURAL_MARBLE_TEXGL): "marble",
                 int(K.GL_PROCEDURAL_CHECKER_TEXGL): "checker"}
_PATTERN_ENUM = {v: k for k, v in PATTERN_ENUMS.items()}
PATTERN = int(K.GL_TEXTURE_PROCEDURAL_TEXGL)
COLORMAP_STOPS = int(K.GL_PROCEDURAL_COLORMAP_STOPS_TEXGL)


def _real(lo=-math.inf, lo_open=False):
    def check(v):
        v = float(v)
        if not math.isfinite(v) or (v <= lo if lo_open else v < lo):
            raise ValueError
        return v
    return check


def _integer(lo, hi):
    def check(v):
        if isinstance(v, float) and not v.is_integer():
            raise ValueError
        v = int(v)
        if not lo <= v <= hi:
            raise ValueError
        return v
    return check


#: Option pnames: (texgl.procedural option name, value check, 'float' | 'int').
OPTIONS = {
    int(K.GL_PROCEDURAL_FREQUENCY_TEXGL): ("frequency", _real(0.0), "float"),
    int(K.GL_PROCEDURAL_NOISE_AMOUNT_TEXGL): ("noise", _real(), "float"),
    int(K.GL_PROCEDURAL_SCALE_TEXGL): ("scale", _real(0.0, True), "float"),
    int(K.GL_PROCEDURAL_OCTAVES_TEXGL): ("octaves", _integer(0, 32), "int"),
    int(K.GL_PROCEDURAL_LACUNARITY_TEXGL): ("lacunarity", _real(0.0, True), "float"),
    int(K.GL_PROCEDURAL_GAIN_TEXGL): ("gain", _real(), "float"),
    int(K.GL_PROCEDURAL_SEED_TEXGL): ("seed", _integer(0, 2**31 - 1), "int"),
}
#: Every pname of the extension that glTexParameter / glGetTexParameter take
#: (COLORMAP_STOPS, the number of colour-map stops, is only read).
PNAMES = frozenset(OPTIONS) | {PATTERN, COLORMAP_STOPS}


def tex_parameter(op: str, args: tuple, obj, target: TextureTarget, pname: int, value) -> None:
    """glTexParameter* for one of :data:`PNAMES` on ``obj`` (bound to ``target``)."""
    if target == TextureTarget.TEXTURE_CUBE_MAP:
        return C.invalid_enum(op, *args, hint="procedural textures are 1D, 2D or 3D, "
                                              "not cube maps")
    if pname == COLORMAP_STOPS:
        return C.invalid_enum(op, *args, hint="the colour map is set with "
                                              "glProceduralColormapTEXGL")
    if pname == PATTERN:
        v = int(value) if float(value).is_integer() else -1
        if v == int(K.GL_NONE):
            pattern = None
        elif v in PATTERN_ENUMS:
            pattern = PATTERN_ENUMS[v]
        else:
            return C.invalid_enum(op, *args, hint="not a GL_PROCEDURAL_*_TEXGL pattern")
        obj.set_param("procedural", pattern)
        return
    name, check, _ = OPTIONS[pname]
    try:
        v = check(value)
    except (ValueError, OverflowError):
        return C.invalid_value(op, *args, hint=f"bad value for the {name} option")
    if obj.procedural_options.get(name) != v:
        obj.procedural_options = {**obj.procedural_options, name: v}
        obj.touch()


def param_value(obj, pname: int):
    """(value, kind) of one of :data:`PNAMES` for glGetTexParameter (kind 'enum' | 'float' | 'int').

    An option never set reads as the current pattern's default (0 when the
    pattern, or no pattern, does not take it)."""
    if pname == COLORMAP_STOPS:
        stops = obj.procedural_colormap
        return (0 if stops is None else len(stops[0])), "int"
    if pname == PATTERN:
        return (int(K.GL_NONE) if obj.procedural is None else _PATTERN_ENUM[obj.procedural]), "enum"
    name, _, kind = OPTIONS[pname]
    v = obj.procedural_options.get(name)
    if v is None and obj.procedural is not None:
        v = pattern_options(obj.procedural).get(name)
    return (0 if v is None else v), kind


def glProceduralColormapTEXGL(target, positions, colors=None):
    """Set (or with ``positions=None`` remove) the colour map of the procedural texture
    bound to ``target`` (GL_TEXGL_procedural_texture).

    Parameters
    ----------
    target : GLenum
        GL_TEXTURE_1D, GL_TEXTURE_2D or GL_TEXTURE_3D.
    positions : array_like (k,) or None
        Increasing stop positions in the pattern's 0..1 values.
    colors : array_like (k, c)
        The stops' colours, c = 1..4 channels in 0..1: the texture's base
        format is LUMINANCE, LUMINANCE_ALPHA, RGB or RGBA accordingly.

    Errors: GL_INVALID_ENUM for another target, GL_INVALID_VALUE for stops
    that are not k increasing finite positions with (k, 1..4) finite colours.
    """
    op = "glProceduralColormapTEXGL"
    args = (target, positions, colors)
    if not C.outside_begin_end(op, args):
        return
    from .texture import BIND_TARGETS
    t = BIND_TARGETS.get(int(target)) if isinstance(target, (int, np.integer)) else None
    if t is None or t == TextureTarget.TEXTURE_CUBE_MAP:
        return C.invalid_enum(op, *args, hint="target must be GL_TEXTURE_1D, 2D or 3D")
    obj = C.current().state.texture.bound(t)
    if positions is None:
        stops = None
    else:
        try:
            pos, cols = colormap_stops((np.asarray(positions, np.float64).reshape(-1),
                                        np.asarray(colors, np.float64)), op)
        except (TypeError, ValueError) as e:
            return C.invalid_value(op, *args, hint=str(e))
        if np.any(cols < 0) or np.any(cols > 1):
            return C.invalid_value(op, *args, hint="colours must be in [0, 1]")
        stops = (tuple(pos.tolist()), tuple(tuple(c) for c in cols.tolist()))
    obj.set_param("procedural_colormap", stops)
