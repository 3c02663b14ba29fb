"""Benchmark scenes, run identically on texgl and on Mesa by benchmarks/run.py.

A benchmark is ``setup(GL, GLU) -> state`` (textures, arrays: done once) and
``frame(GL, GLU, state)`` (draws one full frame).  They are not in the scene
registry: they are too big for the test suite.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from texgl.scenes._util import bricks, checker, make_texture, ortho, rgba_pattern, spot  # noqa: E402


@dataclass(frozen=True)
class Bench:
    name: str
    width: int
    height: int
    setup: Callable = field(repr=False)
    frame: Callable = field(repr=False)
    doc: str = ""


BENCHES: dict[str, Bench] = {}


def bench(width, height, setup):
    def register(frame):
        BENCHES[frame.__name__] = Bench(frame.__name__, width, height, setup, frame,
                                        (frame.__doc__ or "").strip().splitlines()[0])
        return frame
    return register


# -- 1. full-screen bilinear quad -------------------------------------------------

def _setup_bilinear(GL, GLU):
    ortho(GL, 1024, 1024)
    tex = np.kron(rgba_pattern(32, 32), np.ones((8, 8, 1), np.uint8))  # 256x256 RGBA
    tex[..., 3] = 255
    make_texture(GL, tex, filt=GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    return None


@bench(1024, 1024, _setup_bilinear)
def bilinear_quad_1024(GL, GLU, state):
    """1024x1024 full-screen quad, 256x256 RGBA texture, GL_LINEAR magnification, MODULATE."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor4f(1.0, 0.95, 0.9, 1.0)
    GL.glBegin(GL.GL_QUADS)
    GL.glTexCoord2f(0.0, 0.0); GL.glVertex2f(0.0, 0.0)
    GL.glTexCoord2f(1.3, 0.0); GL.glVertex2f(1024.0, 0.0)
    GL.glTexCoord2f(1.3, 1.3); GL.glVertex2f(1024.0, 1024.0)
    GL.glTexCoord2f(0.0, 1.3); GL.glVertex2f(0.0, 1024.0)
    GL.glEnd()


# -- 2. 20,000 small textured, depth-tested triangles ----------------------------------

def _setup_triangles(GL, GLU, n=20_000, seed=1234):
    ortho(GL, 512, 512, -1.0, 1.0)
    rng = np.random.default_rng(seed)
    centre = rng.uniform(4.0, 508.0, size=(n, 1, 2))
    offs = rng.uniform(-5.0, 5.0, size=(n, 3, 2))
    z = rng.uniform(-0.95, 0.95, size=(n, 1, 1)) + rng.uniform(-0.02, 0.02, size=(n, 3, 1))
    pos = np.concatenate([centre + offs, z], axis=2).reshape(-1, 3).astype(np.float32)
    tc = rng.uniform(0.0, 2.0, size=(n, 1, 2)) + offs / 16.0
    tc = tc.reshape(-1, 2).astype(np.float32)
    col = np.repeat(rng.integers(80, 256, size=(n, 1, 4)), 3, axis=1).reshape(-1, 4).astype(np.uint8)
    col[:, 3] = 255
    make_texture(GL, checker(64, 64, 4, (255, 255, 255, 255), (90, 90, 160, 255)), filt=GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    return {"pos": pos, "tc": tc, "col": col, "count": 3 * n}


@bench(512, 512, _setup_triangles)
def triangles_20k_512(GL, GLU, state):
    """512x512, 20,000 small random textured, coloured, depth-tested triangles (vertex arrays + glDrawArrays)."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, state["pos"])
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, state["tc"])
    GL.glColorPointer(4, GL.GL_UNSIGNED_BYTE, 0, state["col"])
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, state["count"])
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


# -- 3. the two-pass light map ------------------------------------------------------------

def _setup_lightmap(GL, GLU):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, 1.0, 0.5, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.6, 1.4, 3.2, -0.4, 0.9, -2.0, 0.0, 1.0, 0.0)
    base = make_texture(GL, bricks(128, 128), filt=GL.GL_LINEAR)
    light = make_texture(GL, spot(32, sigma=0.3, floor=0.15)[..., 0].copy(), filt=GL.GL_LINEAR,
                         wrap=GL.GL_CLAMP_TO_EDGE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glClearColor(0.05, 0.05, 0.08, 1.0)
    return {"base": base, "light": light}


def _room(GL):
    GL.glBegin(GL.GL_QUADS)
    for quad in (((-3, 0, -3), (3, 0, -3), (3, 3, -3), (-3, 3, -3)),      # back wall
                 ((-3, 0, 3), (-3, 0, -3), (-3, 3, -3), (-3, 3, 3)),      # left wall
                 ((-3, 0, 3), (3, 0, 3), (3, 0, -3), (-3, 0, -3))):       # floor
        for (s, t), v in zip(((0, 0), (3, 0), (3, 1.5), (0, 1.5)), quad):
            GL.glTexCoord2f(s, t)
            GL.glVertex3f(*v)
    GL.glEnd()


@bench(512, 512, _setup_lightmap)
def lightmap_512(GL, GLU, state):
    """512x512 perspective room, brick pass then a blended (ZERO, SRC_COLOR) light-map pass under LEQUAL."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glBindTexture(GL.GL_TEXTURE_2D, state["base"])
    GL.glDisable(GL.GL_BLEND)
    GL.glDepthMask(True)
    _room(GL)
    GL.glBindTexture(GL.GL_TEXTURE_2D, state["light"])
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_ZERO, GL.GL_SRC_COLOR)
    GL.glDepthMask(False)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glScalef(0.45, 0.8, 1.0)
    GL.glTranslatef(0.35, -0.1, 0.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    _room(GL)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)


def _teapot_camera(GL, GLU):
    """The view of the teapot benchmarks."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(30.0, 1.0, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.03, -0.05, -6.5)
    GL.glRotatef(21.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-37.0, 0.0, 1.0, 0.0)


def _draw_geometry(GL, g, texcoords):
    """Draw a texgl.glut Geometry (freeglut's own arrays and draw calls) with client arrays.

    Mesa's side of the teapot benchmarks: OSMesa has no freeglut window, so it
    draws freeglut's tessellation directly; texgl calls glutSolidTeapot.
    """
    caps = [GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY] + ([GL.GL_TEXTURE_COORD_ARRAY] if texcoords else [])
    for cap in caps:
        GL.glEnableClientState(cap)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, g.vertices)
    GL.glNormalPointer(GL.GL_FLOAT, 0, g.normals)
    if texcoords:
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, g.texcoords)
    for mode, idx in g.parts:
        GL.glDrawElements(int(mode), len(idx), GL.GL_UNSIGNED_INT, idx.astype(np.uint32))
    for cap in caps:
        GL.glDisableClientState(cap)


# -- environment mapping (issue 5) ------------------------------------------------------

def _setup_cube_sphere(GL, GLU):
    from texgl.scenes.cubemaps import cube_texture
    from texgl.scenes.texgen import sphere_mesh, texgen_mode

    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.05, 0.03, -5.0)
    GL.glRotatef(-50.0, 1.0, 0.15, 0.0)
    cube_texture(GL, 64, GL.GL_LINEAR, cell=8)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    texgen_mode(GL, [GL.GL_S, GL.GL_T, GL.GL_R], GL.GL_REFLECTION_MAP)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    return {"mesh": sphere_mesh(1.6, 64, 64)}


@bench(512, 512, _setup_cube_sphere)
def cubemap_sphere_512(GL, GLU, state):
    """512x512 reflective sphere (64x64 slices/stacks), REFLECTION_MAP texgen, bilinear 64x64 cube map."""
    from texgl.scenes.texgen import draw_mesh

    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    draw_mesh(GL, state["mesh"])


def _setup_sphere_map_teapot(GL, GLU):
    from texgl.glut.teapot import freeglut_teapot
    from texgl.scenes.texgen import sphere_map_image, texgen_mode

    _teapot_camera(GL, GLU)
    make_texture(GL, sphere_map_image(256), filt=GL.GL_LINEAR, wrap=GL.GL_CLAMP_TO_EDGE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    texgen_mode(GL, [GL.GL_S, GL.GL_T], GL.GL_SPHERE_MAP)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    # texgl draws glutSolidTeapot; Mesa (OSMesa has no freeglut window) draws freeglut's
    # own tessellation (texgl.glut.teapot.freeglut_teapot) from the same client arrays.
    return {"texgl": GL.__name__.startswith("texgl"), "geometry": freeglut_teapot(1.0, False)}


@bench(512, 512, _setup_sphere_map_teapot)
def sphere_map_teapot_512(GL, GLU, state):
    """512x512 sphere-mapped freeglut teapot (SPHERE_MAP texgen, bilinear 256x256 sphere map)."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    if state["texgl"]:
        import texgl.GLUT
        texgl.GLUT.glutSolidTeapot(1.0)
        return
    _draw_geometry(GL, state["geometry"], texcoords=False)


# -- minification (issue 3) ------------------------------------------------------------

def _setup_trilinear_floor(GL, GLU):
    from texgl.scenes.mipmaps import _box_levels, _floor_texture, _texture, _upload_levels

    GL.glViewport(0, 0, 1024, 1024)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, 1.0, 0.3, 80.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.13, 1.2, 2.0, 0.31, 0.4, -6.0, 0.0, 1.0, 0.0)
    big = np.kron(_floor_texture(), np.ones((4, 4, 1), np.uint8))      # 256x256 RGB
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    _upload_levels(GL, _box_levels(big))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glClearColor(0.45, 0.6, 0.85, 1.0)
    return None


@bench(1024, 1024, _setup_trilinear_floor)
def trilinear_floor_1024(GL, GLU, state):
    """1024x1024 receding floor filling the lower ~70%, 256x256 RGB mip chain, LINEAR_MIPMAP_LINEAR."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor4f(1.0, 1.0, 1.0, 1.0)
    GL.glBegin(GL.GL_QUADS)
    for s, t, x, z in ((0.0, 0.0, -6.0, 1.8), (16.0, 0.0, 6.0, 1.8), (16.0, 40.0, 6.0, -60.0),
                       (0.0, 40.0, -6.0, -60.0)):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


# -- lighting and standard objects (issue 4) ----------------------------------------------

def _lights(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.9, 0.85, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 40.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_NORMALIZE)


def _setup_lit_teapot(GL, GLU):
    from texgl.glut.teapot import freeglut_teapot

    _teapot_camera(GL, GLU)
    make_texture(GL, checker(64, 64, 8, c0=(230, 200, 120), c1=(60, 90, 160)), filt=GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    _lights(GL)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    # texgl draws glutSolidTeapot; Mesa (OSMesa has no freeglut window) draws
    # freeglut's own tessellation from client arrays, texture coordinates included.
    return {"texgl": GL.__name__.startswith("texgl"), "geometry": freeglut_teapot(1.0, False)}


@bench(512, 512, _setup_lit_teapot)
def lit_textured_teapot_512(GL, GLU, state):
    """512x512 lit (one light, specular), checker-textured (MODULATE, bilinear) freeglut teapot."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glFrontFace(GL.GL_CW)
    if state["texgl"]:
        import texgl.GLUT
        texgl.GLUT.glutSolidTeapot(1.0)
        GL.glFrontFace(GL.GL_CCW)
        return
    _draw_geometry(GL, state["geometry"], texcoords=True)
    GL.glFrontFace(GL.GL_CCW)


def _setup_glu_sphere(GL, GLU):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(35.0, 1.0, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.02, 0.01, -5.0)
    GL.glRotatef(-70.0, 1.0, 0.0, 0.0)
    tex = checker(256, 256, 16, c0=(230, 200, 120), c1=(60, 90, 160))
    tex_id = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex_id)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, 256, 256, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    _lights(GL)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    quad = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(quad, GL.GL_TRUE)
    GLU.gluQuadricNormals(quad, GLU.GLU_SMOOTH)
    return {"quad": quad}


@bench(512, 512, _setup_glu_sphere)
def glu_sphere_128_512(GL, GLU, state):
    """512x512 gluSphere, 128 slices x 128 stacks, lit, textured with a trilinear mip chain."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GLU.gluSphere(state["quad"], 1.5, 128, 128)


# -- issue 8: many small draws and the 1024-pixel versions --------------------------------

def _setup_many_quads(GL, GLU):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, 40.0, 0.0, 40.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    make_texture(GL, checker(16, 16, 4, (250, 240, 220, 255), (60, 80, 140, 255)), filt=GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    return None


@bench(512, 512, _setup_many_quads)
def many_quads_1600_512(GL, GLU, state):
    """512x512, 1,600 textured quads, each its own glBegin/glEnd inside a push, translate, rotate and pop."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    for i in range(40):
        for j in range(40):
            GL.glPushMatrix()
            GL.glTranslatef(i + 0.5, j + 0.5, 0.0)
            GL.glRotatef(7.0 * (i + j), 0.0, 0.0, 1.0)
            GL.glColor3f(0.5 + 0.0125 * i, 0.5 + 0.0125 * j, 0.8)
            GL.glBegin(GL.GL_QUADS)
            GL.glTexCoord2f(0.0, 0.0); GL.glVertex2f(-0.4, -0.4)
            GL.glTexCoord2f(1.0, 0.0); GL.glVertex2f(0.4, -0.4)
            GL.glTexCoord2f(1.0, 1.0); GL.glVertex2f(0.4, 0.4)
            GL.glTexCoord2f(0.0, 1.0); GL.glVertex2f(-0.4, 0.4)
            GL.glEnd()
            GL.glPopMatrix()


def _setup_spheres(GL, GLU):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -16.0)
    GL.glRotatef(-20.0, 1.0, 0.0, 0.0)
    tex = checker(64, 64, 8, c0=(230, 200, 120), c1=(60, 90, 160))
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, 64, 64, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    _lights(GL)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    quad = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(quad, GL.GL_TRUE)
    GLU.gluQuadricNormals(quad, GLU.GLU_SMOOTH)
    return {"quad": quad}


@bench(512, 512, _setup_spheres)
def spheres_36_512(GL, GLU, state):
    """512x512, 36 lit, textured (trilinear) gluSpheres of 24 slices x 16 stacks, one push/translate/pop each."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    for i in range(6):
        for j in range(6):
            GL.glPushMatrix()
            GL.glTranslatef(2.2 * (i - 2.5), 2.2 * (j - 2.5), 0.0)
            GL.glRotatef(30.0 * i + 15.0 * j, 0.3, 1.0, 0.0)
            GLU.gluSphere(state["quad"], 0.9, 24, 16)
            GL.glPopMatrix()


@bench(1024, 1024, _setup_lightmap)
def lightmap_1024(GL, GLU, state):
    """1024x1024 perspective room, brick pass then a blended (ZERO, SRC_COLOR) light-map pass under LEQUAL."""
    lightmap_512(GL, GLU, state)


@bench(1024, 1024, _setup_glu_sphere)
def glu_sphere_128_1024(GL, GLU, state):
    """1024x1024 gluSphere, 128 slices x 128 stacks, lit, textured with a trilinear mip chain."""
    glu_sphere_128_512(GL, GLU, state)
