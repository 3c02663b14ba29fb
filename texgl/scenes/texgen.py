"""Texture coordinate generation (spec 2.11.4): planes, sphere maps, projection.

* Stripes: a 1D texture of 32 texels (4 red, 28 green) with s the (scaled)
  distance to the plane y = 0.  Under OBJECT_LINEAR the stripes follow the
  model; under EYE_LINEAR they stay fixed in the view.
* SPHERE_MAP on a sphere and a torus, in perspective and orthographic
  projection, with and without GL_NORMALIZE / GL_RESCALE_NORMAL under a
  scaled modelview (Mesa leaves the eye normal unnormalised otherwise).
* Projective texturing: EYE_LINEAR on s, t, r and q projects a slide.

Geometry is built with numpy and drawn with vertex arrays, so the same code
runs on Mesa and texgl.  Objects sit slightly off-axis so that no reflection
or stripe edge falls exactly on a pixel centre by symmetry (a tie).
"""

from __future__ import annotations


import numpy as np

from ._registry import scene
from ._util import checker, glut_for, make_texture, palette_texture

# --- geometry (also used by scenes/cubemaps.py) ----------------------------------------


def sphere_mesh(radius=1.0, slices=24, stacks=16):
    """(positions (n, 3), normals (n, 3), triangle indices uint32) of a UV sphere.

    gluSphere's parametrisation: theta = 2 pi i / slices, phi = pi j / stacks,
    vertex r (sin theta sin phi, cos theta sin phi, cos phi).
    """
    th = 2.0 * np.pi * np.arange(slices + 1) / slices
    ph = np.pi * np.arange(stacks + 1) / stacks
    T, P = np.meshgrid(th, ph)                                   # (stacks+1, slices+1)
    n = np.stack([np.sin(T) * np.sin(P), np.cos(T) * np.sin(P), np.cos(P)], axis=-1).reshape(-1, 3)
    return (radius * n).astype(np.float32), n.astype(np.float32), _grid_indices(stacks, slices)


def torus_mesh(R=1.0, r=0.4, nu=32, nv=16):
    """(positions, normals, triangle indices) of a torus around the z axis."""
    u = 2.0 * np.pi * np.arange(nu + 1) / nu
    v = 2.0 * np.pi * np.arange(nv + 1) / nv
    V, U = np.meshgrid(v, u)                                     # (nu+1, nv+1)
    nrm = np.stack([np.cos(V) * np.cos(U), np.cos(V) * np.sin(U), np.sin(V)], axis=-1)
    ring = np.stack([np.cos(U), np.sin(U), np.zeros_like(U)], axis=-1)
    pos = R * ring + r * nrm
    return (pos.reshape(-1, 3).astype(np.float32), nrm.reshape(-1, 3).astype(np.float32),
            _grid_indices(nu, nv))


def _grid_indices(rows, cols):
    """Two counter-clockwise (seen from outside) triangles per cell of a (rows+1) x (cols+1) grid."""
    i, j = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (i * (cols + 1) + j).reshape(-1)
    b = a + 1
    c = a + cols + 1
    d = c + 1
    return np.stack([a, c, b, b, c, d], axis=1).reshape(-1).astype(np.uint32)


def draw_mesh(GL, mesh, texcoords=None):
    """Draw (positions, normals, indices) with glDrawElements (normals always sent)."""
    pos, nrm, idx = mesh
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, nrm)
    if texcoords is not None:
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointer(texcoords.shape[1], GL.GL_FLOAT, 0, texcoords)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx), GL.GL_UNSIGNED_INT, idx)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    if texcoords is not None:
        GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)


def solid_teapot(GL, size=1.0):
    """glutSolidTeapot from the GLUT beside ``GL`` (texgl's, or freeglut on Mesa).

    Scenes that call it are tagged ``"glut"``: the differential harness draws
    them on Mesa through freeglut itself (see scenes/glut_shapes.py).
    """
    glut_for(GL).glutSolidTeapot(size)


def texgen_mode(GL, coords, mode):
    """glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode) and enable GL_TEXTURE_GEN_* for each coord."""
    caps = {GL.GL_S: GL.GL_TEXTURE_GEN_S, GL.GL_T: GL.GL_TEXTURE_GEN_T,
            GL.GL_R: GL.GL_TEXTURE_GEN_R, GL.GL_Q: GL.GL_TEXTURE_GEN_Q}
    for c in coords:
        GL.glTexGeni(c, GL.GL_TEXTURE_GEN_MODE, mode)
        GL.glEnable(caps[c])


def texgen_off(GL):
    for cap in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R, GL.GL_TEXTURE_GEN_Q):
        GL.glDisable(cap)


# --- textures ---------------------------------------------------------------------------

def stripe_texture(GL):
    """The 1D stripe texture: 32 texels, the first 4 red, the rest green; NEAREST, REPEAT."""
    tex = np.zeros((32, 4), np.uint8)
    tex[:, 3] = 255
    tex[:4, 0] = 255
    tex[4:, 1] = 200
    name = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, name)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 32, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, tex)
    GL.glEnable(GL.GL_TEXTURE_1D)
    return name


def sphere_map_image(n=64):
    """(n, n, 3) uint8 sphere-map-like environment: sky/ground gradient, a sun, rings.

    Every texel differs from its neighbours a little, so any misplaced lookup shows.
    """
    c = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    X, Y = np.meshgrid(c, c)
    rr = np.sqrt(X * X + Y * Y)
    sky = np.stack([0.25 + 0.3 * (Y + 1) / 2, 0.45 + 0.35 * (Y + 1) / 2, 0.95 - 0.1 * Y], axis=-1)
    ground = np.stack([0.45 + 0.2 * X, 0.3 + 0.1 * X, 0.15 + 0.05 * Y], axis=-1)
    img = np.where((Y > -0.1)[..., None], sky, ground)
    ring = (np.floor(rr * 6.0) % 2 == 0) & (rr < 1.0)
    img = np.where(ring[..., None], img * 0.75, img)
    sun = (X - 0.35) ** 2 + (Y - 0.4) ** 2 < 0.04
    img[sun] = (1.0, 0.95, 0.6)
    img[rr >= 1.0] = (0.1, 0.1, 0.1)
    return (255 * np.clip(img, 0, 1)).round().astype(np.uint8)


def _perspective(GL, GLU, fovy=40.0, aspect=1.0, near=1.0, far=20.0):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(fovy, aspect, near, far)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _ortho(GL, half=1.5):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-half, half, -half, half, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def _start(GL, w, h, clear=(0.1, 0.1, 0.15, 1.0)):
    GL.glViewport(0, 0, w, h)
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)


# --- stripes ---------------------------------------------------------------------------

_STRIPE_PLANE = (0.0, 2.1, 0.0, 0.013)      # s = 2.1 y (+ a small offset off texel edges)


def _stripes_square(GL, GLU, mode):
    _start(GL, 64, 64)
    _ortho(GL, 1.6)
    stripe_texture(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    pname = GL.GL_OBJECT_PLANE if mode == GL.GL_OBJECT_LINEAR else GL.GL_EYE_PLANE
    GL.glTexGenfv(GL.GL_S, pname, _STRIPE_PLANE)
    texgen_mode(GL, [GL.GL_S], mode)
    GL.glRotatef(31.0, 0.0, 0.0, 1.0)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1.07, -1.06), (1.06, -1.07), (1.07, 1.06), (-1.06, 1.07)):
        GL.glVertex3f(x, y, 0.0)
    GL.glEnd()


@scene(64, 64, tags=("texgen", "object_linear", "texture", "1d"))
def texgen_stripes_object_square(GL, GLU):
    """OBJECT_LINEAR stripes (1D, s = distance to y = 0) on a rotated square: they follow the model."""
    _stripes_square(GL, GLU, GL.GL_OBJECT_LINEAR)


@scene(64, 64, tags=("texgen", "eye_linear", "texture", "1d"))
def texgen_stripes_eye_square(GL, GLU):
    """EYE_LINEAR stripes on the same rotated square: they stay horizontal in the view."""
    _stripes_square(GL, GLU, GL.GL_EYE_LINEAR)


def _stripes_sphere(GL, GLU, mode):
    _start(GL, 64, 64)
    _perspective(GL, GLU, 35.0)
    stripe_texture(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    pname = GL.GL_OBJECT_PLANE if mode == GL.GL_OBJECT_LINEAR else GL.GL_EYE_PLANE
    GL.glTexGenfv(GL.GL_S, pname, (0.0, 1.3, 0.0, 0.011))
    texgen_mode(GL, [GL.GL_S], mode)
    GL.glTranslatef(0.03, -0.02, -5.0)
    GL.glRotatef(37.0, 0.3, 0.1, 1.0)
    GL.glRotatef(-20.0, 1.0, 0.0, 0.0)
    draw_mesh(GL, sphere_mesh(1.3, 28, 18))


@scene(64, 64, tags=("texgen", "object_linear", "texture", "1d", "perspective", "depth"))
def texgen_stripes_object_sphere(GL, GLU):
    """OBJECT_LINEAR stripes on a rotated sphere in perspective: the bands tilt with the model."""
    _stripes_sphere(GL, GLU, GL.GL_OBJECT_LINEAR)


@scene(64, 64, tags=("texgen", "eye_linear", "texture", "1d", "perspective", "depth"))
def texgen_stripes_eye_sphere(GL, GLU):
    """EYE_LINEAR stripes on the same rotated sphere: the bands stay horizontal."""
    _stripes_sphere(GL, GLU, GL.GL_EYE_LINEAR)


def _stripes_teapot(GL, GLU, mode):
    _start(GL, 80, 64)
    _perspective(GL, GLU, 30.0, 80.0 / 64.0)
    stripe_texture(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    pname = GL.GL_OBJECT_PLANE if mode == GL.GL_OBJECT_LINEAR else GL.GL_EYE_PLANE
    GL.glTexGenfv(GL.GL_S, pname, (0.0, 3.3, 0.0, 0.011))
    texgen_mode(GL, [GL.GL_S], mode)
    GL.glTranslatef(0.03, -0.05, -6.5)
    GL.glRotatef(29.0, 0.2, 0.1, 1.0)
    GL.glRotatef(-33.0, 0.0, 1.0, 0.0)
    solid_teapot(GL, 1.0)


@scene(80, 64, tags=("texgen", "object_linear", "texture", "1d", "glut", "teapot"))
def texgen_stripes_object_teapot(GL, GLU):
    """OBJECT_LINEAR stripes on the (freeglut) teapot, tilted: the bands follow the teapot."""
    _stripes_teapot(GL, GLU, GL.GL_OBJECT_LINEAR)


@scene(80, 64, tags=("texgen", "eye_linear", "texture", "1d", "glut", "teapot"))
def texgen_stripes_eye_teapot(GL, GLU):
    """EYE_LINEAR stripes on the same tilted teapot: the bands stay horizontal."""
    _stripes_teapot(GL, GLU, GL.GL_EYE_LINEAR)


@scene(64, 64, tags=("texgen", "eye_linear", "texture", "1d"))
def texgen_eye_plane_modelview(GL, GLU):
    """EYE_PLANE set under a rotated, translated modelview is stored times its inverse: tilted stripes."""
    _start(GL, 64, 64)
    _ortho(GL, 1.6)
    stripe_texture(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glPushMatrix()
    GL.glTranslatef(0.21, 0.13, 0.0)
    GL.glRotatef(-23.0, 0.0, 0.0, 1.0)
    GL.glTexGenfv(GL.GL_S, GL.GL_EYE_PLANE, (0.4, 1.45, 0.0, 0.017))
    GL.glPopMatrix()
    texgen_mode(GL, [GL.GL_S], GL.GL_EYE_LINEAR)
    GL.glRotatef(12.0, 0.0, 0.0, 1.0)     # the drawing's own modelview no longer matters
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1.21, -1.13), (1.17, -1.22), (1.23, 1.16), (-1.14, 1.19)):
        GL.glVertex3f(x, y, 0.0)
    GL.glEnd()


@scene(64, 64, tags=("texgen", "object_linear", "texture", "texture_matrix", "nearest"))
def texgen_object_linear_2d_matrix(GL, GLU):
    """OBJECT_LINEAR s and t on a perspective plane, then a rotating texture matrix (applied after texgen)."""
    _start(GL, 64, 64)
    _perspective(GL, GLU, 45.0, 1.0, 0.5, 20.0)
    make_texture(GL, palette_texture(4, 4))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (0.45, 0.0, 0.0, 0.013))
    GL.glTexGenfv(GL.GL_T, GL.GL_OBJECT_PLANE, (0.0, 0.0, 0.45, 0.021))
    texgen_mode(GL, [GL.GL_S, GL.GL_T], GL.GL_OBJECT_LINEAR)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glRotatef(17.0, 0.0, 0.0, 1.0)
    GL.glScalef(1.1, 0.9, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0.02, -1.0, -3.0)
    GL.glRotatef(25.0, 0.0, 1.0, 0.0)
    GL.glBegin(GL.GL_QUADS)
    for x, z in ((-2.9, 2.1), (3.1, 2.2), (2.8, -6.1), (-3.2, -5.9)):
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


# --- sphere maps -----------------------------------------------------------------------

def _sphere_map_setup(GL, filt=None):
    make_texture(GL, sphere_map_image(64), filt=GL.GL_LINEAR if filt is None else filt,
                 wrap=GL.GL_CLAMP_TO_EDGE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    texgen_mode(GL, [GL.GL_S, GL.GL_T], GL.GL_SPHERE_MAP)


def _sphere_map_object(GL, GLU, mesh, persp, pose):
    _start(GL, 64, 64)
    if persp:
        _perspective(GL, GLU, 38.0)
    else:
        _ortho(GL, 1.55)
    # In front of the eye in both projections: u = normalize(eye position).
    GL.glTranslatef(0.04, 0.03, -5.0)
    _sphere_map_setup(GL)
    pose()
    draw_mesh(GL, mesh)


def _tilt(GL):
    GL.glRotatef(-55.0, 1.0, 0.1, 0.0)
    GL.glRotatef(20.0, 0.0, 0.0, 1.0)


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "linear", "perspective", "depth"))
def texgen_sphere_map_sphere_perspective(GL, GLU):
    """SPHERE_MAP on a sphere in perspective (bilinear sphere-map texture)."""
    _sphere_map_object(GL, GLU, sphere_mesh(1.3, 32, 20), True, lambda: _tilt(GL))


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "linear", "ortho", "depth"))
def texgen_sphere_map_sphere_ortho(GL, GLU):
    """SPHERE_MAP on a sphere in orthographic projection: u is still the normalised eye position."""
    _sphere_map_object(GL, GLU, sphere_mesh(1.3, 32, 20), False, lambda: _tilt(GL))


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "linear", "perspective", "depth"))
def texgen_sphere_map_torus_perspective(GL, GLU):
    """SPHERE_MAP on a tilted torus in perspective."""
    _sphere_map_object(GL, GLU, torus_mesh(1.0, 0.42, 40, 20), True, lambda: _tilt(GL))


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "linear", "ortho", "depth"))
def texgen_sphere_map_torus_ortho(GL, GLU):
    """SPHERE_MAP on a tilted torus in orthographic projection."""
    _sphere_map_object(GL, GLU, torus_mesh(1.0, 0.42, 40, 20), False, lambda: _tilt(GL))


def _sphere_map_teapot(GL, GLU, persp):
    _start(GL, 80, 64)
    if persp:
        _perspective(GL, GLU, 30.0, 80.0 / 64.0)
    else:
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glOrtho(-2.0, 2.0, -1.6, 1.6, -20.0, 20.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
    _sphere_map_setup(GL)
    GL.glTranslatef(0.03, -0.05, -6.5)
    GL.glRotatef(21.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-37.0, 0.0, 1.0, 0.0)
    solid_teapot(GL, 1.0)


@scene(80, 64, tags=("texgen", "sphere_map", "texture", "linear", "perspective", "glut", "teapot"))
def texgen_sphere_map_teapot_perspective(GL, GLU):
    """SPHERE_MAP on the (freeglut) teapot in perspective."""
    _sphere_map_teapot(GL, GLU, True)


@scene(80, 64, tags=("texgen", "sphere_map", "texture", "linear", "ortho", "glut", "teapot"))
def texgen_sphere_map_teapot_ortho(GL, GLU):
    """SPHERE_MAP on the (freeglut) teapot in orthographic projection."""
    _sphere_map_teapot(GL, GLU, False)


def _scaled_sphere_map(GL, GLU, cap):
    _start(GL, 64, 64)
    _perspective(GL, GLU, 38.0)
    GL.glTranslatef(0.04, 0.03, -5.0)
    _sphere_map_setup(GL)
    if cap is not None:
        GL.glEnable(cap)
    GL.glScalef(1.6, 1.6, 1.6)          # scales eye normals by 1/1.6
    _tilt(GL)
    draw_mesh(GL, sphere_mesh(0.8, 32, 20))


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "normalize"))
def texgen_sphere_map_scaled_unnormalized(GL, GLU):
    """SPHERE_MAP under a scaled modelview, GL_NORMALIZE off: Mesa uses the short eye normal as is."""
    _scaled_sphere_map(GL, GLU, None)


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "normalize"))
def texgen_sphere_map_scaled_normalize(GL, GLU):
    """SPHERE_MAP under a scaled modelview with GL_NORMALIZE: unit eye normals again."""
    _scaled_sphere_map(GL, GLU, GL.GL_NORMALIZE)


@scene(64, 64, tags=("texgen", "sphere_map", "texture", "normalize"))
def texgen_sphere_map_scaled_rescale(GL, GLU):
    """SPHERE_MAP under a uniformly scaled modelview with GL_RESCALE_NORMAL."""
    _scaled_sphere_map(GL, GLU, GL.GL_RESCALE_NORMAL)


@scene(64, 64, tags=("texgen", "sphere_map", "object_linear", "multitexture", "texture"))
def texgen_two_units(GL, GLU):
    """Unit 0: OBJECT_LINEAR 1D stripes; unit 1: SPHERE_MAP, MODULATE; both on one torus."""
    _start(GL, 64, 64)
    _perspective(GL, GLU, 38.0)
    GL.glTranslatef(0.04, 0.03, -5.0)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    stripe_texture(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (0.9, 0.6, 0.0, 0.013))
    texgen_mode(GL, [GL.GL_S], GL.GL_OBJECT_LINEAR)
    GL.glActiveTexture(GL.GL_TEXTURE1)
    _sphere_map_setup(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    _tilt(GL)
    draw_mesh(GL, torus_mesh(1.0, 0.42, 40, 20))


# --- projective texturing ----------------------------------------------------------------

def _look_at(eye, center, up):
    """The 4x4 viewing matrix of gluLookAt, as a numpy array (row-major maths)."""
    eye, center, up = (np.asarray(v, np.float64) for v in (eye, center, up))
    f = center - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def _frustum(fovy, aspect, near, far):
    f = 1.0 / np.tan(np.radians(fovy) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def _gl_matrix(m):
    """A numpy matrix as GL's column-major float32 array."""
    return np.ascontiguousarray(np.asarray(m, np.float64).T, np.float32)


def _slide():
    """(32, 32, 4) slide: a palette grid inside a white frame."""
    img = np.repeat(np.repeat(palette_texture(4, 4), 7, axis=0), 7, axis=1)
    out = np.full((32, 32, 4), 255, np.uint8)
    out[2:30, 2:30] = img
    return out


def _room_box(GL):
    """Floor, back wall and a box, white, in world coordinates."""
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glBegin(GL.GL_QUADS)
    for v in ((-3.1, -1.0, 2.2), (3.2, -1.0, 2.1), (3.1, -1.0, -3.9), (-3.0, -1.0, -4.1),   # floor
              (-3.0, -1.0, -4.1), (3.1, -1.0, -3.9), (3.2, 3.1, -4.0), (-3.1, 3.0, -4.2)):  # wall
        GL.glVertex3f(*v)
    x0, x1, y0, y1, z0, z1 = -0.9, 0.3, -1.0, 0.2, -2.3, -1.2
    for v in ((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1),     # front
              (x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1),     # right
              (x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)):    # top
        GL.glVertex3f(*v)
    GL.glEnd()


@scene(96, 64, tags=("texgen", "eye_linear", "projective", "texture", "texture_matrix",
                     "perspective", "depth", "linear"))
def texgen_projective_slide(GL, GLU):
    """A slide projected onto a floor, wall and box: EYE_LINEAR on s, t, r, q, projector in the texture matrix."""
    _start(GL, 96, 64, (0.0, 0.0, 0.0, 1.0))
    _perspective(GL, GLU, 50.0, 1.5, 0.5, 30.0)
    view = _look_at((1.3, 1.9, 4.1), (-0.2, 0.1, -1.6), (0.0, 1.0, 0.0))
    GL.glLoadMatrixf(_gl_matrix(view))
    # Identity planes set under the view matrix: p V^-1, so (s, t, r, q) = world position.
    for c, row in zip((GL.GL_S, GL.GL_T, GL.GL_R, GL.GL_Q), np.identity(4)):
        GL.glTexGenfv(c, GL.GL_EYE_PLANE, row)
    texgen_mode(GL, [GL.GL_S, GL.GL_T, GL.GL_R, GL.GL_Q], GL.GL_EYE_LINEAR)
    tex = make_texture(GL, _slide(), filt=GL.GL_LINEAR, wrap=GL.GL_CLAMP_TO_BORDER)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, (0.25, 0.22, 0.2, 1.0))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    bias = np.array([[0.5, 0, 0, 0.5], [0, 0.5, 0, 0.5], [0, 0, 0.5, 0.5], [0, 0, 0, 1.0]])
    proj = bias @ _frustum(33.0, 1.0, 1.0, 20.0) @ _look_at((-2.3, 2.7, 2.6), (-0.4, -0.6, -2.3),
                                                            (0.0, 1.0, 0.0))
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadMatrixf(_gl_matrix(proj))
    GL.glMatrixMode(GL.GL_MODELVIEW)
    _room_box(GL)


@scene(64, 64, tags=("texgen", "object_linear", "projective", "texture", "nearest"))
def texgen_object_linear_q(GL, GLU):
    """OBJECT_LINEAR on s, t and q (q = 1 + 0.35 x): a projective warp of a checker on a square."""
    _start(GL, 64, 64)
    _ortho(GL, 1.3)
    make_texture(GL, checker(8, 8, 1, (240, 240, 240, 255), (40, 60, 200, 255)))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (0.5, 0.0, 0.0, 0.51))
    GL.glTexGenfv(GL.GL_T, GL.GL_OBJECT_PLANE, (0.0, 0.5, 0.0, 0.503))
    GL.glTexGenfv(GL.GL_Q, GL.GL_OBJECT_PLANE, (0.35, 0.1, 0.0, 1.0))
    texgen_mode(GL, [GL.GL_S, GL.GL_T, GL.GL_Q], GL.GL_OBJECT_LINEAR)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1.11, -1.07), (1.13, -1.09), (1.08, 1.12), (-1.06, 1.1)):
        GL.glVertex3f(x, y, 0.0)
    GL.glEnd()
