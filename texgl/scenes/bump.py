"""Procedural solid textures and DOT3 bump mapping (texgl.procedural, texgl.bump).

The data (3D texture images, normal maps, tangent-space light colours) come
from :mod:`texgl.procedural` and :mod:`texgl.bump`; the drawing is plain GL,
so Mesa and texgl receive exactly the same texels and vertex colours.

* Procedural scenes bake a solid function into a 3D texture with
  ``solid_texture`` and map it with 3D texture coordinates equal to the
  object coordinates: a wood block shows rings on the face across the ring
  axis and grain on the faces along it; blocks and marble run on across
  the edges of the object, as solid textures do.
* Bump scenes use the DOT3 recipe: texture unit 0 holds the normal map
  with GL_COMBINE / GL_DOT3_RGB of (TEXTURE, PRIMARY_COLOR), the primary
  colour carrying the per-vertex tangent-space light vector encoded
  (L + 1)/2 (``light_to_tangent_space``); unit 1 MODULATEs the base
  texture.  Lighting is off: the diffuse term is computed per pixel by the
  combiner, from the interpolated (unnormalised) light colour.

Texture filters are LINEAR and coordinates stay away from texel edges, so
nothing hangs on a NEAREST tie.
"""

from __future__ import annotations

import math

import numpy as np

from .. import bump, procedural
from ._registry import scene
from ._util import bricks

# --- shared GL helpers ------------------------------------------------------------------


def _tex3d(GL, img, filt=None, wrap=None):
    """Create, bind and fill a 3D texture from (d, h, w, c) uint8 texels."""
    d, h, w, c = img.shape
    fmt = {1: GL.GL_LUMINANCE, 3: GL.GL_RGB, 4: GL.GL_RGBA}[c]
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_3D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    filt = GL.GL_LINEAR if filt is None else filt
    wrap = GL.GL_CLAMP_TO_EDGE if wrap is None else wrap
    GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, filt)
    for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T, GL.GL_TEXTURE_WRAP_R):
        GL.glTexParameteri(GL.GL_TEXTURE_3D, p, wrap)
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, fmt, w, h, d, 0, fmt, GL.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(img))
    return tex


def _tex2d(GL, img, wrap_s=None, wrap_t=None, filt=None):
    h, w, c = img.shape
    fmt = {1: GL.GL_LUMINANCE, 3: GL.GL_RGB, 4: GL.GL_RGBA}[c]
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    filt = GL.GL_LINEAR if filt is None else filt
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT if wrap_s is None else wrap_s)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT if wrap_t is None else wrap_t)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, GL.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(img))
    return tex


def _rotation(angle_deg, axis):
    """3x3 matrix of glRotatef(angle, *axis) (spec 2.11.2)."""
    x, y, z = np.asarray(axis, np.float64) / np.linalg.norm(axis)
    a = math.radians(angle_deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([
        [x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
        [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
        [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]])


def _ortho_cell(GL, x, y, w, h, half=1.0):
    GL.glViewport(x, y, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    a = w / h
    GL.glOrtho(-half * a, half * a, -half, half, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _clear(GL, rgb=(0.13, 0.14, 0.17)):
    GL.glClearColor(rgb[0], rgb[1], rgb[2], 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


# Cube faces: (normal axis, sign) -> four corners counter-clockwise seen from outside.
_CUBE_FACES = (
    ((1, 0, 0), ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1))),
)


def _solid_cube(GL):
    """A cube [-1, 1]^3 with 3D texture coordinates (p + 1)/2, as GL_QUADS."""
    GL.glBegin(GL.GL_QUADS)
    for _n, corners in _CUBE_FACES:
        for c in corners:
            s, t, r = (np.asarray(c, np.float64) + 1.0) * 0.5
            GL.glTexCoord3f(s, t, r)
            GL.glVertex3f(*c)
    GL.glEnd()


# --- procedural solid textures ----------------------------------------------------------

_WOOD_SIZE = 64


def _wood_cube(GL, x0, noise):
    img = procedural.solid_texture("wood", _WOOD_SIZE, colormap="wood", frequency=7.0,
                                   noise=noise, seed=3, scale=2.0, octaves=3)
    _tex3d(GL, img)
    GL.glEnable(GL.GL_TEXTURE_3D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _ortho_cell(GL, x0, 0, 64, 64, half=1.75)
    # Against the vertical edge between the +z face (rings) and the +x face (grain),
    # a little from above so the top shows too.  softpipe differs from llvmpipe
    # and texgl on ~5 pixels per cube along the diagonal of the foreshortened
    # top quad: one outlier per row there samples the 3D texture far off the
    # interpolated (s, r) (a probe with a coordinate-valued 3D texture shows
    # it); llvmpipe and texgl agree.
    GL.glRotatef(20.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-40.0, 0.0, 1.0, 0.0)
    _solid_cube(GL)
    GL.glDisable(GL.GL_TEXTURE_3D)


@scene(128, 64, tags=("texture", "texture_3d", "procedural", "wood"))
def procedural_wood_cube(GL, GLU):
    """Solid wood (int(7 r) % 2) as a 3D texture on a cube: rings on +z, grain on +x; right with turbulence."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    _wood_cube(GL, 0, 0.0)
    _wood_cube(GL, 64, 0.12)


def _texgen_object_3d(GL, scale=0.5, offset=0.5):
    """OBJECT_LINEAR s, t, r = scale * (x, y, z) + offset: object space -> [0, 1]^3."""
    for coord, cap, plane in ((GL.GL_S, GL.GL_TEXTURE_GEN_S, (scale, 0.0, 0.0, offset)),
                              (GL.GL_T, GL.GL_TEXTURE_GEN_T, (0.0, scale, 0.0, offset)),
                              (GL.GL_R, GL.GL_TEXTURE_GEN_R, (0.0, 0.0, scale, offset))):
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR)
        GL.glTexGenfv(coord, GL.GL_OBJECT_PLANE, plane)
        GL.glEnable(cap)


def _lit(GL):
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-0.5, 0.7, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.85, 0.85, 0.85, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (1.0, 1.0, 1.0, 1.0))
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHTING)


@scene(128, 64, tags=("texture", "texture_3d", "procedural", "block", "texgen", "quadric"))
def procedural_block_sphere(GL, GLU):
    """Block texture (int(5x)+int(5y)+int(5z)) % 2 carved out of a lit gluSphere by 3D texgen; right with noise."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    _lit(GL)
    q = GLU.gluNewQuadric()
    for k, noise in enumerate((0.0, 0.1)):
        img = procedural.solid_texture("block", 32, colormap="block", frequency=5.0,
                                       noise=noise, seed=5)
        _tex3d(GL, img)
        GL.glEnable(GL.GL_TEXTURE_3D)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
        _ortho_cell(GL, 64 * k, 0, 64, 64, half=1.1)
        GL.glRotatef(-65.0, 1.0, 0.0, 0.0)
        GL.glRotatef(25.0, 0.0, 0.0, 1.0)
        # Object space [-1, 1]^3 -> texture [0.02, 0.98]^3 (inside the clamped edge texels).
        _texgen_object_3d(GL, 0.48, 0.5)
        GLU.gluSphere(q, 1.0, 28, 18)
    GLU.gluDeleteQuadric(q)


@scene(64, 64, tags=("texture", "texture_3d", "procedural", "marble"))
def procedural_marble_cube(GL, GLU):
    """Perlin's marble (sin of x plus turbulence) as a 3D texture: the veins run on across the cube's edges."""
    _clear(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    img = procedural.solid_texture("marble", 64, colormap="marble", seed=11)
    _tex3d(GL, img)
    GL.glEnable(GL.GL_TEXTURE_3D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _ortho_cell(GL, 0, 0, 64, 64, half=1.8)
    GL.glRotatef(30.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-35.0, 0.0, 1.0, 0.0)
    _solid_cube(GL)


@scene(128, 64, tags=("texture", "mipmap", "procedural", "checker"))
def procedural_mipmapped_floor(GL, GLU):
    """A receding floor: left a checker baked with solid_mipmaps (each level band limited), right point-sampled levels."""
    _clear(GL, (0.5, 0.6, 0.75))
    size = 64
    for k in range(2):
        if k == 0:
            levels = procedural.solid_mipmaps("checker", (size, size), colormap="block", frequency=8.0)
        else:
            levels = []
            n = size
            while n >= 1:
                levels.append(procedural.solid_texture("checker", (n, n), colormap="block", frequency=8.0))
                n //= 2
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        for lev, img in enumerate(levels):
            h, w = img.shape[:2]
            GL.glTexImage2D(GL.GL_TEXTURE_2D, lev, GL.GL_RGB, w, h, 0, GL.GL_RGB,
                            GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
        GL.glViewport(64 * k, 0, 64, 64)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 60.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glBegin(GL.GL_QUADS)
        # Floor y = -1 from z = -1.2 to z = -50, 12 texture repeats deep.
        for s, t, x, z in ((0.0, 0.0, -3.0, -1.2), (3.0, 0.0, 3.0, -1.2),
                           (3.0, 12.0, 3.0, -50.0), (0.0, 12.0, -3.0, -50.0)):
            GL.glTexCoord2f(s + 0.13, t + 0.07)
            GL.glVertex3f(x, -1.0, z)
        GL.glEnd()
        GL.glDeleteTextures([tex])


# --- DOT3 bump mapping -------------------------------------------------------------------------


def _dot3_units(GL, normal_tex, base_tex):
    """Unit 0: DOT3_RGB(normal map, primary colour); unit 1: MODULATE by the base texture."""
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, normal_tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, GL.GL_DOT3_RGB)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_RGB, GL.GL_TEXTURE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND0_RGB, GL.GL_SRC_COLOR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE1_RGB, GL.GL_PRIMARY_COLOR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND1_RGB, GL.GL_SRC_COLOR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_ALPHA, GL.GL_REPLACE)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_ALPHA, GL.GL_PRIMARY_COLOR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_OPERAND0_ALPHA, GL.GL_SRC_ALPHA)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, base_tex)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glActiveTexture(GL.GL_TEXTURE0)


def _draw_dot3_mesh(GL, positions, texcoords, colours, indices):
    """glDrawElements with positions, per-vertex light colours and one texcoord array per unit."""
    pos = np.ascontiguousarray(positions, np.float32)
    tc = np.ascontiguousarray(texcoords, np.float32)
    col = np.ascontiguousarray(colours, np.float32)
    idx = np.ascontiguousarray(indices, np.uint32).reshape(-1)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, col)
    for unit in (GL.GL_TEXTURE0, GL.GL_TEXTURE1):
        GL.glClientActiveTexture(unit)
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    for unit in (GL.GL_TEXTURE1, GL.GL_TEXTURE0):
        GL.glClientActiveTexture(unit)
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)


def _wall_mesh(n=8):
    """An n x n grid over [-1, 1]^2 (z = 0) with texture coordinates (x + 1)/2, (y + 1)/2."""
    c = np.linspace(-1.0, 1.0, n + 1)
    x, y = np.meshgrid(c, c)
    pos = np.stack([x, y, np.zeros_like(x)], axis=-1).reshape(-1, 3)
    tex = 0.5 * (pos[:, :2] + 1.0)
    nrm = np.tile([0.0, 0.0, 1.0], (pos.shape[0], 1))
    idx = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    a, b, c2, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    tri = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3),
                          np.stack([a, d, c2], -1).reshape(-1, 3)])
    return pos, nrm, tex, tri


def _brick_height(w=64, h=64, bw=16, bh=8):
    """Heights of :func:`bricks`' layout: bricks 1, mortar 0, bevelled edges, rough faces."""
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float64)
    row = yy // bh
    xs = xx + (row % 2) * (bw // 2)
    # Distance (texels) to the nearest mortar line, rows then columns.
    dy = np.minimum(yy % bh, bh - (yy % bh)) - 0.5
    dx = np.minimum(xs % bw, bw - (xs % bw)) - 0.5
    edge = np.clip(np.minimum(dx, dy) / 1.5, 0.0, 1.0)
    rough = procedural.fbm(xx / 8.0, yy / 8.0, 0.5, octaves=3, seed=2)
    return 0.75 * edge + 0.08 * rough * edge


@scene(96, 96, tags=("texture", "multitexture", "combine", "dot3", "bump"))
def bump_dot3_brick_wall(GL, GLU):
    """DOT3 bump-mapped brick wall in perspective: normal map . tangent-space light colour, times the brick texture."""
    _clear(GL, (0.05, 0.05, 0.07))
    pos, nrm, tex, tri = _wall_mesh(8)
    frames = bump.tangent_frames(pos, nrm, tex, tri)
    # A point light in front of the upper left of the wall (object space).
    colours = bump.light_to_tangent_space(pos, frames, (-0.35, 0.45, 0.55, 1.0))
    normal_tex = _tex2d(GL, bump.normal_map(_brick_height(), strength=3.0))
    base_tex = _tex2d(GL, bricks(64, 64))
    _dot3_units(GL, normal_tex, base_tex)
    GL.glViewport(0, 0, 96, 96)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -2.3)
    GL.glRotatef(-35.0, 0.0, 1.0, 0.0)
    GL.glRotatef(-15.0, 1.0, 0.0, 0.0)
    _draw_dot3_mesh(GL, pos, tex, colours, tri)


def _orange_height(w=128, h=64):
    """Orange-skin pits: turbulence sampled on the sphere point of each texel (no seam in s)."""
    s, t = procedural.texel_centres((w, h))
    theta = 2.0 * np.pi * (1.0 - s)                 # gluSphere: s = 1 - theta / 2pi
    phi = np.pi * (1.0 - t)                         # t = 1 - phi / pi
    p = np.stack(np.broadcast_arrays(np.sin(theta) * np.sin(phi), np.cos(theta) * np.sin(phi),
                                     np.cos(phi)), axis=0)
    return 1.0 - procedural.turbulence(*(13.0 * p), octaves=2, seed=9)


@scene(96, 96, tags=("texture", "multitexture", "combine", "dot3", "bump", "quadric"))
def bump_dot3_orange(GL, GLU):
    """DOT3 orange-skin sphere: gluSphere's mesh and tangent frames from texgl.bump, light vector as colour."""
    _clear(GL, (0.12, 0.1, 0.16))
    mesh = bump.quadric_mesh("sphere", 1.0, 32, 16)
    # Modelview: the sphere's poles (z) turned to point up (y), a little tilted.
    rot = _rotation(-70.0, (1.0, 0.0, 0.0)) @ _rotation(20.0, (0.0, 0.0, 1.0))
    light_eye = np.array([-0.55, 0.6, 0.75])
    light_obj = rot.T @ light_eye                   # directional: inverse rotation only
    colours = bump.light_to_tangent_space(mesh.positions, mesh.frames, (*light_obj, 0.0))
    height = _orange_height()
    normal_tex = _tex2d(GL, bump.normal_map(height, strength=1.5, wrap=(True, False)),
                        wrap_t=GL.GL_CLAMP_TO_EDGE)
    orange = procedural.colormap(0.75 + 0.25 * height, ((0.0, 1.0), ((0.7, 0.3, 0.02), (1.0, 0.6, 0.1))))
    base_tex = _tex2d(GL, np.floor(orange * 255 + 0.5).astype(np.uint8), wrap_t=GL.GL_CLAMP_TO_EDGE)
    _dot3_units(GL, normal_tex, base_tex)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)
    _ortho_cell(GL, 0, 0, 96, 96, half=1.1)
    GL.glRotatef(-70.0, 1.0, 0.0, 0.0)
    GL.glRotatef(20.0, 0.0, 0.0, 1.0)
    _draw_dot3_mesh(GL, mesh.positions, mesh.texcoords, colours, mesh.indices)


@scene(96, 64, tags=("texture", "combine", "dot3", "bump", "cubemap"))
def bump_dot3_flat_vs_normalized(GL, GLU):
    """A flat normal map under DOT3: left the interpolated light colour, right renormalised by a normalization cube map."""
    _clear(GL, (0.05, 0.05, 0.07))
    pos, nrm, tex, tri = _wall_mesh(2)
    frames = bump.tangent_frames(pos, nrm, tex, tri)
    light = bump.light_to_tangent_space(pos, frames, (0.2, -0.1, 0.35, 1.0), encode=False)
    flat = _tex2d(GL, bump.normal_map(np.zeros((4, 4))))
    cube = bump.normalization_cube_map(16)
    for k in range(2):
        GL.glViewport(48 * k, 8, 48, 48)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-1.05, 1.05, -1.05, 1.05, -1.0, 1.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        if k == 0:
            # Unit 0: DOT3(flat map, primary colour = encoded interpolated light).
            GL.glActiveTexture(GL.GL_TEXTURE0)
            GL.glBindTexture(GL.GL_TEXTURE_2D, flat)
            GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, GL.GL_DOT3_RGB)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_RGB, GL.GL_TEXTURE)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE1_RGB, GL.GL_PRIMARY_COLOR)
            GL.glBegin(GL.GL_TRIANGLES)
            for v in tri.reshape(-1):
                GL.glColor3f(*(0.5 * (light[v] + 1.0)))
                GL.glTexCoord2f(*tex[v])
                GL.glVertex3f(*pos[v])
            GL.glEnd()
            GL.glDisable(GL.GL_TEXTURE_2D)
        else:
            # Unit 0: the cube map looked up with the unnormalised light vector (REPLACE);
            # unit 1: DOT3(flat map, PREVIOUS).
            cube_tex = GL.glGenTextures(1)
            GL.glActiveTexture(GL.GL_TEXTURE0)
            GL.glBindTexture(GL.GL_TEXTURE_CUBE_MAP, cube_tex)
            GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
            for f in range(6):
                GL.glTexImage2D(GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL.GL_RGB, 16, 16, 0,
                                GL.GL_RGB, GL.GL_UNSIGNED_BYTE, np.ascontiguousarray(cube[f]))
            GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
            GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
            for p in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T, GL.GL_TEXTURE_WRAP_R):
                GL.glTexParameteri(GL.GL_TEXTURE_CUBE_MAP, p, GL.GL_CLAMP_TO_EDGE)
            GL.glEnable(GL.GL_TEXTURE_CUBE_MAP)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
            GL.glActiveTexture(GL.GL_TEXTURE1)
            GL.glBindTexture(GL.GL_TEXTURE_2D, flat)
            GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_COMBINE)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, GL.GL_DOT3_RGB)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE0_RGB, GL.GL_TEXTURE)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_SOURCE1_RGB, GL.GL_PREVIOUS)
            GL.glColor3f(1.0, 1.0, 1.0)
            GL.glBegin(GL.GL_TRIANGLES)
            for v in tri.reshape(-1):
                GL.glMultiTexCoord3f(GL.GL_TEXTURE0, *light[v])
                GL.glMultiTexCoord2f(GL.GL_TEXTURE1, *tex[v])
                GL.glVertex3f(*pos[v])
            GL.glEnd()
