"""Per-fragment operations on colour: blend factors and equations, alpha test,
colour mask and scissor (spec 4.1).

The destination is a smooth-shaded background whose alpha varies, so every
DST_* factor sees something other than 1.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import make_texture, ortho, shaded_background

BLEND_COLOR = (0.3, 0.6, 0.9, 0.4)

# Source colours at the corners of each cell's quad (smooth, alpha varies).
SRC_COLORS = ((1.0, 0.2, 0.2, 0.25), (0.2, 1.0, 0.3, 0.5),
              (0.3, 0.3, 1.0, 0.75), (1.0, 1.0, 1.0, 1.0))


def _src_quad(GL, x0, y0, x1, y1):
    """Cell quad as two explicit triangles (the diagonal is fixed)."""
    corners = ((x0, y0), (x1, y0), (x1, y1), (x0, y1))
    GL.glBegin(GL.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        GL.glColor4f(*SRC_COLORS[k])
        GL.glVertex2f(*corners[k])
    GL.glEnd()


def _factor_grid(GL, pairs):
    """4x4 grid of 24-pixel cells; cell i is blended with glBlendFunc(*pairs[i])."""
    ortho(GL, 96, 96)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    shaded_background(GL, 96, 96)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendColor(*BLEND_COLOR)
    for i, (src, dst) in enumerate(pairs):
        GL.glBlendFunc(src, dst)
        x0, y0 = 24 * (i % 4) + 2, 24 * (i // 4) + 2
        _src_quad(GL, x0, y0, x0 + 20, y0 + 20)


def _src_factors(GL):
    return (GL.GL_ZERO, GL.GL_ONE, GL.GL_SRC_COLOR, GL.GL_ONE_MINUS_SRC_COLOR,
            GL.GL_DST_COLOR, GL.GL_ONE_MINUS_DST_COLOR, GL.GL_SRC_ALPHA,
            GL.GL_ONE_MINUS_SRC_ALPHA, GL.GL_DST_ALPHA, GL.GL_ONE_MINUS_DST_ALPHA,
            GL.GL_CONSTANT_COLOR, GL.GL_ONE_MINUS_CONSTANT_COLOR, GL.GL_CONSTANT_ALPHA,
            GL.GL_ONE_MINUS_CONSTANT_ALPHA, GL.GL_SRC_ALPHA_SATURATE)


@scene(96, 96, tags=("blend", "blend_factor"))
def blend_src_factors(GL, GLU):
    """All 15 source factors (ZERO ... SRC_ALPHA_SATURATE) with dst ONE_MINUS_SRC_ALPHA."""
    _factor_grid(GL, [(f, GL.GL_ONE_MINUS_SRC_ALPHA) for f in _src_factors(GL)])


@scene(96, 96, tags=("blend", "blend_factor"))
def blend_dst_factors(GL, GLU):
    """All 14 destination factors (ZERO ... ONE_MINUS_CONSTANT_ALPHA) with src SRC_ALPHA."""
    dsts = _src_factors(GL)[:-1]  # SRC_ALPHA_SATURATE is a source factor only in GL 1.x
    _factor_grid(GL, [(GL.GL_SRC_ALPHA, f) for f in dsts])


@scene(96, 96, tags=("blend", "blend_factor"))
def blend_classic_pairs(GL, GLU):
    """Common pairs: additive, multiplicative, premultiplied, constant-colour fades."""
    _factor_grid(GL, [
        (GL.GL_ONE, GL.GL_ONE), (GL.GL_DST_COLOR, GL.GL_ZERO), (GL.GL_ZERO, GL.GL_SRC_COLOR),
        (GL.GL_ONE, GL.GL_ONE_MINUS_SRC_ALPHA), (GL.GL_SRC_ALPHA, GL.GL_ONE),
        (GL.GL_CONSTANT_ALPHA, GL.GL_ONE_MINUS_CONSTANT_ALPHA),
        (GL.GL_CONSTANT_COLOR, GL.GL_ONE_MINUS_CONSTANT_COLOR),
        (GL.GL_DST_ALPHA, GL.GL_ONE_MINUS_DST_ALPHA), (GL.GL_ONE_MINUS_DST_COLOR, GL.GL_ONE),
        (GL.GL_SRC_ALPHA_SATURATE, GL.GL_ONE), (GL.GL_DST_COLOR, GL.GL_SRC_COLOR),
        (GL.GL_ONE_MINUS_DST_ALPHA, GL.GL_DST_ALPHA), (GL.GL_ZERO, GL.GL_ONE),
        (GL.GL_ONE, GL.GL_ZERO), (GL.GL_SRC_COLOR, GL.GL_ONE_MINUS_SRC_COLOR),
        (GL.GL_ONE_MINUS_CONSTANT_ALPHA, GL.GL_CONSTANT_COLOR),
    ])


@scene(96, 64, tags=("blend", "blend_equation"))
def blend_equations(GL, GLU):
    """glBlendEquation FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX; ADD saturating."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    shaded_background(GL, 96, 64)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendColor(*BLEND_COLOR)
    cases = ((GL.GL_FUNC_ADD, GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA),
             (GL.GL_FUNC_SUBTRACT, GL.GL_ONE, GL.GL_CONSTANT_COLOR),
             (GL.GL_FUNC_REVERSE_SUBTRACT, GL.GL_SRC_ALPHA, GL.GL_ONE),
             (GL.GL_MIN, GL.GL_ONE, GL.GL_ONE),  # factors are ignored by MIN/MAX
             (GL.GL_MAX, GL.GL_ZERO, GL.GL_ZERO),
             (GL.GL_FUNC_ADD, GL.GL_ONE, GL.GL_ONE))
    for i, (eq, src, dst) in enumerate(cases):
        GL.glBlendEquation(eq)
        GL.glBlendFunc(src, dst)
        x0, y0 = 32 * (i % 3) + 3, 32 * (i // 3) + 3
        _src_quad(GL, x0, y0, x0 + 26, y0 + 26)
    GL.glBlendEquation(GL.GL_FUNC_ADD)


_LOGIC_OPS = ("CLEAR", "AND", "AND_REVERSE", "COPY", "AND_INVERTED", "NOOP", "XOR", "OR",
              "NOR", "EQUIV", "INVERT", "OR_REVERSE", "COPY_INVERTED", "OR_INVERTED", "NAND",
              "SET")
# Constant colours: a logic op turns a one-code difference into many bits, so the
# scenes use flat colours (exact codes) rather than interpolated ones.
_STRIPES = ((0.9, 0.1, 0.5, 1.0), (0.2, 0.7, 0.3, 0.6), (0.5, 0.5, 1.0, 0.2),
            (1.0, 0.8, 0.0, 0.9), (0.0, 0.3, 0.6, 0.4), (0.6, 0.0, 0.9, 0.8))
_LOGIC_SRC = ((1.0, 0.2, 0.2, 0.25), (0.2, 1.0, 0.3, 0.5), (0.3, 0.3, 1.0, 0.75),
              (0.8, 0.6, 0.4, 1.0))


def _logic_background(GL, w, h):
    """Vertical stripes of constant colours crossed by horizontal ones (exact codes)."""
    n = len(_STRIPES)
    for i, c in enumerate(_STRIPES):
        GL.glColor4f(*c)
        GL.glRectf(w * i / n, 0, w * (i + 1) / n, h)
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    GL.glLogicOp(GL.GL_XOR)
    for i in range(0, 8, 2):
        GL.glColor4f(*_STRIPES[i % n])
        GL.glRectf(0, h * i / 8, w, h * (i + 1) / 8)
    GL.glDisable(GL.GL_COLOR_LOGIC_OP)


def _logic_quad(GL, x0, y0, x1, y1):
    """Four flat quadrants of the cell, one source colour each."""
    xm, ym = (x0 + x1) / 2, (y0 + y1) / 2
    for c, (a, b, cx, d) in zip(_LOGIC_SRC, ((x0, y0, xm, ym), (xm, y0, x1, ym),
                                             (x0, ym, xm, y1), (xm, ym, x1, y1))):
        GL.glColor4f(*c)
        GL.glRectf(a, b, cx, d)


@scene(96, 96, tags=("logic_op",))
def logic_op_all(GL, GLU):
    """glLogicOp with all 16 operations (spec 4.1.10) over striped colours, one per cell."""
    ortho(GL, 96, 96)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _logic_background(GL, 96, 96)
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    for i, name in enumerate(_LOGIC_OPS):
        GL.glLogicOp(getattr(GL, "GL_" + name))
        x0, y0 = 24 * (i % 4) + 2, 24 * (i // 4) + 2
        _logic_quad(GL, x0, y0, x0 + 20, y0 + 20)
    GL.glDisable(GL.GL_COLOR_LOGIC_OP)


@scene(96, 64, tags=("logic_op", "blend", "color_mask"))
def logic_op_over_blending_and_mask(GL, GLU):
    """XOR and INVERT win over enabled blending; the colour mask still applies; XOR twice undoes."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.2, 0.4, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _logic_background(GL, 96, 64)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    GL.glLogicOp(GL.GL_XOR)
    _logic_quad(GL, 4, 4, 44, 60)
    GL.glColorMask(True, False, True, True)
    GL.glLogicOp(GL.GL_INVERT)
    _logic_quad(GL, 52, 4, 92, 60)
    GL.glColorMask(True, True, True, True)
    GL.glLogicOp(GL.GL_XOR)
    _logic_quad(GL, 24, 20, 72, 44)          # XOR twice: the middle comes back
    _logic_quad(GL, 24, 20, 72, 44)
    GL.glDisable(GL.GL_COLOR_LOGIC_OP)
    GL.glDisable(GL.GL_BLEND)
    # Smooth colours through a logic op: COPY writes them as they are.
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    GL.glLogicOp(GL.GL_COPY)
    _src_quad(GL, 76, 44, 92, 60)
    GL.glDisable(GL.GL_COLOR_LOGIC_OP)


@scene(128, 64, tags=("alpha_test", "texture"))
def alpha_func_all(GL, GLU):
    """glAlphaFunc with all eight functions on a stepped-alpha texture (ref 0.4; 1.0 for EQUAL/NOTEQUAL)."""
    ortho(GL, 128, 64)
    GL.glClearColor(0.1, 0.1, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    # Alpha steps left to right (0 and 255 included, none equal to 0.4 = 102/255);
    # colour steps bottom to top.
    steps = np.array([0, 40, 80, 100, 128, 200, 230, 255], np.uint8)
    tex = np.zeros((4, 8, 4), np.uint8)
    tex[..., 3] = steps[None, :]
    tex[..., 0] = np.array([255, 200, 120, 60], np.uint8)[:, None]
    tex[..., 1] = 220
    tex[..., 2] = np.array([40, 90, 160, 230], np.uint8)[:, None]
    make_texture(GL, tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_ALPHA_TEST)
    funcs = ((GL.GL_NEVER, 0.4), (GL.GL_LESS, 0.4), (GL.GL_EQUAL, 1.0), (GL.GL_LEQUAL, 0.4),
             (GL.GL_GREATER, 0.4), (GL.GL_NOTEQUAL, 1.0), (GL.GL_GEQUAL, 0.4), (GL.GL_ALWAYS, 0.4))
    for i, (func, ref) in enumerate(funcs):
        GL.glAlphaFunc(func, ref)
        x0, y0 = 32 * (i % 4) + 4, 32 * (i // 4) + 2
        GL.glBegin(GL.GL_QUADS)
        # 8 texels on 24 pixels, 4 on 28: no texel-edge ties.
        GL.glTexCoord2f(0, 0); GL.glVertex2f(x0, y0)
        GL.glTexCoord2f(1, 0); GL.glVertex2f(x0 + 24, y0)
        GL.glTexCoord2f(1, 1); GL.glVertex2f(x0 + 24, y0 + 28)
        GL.glTexCoord2f(0, 1); GL.glVertex2f(x0, y0 + 28)
        GL.glEnd()


@scene(64, 64, tags=("color_mask", "blend"))
def color_mask(GL, GLU):
    """glColorMask: four quadrants writing R only, G+B, alpha only, and everything."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.25, 0.5, 0.75, 0.5)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    masks = ((True, False, False, False), (False, True, True, False),
             (False, False, False, True), (True, True, True, True))
    for i, m in enumerate(masks):
        GL.glColorMask(*m)
        x0, y0 = 32 * (i % 2), 32 * (i // 2)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor4f(1.0, 0.0, 0.2, 0.0); GL.glVertex2f(x0 + 2.3, y0 + 2.6)
        GL.glColor4f(0.0, 1.0, 0.9, 1.0); GL.glVertex2f(x0 + 29.6, y0 + 4.2)
        GL.glColor4f(0.9, 0.1, 0.0, 0.7); GL.glVertex2f(x0 + 15.2, y0 + 29.3)
        GL.glEnd()
    GL.glColorMask(True, True, True, True)


@scene(64, 64, tags=("draw_buffer", "depth", "clear"))
def draw_buffer_none_depth_prepass(GL, GLU):
    """glDrawBuffer(GL_NONE) writes no colour, clears none, but still writes depth (spec
    4.2.1): a depth-only pre-pass of a triangle then leaves a hole in a farther quad."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.2, 0.3, 0.6, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDrawBuffer(GL.GL_NONE)
    GL.glClearColor(1.0, 1.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)          # no colour buffer selected: nothing cleared
    GL.glBegin(GL.GL_TRIANGLES)                 # near: glOrtho(.., -1, 1) puts z = 0.5 at depth 0.25
    GL.glColor3f(1, 0, 0); GL.glVertex3f(8.3, 6.6, 0.5)
    GL.glColor3f(1, 0, 0); GL.glVertex3f(55.7, 12.2, 0.5)
    GL.glColor3f(1, 0, 0); GL.glVertex3f(30.1, 57.4, 0.5)
    GL.glEnd()
    GL.glDrawBuffer(GL.GL_FRONT)
    GL.glBegin(GL.GL_QUADS)                     # far (depth 0.75): hidden behind the triangle
    GL.glColor3f(0.1, 0.8, 0.2); GL.glVertex3f(2.5, 2.5, -0.5)
    GL.glColor3f(0.1, 0.8, 0.2); GL.glVertex3f(61.5, 2.5, -0.5)
    GL.glColor3f(0.9, 0.8, 0.2); GL.glVertex3f(61.5, 61.5, -0.5)
    GL.glColor3f(0.9, 0.8, 0.2); GL.glVertex3f(2.5, 61.5, -0.5)
    GL.glEnd()
    GL.glDisable(GL.GL_DEPTH_TEST)


@scene(64, 64, tags=("scissor", "clear"))
def scissor_clear_draw(GL, GLU):
    """glScissor limits both glClear and drawing: nested scissored clears and a clipped triangle."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(4, 6, 40, 30)
    GL.glClearColor(0.8, 0.3, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glScissor(20, 24, 40, 36)
    GL.glClearColor(0.1, 0.3, 0.8, 0.5)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glScissor(10, 10, 44, 44)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 1, 0); GL.glVertex2f(-5.3, -4.1)
    GL.glColor3f(0, 1, 1); GL.glVertex2f(70.2, 12.7)
    GL.glColor3f(1, 0, 1); GL.glVertex2f(25.1, 71.9)
    GL.glEnd()
    GL.glDisable(GL.GL_SCISSOR_TEST)


def _accum_frame(GL, dx):
    """One frame of the accumulation scenes: two smooth quads, shifted by dx."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_QUADS)
    for (x0, y0, x1, y1), cols in (((8, 8, 40, 56), ((1, 0.2, 0.1), (1, 0.9, 0.2))),
                                   ((36, 20, 60, 44), ((0.1, 0.4, 1.0), (0.9, 0.9, 1.0)))):
        GL.glColor3f(*cols[0])
        GL.glVertex2f(x0 + dx, y0)
        GL.glVertex2f(x1 + dx, y0)
        GL.glColor3f(*cols[1])
        GL.glVertex2f(x1 + dx, y1)
        GL.glVertex2f(x0 + dx, y1)
    GL.glEnd()


@scene(96, 64, tags=("accum",))
def accum_motion_blur(GL, GLU):
    """Accumulation buffer motion blur (spec 4.2.4): LOAD then ACCUM of 5 shifted frames, each x 1/5, RETURN."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    for i in range(5):
        _accum_frame(GL, 6 * i)
        GL.glAccum(GL.GL_LOAD if i == 0 else GL.GL_ACCUM, 0.2)
    GL.glAccum(GL.GL_RETURN, 1.0)


@scene(96, 64, tags=("accum", "scissor", "color_mask"))
def accum_ops_mult_add_mask(GL, GLU):
    """glClearAccum, ACCUM, MULT, ADD (negative), RETURN x 1.5 under a colour mask, and a scissored RETURN."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.2, 0.1, 0.3, 1.0)
    GL.glClearAccum(0.1, -0.2, 0.3, 0.5)
    GL.glClear(GL.GL_ACCUM_BUFFER_BIT)
    _accum_frame(GL, 0)
    GL.glAccum(GL.GL_ACCUM, 0.6)
    _accum_frame(GL, 24)
    GL.glAccum(GL.GL_ACCUM, 0.5)
    GL.glAccum(GL.GL_MULT, 0.8)
    GL.glAccum(GL.GL_ADD, -0.05)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColorMask(True, False, True, True)
    GL.glAccum(GL.GL_RETURN, 1.5)
    GL.glColorMask(True, True, True, True)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(60, 30, 30, 30)
    GL.glAccum(GL.GL_MULT, -1.0)          # negative values: RETURN clamps them to 0
    GL.glAccum(GL.GL_ADD, 0.7)
    GL.glAccum(GL.GL_RETURN, 1.0)
    GL.glDisable(GL.GL_SCISSOR_TEST)
