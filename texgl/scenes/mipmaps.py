"""Minification: mipmaps, level of detail, 1D textures, GLU mipmaps, anisotropy.

Most scenes look down a receding checkered floor (a perspective quad with the
texture repeated many times), where lambda grows smoothly from about 0 near
the viewer to 6+ at the horizon, so one picture crosses every level.  The
"coloured levels" scenes upload each level as a solid, distinct colour
(levels 0..6: white, red, green, blue, yellow, magenta, cyan), so the level
each pixel uses -- and how biases, LOD clamps and BASE/MAX_LEVEL move it --
is visible directly.

Test design: lambda crosses every k + 1/2 somewhere on a
floor, so the exact boundaries are a handful of pixels where softpipe's table
log2 and llvmpipe's exact rho disagree; the bar scales with that.  The
orthographic LOD scenes use 64-texel textures on 19-pixel quads
(lambda = log2(64/19) = 1.75, away from 1.5 and 2).
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import PALETTE16, checker, ortho

#: GL_TEXTURE_MAX_ANISOTROPY_EXT (EXT_texture_filter_anisotropic).
MAX_ANISOTROPY_EXT = 0x84FE

#: Solid colour of level i in the coloured-level textures.
LEVEL_COLOURS = np.array([
    [255, 255, 255], [230, 40, 40], [40, 200, 60], [40, 80, 230], [250, 220, 30],
    [220, 40, 220], [40, 220, 220], [140, 140, 140],
], np.uint8)


def _box_levels(img: np.ndarray) -> list:
    """A mipmap chain of an (h, w, c) uint8 image by rounded 2x2 box averages."""
    levels = [img]
    cur = img.astype(np.int32)
    while cur.shape[0] > 1 or cur.shape[1] > 1:
        h, w = cur.shape[:2]
        if h > 1:
            cur = (cur[0::2] + cur[1::2])
        else:
            cur = cur * 2
        if w > 1:
            cur = (cur[:, 0::2] + cur[:, 1::2])
        else:
            cur = cur * 2
        cur = (cur + 2) // 4
        levels.append(cur.astype(np.uint8))
    return levels


def _upload_levels(GL, levels, target=None, order=None):
    """glTexImage2D (or 1D) every level; ``order`` is the upload order of level indices."""
    target = GL.GL_TEXTURE_2D if target is None else target
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    fmt = {3: GL.GL_RGB, 4: GL.GL_RGBA}
    for i in (range(len(levels)) if order is None else order):
        img = np.ascontiguousarray(levels[i])
        if target == GL.GL_TEXTURE_1D:
            GL.glTexImage1D(target, i, GL.GL_RGB, img.shape[1], 0, GL.GL_RGB,
                            GL.GL_UNSIGNED_BYTE, img)
        else:
            GL.glTexImage2D(target, i, fmt[img.shape[2]], img.shape[1], img.shape[0], 0,
                            fmt[img.shape[2]], GL.GL_UNSIGNED_BYTE, img)


def _coloured_levels(size=64):
    """Solid levels size x size ... 1 x 1, level i coloured LEVEL_COLOURS[i]."""
    out, i = [], 0
    while size >= 1:
        out.append(np.broadcast_to(LEVEL_COLOURS[i % len(LEVEL_COLOURS)], (size, size, 3)).copy())
        size //= 2
        i += 1
    return out


def _floor_texture():
    """64x64 checker (4-texel cells), two colours plus a thin stripe to show t."""
    img = checker(64, 64, 4, (250, 245, 235), (30, 60, 150))
    img[0:2, :] = (220, 60, 30)
    return img


def _texture(GL, filt, wrap=None, mag=None):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER,
                       GL.GL_LINEAR if mag is None else mag)
    w = GL.GL_REPEAT if wrap is None else wrap
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, w)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, w)
    return tex


def _floor_view(GL, GLU, w, h, roll=0.0):
    """Perspective camera 1.2 above a floor, looking ahead and down; ``roll`` about the view axis."""
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(55.0, w / h, 0.3, 80.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    if roll:
        GL.glRotatef(roll, 0.0, 0.0, 1.0)
    GLU.gluLookAt(0.13, 1.2, 2.0, 0.31, 0.0, -6.0, 0.0, 1.0, 0.0)


def _floor(GL, reps_s=8.0, reps_t=24.0, x0=-3.0, x1=3.0, z0=1.5, z1=-30.0):
    """The floor quad y = 0, texture repeated reps_s x reps_t times."""
    GL.glBegin(GL.GL_QUADS)
    GL.glTexCoord2f(0.0, 0.0); GL.glVertex3f(x0, 0.0, z0)
    GL.glTexCoord2f(reps_s, 0.0); GL.glVertex3f(x1, 0.0, z0)
    GL.glTexCoord2f(reps_s, reps_t); GL.glVertex3f(x1, 0.0, z1)
    GL.glTexCoord2f(0.0, reps_t); GL.glVertex3f(x0, 0.0, z1)
    GL.glEnd()


def _begin(GL, sky=(0.45, 0.6, 0.85)):
    GL.glClearColor(sky[0], sky[1], sky[2], 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)


def _floor_scene(GL, GLU, filt, roll=0.0, aniso=None, w=96, h=72, levels=None):
    _begin(GL)
    _texture(GL, filt)
    if aniso is not None:
        # PyOpenGL keeps the EXT token in OpenGL.GL.EXT; the value is fixed (0x84FE).
        GL.glTexParameterf(GL.GL_TEXTURE_2D, MAX_ANISOTROPY_EXT, aniso)
    _upload_levels(GL, _box_levels(_floor_texture()) if levels is None else levels)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _floor_view(GL, GLU, w, h, roll)
    _floor(GL)


# --- the six minification filters ----------------------------------------------------

@scene(96, 72, tags=("texture", "mipmap", "minify", "nearest", "perspective"))
def floor_nearest(GL, GLU):
    """Receding checkered floor, MIN_FILTER NEAREST: no mipmaps, the far field shimmers."""
    _floor_scene(GL, GLU, GL.GL_NEAREST)


@scene(96, 72, tags=("texture", "mipmap", "minify", "linear", "perspective"))
def floor_linear(GL, GLU):
    """Receding checkered floor, MIN_FILTER LINEAR: still aliased far away."""
    _floor_scene(GL, GLU, GL.GL_LINEAR)


@scene(96, 72, tags=("texture", "mipmap", "minify", "perspective"))
def floor_nearest_mipmap_nearest(GL, GLU):
    """Receding floor, NEAREST_MIPMAP_NEAREST: one level per pixel, visible level seams."""
    _floor_scene(GL, GLU, GL.GL_NEAREST_MIPMAP_NEAREST)


@scene(96, 72, tags=("texture", "mipmap", "minify", "perspective"))
def floor_linear_mipmap_nearest(GL, GLU):
    """Receding floor, LINEAR_MIPMAP_NEAREST: bilinear within the nearest level."""
    _floor_scene(GL, GLU, GL.GL_LINEAR_MIPMAP_NEAREST)


@scene(96, 72, tags=("texture", "mipmap", "minify", "perspective"))
def floor_nearest_mipmap_linear(GL, GLU):
    """Receding floor, NEAREST_MIPMAP_LINEAR: nearest texels, blended between two levels."""
    _floor_scene(GL, GLU, GL.GL_NEAREST_MIPMAP_LINEAR)


@scene(96, 72, tags=("texture", "mipmap", "minify", "trilinear", "perspective"))
def floor_linear_mipmap_linear(GL, GLU):
    """Receding floor, LINEAR_MIPMAP_LINEAR (trilinear): smooth all the way to the horizon."""
    _floor_scene(GL, GLU, GL.GL_LINEAR_MIPMAP_LINEAR)


@scene(96, 72, tags=("texture", "mipmap", "trilinear", "perspective", "rotated"))
def floor_rotated_trilinear(GL, GLU):
    """The trilinear floor rolled 30 degrees about the view axis (derivatives on both axes)."""
    _floor_scene(GL, GLU, GL.GL_LINEAR_MIPMAP_LINEAR, roll=30.0)


@scene(96, 72, tags=("texture", "mipmap", "perspective", "rotated"))
def floor_rotated_nearest_mipmap_nearest(GL, GLU):
    """The NEAREST_MIPMAP_NEAREST floor rolled 30 degrees about the view axis."""
    _floor_scene(GL, GLU, GL.GL_NEAREST_MIPMAP_NEAREST, roll=30.0)


@scene(192, 72, tags=("texture", "mipmap", "perspective", "gallery"))
def floor_without_and_with_mipmaps(GL, GLU):
    """The same floor twice: LINEAR without mipmaps (left), LINEAR_MIPMAP_LINEAR (right)."""
    _begin(GL)
    GL.glEnable(GL.GL_TEXTURE_2D)
    levels = _box_levels(_floor_texture())
    for i, filt in enumerate((GL.GL_LINEAR, GL.GL_LINEAR_MIPMAP_LINEAR)):
        _texture(GL, filt)
        _upload_levels(GL, levels)
        _floor_view(GL, GLU, 96, 72)
        GL.glViewport(96 * i, 0, 96, 72)
        _floor(GL)


# --- coloured levels: which level is used -------------------------------------------

def _coloured_floor(GL, GLU, filt=None, setup=None, order=None):
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR if filt is None else filt)
    _upload_levels(GL, _coloured_levels(64), order=order)
    if setup is not None:
        setup()
    GL.glEnable(GL.GL_TEXTURE_2D)
    _floor_view(GL, GLU, 96, 72)
    _floor(GL)


@scene(96, 72, tags=("texture", "mipmap", "lod", "perspective"))
def lod_levels_coloured(GL, GLU):
    """Each level a solid colour (white, red, green, blue, ...): the bands show lambda."""
    _coloured_floor(GL, GLU, GL.GL_NEAREST_MIPMAP_NEAREST)


@scene(96, 72, tags=("texture", "mipmap", "lod", "bias"))
def lod_bias_object(GL, GLU):
    """TEXTURE_LOD_BIAS 1.3 on the texture object: every band moves 1.3 levels nearer."""
    _coloured_floor(GL, GLU, setup=lambda: GL.glTexParameterf(
        GL.GL_TEXTURE_2D, GL.GL_TEXTURE_LOD_BIAS, 1.3))


@scene(96, 72, tags=("texture", "mipmap", "lod", "bias"))
def lod_bias_unit(GL, GLU):
    """TEXTURE_LOD_BIAS -1.2 on the unit (glTexEnv TEXTURE_FILTER_CONTROL): bands recede."""
    _coloured_floor(GL, GLU, setup=lambda: GL.glTexEnvf(
        GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, -1.2))


@scene(96, 72, tags=("texture", "mipmap", "lod", "bias"))
def lod_bias_both(GL, GLU):
    """Object bias 2.1 plus unit bias -0.8: the two add (net +1.3)."""
    def setup():
        GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_LOD_BIAS, 2.1)
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, -0.8)
    _coloured_floor(GL, GLU, GL.GL_NEAREST_MIPMAP_LINEAR, setup=setup)


@scene(96, 72, tags=("texture", "mipmap", "lod", "clamp"))
def lod_min_max(GL, GLU):
    """TEXTURE_MIN_LOD 1.3 and MAX_LOD 3.6: near pixels never use level 0, far never level 4+."""
    def setup():
        GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_LOD, 1.3)
        GL.glTexParameterf(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LOD, 3.6)
    _coloured_floor(GL, GLU, setup=setup)


@scene(96, 72, tags=("texture", "mipmap", "lod", "base_level"))
def lod_base_max_level(GL, GLU):
    """TEXTURE_BASE_LEVEL 1, MAX_LEVEL 3: red is the largest level used, blue the smallest."""
    def setup():
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BASE_LEVEL, 1)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, 3)
    _coloured_floor(GL, GLU, GL.GL_NEAREST_MIPMAP_NEAREST, setup=setup)


@scene(96, 72, tags=("texture", "mipmap", "lod", "order"))
def lod_levels_reverse_order(GL, GLU):
    """Levels uploaded smallest first (6, 5, ..., 0): the texture is the same once complete."""
    _coloured_floor(GL, GLU, order=range(6, -1, -1))


@scene(96, 48, tags=("texture", "mipmap", "lod"))
def lod_ortho_quads(GL, GLU):
    """64-texel coloured-level textures on 19-pixel quads (lambda 1.75), each min filter."""
    ortho(GL, 96, 48)
    _begin(GL, (0.1, 0.1, 0.1))
    GL.glEnable(GL.GL_TEXTURE_2D)
    filters = (GL.GL_NEAREST_MIPMAP_NEAREST, GL.GL_LINEAR_MIPMAP_NEAREST,
               GL.GL_NEAREST_MIPMAP_LINEAR, GL.GL_LINEAR_MIPMAP_LINEAR)
    img = checker(64, 64, 8, (240, 240, 240), (200, 30, 30))
    for i, filt in enumerate(filters):
        _texture(GL, filt)
        lv = _coloured_levels(64)
        lv[0] = img
        lv[1] = np.broadcast_to(LEVEL_COLOURS[1], (32, 32, 3)).copy()
        lv[1][::4, :] = (255, 255, 255)         # stripes: level 1 and 2 differ visibly
        _upload_levels(GL, lv)
        x0 = 3.3 + 23 * i
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, x0, 4.2), (1, 0, x0 + 19, 4.2), (1, 1, x0 + 19, 23.2),
                           (0, 1, x0, 23.2)):
            GL.glTexCoord2f(s, t); GL.glVertex2f(x, y)
        GL.glEnd()
        # The same with a unit bias of +0.5 (lambda 2.25) in the row above.
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, 0.5)
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, x0, 26.6), (1, 0, x0 + 19, 26.6), (1, 1, x0 + 19, 45.6),
                           (0, 1, x0, 45.6)):
            GL.glTexCoord2f(s, t); GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glTexEnvf(GL.GL_TEXTURE_FILTER_CONTROL, GL.GL_TEXTURE_LOD_BIAS, 0.0)


# --- anisotropic filtering -----------------------------------------------------------

def _aniso_texture():
    """64x64 checker with 8-texel squares and red lines along two edges (every repeat)."""
    img = checker(64, 64, 8, (250, 245, 235), (30, 60, 150))
    img[0:2, :] = (220, 60, 30)
    img[:, 0:2] = (220, 60, 30)
    return img


def _aniso_floor(GL, GLU, aniso):
    """A long floor seen at grazing angles through a narrow (22 degree) lens.

    Most of the frame is floor 3 to 20 degrees below the horizon, where a
    pixel's footprint is 3 to 20 times longer than wide, so 2x, 4x and 16x
    anisotropy each keep the checks visible a little further.
    """
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    if aniso is not None:
        # PyOpenGL keeps the EXT token in OpenGL.GL.EXT; the value is fixed (0x84FE).
        GL.glTexParameterf(GL.GL_TEXTURE_2D, MAX_ANISOTROPY_EXT, aniso)
    _upload_levels(GL, _box_levels(_aniso_texture()))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glViewport(0, 0, 96, 72)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(22.0, 96.0 / 72.0, 0.1, 200.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.13, 1.0, 2.0, 0.31, 0.0, -6.3, 0.0, 1.0, 0.0)
    GL.glBegin(GL.GL_QUADS)
    for s, t, x, z in ((0.0, 0.0, -12.1, 2.03), (12.0, 0.0, 11.9, 2.03),
                       (12.0, 60.0, 11.9, -118.1), (0.0, 60.0, -12.1, -118.1)):
        GL.glTexCoord2f(s + 0.013, t + 0.021)
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


@scene(96, 72, tags=("texture", "mipmap", "anisotropic", "perspective"))
def floor_anisotropic_1x(GL, GLU):
    """Grazing trilinear floor without anisotropy: the reference for the 2x, 4x and 16x scenes."""
    _aniso_floor(GL, GLU, None)


@scene(96, 72, tags=("texture", "mipmap", "anisotropic", "perspective"))
def floor_anisotropic_2x(GL, GLU):
    """The grazing floor with TEXTURE_MAX_ANISOTROPY_EXT 2: sharper than 1x further out."""
    _aniso_floor(GL, GLU, 2.0)


@scene(96, 72, tags=("texture", "mipmap", "anisotropic", "perspective"))
def floor_anisotropic_4x(GL, GLU):
    """The grazing floor with TEXTURE_MAX_ANISOTROPY_EXT 4: checks visible further than 2x."""
    _aniso_floor(GL, GLU, 4.0)


@scene(96, 72, tags=("texture", "mipmap", "anisotropic", "perspective"))
def floor_anisotropic_16x(GL, GLU):
    """The grazing floor with TEXTURE_MAX_ANISOTROPY_EXT 16 (the maximum): checks up to the horizon."""
    _aniso_floor(GL, GLU, 16.0)


def _tex1d(GL, filt, values, wrap=None):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MAG_FILTER, filt)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_WRAP_S,
                       GL.GL_CLAMP_TO_EDGE if wrap is None else wrap)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    data = np.asarray(values, np.uint8)
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_LUMINANCE, data.shape[0], 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, data)
    return tex


#: The worked example of docs/texel_centres.md: 4 texels (8, 0, 0, 0) x 30.
TEXEL_CENTRES_1D = (240, 0, 0, 0)


@scene(32, 8, tags=("texture", "1d", "nearest", "linear", "texel_centres", "gallery"))
def texel_centres_1d(GL, GLU):
    """4-texel 1D texture (8,0,0,0)x30 on 12-pixel quads: NEAREST (left), LINEAR (right)."""
    ortho(GL, 32, 8)
    GL.glClearColor(0.0, 0.0, 0.5, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_1D)
    for x0, filt in ((2, GL.GL_NEAREST), (18, GL.GL_LINEAR)):
        _tex1d(GL, filt, TEXEL_CENTRES_1D)
        GL.glBegin(GL.GL_QUADS)
        GL.glTexCoord1f(0.0); GL.glVertex2f(x0, 0)
        GL.glTexCoord1f(1.0); GL.glVertex2f(x0 + 12, 0)
        GL.glTexCoord1f(1.0); GL.glVertex2f(x0 + 12, 8)
        GL.glTexCoord1f(0.0); GL.glVertex2f(x0, 8)
        GL.glEnd()


@scene(96, 72, tags=("texture", "1d", "mipmap", "perspective"))
def floor_1d_mipmapped(GL, GLU):
    """A 1D stripe texture with coloured levels, trilinear, on the receding floor (s across)."""
    _begin(GL)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    levels = []
    n, i = 32, 0
    while n >= 1:
        row = np.broadcast_to(LEVEL_COLOURS[i % len(LEVEL_COLOURS)], (1, n, 3)).copy()
        row[0, ::4] = (20, 20, 20)
        levels.append(row)
        n //= 2
        i += 1
    _upload_levels(GL, levels, target=GL.GL_TEXTURE_1D)
    GL.glEnable(GL.GL_TEXTURE_1D)
    _floor_view(GL, GLU, 96, 72, roll=20.0)
    GL.glBegin(GL.GL_QUADS)
    for s, x, z in ((0.0, -3.0, 1.5), (6.0, 3.0, 1.5), (6.0, 3.0, -30.0), (0.0, -3.0, -30.0)):
        GL.glTexCoord1f(s); GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


# --- completeness --------------------------------------------------------------------

def _shaded_floor(GL, GLU):
    """The floor with per-vertex colours: what an incomplete texture leaves visible."""
    _floor_view(GL, GLU, 96, 72)
    GL.glBegin(GL.GL_QUADS)
    for (s, t, x, z), c in zip(((0, 0, -3.0, 1.5), (8, 0, 3.0, 1.5), (8, 24, 3.0, -30.0),
                                (0, 24, -3.0, -30.0)),
                               ((0.9, 0.3, 0.2), (0.2, 0.8, 0.3), (0.2, 0.3, 0.9), (0.9, 0.9, 0.2))):
        GL.glColor3f(*c)
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


@scene(96, 72, tags=("texture", "mipmap", "incomplete"))
def incomplete_missing_level(GL, GLU):
    """A mipmap filter with level 3 missing: the texture is incomplete, the floor keeps its colours."""
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    levels = _box_levels(_floor_texture())
    _upload_levels(GL, levels, order=[i for i in range(len(levels)) if i != 3])
    GL.glEnable(GL.GL_TEXTURE_2D)
    _shaded_floor(GL, GLU)


@scene(96, 72, tags=("texture", "mipmap", "incomplete"))
def incomplete_wrong_size(GL, GLU):
    """Level 2 is 15x16 instead of 16x16: incomplete, so texturing is off; left half complete."""
    _begin(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    levels = _box_levels(_floor_texture())
    bad = list(levels)
    bad[2] = np.ascontiguousarray(levels[2][:, :15])
    GL.glEnable(GL.GL_TEXTURE_2D)
    for i, lv in enumerate((levels, bad)):
        _texture(GL, GL.GL_NEAREST_MIPMAP_LINEAR)
        _upload_levels(GL, lv)
        GL.glScissor(48 * i, 0, 48, 72)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        _shaded_floor(GL, GLU)
    GL.glDisable(GL.GL_SCISSOR_TEST)


@scene(96, 72, tags=("texture", "mipmap", "incomplete"))
def incomplete_fixed_by_max_level(GL, GLU):
    """Only levels 0-2 defined, then MAX_LEVEL 2: complete again (left incomplete, right fixed)."""
    _begin(GL)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    levels = _coloured_levels(64)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_SCISSOR_TEST)
    for i in range(2):
        _texture(GL, GL.GL_LINEAR_MIPMAP_NEAREST)
        _upload_levels(GL, levels, order=(0, 1, 2))
        if i:
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, 2)
        GL.glScissor(48 * i, 0, 48, 72)
        _shaded_floor(GL, GLU)
    GL.glDisable(GL.GL_SCISSOR_TEST)


# --- GLU and automatic mipmaps ---------------------------------------------------------

def _npot_image():
    """100x37 RGB image: diagonal colour stripes (not a power of two in either size)."""
    yy, xx = np.mgrid[0:37, 0:100]
    idx = ((xx + 2 * yy) // 7) % 16
    return np.ascontiguousarray(PALETTE16[idx])


@scene(96, 72, tags=("texture", "mipmap", "glu", "perspective"))
def floor_glu_build2d_mipmaps(GL, GLU):
    """gluBuild2DMipmaps of a 100x37 image (rescaled to 128x32), trilinear on the floor."""
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, 100, 37, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                          _npot_image().tobytes())
    GL.glEnable(GL.GL_TEXTURE_2D)
    _floor_view(GL, GLU, 96, 72)
    _floor(GL, 3.0, 12.0)


@scene(96, 72, tags=("texture", "mipmap", "glu", "1d"))
def floor_glu_build1d_mipmaps(GL, GLU):
    """gluBuild1DMipmaps of a 37-texel ramp (scaled to 32), trilinear, s across a rolled floor."""
    _begin(GL)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_1D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_1D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    ramp = np.ascontiguousarray(PALETTE16[(np.arange(37) // 3) % 16])
    GLU.gluBuild1DMipmaps(GL.GL_TEXTURE_1D, GL.GL_RGB, 37, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                          ramp.tobytes())
    GL.glEnable(GL.GL_TEXTURE_1D)
    _floor_view(GL, GLU, 96, 72, roll=-25.0)
    GL.glBegin(GL.GL_QUADS)
    for s, x, z in ((0.0, -3.0, 1.5), (4.0, 3.0, 1.5), (4.0, 3.0, -30.0), (0.0, -3.0, -30.0)):
        GL.glTexCoord1f(s); GL.glVertex3f(x, 0.0, z)
    GL.glEnd()


@scene(96, 72, tags=("texture", "mipmap", "generate_mipmap", "perspective"))
def floor_generate_mipmap(GL, GLU):
    """GL_GENERATE_MIPMAP set, then only level 0 uploaded (and patched): levels come for free."""
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    img = _floor_texture()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 64, 64, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    # A sub-image change of the base level regenerates the chain again.
    patch = np.ascontiguousarray(np.broadcast_to(np.array([40, 200, 60], np.uint8), (16, 16, 3)))
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 8, 8, 16, 16, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, patch)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _floor_view(GL, GLU, 96, 72)
    _floor(GL)


@scene(96, 72, tags=("texture", "mipmap", "npot", "generate_mipmap", "perspective"))
def floor_npot_generated(GL, GLU):
    """A 100x37 (non-power-of-two) texture, GL_GENERATE_MIPMAP chain 50x18 ... 1x1, trilinear."""
    _begin(GL)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 100, 37, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    _npot_image())
    GL.glEnable(GL.GL_TEXTURE_2D)
    _floor_view(GL, GLU, 96, 72, roll=12.0)
    _floor(GL, 3.0, 12.0)


@scene(64, 64, tags=("texture", "npot", "wrap", "linear"))
def npot_repeat(GL, GLU):
    """A 6x5 texture repeated 3.3 x 2.7 times with REPEAT, NEAREST (bottom) and LINEAR (top)."""
    ortho(GL, 64, 64)
    _begin(GL, (0.1, 0.1, 0.1))
    GL.glEnable(GL.GL_TEXTURE_2D)
    idx = (np.arange(5)[:, None] * 6 + np.arange(6)[None, :]) % 16
    img = np.ascontiguousarray(PALETTE16[idx])
    for i, filt in enumerate((GL.GL_NEAREST, GL.GL_LINEAR)):
        _texture(GL, filt, mag=filt)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 6, 5, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
        y0 = 1.3 + 32 * i
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((-0.13, -0.21, 1.2, y0), (3.17, -0.21, 62.7, y0),
                           (3.17, 2.49, 62.7, y0 + 29.4), (-0.13, 2.49, 1.2, y0 + 29.4)):
            GL.glTexCoord2f(s, t); GL.glVertex2f(x, y)
        GL.glEnd()


@scene(96, 72, tags=("texture", "mipmap", "sphere", "glu"))
def sphere_mipmapped(GL, GLU):
    """A gluSphere with a 64x64 checker, LINEAR_MIPMAP_LINEAR: the cells shrink without aliasing."""
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    _texture(GL, GL.GL_LINEAR_MIPMAP_LINEAR)
    img = checker(64, 64, 2, (250, 240, 210), (160, 30, 40))
    _upload_levels(GL, _box_levels(img))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glViewport(0, 0, 96, 72)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 96 / 72, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.07, -0.03, -5.0)
    GL.glRotatef(-63.0, 1.0, 0.0, 0.0)
    GL.glRotatef(21.0, 0.0, 0.0, 1.0)
    q = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(q, GL.GL_TRUE)
    GLU.gluSphere(q, 1.6, 24, 16)
    GLU.gluDeleteQuadric(q)


def _volume(w, h, d, seed):
    """A smooth RGB volume with some fine detail (so every level differs)."""
    z, y, x = np.mgrid[0:d, 0:h, 0:w].astype(np.float64)
    rng = np.random.default_rng(seed)
    r = 0.5 + 0.5 * np.sin(x * 0.9 + z * 0.4)
    g = 0.5 + 0.5 * np.cos(y * 1.3 - z * 0.7)
    b = rng.random((d, h, w))
    return (np.stack([r, g, b], -1) * 255).round().astype(np.uint8)


@scene(96, 64, tags=("texture", "mipmap", "texture_3d", "glu"))
def glu_build_3d_mipmaps(GL, GLU):
    """gluBuild3DMipmaps of a 16^3 and a 12x10x6 (rescaled) volume, and gluBuild3DMipmapLevels 1..3, minified trilinearly."""
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 96, 0, 64, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glEnable(GL.GL_TEXTURE_3D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    cases = ((16, 16, 16, None), (12, 10, 6, None), (16, 16, 16, (1, 1, 3)))
    for i, (w, h, d, lv) in enumerate(cases):
        GL.glBindTexture(GL.GL_TEXTURE_3D, GL.glGenTextures(1))
        data = _volume(w, h, d, i)
        if lv is None:
            GLU.gluBuild3DMipmaps(GL.GL_TEXTURE_3D, GL.GL_RGB, w, h, d, GL.GL_RGB,
                                  GL.GL_UNSIGNED_BYTE, data)
        else:
            GLU.gluBuild3DMipmapLevels(GL.GL_TEXTURE_3D, GL.GL_RGB, w, h, d, GL.GL_RGB,
                                       GL.GL_UNSIGNED_BYTE, *lv, data)
            GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_BASE_LEVEL, 1)
            GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MAX_LEVEL, 3)
        GL.glTexParameteri(GL.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
        x0 = 2 + 32 * i
        GL.glBegin(GL.GL_QUADS)             # repeats 3x across 28 pixels: minified
        for s, t, x, y in ((0, 0, x0, 2), (3, 0, x0 + 28, 2), (3, 3, x0 + 28, 30), (0, 3, x0, 30)):
            GL.glTexCoord3f(s, t, 0.3 + 0.1 * s)
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glBegin(GL.GL_QUADS)             # and 1:1-ish above
        for s, t, x, y in ((0, 0, x0, 34), (1, 0, x0 + 28, 34), (1, 1, x0 + 28, 62), (0, 1, x0, 62)):
            GL.glTexCoord3f(s, t, 0.6)
            GL.glVertex2f(x, y)
        GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_3D)
