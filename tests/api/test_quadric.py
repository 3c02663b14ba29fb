"""GLU quadrics against SGI GLU's libutil/quad.c (the code in Mesa's libGLU).

The draw path is intercepted, so each test sees the primitives a quadric
issues: glBegin mode, vertices, normals and texture coordinates, compared with
the formulas of quad.c (gluSphere, gluCylinder, gluPartialDisk).
"""

import math

import numpy as np
import pytest

import texgl
import texgl.state.draw as state_draw
from texgl import GL, GLU
from texgl.pipeline.modes import Primitive
from texgl.pipeline.vertex import VertexRecord


@pytest.fixture
def ctx():
    return texgl.Context(8, 8)


@pytest.fixture
def prims(ctx, monkeypatch):
    """List of (mode, positions (n, 3), normals (n, 3), texcoords (n, 2)) drawn."""
    out = []

    def capture(_ctx, mode, positions, records):
        out.append((Primitive(mode), positions[:, :3].copy(),
                    records[:, VertexRecord.NORMAL].copy(),
                    records[:, VertexRecord.TEX0:VertexRecord.TEX0 + 2].copy()))

    def capture_runs(_ctx, runs, positions, records):
        for mode, p, r in state_draw_segments(runs, positions, records):
            capture(_ctx, mode, p, r)

    monkeypatch.setattr(state_draw, "draw", capture)
    monkeypatch.setattr(state_draw, "draw_runs", capture_runs)
    return out


def state_draw_segments(runs, positions, records):
    """The (mode, positions, records) segments of state.draw.draw_runs' arguments."""
    for _kind, modes, starts, rows in runs:
        for i, mode in enumerate(modes):
            sl = slice(rows.start + starts[i], rows.start + starts[i + 1])
            yield mode, positions[sl], records[sl]


def quadric(style=GLU.GLU_FILL, normals=GLU.GLU_SMOOTH, orientation=GLU.GLU_OUTSIDE, tex=False):
    q = GLU.gluNewQuadric()
    GLU.gluQuadricDrawStyle(q, style)
    GLU.gluQuadricNormals(q, normals)
    GLU.gluQuadricOrientation(q, orientation)
    GLU.gluQuadricTexture(q, tex)
    return q


def winding(p):
    """Signed area (x-y plane) of the first triangle of a strip."""
    a, b, c = p[0], p[1], p[2]
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


# --- the quadric object -------------------------------------------------------------

def test_defaults():
    # quad.c gluNewQuadric: SMOOTH normals, no texture, OUTSIDE, FILL, no callback.
    q = GLU.gluNewQuadric()
    assert (q.normals, q.texture, q.orientation, q.draw_style, q.error_callback) == (
        GLU.GLU_SMOOTH, False, GLU.GLU_OUTSIDE, GLU.GLU_FILL, None)
    assert isinstance(q, GLU.GLUquadric) and GLU.GLUQuadric is GLU.GLUquadric


@pytest.mark.parametrize("setter, attr", [
    (GLU.gluQuadricDrawStyle, "draw_style"), (GLU.gluQuadricNormals, "normals"),
    (GLU.gluQuadricOrientation, "orientation")])
def test_bad_enum_calls_error_callback_and_keeps_state(setter, attr):
    # quad.c: an unknown value calls gluQuadricError(GLU_INVALID_ENUM) and returns.
    q = GLU.gluNewQuadric()
    errors = []
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, errors.append)
    before = getattr(q, attr)
    setter(q, 12345)
    assert errors == [GLU.GLU_INVALID_ENUM] and getattr(q, attr) == before


def test_callback_other_than_error_raises():
    # PyOpenGL only knows GLU_ERROR callbacks for quadrics (ValueError otherwise).
    with pytest.raises(ValueError):
        GLU.gluQuadricCallback(GLU.gluNewQuadric(), GLU.GLU_FILL, print)


@pytest.mark.parametrize("call", [
    lambda q: GLU.gluSphere(q, -1.0, 8, 4),            # radius < 0
    lambda q: GLU.gluSphere(q, 1.0, 1, 4),             # slices < 2
    lambda q: GLU.gluSphere(q, 1.0, 8, 0),             # stacks < 1
    lambda q: GLU.gluCylinder(q, -0.1, 1.0, 1.0, 8, 2),
    lambda q: GLU.gluCylinder(q, 1.0, -0.1, 1.0, 8, 2),
    lambda q: GLU.gluCylinder(q, 1.0, 1.0, -1.0, 8, 2),
    lambda q: GLU.gluCylinder(q, 1.0, 1.0, 1.0, 1, 2),
    lambda q: GLU.gluCylinder(q, 1.0, 1.0, 1.0, 8, 0),
    lambda q: GLU.gluCylinder(q, 0.5, 0.5, 0.0, 8, 2),  # length 0: no normal direction
    lambda q: GLU.gluDisk(q, 0.0, 0.0, 8, 2),           # outer <= 0
    lambda q: GLU.gluDisk(q, -0.5, 1.0, 8, 2),          # inner < 0
    lambda q: GLU.gluDisk(q, 1.5, 1.0, 8, 2),           # inner > outer
    lambda q: GLU.gluDisk(q, 0.0, 1.0, 1, 2),
    lambda q: GLU.gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0),   # loops < 1
])
def test_invalid_value_draws_nothing(ctx, prims, call):
    q = quadric()
    errors = []
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, errors.append)
    normal = ctx.state.current.normal
    call(q)
    assert errors == [GLU.GLU_INVALID_VALUE] and prims == []
    assert ctx.state.current.normal == normal


def test_invalid_value_without_callback_is_silent(ctx, prims):
    GLU.gluSphere(quadric(), -1.0, 8, 4)
    assert prims == [] and GL.glGetError() == 0


# --- gluSphere --------------------------------------------------------------------------

@pytest.mark.parametrize("slices, stacks", [(8, 4), (5, 3)])
def test_sphere_textured_fill(ctx, prims, slices, stacks):
    # With texture coordinates every stack is a QUAD_STRIP (quad.c: start = 0,
    # finish = stacks), OUTSIDE emitting (i, j + 1) then (i, j).
    r = 2.0
    GLU.gluSphere(quadric(tex=True), r, slices, stacks)
    assert [p[0] for p in prims] == [Primitive.QUAD_STRIP] * stacks
    assert all(p[1].shape == (2 * (slices + 1), 3) for p in prims)
    mode, pos, nrm, tex = prims[0]
    phi = math.pi / stacks
    # First vertex: i = 0, j = 1 -> r (sin 0 sin phi, cos 0 sin phi, cos phi), t = 1 - 1/stacks.
    np.testing.assert_allclose(pos[0], (0.0, r * math.sin(phi), r * math.cos(phi)), atol=1e-6)
    np.testing.assert_allclose(tex[0], (1.0, 1.0 - 1.0 / stacks), atol=1e-7)
    np.testing.assert_allclose(pos[1], (0.0, 0.0, r), atol=1e-6)          # the +z pole
    np.testing.assert_allclose(tex[1], (1.0, 1.0), atol=1e-7)
    # Smooth normals are the unit position vectors.
    np.testing.assert_allclose(nrm * r, pos, atol=1e-5)
    # Last vertex of the last strip: i = slices (the seam, = i 0), j = stacks - 1, s = 0.
    mode, pos, nrm, tex = prims[-1]
    phi = math.pi * (stacks - 1) / stacks
    np.testing.assert_allclose(pos[-1], (0.0, r * math.sin(phi), r * math.cos(phi)), atol=1e-6)
    np.testing.assert_allclose(tex[-1], (0.0, 1.0 / stacks), atol=1e-7)
    # s runs 1 - i / slices along the strip.
    np.testing.assert_allclose(tex[0::2, 0], 1.0 - np.arange(slices + 1) / slices, atol=1e-7)
    # The quadric leaves its last normal and texture coordinate current.
    np.testing.assert_allclose(ctx.state.current.normal, nrm[-1])
    np.testing.assert_allclose(ctx.state.current.texcoords[0], (*tex[-1], 0.0, 1.0))


def test_sphere_untextured_uses_fans(prims):
    # quad.c: without texture coordinates the end stacks are TRIANGLE_FANs
    # around (0, 0, r) and (0, 0, -r); OUTSIDE, the top rim runs i = slices .. 0.
    slices, stacks, r = 6, 4, 1.0
    GLU.gluSphere(quadric(), r, slices, stacks)
    modes = [p[0] for p in prims]
    assert modes == [Primitive.TRIANGLE_FAN] * 2 + [Primitive.QUAD_STRIP] * (stacks - 2)
    top, bottom = prims[0][1], prims[1][1]
    assert top.shape == bottom.shape == (slices + 2, 3)
    np.testing.assert_allclose(top[0], (0, 0, r), atol=1e-7)
    np.testing.assert_allclose(bottom[0], (0, 0, -r), atol=1e-7)
    ang = 2 * math.pi * np.arange(slices + 1)[::-1] / slices
    phi = math.pi / stacks
    np.testing.assert_allclose(top[1:, 0], r * math.sin(phi) * np.sin(ang), atol=1e-6)
    np.testing.assert_allclose(top[1:, 1], r * math.sin(phi) * np.cos(ang), atol=1e-6)


def test_sphere_flat_fan_apex_keeps_previous_normal(prims):
    # quad.c GLU_FLAT: no glNormal before the top apex (nor before rim vertex
    # i == slices), so they keep the normal current before the call.
    GL.glNormal3f(0.0, 0.6, 0.8)
    GLU.gluSphere(quadric(normals=GLU.GLU_FLAT), 1.0, 6, 4)
    nrm = prims[0][2]
    np.testing.assert_allclose(nrm[0], (0.0, 0.6, 0.8), atol=1e-7)
    np.testing.assert_allclose(nrm[1], (0.0, 0.6, 0.8), atol=1e-7)
    # The next rim normal is the face normal at angle 2 pi (i + 1 - 1/2) / slices, i = slices - 1.
    a = 2 * math.pi * (5 + 1 - 0.5) / 6
    b = math.pi * 0.5 / 4
    np.testing.assert_allclose(nrm[2], (math.sin(a) * math.sin(b), math.cos(a) * math.sin(b),
                                        math.cos(b)), atol=1e-6)


def test_a_recorded_tessellation_takes_the_attributes_current_at_each_call(prims):
    # The tessellation is kept per parameters (issue 8), but what quad.c leaves
    # to the caller stays the caller's: the normal before its first glNormal,
    # the texture coordinate when texturing is off, and the colour.
    q = quadric(normals=GLU.GLU_FLAT)
    for normal, color in (((0.0, 0.6, 0.8), (1.0, 0.0, 0.0, 1.0)),
                          ((0.8, 0.0, 0.6), (0.0, 1.0, 0.0, 0.5))):
        GL.glNormal3f(*normal)
        GL.glColor4f(*color)
        GL.glTexCoord2f(0.25, 0.75)
        GLU.gluSphere(q, 1.0, 6, 4)
    first, second = prims[:len(prims) // 2], prims[len(prims) // 2:]
    assert [p[0] for p in first] == [p[0] for p in second]
    for a, b in zip(first, second):
        np.testing.assert_array_equal(a[1], b[1])
    np.testing.assert_allclose(first[0][2][0], (0.0, 0.6, 0.8), atol=1e-7)
    np.testing.assert_allclose(second[0][2][0], (0.8, 0.0, 0.6), atol=1e-7)
    np.testing.assert_array_equal(first[0][2][2:], second[0][2][2:])
    np.testing.assert_allclose(second[0][3], np.broadcast_to((0.25, 0.75), second[0][3].shape))


def test_the_recorded_colour_is_the_current_one(ctx, monkeypatch):
    colors = []
    monkeypatch.setattr(state_draw, "draw_runs", lambda _c, runs, p, r: colors.append(
        r[:, VertexRecord.COLOR].copy()))
    q = quadric()
    GL.glColor3f(1.0, 0.0, 0.0)
    GLU.gluCylinder(q, 1.0, 0.5, 1.0, 5, 2)
    GL.glColor3f(0.0, 0.0, 1.0)
    GLU.gluCylinder(q, 1.0, 0.5, 1.0, 5, 2)
    assert (colors[0] == (1, 0, 0, 1)).all() and (colors[1] == (0, 0, 1, 1)).all()


def test_sphere_inside_flips_normals_and_winding(prims):
    GLU.gluSphere(quadric(tex=True), 1.0, 8, 4)
    out = [p[1:] for p in prims]
    prims.clear()
    GLU.gluSphere(quadric(tex=True, orientation=GLU.GLU_INSIDE), 1.0, 8, 4)
    for (pos_o, nrm_o, tex_o), (_, pos_i, nrm_i, tex_i) in zip(out, prims):
        # INSIDE swaps the two vertices of each pair: same points, reversed winding.
        np.testing.assert_array_equal(pos_i[0::2], pos_o[1::2])
        np.testing.assert_array_equal(tex_i[0::2], tex_o[1::2])
        np.testing.assert_allclose(nrm_i[0::2], -nrm_o[1::2], atol=1e-6)
    j = 1     # a stack away from the poles
    assert np.sign(winding(prims[j][1])) == -np.sign(winding(out[j][0])) != 0


@pytest.mark.parametrize("style", [GLU.GLU_LINE, GLU.GLU_SILHOUETTE])
def test_sphere_lines(prims, style):
    # quad.c: GLU_LINE and GLU_SILHOUETTE both draw stacks - 1 rings, then slices meridians.
    slices, stacks = 7, 5
    GLU.gluSphere(quadric(style), 1.0, slices, stacks)
    assert [p[0] for p in prims] == [Primitive.LINE_STRIP] * (stacks - 1 + slices)
    assert prims[0][1].shape == (slices + 1, 3) and prims[-1][1].shape == (stacks + 1, 3)
    meridian = prims[stacks - 1][1]          # i = 0: pole to pole in the y-z plane
    np.testing.assert_allclose(meridian[0], (0, 0, 1), atol=1e-7)
    np.testing.assert_allclose(meridian[-1], (0, 0, -1), atol=1e-7)


def test_sphere_points(prims):
    slices, stacks = 6, 3
    GLU.gluSphere(quadric(GLU.GLU_POINT, tex=True), 1.0, slices, stacks)
    (mode, pos, nrm, tex), = prims
    assert mode == Primitive.POINTS and pos.shape == (slices * (stacks + 1), 3)
    np.testing.assert_allclose(tex[:slices, 1], 1.0)                       # j = 0 first
    np.testing.assert_allclose(tex[:slices, 0], 1.0 - np.arange(slices) / slices, atol=1e-7)


def test_sphere_caps_slices_at_239(prims):
    GLU.gluSphere(quadric(tex=True), 1.0, 500, 2)
    assert prims[0][1].shape == (2 * 240, 3)


# --- gluCylinder -------------------------------------------------------------------------

def test_cylinder_fill(prims):
    base, top, height, slices, stacks = 1.0, 0.5, 2.0, 8, 2
    GLU.gluCylinder(quadric(tex=True), base, top, height, slices, stacks)
    assert [p[0] for p in prims] == [Primitive.QUAD_STRIP] * stacks
    mode, pos, nrm, tex = prims[0]
    # OUTSIDE: (radiusLow sin, radiusLow cos, zLow) then the zHigh vertex; angle 0 is +y.
    np.testing.assert_allclose(pos[0], (0.0, base, 0.0), atol=1e-7)
    np.testing.assert_allclose(pos[1], (0.0, 0.75, 1.0), atol=1e-7)
    np.testing.assert_allclose(tex[:2], [(1.0, 0.0), (1.0, 0.5)], atol=1e-7)
    # Normal (xyRatio sin, xyRatio cos, zNormal): zNormal = (base - top) / length.
    length = math.hypot(base - top, height)
    np.testing.assert_allclose(nrm[0], (0.0, height / length, (base - top) / length), atol=1e-6)
    ang = 2 * math.pi * 3 / slices
    np.testing.assert_allclose(pos[6], (base * math.sin(ang), base * math.cos(ang), 0.0), atol=1e-6)


def test_cylinder_flat_normals_face_centres(prims):
    GLU.gluCylinder(quadric(normals=GLU.GLU_FLAT), 1.0, 1.0, 1.0, 4, 1)
    nrm = prims[0][2]
    # quad.c cache3: angle 2 pi (i - 1/2) / slices, shared by both vertices of the pair.
    for i in range(5):
        a = 2 * math.pi * (i - 0.5) / 4
        np.testing.assert_allclose(nrm[2 * i], (math.sin(a), math.cos(a), 0.0), atol=1e-6)
        np.testing.assert_allclose(nrm[2 * i + 1], nrm[2 * i])


def test_cylinder_inside(prims):
    GLU.gluCylinder(quadric(orientation=GLU.GLU_INSIDE), 1.0, 1.0, 1.0, 6, 1)
    mode, pos, nrm, tex = prims[0]
    np.testing.assert_allclose(pos[0], (0.0, 1.0, 1.0), atol=1e-7)     # zHigh first
    np.testing.assert_allclose(nrm[0], (0.0, -1.0, 0.0), atol=1e-7)


@pytest.mark.parametrize("style, rings", [(GLU.GLU_LINE, 3 - 1 + 2), (GLU.GLU_SILHOUETTE, 2)])
def test_cylinder_lines(prims, style, rings):
    # GLU_LINE: inner rings j = 1 .. stacks-1, then (falling through) the end rings and meridians.
    slices, stacks = 5, 3
    GLU.gluCylinder(quadric(style), 1.0, 1.0, 1.0, slices, stacks)
    assert len(prims) == rings + slices
    assert all(p[0] == Primitive.LINE_STRIP for p in prims)
    assert prims[-1][1].shape == (stacks + 1, 3)
    np.testing.assert_allclose(prims[-1][2][:, 2], 0.0)     # meridian normals have z = 0


def test_cylinder_points(prims):
    GLU.gluCylinder(quadric(GLU.GLU_POINT), 1.0, 0.0, 1.0, 4, 2)
    (mode, pos, nrm, tex), = prims
    assert mode == Primitive.POINTS and pos.shape == (4 * 3, 3)
    np.testing.assert_allclose(pos[2], (0.0, 0.0, 1.0), atol=1e-7)     # the apex of slice 0


# --- gluDisk / gluPartialDisk ---------------------------------------------------------------

def test_disk_with_centre_fan(prims):
    slices, loops = 6, 3
    GLU.gluDisk(quadric(tex=True), 0.0, 2.0, slices, loops)
    assert [p[0] for p in prims] == [Primitive.TRIANGLE_FAN] + [Primitive.QUAD_STRIP] * (loops - 1)
    mode, pos, nrm, tex = prims[0]
    np.testing.assert_allclose(pos[0], 0.0)
    np.testing.assert_allclose(tex[0], (0.5, 0.5))
    np.testing.assert_allclose(nrm, np.tile((0.0, 0.0, 1.0), (len(pos), 1)))
    # Fan rim at radius outer - delta (loops - 1) / loops, OUTSIDE from i = slices down to 0.
    r = 2.0 / 3.0
    np.testing.assert_allclose(pos[1], (0.0, r, 0.0), atol=1e-6)
    a = 2 * math.pi * (slices - 1) / slices
    np.testing.assert_allclose(pos[2], (r * math.sin(a), r * math.cos(a), 0.0), atol=1e-6)
    # Texture coordinates: (r / outer / 2) (sin, cos) + 1/2.
    np.testing.assert_allclose(tex[2], (r / 4 * math.sin(a) + 0.5, r / 4 * math.cos(a) + 0.5), atol=1e-6)
    # The outer quad strip starts on the outer radius (j = 0).
    np.testing.assert_allclose(prims[1][1][0], (0.0, 2.0, 0.0), atol=1e-7)
    assert winding(pos) > 0            # OUTSIDE faces +z, counter-clockwise


def test_disk_inside(prims):
    GLU.gluDisk(quadric(orientation=GLU.GLU_INSIDE), 0.0, 1.0, 6, 1)
    (mode, pos, nrm, tex), = prims
    np.testing.assert_allclose(nrm[0], (0.0, 0.0, -1.0))
    assert winding(pos) < 0


def test_annulus_has_no_fan(prims):
    GLU.gluDisk(quadric(), 0.5, 1.0, 6, 2)
    assert [p[0] for p in prims] == [Primitive.QUAD_STRIP] * 2


def test_partial_disk_negative_sweep(prims):
    # quad.c: a negative sweep becomes (start + sweep, -sweep); 90 degrees is +x.
    GLU.gluPartialDisk(quadric(GLU.GLU_SILHOUETTE), 0.5, 1.0, 4, 1, 90.0, -90.0)
    # Silhouette of a partial disk: the two radial edges, then the outer and inner arcs.
    assert len(prims) == 4
    edge0 = prims[0][1]
    np.testing.assert_allclose(edge0, [(0.0, 1.0, 0.0), (0.0, 0.5, 0.0)], atol=1e-7)
    outer = prims[2][1]
    np.testing.assert_allclose(outer[-1], (1.0, 0.0, 0.0), atol=1e-6)


@pytest.mark.parametrize("inner, sweep, n", [
    (0.5, 360.0, (2 + 1) + 6),      # loops + 1 circles, slices radials
    (0.5, 180.0, (2 + 1) + 7),      # slices + 1 radials for a partial disk
    (1.0, 360.0, 1),                # inner == outer: one circle
])
def test_disk_lines(prims, inner, sweep, n):
    GLU.gluPartialDisk(quadric(GLU.GLU_LINE), inner, 1.0, 6, 2, 0.0, sweep)
    assert len(prims) == n and all(p[0] == Primitive.LINE_STRIP for p in prims)


def test_disk_points(prims):
    GLU.gluPartialDisk(quadric(GLU.GLU_POINT), 0.0, 1.0, 4, 2, 0.0, 90.0)
    (mode, pos, nrm, tex), = prims
    assert mode == Primitive.POINTS and pos.shape == ((4 + 1) * 3, 3)


def test_quadric_inside_begin_end_is_invalid_operation(ctx, prims):
    GL.glBegin(GL.GL_POINTS)
    GLU.gluSphere(quadric(), 1.0, 4, 2)
    assert prims == []
    with pytest.raises(texgl.GLError):
        GL.glEnd()


def test_quadric_in_display_list_replays(ctx, prims):
    # spec 5.4: GLU's GL commands are compiled; the quadric state is that of compile time.
    q = quadric(tex=True)
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GLU.gluSphere(q, 1.0, 6, 3)
    GL.glEndList()
    assert prims == []
    GLU.gluQuadricTexture(q, False)
    GL.glCallList(lst)
    assert [p[0] for p in prims] == [Primitive.QUAD_STRIP] * 3
