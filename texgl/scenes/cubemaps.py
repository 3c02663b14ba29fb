"""Cube map textures (spec 3.8.6) and environment maps made by rendering.

* REFLECTION_MAP and NORMAL_MAP texgen on spheres and tori, with a cube map
  whose six faces have distinct colours (a checker of each face colour), in
  CLAMP_TO_EDGE (llvmpipe forces it on cube maps).
* Explicit glTexCoord3f / glTexCoord4f directions: the cube unfolded.
* A mipmapped cube map, precedence (cube over 2D), an incomplete cube.
* Maps made by rendering: the dynamic cube map (the scene rendered six times
  with 90 degree frusta, each view copied into a face with
  glCopyTexSubImage2D, see docs/dynamic_cubemap.md), faces defined with
  glCopyTexImage2D, and a sphere map made from a cube map.

Reflection vectors are in eye coordinates; scenes with a moving camera load
the inverse of the view rotation into the texture matrix so the lookup is in
world coordinates.  Objects sit off-axis and rotated so that no pixel's
direction lands exactly on a cube-face tie (softpipe prefers X, llvmpipe Z).
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture
from .texgen import (
    _gl_matrix, _look_at, draw_mesh, solid_teapot, sphere_mesh, texgen_mode, texgen_off, torus_mesh,
)

#: Face colours in face order +X, -X, +Y, -Y, +Z, -Z.
FACE_COLORS = ((235, 60, 45), (40, 200, 215), (70, 205, 60),
               (205, 70, 205), (55, 85, 235), (240, 205, 35))


def face_image(color, n=16, cell=4, shade=0.55, level_tint=None):
    """(n, n, 3) checker of ``color`` and a darker shade (optionally tinted for a mip level)."""
    c0 = np.array(color, np.float64)
    if level_tint is not None:
        c0 = 0.5 * c0 + 0.5 * np.array(level_tint, np.float64)
    c1 = shade * c0
    img = checker(n, n, max(1, cell), tuple(c0.round().astype(int)), tuple(c1.round().astype(int)))
    return img.astype(np.uint8)


def cube_texture(GL, n=16, filt=None, cell=4, mipmaps=False, level_tints=None):
    """Create and bind a cube map with :data:`FACE_COLORS` checkers; CLAMP_TO_EDGE."""
    filt = GL.GL_NEAREST if filt is None else filt
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    min_filt = filt
    if mipmaps:
        min_filt = GL.GL_LINEAR_MIPMAP_LINEAR if filt == GL.GL_LINEAR else GL.GL_NEAREST_MIPMAP_NEAREST
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, min_filt)
    GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, filt)
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T, GL.GL_TEXTURE_WRAP_R):
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, GL.GL_CLAMP_TO_EDGE)
    nlev = int(np.log2(n)) + 1 if mipmaps else 1
    for f in range(6):
        for lev in range(nlev):
            size = n >> lev
            tint = None if level_tints is None else level_tints[lev % len(level_tints)]
            img = face_image(FACE_COLORS[f], size, cell >> lev, level_tint=tint)
            GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, lev, GL.GL_RGB, size, size, 0,
                            GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    return tex


def _start(GL, w, h, clear=(0.08, 0.08, 0.1, 1.0)):
    GL.glViewport(0, 0, w, h)
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)


def _projection(GL, GLU, persp=True, aspect=1.0, half=1.5):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if persp:
        GLU.gluPerspective(40.0, aspect, 1.0, 30.0)
    else:
        GL.glOrtho(-half * aspect, half * aspect, -half, half, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _env_lookup(GL, mode=None, env=None):
    """Texgen ``mode`` (REFLECTION_MAP by default) on s, t, r; cube texturing on."""
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE if env is None else env)
    texgen_mode(GL, [GL.GL_S, GL.GL_T, GL.GL_R], GL.GL_REFLECTION_MAP if mode is None else mode)


def _world_lookup(GL, view):
    """Texture matrix = inverse view rotation: eye-space vectors back to world space."""
    m = np.identity(4)
    m[:3, :3] = np.asarray(view)[:3, :3].T
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadMatrixf(_gl_matrix(m))
    GL.glMatrixMode(GL.GL_MODELVIEW)


def _pose(GL):
    GL.glTranslatef(0.05, 0.03, -5.0)
    GL.glRotatef(-50.0, 1.0, 0.15, 0.0)
    GL.glRotatef(27.0, 0.0, 0.0, 1.0)


# --- reflection and normal maps on objects -------------------------------------------------

@scene(64, 64, tags=("cubemap", "texgen", "reflection_map", "texture", "nearest", "perspective"))
def cubemap_reflect_sphere(GL, GLU):
    """REFLECTION_MAP on a sphere in perspective, six distinctly coloured checkered faces (NEAREST)."""
    _start(GL, 64, 64)
    _projection(GL, GLU)
    cube_texture(GL)
    _env_lookup(GL)
    _pose(GL)
    draw_mesh(GL, sphere_mesh(1.3, 32, 20))


@scene(64, 64, tags=("cubemap", "texgen", "reflection_map", "texture", "linear", "ortho"))
def cubemap_reflect_sphere_ortho_linear(GL, GLU):
    """REFLECTION_MAP on a sphere in orthographic projection, bilinear 8x8 faces (CLAMP_TO_EDGE)."""
    _start(GL, 64, 64)
    _projection(GL, GLU, persp=False)
    cube_texture(GL, 8, GL.GL_LINEAR, cell=2)
    _env_lookup(GL)
    _pose(GL)
    draw_mesh(GL, sphere_mesh(1.3, 32, 20))


@scene(64, 64, tags=("cubemap", "texgen", "reflection_map", "texture", "nearest", "perspective"))
def cubemap_reflect_torus(GL, GLU):
    """REFLECTION_MAP on a tilted torus in perspective."""
    _start(GL, 64, 64)
    _projection(GL, GLU)
    cube_texture(GL)
    _env_lookup(GL)
    _pose(GL)
    draw_mesh(GL, torus_mesh(1.0, 0.42, 40, 20))


@scene(64, 64, tags=("cubemap", "texgen", "normal_map", "texture", "nearest"))
def cubemap_normal_map_sphere(GL, GLU):
    """NORMAL_MAP on a rotated sphere: the eye normal picks the face (a view-fixed colouring)."""
    _start(GL, 64, 64)
    _projection(GL, GLU)
    cube_texture(GL)
    _env_lookup(GL, GL.GL_NORMAL_MAP)
    _pose(GL)
    draw_mesh(GL, sphere_mesh(1.3, 32, 20))


@scene(64, 64, tags=("cubemap", "texgen", "normal_map", "texture", "linear", "texture_matrix"))
def cubemap_normal_map_torus_matrix(GL, GLU):
    """NORMAL_MAP on a torus, the directions rotated by the texture matrix, bilinear, MODULATE."""
    _start(GL, 64, 64)
    _projection(GL, GLU)
    cube_texture(GL, 8, GL.GL_LINEAR, cell=2)
    _env_lookup(GL, GL.GL_NORMAL_MAP, GL.GL_MODULATE)
    GL.glColor3f(1.0, 0.9, 0.75)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glRotatef(33.0, 0.2, 1.0, 0.1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    _pose(GL)
    draw_mesh(GL, torus_mesh(1.0, 0.42, 40, 20))


# --- the reflective sphere in a checkered room ---------------------------------------------

_ROOM = 4.0


def _room(GL, wall_tex):
    """The inside of a cube of half-size 4 around the origin; each wall a checker in its face colour."""
    GL.glBindTexture(GL.GL_TEXTURE_2D, wall_tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    a = _ROOM
    # (face index, four corners) in face order +X, -X, +Y, -Y, +Z, -Z.
    walls = ((0, ((a, -a, a), (a, -a, -a), (a, a, -a), (a, a, a))),
             (1, ((-a, -a, -a), (-a, -a, a), (-a, a, a), (-a, a, -a))),
             (2, ((-a, a, -a), (-a, a, a), (a, a, a), (a, a, -a))),
             (3, ((-a, -a, a), (-a, -a, -a), (a, -a, -a), (a, -a, a))),
             (4, ((-a, -a, a), (a, -a, a), (a, a, a), (-a, a, a))),
             (5, ((a, -a, -a), (-a, -a, -a), (-a, a, -a), (a, a, -a))))
    GL.glBegin(GL.GL_QUADS)
    for f, corners in walls:
        GL.glColor3ub(*FACE_COLORS[f])
        for (s, t), v in zip(((0, 0), (2, 0), (2, 2), (0, 2)), corners):
            GL.glTexCoord2f(s, t)
            GL.glVertex3f(*v)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)


@scene(96, 80, tags=("cubemap", "texgen", "reflection_map", "texture", "perspective", "depth",
                     "texture_matrix"))
def cubemap_reflect_sphere_room(GL, GLU):
    """A reflective sphere in a room with checkered walls: REFLECTION_MAP, world-space via the texture matrix."""
    _start(GL, 96, 80)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, 96.0 / 80.0, 0.5, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    view = _look_at((1.7, 1.1, 3.1), (-0.1, -0.2, 0.0), (0.0, 1.0, 0.0))
    GL.glLoadMatrixf(_gl_matrix(view))
    wall = make_texture(GL, checker(8, 8, 2, (255, 255, 255, 255), (120, 120, 120, 255)))
    _room(GL, wall)
    cube_texture(GL, 16, GL.GL_LINEAR, cell=4)
    _env_lookup(GL)
    _world_lookup(GL, view)
    GL.glPushMatrix()
    GL.glTranslatef(0.02, -0.1, 0.03)
    GL.glRotatef(21.0, 0.3, 1.0, 0.2)
    draw_mesh(GL, sphere_mesh(1.2, 36, 24))
    GL.glPopMatrix()


@scene(96, 80, tags=("cubemap", "texgen", "reflection_map", "texture", "perspective", "depth",
                     "texture_matrix", "glut", "teapot"))
def cubemap_reflect_teapot_room(GL, GLU):
    """A reflective (freeglut) teapot in the checkered room: REFLECTION_MAP, world-space lookups."""
    _start(GL, 96, 80)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(55.0, 96.0 / 80.0, 0.5, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    view = _look_at((1.9, 1.3, 3.3), (-0.1, -0.2, 0.0), (0.0, 1.0, 0.0))
    GL.glLoadMatrixf(_gl_matrix(view))
    wall = make_texture(GL, checker(8, 8, 2, (255, 255, 255, 255), (120, 120, 120, 255)))
    _room(GL, wall)
    cube_texture(GL, 16, GL.GL_LINEAR, cell=4)
    _env_lookup(GL)
    _world_lookup(GL, view)
    GL.glPushMatrix()
    GL.glTranslatef(0.02, -0.15, 0.03)
    GL.glRotatef(-27.0, 0.1, 1.0, 0.05)
    solid_teapot(GL, 1.1)
    GL.glPopMatrix()


# --- explicit directions ------------------------------------------------------------------

# Directions for a cell (u, v) in [-1, 1]^2 of the unfolded cube seen from inside
# (front -Z, right +X, back +Z, left -X, top +Y, bottom -Y): edges meet continuously.
_UNFOLD = {
    5: (1, 1, lambda u, v: (u, v, -1.0)),      # (column, row) in a 4 x 3 net, bottom row 0
    0: (2, 1, lambda u, v: (1.0, v, u)),
    4: (3, 1, lambda u, v: (-u, v, 1.0)),
    1: (0, 1, lambda u, v: (-1.0, v, -u)),
    2: (1, 2, lambda u, v: (u, 1.0, v)),
    3: (1, 0, lambda u, v: (u, -1.0, -v)),
}


def _unfolded_cube(GL, x0, y0, cell, q=None, grid=4, inset=0.985):
    """Draw the cube net with glTexCoord3f (or glTexCoord4f scaled by ``q(u, v)``) directions."""
    k = np.linspace(-inset, inset, grid + 1)
    GL.glBegin(GL.GL_QUADS)
    for f, (col, row, direction) in _UNFOLD.items():
        for i in range(grid):
            for j in range(grid):
                for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    u, v = k[i + du], k[j + dv]
                    d = direction(u, v)
                    if q is None:
                        GL.glTexCoord3f(*d)
                    else:
                        w = q(u, v)
                        GL.glTexCoord4f(d[0] * w, d[1] * w, d[2] * w, w)
                    GL.glVertex2f(x0 + cell * (col + (u + 1) / 2), y0 + cell * (row + (v + 1) / 2))
    GL.glEnd()


def _window_ortho(GL, w, h):
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


@scene(96, 72, tags=("cubemap", "texture", "texcoord3", "nearest"))
def cubemap_texcoord3f_unfolded(GL, GLU):
    """The cube unfolded into a net, each face drawn with explicit glTexCoord3f directions."""
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _window_ortho(GL, 96, 72)
    cube_texture(GL, 16, GL.GL_NEAREST, cell=4)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _unfolded_cube(GL, 0.3, 0.4, 23.7)


@scene(96, 72, tags=("cubemap", "texture", "projective", "linear"))
def cubemap_texcoord4f_q(GL, GLU):
    """The cube net with glTexCoord4f(q d, q): per-vertex q varies, the lookup divides by it (bilinear)."""
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _window_ortho(GL, 96, 72)
    cube_texture(GL, 8, GL.GL_LINEAR, cell=2)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _unfolded_cube(GL, 0.3, 0.4, 23.7, q=lambda u, v: 0.6 + 0.35 * (u + 1.0) + 0.2 * v)


@scene(64, 64, tags=("cubemap", "texgen", "reflection_map", "mipmap", "texture", "linear"))
def cubemap_mipmapped(GL, GLU):
    """A mipmapped cube map (LINEAR_MIPMAP_LINEAR, each level tinted) on a small far sphere and a tilted torus."""
    _start(GL, 64, 64)
    _projection(GL, GLU)
    tints = ((255, 255, 255), (255, 60, 60), (60, 255, 60), (60, 60, 255), (255, 255, 60), (60, 255, 255))
    cube_texture(GL, 32, GL.GL_LINEAR, cell=8, mipmaps=True, level_tints=tints)
    _env_lookup(GL)
    GL.glPushMatrix()
    GL.glTranslatef(-0.72, 0.61, -7.5)
    GL.glRotatef(-40.0, 1.0, 0.2, 0.0)
    draw_mesh(GL, sphere_mesh(0.55, 24, 16))
    GL.glPopMatrix()
    GL.glTranslatef(0.45, -0.35, -5.0)
    GL.glRotatef(-62.0, 1.0, 0.15, 0.0)
    draw_mesh(GL, torus_mesh(0.8, 0.3, 40, 20))


@scene(64, 64, tags=("cubemap", "texgen", "texture", "precedence"))
def cubemap_precedence_over_2d(GL, GLU):
    """TEXTURE_2D and TEXTURE_CUBE_MAP both enabled: the cube map wins (left); 2D alone (right)."""
    _start(GL, 64, 64)
    _projection(GL, GLU, persp=False)
    make_texture(GL, checker(4, 4, 1, (255, 255, 255, 255), (0, 0, 0, 255)))
    GL.glEnable(GL.GL_TEXTURE_2D)
    cube_texture(GL)
    _env_lookup(GL)
    GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_REFLECTION_MAP)
    GL.glTranslatef(0.0, 0.0, -5.0)
    for x, cube in ((-0.73, True), (0.77, False)):
        if not cube:
            GL.glDisable(GL.GL_TEXTURE_CUBE_MAP)
            GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
            GL.glTexGeni(GL.GL_T, GL.GL_TEXTURE_GEN_MODE, GL.GL_SPHERE_MAP)
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.03, 0.0)
        GL.glRotatef(-50.0, 1.0, 0.15, 0.0)
        draw_mesh(GL, sphere_mesh(0.68, 24, 16))
        GL.glPopMatrix()


@scene(64, 64, tags=("cubemap", "texgen", "texture", "incomplete"))
def cubemap_incomplete_faces(GL, GLU):
    """A cube map whose -Z face has another size (left) or format (right): incomplete, texturing is off."""
    _start(GL, 64, 64)
    _projection(GL, GLU, persp=False)
    GL.glTranslatef(0.0, 0.0, -5.0)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    for x, how in ((-0.74, "size"), (0.76, "format")):
        cube_texture(GL)
        if how == "size":
            img = face_image(FACE_COLORS[5], 8, 2)
            GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL.GL_RGB, 8, 8, 0,
                            GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
        else:
            img = face_image(FACE_COLORS[5], 16, 4)[..., 0].copy()
            GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL.GL_LUMINANCE, 16, 16, 0,
                            GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE, img)
        _env_lookup(GL, env=GL.GL_MODULATE)
        GL.glColor3f(0.9, 0.6 if how == "size" else 0.3, 0.2)
        GL.glPushMatrix()
        GL.glTranslatef(x, 0.03, 0.0)
        draw_mesh(GL, sphere_mesh(0.68, 24, 16))
        GL.glPopMatrix()


# --- maps made by rendering ---------------------------------------------------------------

#: (look direction, up) of each face's camera, in face order (spec 3.8.6 table 3.19):
#: window x then runs along sc and window y along tc.
FACE_CAMERAS = (((1, 0, 0), (0, -1, 0)), ((-1, 0, 0), (0, -1, 0)),
                ((0, 1, 0), (0, 0, 1)), ((0, -1, 0), (0, 0, -1)),
                ((0, 0, 1), (0, -1, 0)), ((0, 0, -1), (0, -1, 0)))


def _box(GL, center, half, color):
    """An axis-aligned box, flat colour, all six faces."""
    cx, cy, cz = center
    hx, hy, hz = half
    GL.glColor3f(*color)
    GL.glBegin(GL.GL_QUADS)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            quad = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign
                p[(axis + 1) % 3] = a
                p[(axis + 2) % 3] = b
                quad.append((cx + p[0] * hx, cy + p[1] * hy, cz + p[2] * hz))
            for v in quad:
                GL.glVertex3f(*v)
    GL.glEnd()


def _dynamic_world(GL, floor_tex):
    """The environment: a checkered floor, a sky-ish back wall, and four coloured boxes."""
    GL.glBindTexture(GL.GL_TEXTURE_2D, floor_tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glColor3f(0.9, 0.9, 0.85)
    GL.glBegin(GL.GL_QUADS)
    for (s, t), (x, z) in zip(((0, 0), (4, 0), (4, 4), (0, 4)),
                              ((-6.1, 6.2), (6.3, 6.1), (6.2, -6.3), (-6.2, -6.1))):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, -1.6, z)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)                     # gradient "sky" walls all round, and a ceiling
    corners = ((-6.0, -6.0), (6.0, -6.0), (6.0, 6.0), (-6.0, 6.0))
    for k in range(4):
        (x0, z0), (x1, z1) = corners[k], corners[(k + 1) % 4]
        GL.glColor3f(0.55 + 0.1 * k, 0.7, 1.0 - 0.1 * k)
        GL.glVertex3f(x0, -1.6, z0)
        GL.glVertex3f(x1, -1.6, z1)
        GL.glColor3f(0.1, 0.15 + 0.05 * k, 0.55)
        GL.glVertex3f(x1, 6.0, z1)
        GL.glVertex3f(x0, 6.0, z0)
    GL.glColor3f(0.1, 0.15, 0.55)
    for x, z in corners:
        GL.glVertex3f(x, 6.0, z)
    GL.glEnd()
    _box(GL, (2.6, -0.6, 0.3), (0.5, 1.0, 0.6), (0.95, 0.3, 0.2))
    _box(GL, (-2.4, -0.9, -0.6), (0.6, 0.7, 0.5), (0.2, 0.85, 0.3))
    _box(GL, (0.4, -0.5, -2.7), (0.7, 1.1, 0.4), (0.95, 0.85, 0.2))
    _box(GL, (-0.3, -1.0, 2.5), (0.5, 0.6, 0.5), (0.8, 0.3, 0.9))


def render_dynamic_cube_map(GL, GLU, draw_world, size=32, near=0.1, far=40.0):
    """Render ``draw_world()`` six times from the origin with 90 degree frusta into a new cube map.

    Each view is drawn into the window's lower-left ``size`` x ``size`` pixels
    and copied into its face with glCopyTexSubImage2D.  Returns the texture
    name (bound to GL_TEXTURE_CUBE_MAP, bilinear, CLAMP_TO_EDGE).
    """
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, tex)
    for p, v in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR),
                 (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE), (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE),
                 (GL.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE)):
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, v)
    for f in range(6):
        GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL.GL_RGB, size, size, 0,
                        GL.GL_RGB, GL.GL_UNSIGNED_BYTE, None)
    GL.glViewport(0, 0, size, size)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(90.0, 1.0, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    for f, (look, up) in enumerate(FACE_CAMERAS):
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glLoadIdentity()
        GLU.gluLookAt(0.0, 0.0, 0.0, look[0], look[1], look[2], up[0], up[1], up[2])
        draw_world()
        GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, tex)
        GL.glCopyTexSubImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, 0, 0, 0, 0, size, size)
    return tex


@scene(96, 96, tags=("cubemap", "texgen", "reflection_map", "copytex", "dynamic", "perspective",
                     "depth", "texture_matrix", "linear"))
def cubemap_dynamic(GL, GLU):
    """The dynamic cube map: six 90-degree views copied into faces, then reflected by a sphere."""
    GL.glClearColor(0.05, 0.05, 0.08, 1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    floor = make_texture(GL, checker(8, 8, 1, (255, 255, 255, 255), (60, 60, 70, 255)))
    render_dynamic_cube_map(GL, GLU, lambda: _dynamic_world(GL, floor), size=32)
    # The main view.
    GL.glViewport(0, 0, 96, 96)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(55.0, 1.0, 0.5, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    view = _look_at((2.1, 1.5, 4.3), (0.03, -0.2, 0.0), (0.0, 1.0, 0.0))
    GL.glLoadMatrixf(_gl_matrix(view))
    _dynamic_world(GL, floor)
    _env_lookup(GL)
    _world_lookup(GL, view)
    draw_mesh(GL, sphere_mesh(1.1, 36, 24))


@scene(96, 72, tags=("cubemap", "copytex", "texcoord3", "nearest"))
def cubemap_copyteximage_faces(GL, GLU):
    """Each face defined by glCopyTexImage2D from a drawn pattern, shown as the unfolded net."""
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    _window_ortho(GL, 96, 72)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, tex)
    for p, v in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST),
                 (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE), (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE),
                 (GL.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE)):
        GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, v)
    for f in range(6):
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        c = np.array(FACE_COLORS[f]) / 255.0
        GL.glBegin(GL.GL_TRIANGLES)             # a corner triangle marks the face's (0, 0)
        GL.glColor3f(*c)
        for v in ((0.0, 0.0), (16.0, 0.0), (16.0, 16.0), (0.0, 0.0), (16.0, 16.0), (0.0, 16.0)):
            GL.glVertex2f(*v)
        GL.glColor3f(*(1.0 - c))
        for v in ((0.0, 0.0), (7.3, 0.0), (0.0, 4.6)):
            GL.glVertex2f(*v)
        GL.glEnd()
        GL.glCopyTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL.GL_RGB, 0, 0, 16, 16, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _unfolded_cube(GL, 0.3, 0.4, 23.7)


def _sphere_map_disc(GL, rings=12, sectors=32):
    """Draw the unit disc with, at each point (x, y), the direction a sphere map stores there.

    Normal n = (x, y, sqrt(1 - x^2 - y^2)); reflecting the view ray (0, 0, -1)
    gives r = (2 nz x, 2 nz y, 2 nz^2 - 1) (spec 2.11.4: SPHERE_MAP inverted).
    """
    rho = np.linspace(0.0, 1.0, rings + 1)
    th = 2.0 * np.pi * (np.arange(sectors + 1) + 0.37) / sectors
    GL.glBegin(GL.GL_QUADS)
    for i in range(rings):
        for j in range(sectors):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                r = rho[i + di]
                x, y = r * np.cos(th[j + dj]), r * np.sin(th[j + dj])
                nz = np.sqrt(max(0.0, 1.0 - x * x - y * y))
                GL.glTexCoord3f(2 * nz * x, 2 * nz * y, 2 * nz * nz - 1.0)
                GL.glVertex2f(x, y)
    GL.glEnd()


def sphere_map_from_cube(GL, cube_tex, size=64):
    """Make a 2D sphere-map texture from a cube map by rendering directions and copying.

    Draws the disc in the lower-left ``size`` x ``size`` pixels, copies them
    with glCopyTexImage2D; returns the 2D texture name (bilinear, CLAMP_TO_EDGE).
    """
    GL.glViewport(0, 0, size, size)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, cube_tex)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _sphere_map_disc(GL)
    GL.glDisable(GL.GL_TEXTURE_CUBE_MAP)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    for p, v in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR),
                 (GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE), (GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, p, v)
    GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 0, 0, size, size, 0)
    return tex


@scene(128, 64, tags=("cubemap", "sphere_map", "texgen", "copytex", "linear"))
def cubemap_to_sphere_map(GL, GLU):
    """A sphere map made from a cube map: cube-mapped sphere (left) beside the sphere-mapped one (right)."""
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    cube = cube_texture(GL, 16, GL.GL_LINEAR, cell=4)
    smap = sphere_map_from_cube(GL, cube, 64)
    GL.glViewport(0, 0, 128, 64)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    _projection(GL, GLU, persp=False, aspect=2.0, half=1.05)
    GL.glTranslatef(0.0, 0.0, -5.0)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    mesh = sphere_mesh(0.93, 40, 28)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, cube)
    _env_lookup(GL)
    GL.glPushMatrix()
    GL.glTranslatef(-1.03, 0.01, 0.0)
    GL.glRotatef(-61.0, 1.0, 0.1, 0.0)
    draw_mesh(GL, mesh)
    GL.glPopMatrix()
    GL.glDisable(GL.GL_TEXTURE_CUBE_MAP)
    texgen_off(GL)
    GL.glBindTexture(GL.GL_TEXTURE_2D, smap)
    GL.glEnable(GL.GL_TEXTURE_2D)
    texgen_mode(GL, [GL.GL_S, GL.GL_T], GL.GL_SPHERE_MAP)
    GL.glTranslatef(1.04, 0.01, 0.0)
    GL.glRotatef(-61.0, 1.0, 0.1, 0.0)
    draw_mesh(GL, mesh)


@scene(160, 72, tags=("cubemap", "sphere_map", "copytex", "texcoord3", "gallery"))
def cubemap_unfolded_and_sphere_map(GL, GLU):
    """The cube map unfolded (left) beside the sphere map made from it (right), for the gallery."""
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    cube = cube_texture(GL, 16, GL.GL_NEAREST, cell=4)
    smap = sphere_map_from_cube(GL, cube, 64)
    GL.glViewport(0, 0, 160, 72)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _window_ortho(GL, 160, 72)
    GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, cube)
    GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _unfolded_cube(GL, 0.3, 0.4, 23.7)
    GL.glDisable(GL.GL_TEXTURE_CUBE_MAP)
    GL.glBindTexture(GL.GL_TEXTURE_2D, smap)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(98.0 + 60.0 * s, 6.0 + 60.0 * t)
    GL.glEnd()
