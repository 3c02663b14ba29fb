"""Fixed-function lighting (spec 2.14): directional, positional and spot lights,
attenuation, materials and shininess, colour material, two-sided lighting,
separate specular colour on a texture, GL_NORMALIZE / GL_RESCALE_NORMAL, local
viewer, and the colour sum with lighting off.

Spheres are built here as vertex arrays with numpy (gluSphere's layout, as in
SGI's GLU: texgl/glu) and drawn with glDrawElements.  Light positions, spot cones and
the tessellation avoid vertices that sit exactly on a spot-cone edge or at
n.L = 0, where float rounding would decide between lit and unlit.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture


def _sphere(slices: int = 24, stacks: int = 16):
    """Unit sphere as (positions (n, 3), texcoords (n, 2), triangle indices) arrays.

    theta_i = 2 pi i / slices, phi_j = pi j / stacks; vertex = (sin theta sin phi,
    cos theta sin phi, cos phi), like gluSphere; the normal equals the position.
    Counter-clockwise seen from outside; no zero-area triangles at the poles.
    """
    i = np.arange(slices + 1)
    j = np.arange(stacks + 1)
    theta = 2.0 * np.pi * i / slices
    phi = np.pi * j / stacks
    th, ph = np.meshgrid(theta, phi)                      # (stacks+1, slices+1)
    pos = np.stack([np.sin(th) * np.sin(ph), np.cos(th) * np.sin(ph), np.cos(ph)], axis=-1)
    tc = np.stack([1.0 - i[None, :] / slices + 0.0 * ph, 1.0 - j[:, None] / stacks + 0.0 * th], axis=-1)
    idx = np.arange((stacks + 1) * (slices + 1)).reshape(stacks + 1, slices + 1)
    a, b = idx[:-1, :-1], idx[:-1, 1:]                    # stack j
    c, d = idx[1:, :-1], idx[1:, 1:]                      # stack j + 1
    t1 = np.stack([a, d, b], axis=-1)[1:]                 # skip the degenerate ones at the poles
    t2 = np.stack([a, c, d], axis=-1)[:-1]
    tris = np.concatenate([t1.reshape(-1, 3), t2.reshape(-1, 3)]).astype(np.uint32)
    return (pos.reshape(-1, 3).astype(np.float32), tc.reshape(-1, 2).astype(np.float32),
            tris.reshape(-1))


def _draw_sphere(GL, mesh, texcoords=False, colors=None):
    """Draw a :func:`_sphere` mesh with vertex, normal (and texcoord / colour) arrays."""
    pos, tc, idx = mesh
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, pos)
    if texcoords:
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
    if colors is not None:
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


def _grid(n: int = 16, size: float = 2.0):
    """A flat n x n quad grid in z = 0 over [-size/2, size/2]^2, normal +z:
    (positions (m, 3), normals (m, 3), triangle indices)."""
    c = (np.arange(n + 1) / n - 0.5) * size
    x, y = np.meshgrid(c, c)
    pos = np.stack([x, y, np.zeros_like(x)], axis=-1).reshape(-1, 3).astype(np.float32)
    nrm = np.tile(np.array([0.0, 0.0, 1.0], np.float32), (pos.shape[0], 1))
    idx = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    a, b, c2, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    tris = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3),
                           np.stack([a, d, c2], -1).reshape(-1, 3)]).astype(np.uint32)
    return pos, nrm, tris.reshape(-1)


def _draw_mesh(GL, pos, nrm, idx):
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)


def _perspective(GL, w, h, near=1.0, far=20.0, half=0.5):
    """Viewport over the window and a symmetric frustum (camera at the origin looking down -z)."""
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    a = w / h
    GL.glFrustum(-half * a, half * a, -half, half, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _ortho(GL, w, h, half=1.0):
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    a = w / h
    GL.glOrtho(-half * a, half * a, -half, half, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _begin(GL, clear=(0.05, 0.05, 0.1, 1.0)):
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)


def _material(GL, face=None, ambient=None, diffuse=None, specular=None, emission=None,
              shininess=None):
    face = GL.GL_FRONT_AND_BACK if face is None else face
    for pname, v in ((GL.GL_AMBIENT, ambient), (GL.GL_DIFFUSE, diffuse),
                     (GL.GL_SPECULAR, specular), (GL.GL_EMISSION, emission)):
        if v is not None:
            GL.glMaterialfv(face, pname, v)
    if shininess is not None:
        GL.glMaterialf(face, GL.GL_SHININESS, shininess)


@scene(96, 96, tags=("lighting", "directional", "specular"))
def lighting_sphere_directional(GL, GLU):
    """A red sphere under one white directional light: diffuse shading and a white specular highlight."""
    _perspective(GL, 96, 96)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    # Directional light from the upper left front, set with an identity modelview (eye space).
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-0.55, 0.62, 0.57, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    _material(GL, ambient=(0.25, 0.05, 0.05, 1.0), diffuse=(0.85, 0.15, 0.1, 1.0),
              specular=(0.9, 0.9, 0.9, 1.0), shininess=24.0)
    GL.glTranslatef(0.0, 0.0, -4.0)
    GL.glRotatef(-70.0, 1.0, 0.0, 0.0)
    GL.glRotatef(17.0, 0.0, 0.0, 1.0)
    _draw_sphere(GL, _sphere(32, 20))


@scene(128, 96, tags=("lighting", "positional", "attenuation"))
def lighting_positional_lights(GL, GLU):
    """A grid floor and a sphere under two positional coloured lights with distance attenuation."""
    _perspective(GL, 128, 96)
    _begin(GL)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.08, 0.08, 0.08, 1.0))
    GL.glTranslatef(0.0, -0.6, -4.5)
    GL.glRotatef(25.0, 1.0, 0.0, 0.0)
    # Positions given under the scene's modelview (spec 2.14.2: transformed by it).
    GL.glEnable(GL.GL_LIGHT1)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-1.13, 0.71, 0.93, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (1.0, 0.45, 0.2, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPECULAR, (1.0, 0.6, 0.4, 1.0))
    GL.glLightf(GL.GL_LIGHT1, GL.GL_LINEAR_ATTENUATION, 0.35)
    GL.glEnable(GL.GL_LIGHT2)
    GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, (1.27, 0.53, -0.41, 1.0))
    GL.glLightfv(GL.GL_LIGHT2, GL.GL_DIFFUSE, (0.2, 0.5, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT2, GL.GL_AMBIENT, (0.0, 0.05, 0.15, 1.0))
    GL.glLightf(GL.GL_LIGHT2, GL.GL_CONSTANT_ATTENUATION, 0.6)
    GL.glLightf(GL.GL_LIGHT2, GL.GL_QUADRATIC_ATTENUATION, 0.4)
    _material(GL, diffuse=(0.8, 0.8, 0.8, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=16.0)
    GL.glPushMatrix()
    GL.glRotatef(-90.0, 1.0, 0.0, 0.0)
    GL.glScalef(1.6, 1.6, 1.0)
    _draw_mesh(GL, *_grid(20, 2.5))
    GL.glPopMatrix()
    GL.glTranslatef(0.07, 0.52, 0.03)
    GL.glScalef(0.5, 0.5, 0.5)
    GL.glEnable(GL.GL_NORMALIZE)
    _draw_sphere(GL, _sphere(28, 18))


@scene(96, 96, tags=("lighting", "spot", "attenuation"))
def lighting_spot_attenuation(GL, GLU):
    """A spotlight (cutoff 28, exponent 6, linear + quadratic attenuation) on a finely tessellated wall."""
    _perspective(GL, 96, 96)
    _begin(GL)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.31, 0.27, -1.9, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPOT_DIRECTION, (-0.23, -0.17, -1.0))
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 28.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 6.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, 0.4)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, 0.2)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, 0.15)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.6, 0.6, 0.4, 1.0))
    _material(GL, diffuse=(0.9, 0.85, 0.6, 1.0), specular=(0.4, 0.4, 0.4, 1.0), shininess=10.0)
    GL.glTranslatef(0.0, 0.0, -3.6)
    GL.glRotatef(-12.0, 0.0, 1.0, 0.0)
    _draw_mesh(GL, *_grid(40, 2.6))


@scene(128, 64, tags=("lighting", "color_material"))
def lighting_color_material(GL, GLU):
    """Colour material: per-vertex colours drive AMBIENT_AND_DIFFUSE, DIFFUSE, EMISSION and SPECULAR."""
    _perspective(GL, 128, 64, half=0.3)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.4, 0.5, 0.77, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    _material(GL, specular=(0.6, 0.6, 0.6, 1.0), shininess=20.0)
    mesh = _sphere(24, 16)
    pos = mesh[0]
    # Colours vary over the sphere: red..green along x, blue with z, alpha 1.
    cols = np.stack([0.5 + 0.5 * pos[:, 0], 0.5 - 0.5 * pos[:, 0], 0.5 + 0.5 * pos[:, 2],
                     np.ones(len(pos))], axis=-1).astype(np.float32)
    modes = (GL.GL_AMBIENT_AND_DIFFUSE, GL.GL_DIFFUSE, GL.GL_EMISSION, GL.GL_SPECULAR)
    GL.glColor4f(0.3, 0.3, 0.3, 1.0)
    for k, mode in enumerate(modes):
        # Untracked properties from glMaterial; glColorMaterial before glEnable, as
        # the man page advises (Mesa updates a tracked property from a glColor
        # issued just before glColorMaterial only for the new mode).
        GL.glDisable(GL.GL_COLOR_MATERIAL)
        _material(GL, GL.GL_FRONT, ambient=(0.15, 0.1, 0.1, 1.0), diffuse=(0.5, 0.5, 0.5, 1.0),
                  specular=(0.6, 0.6, 0.6, 1.0), emission=(0.0, 0.0, 0.0, 1.0))
        GL.glColorMaterial(GL.GL_FRONT, mode)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glLoadIdentity()
        GL.glTranslatef(-1.5 + k, 0.0, -5.0)
        GL.glRotatef(30.0 + 20 * k, 0.3, 1.0, 0.1)
        GL.glScalef(0.45, 0.45, 0.45)
        GL.glEnable(GL.GL_RESCALE_NORMAL)
        _draw_sphere(GL, mesh, colors=cols)
    GL.glDisable(GL.GL_COLOR_MATERIAL)


@scene(96, 96, tags=("lighting", "two_side", "cull"))
def lighting_two_side(GL, GLU):
    """Two-sided lighting on an open, wavy sheet seen from both sides: distinct front and back materials."""
    _perspective(GL, 96, 96)
    _begin(GL)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.3, 0.6, 0.74, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glEnable(GL.GL_LIGHT1)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-0.5, -0.3, -0.81, 0.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.6, 0.6, 0.9, 1.0))
    _material(GL, GL.GL_FRONT, ambient=(0.2, 0.1, 0.0, 1.0), diffuse=(0.95, 0.55, 0.1, 1.0),
              specular=(0.8, 0.8, 0.8, 1.0), shininess=30.0)
    _material(GL, GL.GL_BACK, ambient=(0.0, 0.1, 0.2, 1.0), diffuse=(0.15, 0.6, 0.95, 1.0),
              specular=(0.3, 0.3, 0.3, 1.0), emission=(0.0, 0.05, 0.0, 1.0), shininess=8.0)
    # A half-open tube: a sheet bent around the y axis, normals pointing outwards.
    n_u, n_v = 24, 8
    # The gap (a third of the turn) faces the viewer, so the inside shows.
    u = np.linspace(0.85 * np.pi, 2.15 * np.pi, n_u + 1)
    v = np.linspace(-0.8, 0.8, n_v + 1)
    uu, vv = np.meshgrid(u, v)
    pos = np.stack([0.8 * np.cos(uu), vv, 0.8 * np.sin(uu)], -1).reshape(-1, 3).astype(np.float32)
    nrm = np.stack([np.cos(uu), 0.0 * vv, np.sin(uu)], -1).reshape(-1, 3).astype(np.float32)
    idx = np.arange((n_v + 1) * (n_u + 1)).reshape(n_v + 1, n_u + 1)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    # Counter-clockwise seen from outside (the side the normals point to).
    tris = np.concatenate([np.stack([a, c, d], -1).reshape(-1, 3),
                           np.stack([a, d, b], -1).reshape(-1, 3)]).astype(np.uint32).reshape(-1)
    GL.glTranslatef(0.0, 0.0, -3.2)
    GL.glRotatef(23.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-38.0, 0.0, 1.0, 0.0)
    _draw_mesh(GL, pos, nrm, tris)


@scene(128, 64, tags=("lighting", "separate_specular", "texture", "modulate", "color_sum"))
def lighting_separate_specular_texture(GL, GLU):
    """Textured spheres (MODULATE): SINGLE_COLOR dims the highlight; SEPARATE_SPECULAR_COLOR adds it after texturing."""
    _perspective(GL, 128, 64, half=0.32)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-0.3, 0.5, 0.81, 0.0))
    _material(GL, ambient=(0.3, 0.3, 0.3, 1.0), diffuse=(0.9, 0.9, 0.9, 1.0),
              specular=(1.0, 1.0, 1.0, 1.0), shininess=18.0)
    tex = checker(8, 8, 1, (230, 60, 40, 255), (40, 70, 200, 255))
    make_texture(GL, tex, filt=GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    mesh = _sphere(24, 16)
    for k, control in enumerate((GL.GL_SINGLE_COLOR, GL.GL_SEPARATE_SPECULAR_COLOR)):
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, control)
        GL.glLoadIdentity()
        GL.glTranslatef(-0.93 + 1.86 * k, 0.0, -5.0)
        GL.glRotatef(-75.0, 1.0, 0.0, 0.0)
        GL.glRotatef(11.0, 0.0, 0.0, 1.0)
        GL.glScalef(0.8, 0.8, 0.8)
        GL.glEnable(GL.GL_NORMALIZE)
        _draw_sphere(GL, mesh, texcoords=True)


@scene(160, 48, tags=("lighting", "shininess", "specular"))
def lighting_shininess(GL, GLU):
    """Five spheres with shininess 0, 4, 16, 48 and 128 under one directional white light."""
    _ortho(GL, 160, 48, half=0.55)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-0.35, 0.45, 0.82, 0.0))
    mesh = _sphere(28, 18)
    for k, s in enumerate((0.0, 4.0, 16.0, 48.0, 128.0)):
        _material(GL, ambient=(0.1, 0.15, 0.2, 1.0), diffuse=(0.2, 0.45, 0.7, 1.0),
                  specular=(0.55, 0.55, 0.5, 1.0), shininess=s)
        GL.glLoadIdentity()
        GL.glTranslatef(-1.47 + 0.735 * k, 0.0, 0.0)
        GL.glScalef(0.33, 0.33, 0.33)
        GL.glRotatef(-80.0, 1.0, 0.0, 0.0)
        GL.glEnable(GL.GL_NORMALIZE)
        _draw_sphere(GL, mesh)


@scene(144, 64, tags=("lighting", "normalize", "rescale_normal"))
def lighting_normalize_scaled(GL, GLU):
    """Scaled spheres: no normal fix (normals twice too long: too bright), GL_RESCALE_NORMAL, GL_NORMALIZE on a non-uniform scale."""
    _perspective(GL, 144, 64, half=0.3)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.3, 0.4, 0.87, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    _material(GL, diffuse=(0.3, 0.85, 0.35, 1.0), specular=(0.7, 0.7, 0.7, 1.0), shininess=12.0)
    mesh = _sphere(24, 16)
    setups = (("none", (0.5, 0.5, 0.5)), ("rescale", (0.5, 0.5, 0.5)), ("normalize", (0.65, 0.4, 0.5)))
    for k, (fix, scale) in enumerate(setups):
        GL.glDisable(GL.GL_NORMALIZE)
        GL.glDisable(GL.GL_RESCALE_NORMAL)
        if fix == "rescale":
            GL.glEnable(GL.GL_RESCALE_NORMAL)
        elif fix == "normalize":
            GL.glEnable(GL.GL_NORMALIZE)
        GL.glLoadIdentity()
        GL.glTranslatef(-1.23 + 1.23 * k, 0.0, -5.0)
        GL.glRotatef(-60.0, 1.0, 0.0, 0.0)
        GL.glRotatef(25.0, 0.0, 0.0, 1.0)
        GL.glScalef(*scale)
        _draw_sphere(GL, mesh)


@scene(128, 64, tags=("lighting", "local_viewer", "specular", "positional"))
def lighting_local_viewer(GL, GLU):
    """Infinite viewer (left) against LIGHT_MODEL_LOCAL_VIEWER (right): the highlights move."""
    _perspective(GL, 128, 64, half=0.4)
    _begin(GL)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.07, 1.1, 0.9, 1.0))
    GL.glEnable(GL.GL_LIGHT3)
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_POSITION, (-0.6, -0.2, 0.78, 0.0))
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_DIFFUSE, (0.3, 0.2, 0.5, 1.0))
    GL.glLightfv(GL.GL_LIGHT3, GL.GL_SPECULAR, (0.6, 0.9, 0.6, 1.0))
    _material(GL, ambient=(0.15, 0.1, 0.05, 1.0), diffuse=(0.7, 0.5, 0.3, 1.0),
              specular=(1.0, 1.0, 1.0, 1.0), shininess=40.0)
    mesh = _sphere(28, 18)
    for k in range(2):
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, k)
        GL.glLoadIdentity()
        GL.glTranslatef(-0.75 + 1.5 * k, 0.0, -3.5)
        GL.glRotatef(-90.0, 1.0, 0.0, 0.0)
        GL.glScalef(0.62, 0.62, 0.62)
        GL.glEnable(GL.GL_RESCALE_NORMAL)
        _draw_sphere(GL, mesh)


@scene(96, 64, tags=("lighting", "immediate", "flat", "color_material"))
def lighting_immediate_mode(GL, GLU):
    """Immediate-mode lit quads and a flat-shaded fan: glNormal per vertex, glColor with COLOR_MATERIAL inside glBegin."""
    _ortho(GL, 96, 64)
    _begin(GL, clear=(0.1, 0.1, 0.1, 1.0))
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.2, 0.3, 0.93, 0.0))
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glColorMaterial(GL.GL_FRONT, GL.GL_DIFFUSE)
    _material(GL, GL.GL_FRONT, specular=(0.5, 0.5, 0.5, 1.0), shininess=6.0)
    # A strip of quads whose normals tilt left to right: smooth diffuse + specular ramp.
    GL.glBegin(GL.GL_QUAD_STRIP)
    for k in range(9):
        a = -1.1 + 2.2 * k / 8
        x = -1.43 + 1.3 * k / 8
        GL.glColor3f(0.9, 0.3 + 0.07 * k, 0.2)
        GL.glNormal3f(np.sin(a), 0.0, np.cos(a))
        GL.glVertex2f(x, -0.91)
        GL.glVertex2f(x, 0.87)
    GL.glEnd()
    # A flat-shaded fan: each triangle takes the provoking (last) vertex's lit colour.
    GL.glShadeModel(GL.GL_FLAT)
    GL.glBegin(GL.GL_TRIANGLE_FAN)
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glVertex2f(0.77, 0.03)
    for k in range(7):
        a = 2 * np.pi * k / 6 + 0.1
        GL.glColor3f(0.5 + 0.5 * np.cos(a), 0.5 + 0.5 * np.sin(a), 0.6)
        GL.glNormal3f(0.6 * np.cos(a), 0.6 * np.sin(a), 0.8)
        GL.glVertex2f(0.77 + 0.62 * np.cos(a), 0.03 + 0.62 * np.sin(a))
    GL.glEnd()


@scene(64, 64, tags=("color_sum", "texture", "secondary_color"))
def lighting_off_color_sum(GL, GLU):
    """Lighting off: GL_COLOR_SUM adds the per-vertex secondary colour after MODULATE texturing (spec 3.9)."""
    GL.glViewport(0, 0, 64, 64)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    make_texture(GL, checker(4, 4, 1, (200, 200, 200, 255), (60, 60, 60, 255)))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    for k, on in enumerate((False, True)):
        if on:
            GL.glEnable(GL.GL_COLOR_SUM)
        # Texel edges (s, t = k/4) must not fall on pixel centres.
        y0 = 2.3 + 31.0 * k
        GL.glBegin(GL.GL_QUADS)
        for (s, t), (x, y), sec in (((0, 0), (2.3, y0), (0.5, 0.0, 0.0)),
                                    ((1, 0), (61.7, y0), (0.0, 0.4, 0.0)),
                                    ((1, 1), (61.7, y0 + 27.9), (0.0, 0.0, 0.6)),
                                    ((0, 1), (2.3, y0 + 27.9), (0.3, 0.3, 0.0))):
            GL.glColor3f(0.8, 0.7, 0.9)
            GL.glSecondaryColor3f(*sec)
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
    GL.glDisable(GL.GL_COLOR_SUM)
