"""Matrix entry points (spec 2.11.2): glMatrixMode ... glPopMatrix, glViewport, glDepthRange."""

from __future__ import annotations

import math

import numpy as np

from ..pipeline import transforms
from . import _context as C
from ._get_registry import getters
from .constants import (
    GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE,
    GL_DEPTH_RANGE, GL_MATRIX_MODE,
    GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
    GL_MAX_VIEWPORT_DIMS, GL_MODELVIEW_MATRIX, GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_MATRIX, GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_MATRIX,
    GL_TEXTURE_STACK_DEPTH, GL_TRANSPOSE_MODELVIEW_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX,
    GL_TRANSPOSE_TEXTURE_MATRIX, GL_VIEWPORT,
)
from ..state import limits

# GL_COLOR (the colour matrix of the imaging subset) is not a mode: Mesa has
# no GL_ARB_imaging, and glMatrixMode(GL_COLOR) is GL_INVALID_ENUM there too.
_MODES = {int(GL_MODELVIEW): "modelview", int(GL_PROJECTION): "projection",
          int(GL_TEXTURE): "texture"}
_MODE_ENUMS = {v: k for k, v in _MODES.items()}


def _stack(st):
    mode = st.transform.matrix_mode
    if mode == "texture":
        return st.texture.unit.matrix
    return getattr(st.transform, mode)


def _matrix_arg(op, m, transpose=False):
    """A 16-value matrix argument in GL's column-major order -> 4x4 (row = output)."""
    try:
        a = np.asarray(m, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise TypeError(f"{op} expects 16 numbers, got {type(m).__name__}") from None
    if a.size != 16:
        raise ValueError(f"{op} expects 16 numbers, got {a.size}")
    a = a.reshape(4, 4)
    return a if transpose else a.T


def glMatrixMode(mode):
    if not C.outside_begin_end("glMatrixMode", (mode,)):
        return
    name = _MODES.get(int(mode))
    if name is None:
        return C.invalid_enum("glMatrixMode", mode)
    C.current().state.transform.matrix_mode = name


def glLoadIdentity():
    if C.outside_begin_end("glLoadIdentity"):
        _stack(C.current().state).load(np.eye(4))


def _load(op, m, transpose):
    mat = _matrix_arg(op, m, transpose)
    if C.outside_begin_end(op, (m,)):
        _stack(C.current().state).load(mat)


def _mult(op, m, transpose):
    mat = _matrix_arg(op, m, transpose)
    if C.outside_begin_end(op, (m,)):
        _stack(C.current().state).multiply(mat)


def glLoadMatrixf(m): _load("glLoadMatrixf", m, False)
def glLoadMatrixd(m): _load("glLoadMatrixd", m, False)
def glMultMatrixf(m): _mult("glMultMatrixf", m, False)
def glMultMatrixd(m): _mult("glMultMatrixd", m, False)
def glLoadTransposeMatrixf(m): _load("glLoadTransposeMatrixf", m, True)
def glLoadTransposeMatrixd(m): _load("glLoadTransposeMatrixd", m, True)
def glMultTransposeMatrixf(m): _mult("glMultTransposeMatrixf", m, True)
def glMultTransposeMatrixd(m): _mult("glMultTransposeMatrixd", m, True)


glLoadMatrix = glLoadMatrixd
glMultMatrix = glMultMatrixd
glLoadTransposeMatrixfARB = glLoadTransposeMatrixf
glLoadTransposeMatrixdARB = glLoadTransposeMatrixd
glMultTransposeMatrixfARB = glMultTransposeMatrixf
glMultTransposeMatrixdARB = glMultTransposeMatrixd


def _transform(op, args, method):
    """glRotate/glTranslate/glScale: convert, check begin/end, apply to the current stack."""
    vals = [float(a) for a in args]
    if C.outside_begin_end(op, args):
        getattr(_stack(C.current().state), method)(*vals)


def glRotatef(angle, x, y, z):
    _transform("glRotatef", (angle, x, y, z), "rotate")


def glRotated(angle, x, y, z):
    _transform("glRotated", (angle, x, y, z), "rotate")


def glTranslatef(x, y, z):
    _transform("glTranslatef", (x, y, z), "translate")


def glTranslated(x, y, z):
    _transform("glTranslated", (x, y, z), "translate")


def glScalef(x, y, z):
    _transform("glScalef", (x, y, z), "scale")


def glScaled(x, y, z):
    _transform("glScaled", (x, y, z), "scale")


glRotate, glTranslate, glScale = glRotated, glTranslated, glScaled


def glFrustum(left, right, bottom, top, zNear, zFar):
    args = (left, right, bottom, top, zNear, zFar)
    l, r, b, t, n, f = (float(v) for v in args)
    if not C.outside_begin_end("glFrustum", args):
        return
    # spec 2.11.2: INVALID_VALUE if n <= 0, f <= 0, l == r, b == t or n == f.
    if n <= 0 or f <= 0 or l == r or b == t or n == f:
        return C.invalid_value("glFrustum", *args)
    _stack(C.current().state).multiply(transforms.frustum(l, r, b, t, n, f))


def glOrtho(left, right, bottom, top, zNear, zFar):
    args = (left, right, bottom, top, zNear, zFar)
    l, r, b, t, n, f = (float(v) for v in args)
    if not C.outside_begin_end("glOrtho", args):
        return
    if l == r or b == t or n == f:
        return C.invalid_value("glOrtho", *args)
    _stack(C.current().state).multiply(transforms.ortho(l, r, b, t, n, f))


def glPushMatrix():
    if not C.outside_begin_end("glPushMatrix"):
        return
    if not _stack(C.current().state).push():
        C.error(C.GL_STACK_OVERFLOW, "glPushMatrix")


def glPopMatrix():
    if not C.outside_begin_end("glPopMatrix"):
        return
    if not _stack(C.current().state).pop():
        C.error(C.GL_STACK_UNDERFLOW, "glPopMatrix")


def glViewport(x, y, width, height):
    args = (x, y, width, height)
    if not C.outside_begin_end("glViewport", args):
        return
    x, y, w, h = (int(v) for v in args)
    if w < 0 or h < 0:
        return C.invalid_value("glViewport", *args)
    mw, mh = limits.MAX_VIEWPORT_DIMS
    C.current().state.transform.viewport = (x, y, min(w, mw), min(h, mh))


def glDepthRange(zNear, zFar):
    if not C.outside_begin_end("glDepthRange", (zNear, zFar)):
        return
    n, f = float(zNear), float(zFar)
    if math.isnan(n) or math.isnan(f):
        return C.invalid_value("glDepthRange", zNear, zFar)
    # spec 2.11.1: both clamped to [0, 1].
    C.current().state.transform.depth_range = (min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0))


glDepthRanged = glDepthRange


def glDepthRangef(zNear, zFar):
    glDepthRange(zNear, zFar)


def _gl_matrix(m):
    """A 4x4 matrix as glGetFloatv returns it: rows are GL's columns."""
    return np.ascontiguousarray(m.T)


getters({
    GL_MATRIX_MODE: lambda st: _MODE_ENUMS[st.transform.matrix_mode],
    GL_MODELVIEW_MATRIX: lambda st: _gl_matrix(st.transform.modelview.top),
    GL_PROJECTION_MATRIX: lambda st: _gl_matrix(st.transform.projection.top),
    GL_TEXTURE_MATRIX: lambda st: _gl_matrix(st.texture.unit.matrix.top),
    GL_TRANSPOSE_MODELVIEW_MATRIX: lambda st: st.transform.modelview.top.copy(),
    GL_TRANSPOSE_PROJECTION_MATRIX: lambda st: st.transform.projection.top.copy(),
    GL_TRANSPOSE_TEXTURE_MATRIX: lambda st: st.texture.unit.matrix.top.copy(),
    GL_MODELVIEW_STACK_DEPTH: lambda st: st.transform.modelview.depth,
    GL_PROJECTION_STACK_DEPTH: lambda st: st.transform.projection.depth,
    GL_TEXTURE_STACK_DEPTH: lambda st: st.texture.unit.matrix.depth,
    GL_MAX_MODELVIEW_STACK_DEPTH: lambda st: limits.MAX_MODELVIEW_STACK_DEPTH,
    GL_MAX_PROJECTION_STACK_DEPTH: lambda st: limits.MAX_PROJECTION_STACK_DEPTH,
    GL_MAX_TEXTURE_STACK_DEPTH: lambda st: limits.MAX_TEXTURE_STACK_DEPTH,
    GL_VIEWPORT: lambda st: tuple(st.transform.viewport),
    GL_MAX_VIEWPORT_DIMS: lambda st: limits.MAX_VIEWPORT_DIMS,
    GL_DEPTH_RANGE: lambda st: tuple(st.transform.depth_range),
})
