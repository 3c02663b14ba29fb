"""glTexGen* / glGetTexGen* and the texgen / cube-map bad-input cases (spec 2.11.4,
3.8.1, 3.8.6, 3.8.10; errors as Mesa texgen.c and teximage.c report them).

Every error leaves the state unchanged, with error checking on (raises) and
off (glGetError).  Values of the eye-plane transform were checked on Mesa
softpipe (glGetTexGenfv after glTranslatef(1, 2, 3), glScalef(2, 2, 2)).
"""

import numpy as np
import pytest

import texgl
from texgl import GL
from texgl.errors import GLError
from texgl.pipeline.modes import TexGenMode

S, T, R, Q = GL.GL_S, GL.GL_T, GL.GL_R, GL.GL_Q
MODE = GL.GL_TEXTURE_GEN_MODE


@pytest.fixture
def ctx():
    c = texgl.Context(8, 8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    return c


def _texgen_state(ctx):
    u = ctx.state.texture.unit
    return (tuple(u.texgen_mode), tuple(u.texgen_enabled), u.object_plane.tobytes(),
            u.eye_plane.tobytes())


# --- defaults and round trips (spec table 6.16) ------------------------------------------

@pytest.mark.parametrize("coord, obj", [(S, (1, 0, 0, 0)), (T, (0, 1, 0, 0)), (R, (0, 0, 0, 0)),
                                        (Q, (0, 0, 0, 0))])
def test_defaults(ctx, coord, obj):
    assert GL.glGetTexGeniv(coord, MODE) == GL.GL_EYE_LINEAR
    assert tuple(GL.glGetTexGenfv(coord, GL.GL_OBJECT_PLANE)) == obj
    assert tuple(GL.glGetTexGendv(coord, GL.GL_EYE_PLANE)) == obj
    cap = {S: GL.GL_TEXTURE_GEN_S, T: GL.GL_TEXTURE_GEN_T, R: GL.GL_TEXTURE_GEN_R,
           Q: GL.GL_TEXTURE_GEN_Q}[coord]
    assert GL.glIsEnabled(cap) == 0


@pytest.mark.parametrize("fn, coord, mode", [
    ("glTexGeni", S, GL.GL_SPHERE_MAP), ("glTexGenf", T, GL.GL_SPHERE_MAP),
    ("glTexGend", R, GL.GL_REFLECTION_MAP), ("glTexGeni", R, GL.GL_NORMAL_MAP),
    ("glTexGeni", Q, GL.GL_OBJECT_LINEAR), ("glTexGeni", Q, GL.GL_EYE_LINEAR),
])
def test_mode_round_trip(ctx, fn, coord, mode):
    getattr(GL, fn)(coord, MODE, mode)
    assert GL.glGetTexGeniv(coord, MODE) == mode
    assert GL.glGetTexGenfv(coord, MODE) == float(mode)


def test_vector_forms_and_int_truncation(ctx):
    GL.glTexGeniv(S, MODE, [GL.GL_OBJECT_LINEAR])
    GL.glTexGendv(T, MODE, [GL.GL_SPHERE_MAP])
    GL.glTexGenfv(T, GL.GL_OBJECT_PLANE, [1.7, -1.7, 2.5, -2.5])
    assert GL.glGetTexGeniv(S, MODE) == GL.GL_OBJECT_LINEAR
    assert GL.glGetTexGeniv(T, MODE) == GL.GL_SPHERE_MAP
    # Mesa's glGetTexGeniv casts each plane value: truncation toward zero.
    assert tuple(GL.glGetTexGeniv(T, GL.GL_OBJECT_PLANE)) == (1, -1, 2, -2)
    GL.glTexGeniv(R, GL.GL_OBJECT_PLANE, [3, 0, -2, 1])
    assert tuple(GL.glGetTexGenfv(R, GL.GL_OBJECT_PLANE)) == (3.0, 0.0, -2.0, 1.0)


def test_eye_plane_times_inverse_modelview(ctx):
    """spec 2.11.4: the EYE_PLANE is stored as p M^-1 with M the modelview at the call."""
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(1, 2, 3)
    GL.glScalef(2, 2, 2)
    GL.glTexGenfv(S, GL.GL_EYE_PLANE, [1, 0.5, 0.25, 0.7])
    assert tuple(GL.glGetTexGenfv(S, GL.GL_EYE_PLANE)) == pytest.approx((0.5, 0.25, 0.125, -0.675))
    GL.glLoadIdentity()                     # later changes do not touch the stored plane
    assert tuple(GL.glGetTexGenfv(S, GL.GL_EYE_PLANE)) == pytest.approx((0.5, 0.25, 0.125, -0.675))
    # OBJECT_PLANE is stored as given.
    GL.glTranslatef(5, 5, 5)
    GL.glTexGenfv(S, GL.GL_OBJECT_PLANE, [1, 0.5, 0.25, 0.7])
    assert tuple(GL.glGetTexGenfv(S, GL.GL_OBJECT_PLANE)) == pytest.approx((1, 0.5, 0.25, 0.7))


def test_scalar_form_sets_plane_like_mesa(ctx):
    """Deviation kept from Mesa: glTexGenf(coord, OBJECT_PLANE, v) sets (v, 0, 0, 0)."""
    GL.glTexGenf(S, GL.GL_OBJECT_PLANE, 3.0)
    assert tuple(GL.glGetTexGenfv(S, GL.GL_OBJECT_PLANE)) == (3.0, 0.0, 0.0, 0.0)


def test_state_is_per_unit(ctx):
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glTexGeni(S, MODE, GL.GL_SPHERE_MAP)
    GL.glEnable(GL.GL_TEXTURE_GEN_S)
    assert GL.glIsEnabled(GL.GL_TEXTURE_GEN_S) == 1
    GL.glActiveTexture(GL.GL_TEXTURE0)
    assert GL.glGetTexGeniv(S, MODE) == GL.GL_EYE_LINEAR
    assert GL.glIsEnabled(GL.GL_TEXTURE_GEN_S) == 0
    units = ctx.state.texture.units
    assert units[1].texgen_params().modes == (TexGenMode.SPHERE_MAP, None, None, None)
    assert units[0].texgen_params() is None
    GL.glActiveTexture(GL.GL_TEXTURE7)
    GL.glTexGeni(Q, MODE, GL.GL_OBJECT_LINEAR)          # the last unit works too
    assert GL.glGetTexGeniv(Q, MODE) == GL.GL_OBJECT_LINEAR


def test_enable_queries(ctx):
    GL.glEnable(GL.GL_TEXTURE_GEN_R)
    assert GL.glGetBooleanv(GL.GL_TEXTURE_GEN_R)
    GL.glDisable(GL.GL_TEXTURE_GEN_R)
    assert not GL.glGetBooleanv(GL.GL_TEXTURE_GEN_R)


# --- errors ------------------------------------------------------------------------------

ENUM = GL.GL_INVALID_ENUM


@pytest.mark.parametrize("fn, args, code", [
    ("glTexGeni", (R, MODE, GL.GL_SPHERE_MAP), ENUM),            # spec 2.11.4: s and t only
    ("glTexGeni", (Q, MODE, GL.GL_SPHERE_MAP), ENUM),
    ("glTexGenfv", (Q, MODE, [GL.GL_SPHERE_MAP]), ENUM),
    ("glTexGeni", (Q, MODE, GL.GL_REFLECTION_MAP), ENUM),        # not on q
    ("glTexGeni", (Q, MODE, GL.GL_NORMAL_MAP), ENUM),
    ("glTexGeni", (S, MODE, GL.GL_LINEAR), ENUM),                # not a mode
    ("glTexGeni", (0x1234, MODE, GL.GL_EYE_LINEAR), ENUM),       # bad coord
    ("glTexGenfv", (GL.GL_TEXTURE_2D, GL.GL_OBJECT_PLANE, [1, 2, 3, 4]), ENUM),
    ("glTexGeni", (S, 0x1234, GL.GL_EYE_LINEAR), ENUM),          # bad pname
    ("glTexGenfv", (S, GL.GL_TEXTURE_ENV_MODE, [1, 2, 3, 4]), ENUM),
    ("glGetTexGeniv", (0x1234, MODE), ENUM),
    ("glGetTexGenfv", (S, 0x1234), ENUM),
    ("glGetTexGendv", (GL.GL_S + 4, GL.GL_EYE_PLANE), ENUM),
])
def test_errors_leave_state_unchanged(ctx, fn, args, code):
    GL.glTexGeni(Q, MODE, GL.GL_OBJECT_LINEAR)
    before = _texgen_state(ctx)
    with pytest.raises(GLError) as e:
        getattr(GL, fn)(*args)
    assert e.value.err == code
    assert _texgen_state(ctx) == before
    texgl.config.ERROR_CHECKING = False
    try:
        getattr(GL, fn)(*args)
        assert GL.glGetError() == code
    finally:
        texgl.config.ERROR_CHECKING = True
    assert _texgen_state(ctx) == before


def test_inside_begin_end_is_invalid_operation(ctx):
    before = _texgen_state(ctx)
    GL.glBegin(GL.GL_POINTS)
    GL.glTexGeni(S, MODE, GL.GL_SPHERE_MAP)
    with pytest.raises(GLError) as e:
        GL.glEnd()
    assert e.value.err == GL.GL_INVALID_OPERATION
    assert _texgen_state(ctx) == before


# --- cube maps: bad input (spec 3.8.1, 3.8.10) ------------------------------------------

def _cube(n=4, faces=None):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    for f in range(6):
        size, fmt = (faces or {}).get(f, (n, GL.GL_RGB))
        img = np.full((size, size, 3 if fmt == GL.GL_RGB else 1), 200, np.uint8)
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, fmt, size, size, 0, fmt,
                        GL.GL_UNSIGNED_BYTE, img)
    return tex


@pytest.mark.parametrize("call", ["glTexImage2D", "glCopyTexImage2D"])
def test_non_square_cube_face_is_invalid_value(ctx, call):
    _cube()
    obj = ctx.state.texture.bound(3)
    before = obj.image(2, 0)
    with pytest.raises(GLError) as e:
        if call == "glTexImage2D":
            GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL.GL_RGB, 4, 2, 0, GL.GL_RGB,
                            GL.GL_UNSIGNED_BYTE, np.zeros((2, 4, 3), np.uint8))
        else:
            GL.glCopyTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL.GL_RGB, 0, 0, 4, 2, 0)
    assert e.value.err == GL.GL_INVALID_VALUE
    assert obj.image(2, 0) is before


def _draw_reflective_point(color=(0.25, 0.5, 0.75)):
    """One pixel-covering quad with REFLECTION_MAP on s, t, r; returns its colour."""
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    for c, cap in ((S, GL.GL_TEXTURE_GEN_S), (T, GL.GL_TEXTURE_GEN_T), (R, GL.GL_TEXTURE_GEN_R)):
        GL.glTexGeni(c, MODE, GL.GL_REFLECTION_MAP)
        GL.glEnable(cap)
    GL.glColor3f(*color)
    GL.glNormal3f(0.1, 0.2, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -0.5)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()


@pytest.mark.parametrize("faces", [
    {5: (2, GL.GL_RGB)},                 # -Z face of another size
    {1: (4, GL.GL_LUMINANCE)},           # -X face of another format
])
def test_mismatched_faces_disable_texturing(ctx, faces):
    """spec 3.8.10 cube completeness: the unit then passes the fragment colour through."""
    _cube(4, faces)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    assert ctx.state.texture.draw_units()[0] is None
    _draw_reflective_point()
    img = np.asarray(ctx.image())
    assert (img[..., :3] == np.round(np.array([0.25, 0.5, 0.75]) * 255)).all()
    # With matching faces the same draw is textured (all faces 200).
    _cube(4)
    _draw_reflective_point()
    assert (np.asarray(ctx.image())[..., :3] == 200).all()


# --- a zero q (spec 3.8.6: the lookup divides by q) --------------------------------------

def _finite_colours(ctx):
    """The float colours pending in the framebuffer (softpipe-style shadow) hold no NaN."""
    fb = ctx.framebuffer
    fb.execute()                              # run the draw, keep the float shadow
    assert fb.shadow_valid.any()              # the draw wrote fragments
    assert np.isfinite(fb.color_float).all()
    ctx.image()                               # flush: rounding must not fail either


@pytest.mark.parametrize("target", ["2d", "cube"])
def test_zero_q_no_crash_no_nan(ctx, target):
    if target == "2d":
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
        for lev, n in enumerate((4, 2, 1)):
            GL.glTexImage2D(GL.GL_TEXTURE_2D, lev, GL.GL_RGB, n, n, 0, GL.GL_RGB,
                            GL.GL_UNSIGNED_BYTE, np.full((n, n, 3), 90 + 40 * lev, np.uint8))
        GL.glEnable(GL.GL_TEXTURE_2D)
    else:
        _cube(4)
        GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    # q = 0 at every vertex (explicitly), then q from OBJECT_LINEAR with the default
    # all-zero Q plane, then q crossing zero inside the primitive.
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glTexCoord4f(0.3 * x, 0.2 * y, 0.5, 0.0)
        GL.glVertex2f(x, y)
    GL.glEnd()
    _finite_colours(ctx)
    GL.glTexGeni(Q, MODE, GL.GL_OBJECT_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_GEN_Q)
    GL.glBegin(GL.GL_TRIANGLES)
    for x, y in ((-1, -1), (1, -1), (0, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    _finite_colours(ctx)
    GL.glDisable(GL.GL_TEXTURE_GEN_Q)
    GL.glBegin(GL.GL_QUADS)
    for (x, y), q in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), (-1.0, 1.0, 1.0, -1.0)):
        GL.glTexCoord4f(0.0, 0.0, 0.5, q)
        GL.glVertex2f(x, y)
    GL.glEnd()
    _finite_colours(ctx)


# --- order: texgen, then the texture matrix (spec 2.11.4) ---------------------------------

@pytest.mark.parametrize("shift, expect", [(0.0, (0, 1)), (0.5, (1, 0))])
def test_texture_matrix_applies_after_texgen(shift, expect):
    """s = x/2 by OBJECT_LINEAR over two pixels, then s + shift; a 2-texel 1D texture (NEAREST, REPEAT)."""
    c = texgl.Context(2, 1)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    texels = np.array([[255, 0, 0], [0, 0, 255]], np.uint8)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGB, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, texels)
    GL.glEnable(GL.GL_TEXTURE_1D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, 2, 0, 1, -1, 1)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glTranslatef(shift, 0.0, 0.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTexGenfv(S, GL.GL_OBJECT_PLANE, [0.5, 0, 0, 0])
    GL.glTexGeni(S, MODE, GL.GL_OBJECT_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_GEN_S)
    GL.glTexCoord1f(0.9)                          # ignored: s is generated
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((0, 0), (2, 0), (2, 1), (0, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    img = np.asarray(c.image())[0, :, :3]
    assert [tuple(img[i]) for i in range(2)] == [tuple(texels[k]) for k in expect]
