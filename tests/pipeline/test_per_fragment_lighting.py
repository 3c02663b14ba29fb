"""Per-fragment lighting (GL_TEXGL_per_fragment_lighting, kernels/perpixel.py).

The lighting equation of spec 2.14.1 evaluated per fragment with the
interpolated, normalised normal.  On a finely tessellated surface it must
converge to per-vertex lighting (the per-vertex colours then vary little
across a triangle); on a coarse one it must be closer to the fine result
than per-vertex lighting is.  Normal maps (GL_NORMAL_MAP_TEXGL) perturb the
normal in the cotangent frame of (s, t).
"""

import numpy as np
import pytest

import texgl
from texgl import api, bump
from texgl.GL import *  # noqa: F403
from texgl.GLU import gluNewQuadric, gluPerspective, gluQuadricTexture, gluSphere

N = 96


def _lit_sphere(per_fragment, slices, stacks, setup=None, n=N, textured=False, fovy=40):
    ctx = texgl.Context(n, n)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(fovy, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -4)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 1))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
    if setup is not None:
        setup()
    if per_fragment:
        glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    q = gluNewQuadric()
    gluQuadricTexture(q, textured)
    gluSphere(q, 1, slices, stacks)
    return ctx.image().astype(int)


def _spot():
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25)
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (-1, -1, -4))
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4)


def _attenuation_local_viewer_separate_specular():
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)


def _two_lights_colour_material():
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT1, GL_POSITION, (-1, 0.5, 0.5, 0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.4, 1.0, 1))
    glEnable(GL_COLOR_MATERIAL)
    glColor3f(0.3, 0.9, 0.4)


CONFIGS = {"point light": None, "spot": _spot,
           "attenuation, local viewer, separate specular": _attenuation_local_viewer_separate_specular,
           "two lights, colour material": _two_lights_colour_material}


@pytest.mark.parametrize("name", list(CONFIGS))
def test_converges_to_per_vertex_lighting_on_a_fine_mesh(name):
    setup = CONFIGS[name]
    fine_vertex = _lit_sphere(False, 360, 180, setup)
    fine_fragment = _lit_sphere(True, 360, 180, setup)
    diff = np.abs(fine_fragment - fine_vertex)
    # (A spot cone's edge is a discontinuity that Gouraud shading smears over a
    # triangle, however small: a ring of pixels differs there.)
    assert diff.mean() < 0.15 and (diff > 2).mean() < 0.005, (diff.mean(), (diff > 2).mean())
    # On a coarse mesh per-fragment lighting stays close to the fine result,
    # per-vertex lighting does not (Gouraud loses the highlight's shape).
    coarse_fragment = _lit_sphere(True, 16, 8, setup)
    coarse_vertex = _lit_sphere(False, 16, 8, setup)
    err_fragment = np.abs(coarse_fragment - fine_vertex).mean()
    err_vertex = np.abs(coarse_vertex - fine_vertex).mean()
    assert err_fragment < 0.7 * err_vertex, (err_fragment, err_vertex)


def test_two_sided_lighting_lights_the_back_faces_with_the_back_material():
    def setup():
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
        glMaterialfv(GL_BACK, GL_DIFFUSE, (0.1, 0.9, 0.1, 1))
        glEnable(GL_CLIP_PLANE0)                      # cut the sphere open: see inside
        glClipPlane(GL_CLIP_PLANE0, (0, 0, -1, 0.2))
        glRotatef(30, 1, 0, 0)
    vertex = _lit_sphere(False, 360, 180, setup)
    fragment = _lit_sphere(True, 360, 180, setup)
    diff = np.abs(fragment - vertex)
    assert diff.mean() < 0.05 and (diff > 2).mean() < 0.002
    assert (fragment[..., 1] > fragment[..., 0] + 40).mean() > 0.05   # green insides


def test_flat_shading_lights_per_fragment_with_the_provoking_normal():
    # Flat shading keeps the provoking vertex's normal: the highlight is still
    # computed per pixel (position varies) but every facet keeps its normal.
    flat = _lit_sphere(True, 16, 8, lambda: glShadeModel(GL_FLAT))
    smooth = _lit_sphere(True, 16, 8)
    assert np.abs(flat - smooth).mean() > 1.0


def _quad(map_code=None, normal=(0.0, 0.0, 1.0), mirror=False, n=64):
    ctx = texgl.Context(n, n)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -3)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 0.3, 1, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    if map_code is not None:
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(map_code))
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NORMAL_MAP_TEXGL)
        glEnable(GL_TEXTURE_2D)
    glNormal3f(*normal)
    glBegin(GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        glTexCoord2f(1 - s if mirror else s, t)
        glVertex2f(x, y)
    glEnd()
    return ctx.image().astype(int)


def test_a_normal_map_turns_the_normal_in_the_frame_of_s_and_t():
    # A constant tangent-space normal on a quad whose s runs along +x and t
    # along +y is that normal in eye space (decoded as 2c/255 - 1, renormalised);
    # with s mirrored, its x component flips.
    code = (204, 128, 230)
    n = np.array(code) / 255 * 2 - 1
    bumped = _quad(code)
    assert np.array_equal(bumped, _quad(None, tuple(n)))
    assert np.array_equal(_quad(code, mirror=True), _quad(None, (-n[0], n[1], n[2])))
    assert np.abs(bumped - _quad()).mean() > 10


def test_a_flat_normal_map_on_a_fine_mesh_converges_to_per_vertex_lighting():
    # (128, 128, 255) is the flat normal (texgl.bump.normal_map of a flat height),
    # 2c/255 - 1 = (1/255, 1/255, 1): a tilt of 0.3 degrees.
    flat = bump.normal_map(np.zeros((8, 8)))
    assert tuple(flat[0, 0]) == (128, 128, 255)

    def setup():
        glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, flat)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NORMAL_MAP_TEXGL)
        glEnable(GL_TEXTURE_2D)

    vertex = _lit_sphere(False, 360, 180)
    mapped = _lit_sphere(True, 360, 180, setup, textured=True)
    diff = np.abs(mapped - vertex)
    assert diff.mean() < 0.25 and diff.max() <= 8, (diff.mean(), diff.max())


def test_the_normal_map_unit_passes_the_colour_on():
    # Without per-fragment lighting the unit still contributes no colour.
    ctx = texgl.Context(16, 16)
    glClear(GL_COLOR_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes((0, 0, 0)))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NORMAL_MAP_TEXGL)
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_NORMAL_MAP_TEXGL
    glEnable(GL_TEXTURE_2D)
    glColor4f(0.2, 0.4, 0.6, 1.0)
    glRectf(-1, -1, 1, 1)
    assert tuple(ctx.image()[8, 8]) == (51, 102, 153, 255)


def test_the_enable_is_state_like_any_capability():
    texgl.Context(8, 8)
    assert not glIsEnabled(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glPushAttrib(GL_LIGHTING_BIT)
    glDisable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glPopAttrib()
    assert glIsEnabled(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glPopAttrib()
    assert glIsEnabled(GL_PER_FRAGMENT_LIGHTING_TEXGL)


def test_pixel_rectangles_and_raster_colours_keep_per_vertex_lighting():
    # glRasterPos is lit per vertex (spec 2.13); its colour is what glBitmap draws.
    ctx = texgl.Context(16, 16)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glNormal3f(0, 0, 1)
    glRasterPos2f(0, 0)
    lit = glGetFloatv(GL_CURRENT_RASTER_COLOR)
    glBitmap(1, 1, 0, 0, 0, 0, bytes([0x80]))
    px = ctx.image()[7, 8]
    assert np.allclose(px[:3] / 255.0, lit[:3], atol=1 / 255 + 1e-6)
    assert lit[0] > 0.5


# --- the Pythonic API ------------------------------------------------------------------

def test_pythonic_per_pixel_lighting_matches_the_gl_calls():
    r = api.Renderer(N, N, projection="perspective")
    r.light(0, position=(1, 1, 2, 1), specular=(1, 1, 1, 1))
    r.material(diffuse=(0.8, 0.3, 0.2, 1), specular=(1, 1, 1, 1), shininess=40)
    r.enable("lighting", "per_pixel_lighting", "depth_test")
    r.clear((0, 0, 0, 1))
    verts, normals = _sphere_triangles(16, 8)
    r.draw("triangles", verts - (0, 0, 4), normals=normals)
    got = r.image().astype(int)

    ctx = texgl.Context(N, N)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45.0, 1.0, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 1))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40)
    glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
    glBegin(GL_TRIANGLES)
    for v, nrm in zip(verts - (0, 0, 4), normals):
        glNormal3f(*nrm)
        glVertex3f(*v)
    glEnd()
    assert np.array_equal(got, ctx.image().astype(int))
    assert (got[..., 0] > 0).mean() > 0.2


def _sphere_triangles(slices, stacks):
    """A unit sphere's triangles and their vertex normals (= positions)."""
    th = np.linspace(0, np.pi, stacks + 1)
    ph = np.linspace(0, 2 * np.pi, slices + 1)
    p = np.stack([np.sin(th)[:, None] * np.cos(ph), np.sin(th)[:, None] * np.sin(ph),
                  np.cos(th)[:, None] * np.ones_like(ph)], -1)
    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b, c, d = p[i, j], p[i + 1, j], p[i + 1, j + 1], p[i, j + 1]
            tris += [a, b, c, a, c, d]
    v = np.array(tris)
    return v, v.copy()


@pytest.mark.parametrize("call,error,text", [
    (lambda r: r.light(8), ValueError, "0..7"),
    (lambda r: r.light(0, position=(1, 2)), ValueError, "position"),
    (lambda r: r.material(shininess=200), ValueError, "0..128"),
    (lambda r: r.material(diffuse="red"), TypeError, "diffuse"),
    (lambda r: r.enable("per_pixel"), ValueError, "per_pixel_lighting"),
])
def test_pythonic_lighting_errors_name_the_choices(call, error, text):
    r = api.Renderer(8, 8)
    with pytest.raises(error, match=text):
        call(r)


def test_the_extensions_are_listed():
    texgl.Context(8, 8)
    names = glGetString(GL_EXTENSIONS).split()
    assert b"GL_TEXGL_per_fragment_lighting" in names or "GL_TEXGL_per_fragment_lighting" in names
    assert b"GL_TEXGL_procedural_texture" in names or "GL_TEXGL_procedural_texture" in names
