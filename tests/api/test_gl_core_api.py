"""Entry points of the core: errors as the spec names them (spec 2.5), state
unchanged after a failing call, PyOpenGL's return types."""

import math

import numpy as np
import pytest

import texgl
from texgl import GL
from texgl.errors import GLError


@pytest.fixture
def ctx():
    return texgl.Context(16, 16)


@pytest.fixture
def unchecked(ctx):
    texgl.config.ERROR_CHECKING = False
    yield ctx
    texgl.config.ERROR_CHECKING = True


def test_constants_have_pyopengl_values_and_names():
    assert GL.GL_TEXTURE_2D == 0x0DE1 and repr(GL.GL_TEXTURE_2D) == "GL_TEXTURE_2D"
    assert GL.GL_CLAMP_TO_EDGE == 0x812F and GL.GL_COMBINE == 0x8570


@pytest.mark.parametrize("call, args, code", [
    ("glEnable", (12345,), GL.GL_INVALID_ENUM),
    ("glMatrixMode", (GL.GL_TEXTURE_2D,), GL.GL_INVALID_ENUM),
    ("glBegin", (10,), GL.GL_INVALID_ENUM),
    ("glDepthFunc", (GL.GL_LINEAR,), GL.GL_INVALID_ENUM),
    ("glBlendFunc", (GL.GL_ONE, GL.GL_SRC_ALPHA_SATURATE + 1), GL.GL_INVALID_ENUM),
    ("glViewport", (0, 0, -1, 4), GL.GL_INVALID_VALUE),
    ("glScissor", (0, 0, 4, -4), GL.GL_INVALID_VALUE),
    ("glPointSize", (0.0,), GL.GL_INVALID_VALUE),
    ("glLineWidth", (-1.0,), GL.GL_INVALID_VALUE),
    ("glFrustum", (-1, 1, -1, 1, 0.0, 10), GL.GL_INVALID_VALUE),
    ("glOrtho", (1, 1, -1, 1, -1, 1), GL.GL_INVALID_VALUE),
    ("glClear", (0x1,), GL.GL_INVALID_VALUE),
    ("glFogf", (GL.GL_FOG_DENSITY, -1.0), GL.GL_INVALID_VALUE),
    ("glEnd", (), GL.GL_INVALID_OPERATION),
    ("glPopMatrix", (), GL.GL_STACK_UNDERFLOW),
    ("glGetString", (GL.GL_TEXTURE_2D,), GL.GL_INVALID_ENUM),
])
def test_errors_raise_with_checking_and_record_without(ctx, call, args, code):
    fn = getattr(GL, call)
    with pytest.raises(GLError) as exc:
        fn(*args)
    assert exc.value.err == code and exc.value.baseOperation == call
    assert GL.glGetError() == GL.GL_NO_ERROR       # raising consumed it, as in PyOpenGL
    texgl.config.ERROR_CHECKING = False
    try:
        fn(*args)
        assert GL.glGetError() == code
        assert GL.glGetError() == GL.GL_NO_ERROR
    finally:
        texgl.config.ERROR_CHECKING = True


def test_first_error_is_kept(unchecked):
    GL.glEnable(1)
    GL.glViewport(0, 0, -1, -1)
    assert GL.glGetError() == GL.GL_INVALID_ENUM
    assert GL.glGetError() == GL.GL_NO_ERROR


def test_failing_call_changes_nothing(ctx):
    GL.glViewport(1, 2, 3, 4)
    with pytest.raises(GLError):
        GL.glViewport(0, 0, -5, 5)
    assert GL.glGetIntegerv(GL.GL_VIEWPORT).tolist() == [1, 2, 3, 4]
    GL.glDepthFunc(GL.GL_GEQUAL)
    with pytest.raises(GLError):
        GL.glDepthFunc(0)
    assert GL.glGetIntegerv(GL.GL_DEPTH_FUNC) == GL.GL_GEQUAL


def test_matrix_stack_overflow(ctx):
    GL.glMatrixMode(GL.GL_PROJECTION)
    depth = GL.glGetIntegerv(GL.GL_MAX_PROJECTION_STACK_DEPTH)
    for _ in range(depth - 1):
        GL.glPushMatrix()
    GL.glTranslatef(1, 2, 3)
    with pytest.raises(GLError) as exc:
        GL.glPushMatrix()
    assert exc.value.err == GL.GL_STACK_OVERFLOW
    assert GL.glGetIntegerv(GL.GL_PROJECTION_STACK_DEPTH) == depth
    assert GL.glGetFloatv(GL.GL_PROJECTION_MATRIX)[3, :3].tolist() == [1, 2, 3]


def test_calls_not_allowed_between_begin_and_end(ctx):
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glEnable(GL.GL_DEPTH_TEST)          # recorded, reported at glEnd (PyOpenGL)
    GL.glVertex2f(0, 0)
    with pytest.raises(GLError) as exc:
        GL.glEnd()
    assert exc.value.err == GL.GL_INVALID_OPERATION
    assert not GL.glIsEnabled(GL.GL_DEPTH_TEST)


def test_nested_begin(unchecked):
    GL.glBegin(GL.GL_POINTS)
    GL.glBegin(GL.GL_LINES)
    GL.glEnd()
    assert GL.glGetError() == GL.GL_INVALID_OPERATION


def test_return_types_match_pyopengl(ctx):
    v = GL.glGetIntegerv(GL.GL_VIEWPORT)
    assert isinstance(v, np.ndarray) and v.dtype == np.int32
    assert isinstance(GL.glGetIntegerv(GL.GL_MATRIX_MODE), np.int32)
    m = GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)
    assert m.shape == (4, 4) and m.dtype == np.float32
    assert GL.glGetDoublev(GL.GL_PROJECTION_MATRIX).dtype == np.float64
    assert isinstance(GL.glGetBooleanv(GL.GL_DEPTH_TEST), np.uint8)
    assert GL.glGetBooleanv(GL.GL_COLOR_WRITEMASK).tolist() == [1, 1, 1, 1]
    assert isinstance(GL.glGetFloatv(GL.GL_LINE_WIDTH), np.float32)
    assert GL.glIsEnabled(GL.GL_DEPTH_TEST) == 0
    assert GL.glGetError() == 0
    version = GL.glGetString(GL.GL_VERSION)
    assert isinstance(version, bytes) and version.startswith(b"1.5 texgl ")


def test_matrices_come_back_column_major(ctx):
    GL.glTranslatef(1, 2, 3)
    m = GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)
    assert m[3, :3].tolist() == [1, 2, 3]           # as PyOpenGL returns it
    GL.glLoadMatrixf(m)
    assert np.array_equal(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), m)
    GL.glLoadTransposeMatrixf(m)
    assert np.array_equal(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), m.T)


def test_rotation_matches_the_spec_formula(ctx):
    # spec 2.11.2: glRotate(90, 0, 0, 1) maps x to y.
    GL.glRotatef(90, 0, 0, 1)
    m = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX).T
    assert np.allclose(m @ [1, 0, 0, 1], [0, 1, 0, 1])


def test_depth_range_clamped(ctx):
    GL.glDepthRange(-1, 2)
    assert GL.glGetFloatv(GL.GL_DEPTH_RANGE).tolist() == [0.0, 1.0]


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 1e300])
def test_non_finite_vertices_do_not_crash(ctx, bad):
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex3f(bad, 0, 0); GL.glVertex3f(1, -1, 0); GL.glVertex3f(0, bad, 0)
    GL.glVertex3f(-1, -1, 0); GL.glVertex3f(1, -1, 0); GL.glVertex3f(0, 1, 0)
    GL.glEnd()
    img = ctx.image()
    assert img[8, 8, 0] == 255                       # the finite triangle is drawn
    assert np.isfinite(img).all()


def test_contexts_have_their_own_state():
    a = texgl.Context(8, 8)
    GL.glEnable(GL.GL_DEPTH_TEST)
    b = texgl.Context(4, 4)
    assert not GL.glIsEnabled(GL.GL_DEPTH_TEST)
    a.make_current()
    assert GL.glIsEnabled(GL.GL_DEPTH_TEST)


def test_no_context_raises():
    from texgl.gl import _context
    saved = _context.peek()
    _context.set_current(None)
    try:
        with pytest.raises(texgl.NoContextError):
            GL.glEnable(GL.GL_BLEND)
    finally:
        _context.set_current(saved)


def test_singular_matrices_draw_without_raising(ctx):
    """A singular modelview is legal (spec 2.11.2); lighting, texgen and clip
    planes then use Mesa's fallback instead of failing."""
    GL.glScalef(0.0, 0.0, 0.0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glTexGenfv(GL.GL_S, GL.GL_EYE_PLANE, (1, 0, 0, 0))
    GL.glClipPlane(GL.GL_CLIP_PLANE0, (1, 0, 0, 0))
    GL.glEnable(GL.GL_CLIP_PLANE0)
    GL.glEnable(GL.GL_TEXTURE_GEN_S)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex2f(-1, -1); GL.glVertex2f(1, -1); GL.glVertex2f(0, 1)
    GL.glEnd()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glScalef(0.0, 1.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex2f(-1, -1); GL.glVertex2f(1, -1); GL.glVertex2f(0, 1)
    GL.glEnd()
    assert ctx.image().shape == (16, 16, 4)


def test_unimplemented_capabilities_warn_instead_of_drawing_silently(ctx):
    with pytest.warns(RuntimeWarning, match="GL_MULTISAMPLE"):
        GL.glEnable(GL.GL_MULTISAMPLE)
    assert GL.glIsEnabled(GL.GL_MULTISAMPLE)
    with pytest.warns(RuntimeWarning, match="GL_INDEX_LOGIC_OP.*colour-index"):
        GL.glEnable(GL.GL_INDEX_LOGIC_OP)
    assert GL.glIsEnabled(GL.GL_INDEX_LOGIC_OP)
