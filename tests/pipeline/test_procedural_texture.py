"""Procedural textures evaluated per fragment (GL_TEXGL_procedural_texture, texgl/gl/procedural.py).

A unit bound to a procedural texture computes its texel with the pattern
kernels at the fragment's (s, t, r) / q (texgl/pipeline/kernels/procedural.py).
Point evaluation must equal texgl.procedural's functions; band limiting must
alias less than the same function baked to a mipmapped 3D texture; the
value enters the texture environment like a texel of its base format
(spec 3.8.13, table 3.15 of GL 1.5); bad calls are GL errors that change nothing.
"""

import numpy as np
import pytest

import texgl
from texgl import api, procedural as pt
from texgl.GL import *  # noqa: F403
from texgl.GLU import gluLookAt, gluPerspective
from texgl.errors import GLError
from texgl.pipeline.modes import TextureTarget

N = 64


def _ctx(n=N):
    ctx = texgl.Context(n, n)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    return ctx


def _procedural(target, pattern, minf=GL_NEAREST, **options):
    tex = glGenTextures(1)
    glBindTexture(target, tex)
    glTexParameteri(target, GL_TEXTURE_PROCEDURAL_TEXGL,
                    getattr(texgl.GL, f"GL_PROCEDURAL_{pattern.upper()}_TEXGL"))
    for k, v in options.items():
        name = {"noise": "NOISE_AMOUNT"}.get(k, k.upper())
        glTexParameterf(target, getattr(texgl.GL, f"GL_PROCEDURAL_{name}_TEXGL"), v)
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, minf)
    glEnable(target)
    return tex


def _quad(tc, z=None):
    """A window-filling quad with texture coordinates (s, t) spanning tc = (s0, t0, s1, t1)."""
    s0, t0, s1, t1 = tc
    glBegin(GL_QUADS)
    for (s, t), (x, y) in zip(((s0, t0), (s1, t0), (s1, t1), (s0, t1)),
                              ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        if z is None:
            glTexCoord2f(s, t)
        else:
            glTexCoord3f(s, t, z)
        glVertex2f(x, y)
    glEnd()


def _centres(n, tc):
    """Texture coordinates of the pixel centres, top row first (as image() returns them)."""
    s0, t0, s1, t1 = tc
    u = (np.arange(n) + 0.5) / n
    s = s0 + (s1 - s0) * u
    t = (t0 + (t1 - t0) * u)[::-1]
    return np.meshgrid(s, t)


@pytest.mark.parametrize("pattern,options", [
    ("wood", dict(frequency=8.0)),
    ("wood", dict(frequency=6.0, noise=0.3, seed=3)),
    ("block", dict(frequency=5.0, noise=0.2)),
    ("checker", dict(frequency=4.0)),
    ("marble", dict(frequency=2.0, noise=0.5)),
    ("turbulence", dict(octaves=4)),
    ("noise", {}),
])
def test_point_evaluation_is_the_pattern_at_the_fragment(pattern, options):
    # NEAREST minification: the exact function at (s, t, r) (kernels/procedural.py).
    ctx = _ctx()
    _procedural(GL_TEXTURE_3D, pattern, **options)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    tc = (0.1, 0.05, 0.9, 0.95)
    _quad(tc, z=0.35)
    s, t = _centres(N, tc)
    ref = pt.evaluate(pattern, s, t, 0.35, **options)
    if pattern == "noise":
        ref = 0.5 + 0.5 * ref
    got = ctx.image()[..., 0] / 255.0
    off = np.abs(got - np.clip(ref, 0, 1)) > 1.0 / 255 + 1e-9
    # Only fragments within float32 interpolation error of a ring/block edge may differ.
    assert off.mean() <= 0.005, off.mean()


def test_colour_map_gives_the_base_format_and_values():
    # An RGB colour map: REPLACE takes the texel's RGB and keeps the fragment's
    # alpha (RGB base, spec 3.8.13 table 3.22).
    ctx = _ctx()
    stops = pt.colormap_stops("wood")
    _procedural(GL_TEXTURE_2D, "wood", frequency=8.0)
    glProceduralColormapTEXGL(GL_TEXTURE_2D, stops[0], stops[1])
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_PROCEDURAL_COLORMAP_STOPS_TEXGL) == 3
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glColor4f(1, 1, 1, 0.5)
    tc = (0, 0, 1, 1)
    _quad(tc)
    s, t = _centres(N, tc)
    ref = pt.colormap(pt.wood(s, t, 0.0, frequency=8.0), "wood")
    img = ctx.image()
    assert np.mean(np.abs(img[..., :3] / 255.0 - ref) > 1.0 / 255 + 1e-9) <= 0.005
    assert np.all(img[..., 3] == 128)


def test_rgba_colour_map_replaces_alpha_and_modulate_multiplies():
    ctx = _ctx()
    _procedural(GL_TEXTURE_2D, "checker", frequency=2.0)
    glProceduralColormapTEXGL(GL_TEXTURE_2D, [0.0, 1.0], [[1, 0, 0, 0.25], [0, 1, 0, 1.0]])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor4f(0.5, 0.5, 0.5, 1.0)
    _quad((0, 0, 1, 1))
    img = ctx.image().astype(int)
    # checker(s, t) with f = 2: the bottom-left quarter (floor sum 0) is value 0 = red.
    assert tuple(img[N - 4, 4]) == (128, 0, 0, 64)
    assert tuple(img[N - 4, N - 4]) == (0, 128, 0, 255)


def test_wrap_repeat_tiles_and_clamp_to_border_gives_the_border():
    ctx = _ctx()
    _procedural(GL_TEXTURE_2D, "wood", frequency=5.0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    _quad((0, 0, 2, 2))
    img = ctx.image()[..., 0]
    h = N // 2
    assert np.array_equal(img[:h, :h], img[h:, h:])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [0.0, 0.0, 1.0, 1.0])
    glClear(GL_COLOR_BUFFER_BIT)
    _quad((0, 0, 2, 2))
    img = ctx.image()
    assert np.all(img[:, h + 1:, 2] == 255) and np.all(img[:, h + 1:, 0] == 0)
    assert np.array_equal(img[:, :h - 1, 0], img[:, :h - 1, 2])      # luminance inside


def _floor(n, pattern, options, mode):
    """A receding textured floor (strong minification) drawn with the pattern
    procedural ('point' or 'filtered') or baked to a mipmapped 64^3 texture."""
    ctx = _ctx(n)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(50, 1, 0.1, 100)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 1, 3, 0, 0, -6, 0, 1, 0)
    if mode == "baked":
        glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        for level, img in enumerate(pt.solid_mipmaps(pattern, 64, **options)):
            d, h, w = img.shape[:3]
            glTexImage3D(GL_TEXTURE_3D, level, GL_LUMINANCE, w, h, d, 0, GL_LUMINANCE,
                         GL_UNSIGNED_BYTE, img)
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
        glEnable(GL_TEXTURE_3D)
    else:
        _procedural(GL_TEXTURE_3D, pattern,
                    GL_NEAREST if mode == "point" else GL_LINEAR_MIPMAP_LINEAR, **options)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glBegin(GL_QUADS)
    for x, z in ((-4, 2), (4, 2), (4, -30), (-4, -30)):
        glTexCoord3f(x / 8 + 0.5, z / 8, 0.3)
        glVertex3f(x, 0, z)
    glEnd()
    return ctx.image()[..., 0] / 255.0


@pytest.mark.parametrize("pattern,options", [
    ("wood", dict(frequency=16.0)),
    ("wood", dict(frequency=16.0, noise=0.3)),
    ("block", dict(frequency=10.0, noise=0.2)),
    ("marble", dict(frequency=3.0)),
])
def test_band_limited_pattern_aliases_less_than_the_baked_mipmapped_texture(pattern, options):
    # The reference is the pattern supersampled 8 x 8 per pixel (box filter).
    n = 64
    truth = _floor(8 * n, pattern, options, "point").reshape(n, 8, n, 8).mean(axis=(1, 3))
    rms = {m: np.sqrt(np.mean((_floor(n, pattern, options, m) - truth) ** 2))
           for m in ("point", "filtered", "baked")}
    assert rms["filtered"] < rms["baked"], rms
    assert rms["filtered"] < rms["point"], rms


def test_magnified_band_limited_pattern_is_the_point_value():
    # Under magnification the footprint is a small fraction of a ring: the
    # filtered edges ramp over under a pixel, so nearly every pixel is exact.
    ctx = _ctx()
    _procedural(GL_TEXTURE_2D, "wood", GL_LINEAR_MIPMAP_LINEAR, frequency=8.0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    tc = (0.3, 0.3, 0.5, 0.5)
    _quad(tc)
    s, t = _centres(N, tc)
    got = ctx.image()[..., 0] / 255.0
    assert np.mean(np.abs(got - pt.wood(s, t, 0.0, frequency=8.0)) > 0.02) < 0.06


def test_lod_bias_widens_the_footprint():
    # Spec 3.8.8: the bias adds to lambda, i.e. scales the footprint by 2^bias.
    # A footprint of many rings averages the square wave to 1/2.
    ctx = _ctx()
    _procedural(GL_TEXTURE_2D, "wood", GL_LINEAR_MIPMAP_LINEAR, frequency=8.0)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 12.0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    _quad((0, 0, 1, 1))
    img = ctx.image()[..., 0].astype(int)
    assert np.all(np.abs(img - 128) <= 2)


def test_a_procedural_unit_combines_with_an_image_unit():
    # Unit 0: a 1x1 luminance image of 0.5 (REPLACE); unit 1: procedural checker, MODULATE.
    ctx = _ctx()
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 bytes([128]))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glActiveTexture(GL_TEXTURE1)
    _procedural(GL_TEXTURE_2D, "checker", frequency=2.0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glBegin(GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                              ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        glMultiTexCoord2f(GL_TEXTURE0, s, t)
        glMultiTexCoord2f(GL_TEXTURE1, s, t)
        glVertex2f(x, y)
    glEnd()
    img = ctx.image()[..., 0].astype(int)
    assert img[N - 4, 4] == 0 and img[N - 4, N - 4] == 128


def test_texgen_and_the_texture_matrix_feed_the_pattern():
    # OBJECT_LINEAR s = x, t = y; the texture matrix maps [-1, 1] to [0, 1].
    ctx = _ctx()
    _procedural(GL_TEXTURE_2D, "wood", frequency=8.0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    for coord in (GL_S, GL_T):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glEnable(GL_TEXTURE_GEN_S if coord == GL_S else GL_TEXTURE_GEN_T)
    glMatrixMode(GL_TEXTURE)
    glTranslatef(0.5, 0.5, 0)
    glScalef(0.5, 0.5, 1)
    glMatrixMode(GL_MODELVIEW)
    _quad((0, 0, 0, 0))
    s, t = _centres(N, (0, 0, 1, 1))
    got = ctx.image()[..., 0] / 255.0
    assert np.mean(np.abs(got - pt.wood(s, t, 0.0, frequency=8.0)) > 0.01) <= 0.005


# --- errors (GL_TEXGL_procedural_texture) ---------------------------------------------

def _error_of(call):
    try:
        call()
    except GLError as e:
        return e.err
    return glGetError()


def test_bad_calls_are_gl_errors_and_change_nothing():
    _ctx()
    tex = _procedural(GL_TEXTURE_2D, "wood", frequency=8.0)
    assert _error_of(lambda: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_PROCEDURAL_TEXGL,
                                             GL_LINEAR)) == GL_INVALID_ENUM
    assert _error_of(lambda: glTexParameterf(GL_TEXTURE_2D, GL_PROCEDURAL_FREQUENCY_TEXGL,
                                             -1.0)) == GL_INVALID_VALUE
    assert _error_of(lambda: glTexParameterf(GL_TEXTURE_2D, GL_PROCEDURAL_OCTAVES_TEXGL,
                                             1.5)) == GL_INVALID_VALUE
    assert _error_of(lambda: glTexParameterf(GL_TEXTURE_2D, GL_PROCEDURAL_SCALE_TEXGL,
                                             float("nan"))) == GL_INVALID_VALUE
    assert _error_of(lambda: glTexParameteri(GL_TEXTURE_2D, GL_PROCEDURAL_COLORMAP_STOPS_TEXGL,
                                             2)) == GL_INVALID_ENUM
    assert _error_of(lambda: glProceduralColormapTEXGL(GL_TEXTURE_2D, [1.0, 0.0],
                                                       [[0.0], [1.0]])) == GL_INVALID_VALUE
    assert _error_of(lambda: glProceduralColormapTEXGL(GL_TEXTURE_2D, [0.0, 1.0],
                                                       [[0.0], [2.0]])) == GL_INVALID_VALUE
    assert _error_of(lambda: glProceduralColormapTEXGL(GL_TEXTURE_CUBE_MAP, [0.0], [[1.0]])) \
        == GL_INVALID_ENUM
    glBindTexture(GL_TEXTURE_CUBE_MAP, glGenTextures(1))
    assert _error_of(lambda: glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_PROCEDURAL_TEXGL,
                                             GL_PROCEDURAL_WOOD_TEXGL)) == GL_INVALID_ENUM
    glBindTexture(GL_TEXTURE_2D, tex)
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_PROCEDURAL_TEXGL) == \
        GL_PROCEDURAL_WOOD_TEXGL
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_PROCEDURAL_FREQUENCY_TEXGL) == 8.0
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_PROCEDURAL_OCTAVES_TEXGL) == 4
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_PROCEDURAL_COLORMAP_STOPS_TEXGL) == 0
    assert glGetError() == GL_NO_ERROR


def test_unset_options_read_as_the_patterns_defaults_and_none_returns_to_images():
    ctx = _ctx()
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    assert glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_PROCEDURAL_TEXGL) == GL_NONE
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_PROCEDURAL_TEXGL, GL_PROCEDURAL_MARBLE_TEXGL)
    assert glGetTexParameterfv(GL_TEXTURE_3D, GL_PROCEDURAL_SCALE_TEXGL) == 3.0
    assert glGetTexParameterfv(GL_TEXTURE_3D, GL_PROCEDURAL_NOISE_AMOUNT_TEXGL) == \
        pytest.approx(0.6)
    obj = ctx.state.texture.bound(TextureTarget.TEXTURE_3D)
    assert obj.is_complete                       # complete without images
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_PROCEDURAL_TEXGL, GL_NONE)
    assert not obj.is_complete                   # back to its (missing) images


# --- the Pythonic API ------------------------------------------------------------------

def test_pythonic_procedural_texture_draws_the_pattern():
    r = api.Renderer(N, N)
    wood = r.procedural_texture("wood", colormap="wood", frequency=8, antialias=False)
    assert wood.format == "rgb" and wood.dims == 3
    tc = (0.0, 0.0, 1.0, 1.0)
    r.draw("quads", [[-1, -1], [1, -1], [1, 1], [-1, 1]],
           texcoords=[[0, 0, 0.5], [1, 0, 0.5], [1, 1, 0.5], [0, 1, 0.5]], texture=wood,
           env="replace")
    s, t = _centres(N, tc)
    ref = pt.colormap(pt.wood(s, t, 0.5, frequency=8), "wood")
    assert np.mean(np.abs(r.image()[..., :3] / 255.0 - ref) > 1.0 / 255 + 1e-9) <= 0.005


@pytest.mark.parametrize("kwargs,error,text", [
    (dict(pattern="wod"), ValueError, "block, checker, fbm"),
    (dict(pattern="wood", frequency=-1), ValueError, "frequency"),
    (dict(pattern="wood", colour=1), TypeError, "frequency, noise, seed"),
    (dict(pattern="wood", colormap="blue"), ValueError, "'marble'"),
    (dict(pattern="wood", dims=4), ValueError, "1, 2 or 3"),
    (dict(pattern="wood", wrap="tile"), ValueError, "clamp_to_edge"),
    (dict(pattern="noise", seed=2**40), ValueError, "seed"),
])
def test_pythonic_procedural_texture_errors_name_the_choices(kwargs, error, text):
    r = api.Renderer(8, 8)
    with pytest.raises(error, match=text):
        r.procedural_texture(**kwargs)


def test_pythonic_procedural_texture_has_no_mipmaps_to_build():
    r = api.Renderer(8, 8)
    tex = r.procedural_texture("checker", dims=2)
    with pytest.raises(TypeError, match="no images"):
        tex.generate_mipmaps()
    assert tex.levels == [] and tex.nbytes == 0
    assert tex.set_filter("nearest") is tex and not tex.antialias
