"""The Pythonic API: texgl for people who do not think in GL enums.

Keyword strings instead of enums, NumPy arrays in and out, and errors that
name the valid choices.  It drives the same core as ``texgl.GL`` (each method
is a few GL calls), so everything it draws is exactly what the GL would.

It never draws a silently different image:

* a mipmap filter ('linear_mipmap_linear', ...) builds the mipmaps
  (``glGenerateMipmap``) unless told ``mipmaps=False``, which is then an
  error instead of an incomplete (white) texture;
* integer images of any width are normalised by their type's range (uint8
  by 255, uint16 by 65535, int16 by 32767, ... as the GL converts them);
* a Texture belongs to the Renderer that made it; another Renderer rejects it;
* every bad argument is a TypeError or ValueError naming the method, the
  argument and the valid choices (:func:`choices` lists them by kind).

Examples
--------
>>> import numpy as np
>>> from texgl import api
>>> r = api.Renderer(64, 64)
>>> checker = (np.indices((8, 8)).sum(0) % 2 * 255).astype(np.uint8)
>>> tex = r.texture(checker, format="luminance", filter="nearest", wrap="repeat")
>>> r.clear((0.0, 0.0, 0.0, 1.0))
>>> r.draw("quads", [[-1, -1], [1, -1], [1, 1], [-1, 1]],
...        texcoords=[[0, 0], [2, 0], [2, 2], [0, 2]], texture=tex)
>>> r.image().shape
(64, 64, 4)
"""

from __future__ import annotations

import os

import numpy as np

from . import GL as _gl
from .context import Context

__all__ = ["Renderer", "Texture", "ProceduralTexture", "choices"]


def _table(prefix_pairs):
    return {name: getattr(_gl, "GL_" + name.upper()) for name in prefix_pairs}


_WRAPS = _table(["repeat", "clamp", "clamp_to_edge", "clamp_to_border", "mirrored_repeat"])
_FILTERS = _table(["nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
                   "nearest_mipmap_linear", "linear_mipmap_linear"])
_ENV_MODES = _table(["replace", "modulate", "decal", "blend", "add"])
_FORMATS = _table(["alpha", "luminance", "luminance_alpha", "intensity", "rgb", "rgba"])
_PRIMITIVES = _table(["points", "lines", "line_loop", "line_strip", "triangles",
                      "triangle_strip", "triangle_fan", "quads", "quad_strip", "polygon"])
_BLEND_FACTORS = _table(["zero", "one", "src_color", "one_minus_src_color", "dst_color",
                         "one_minus_dst_color", "src_alpha", "one_minus_src_alpha", "dst_alpha",
                         "one_minus_dst_alpha", "constant_color", "one_minus_constant_color",
                         "constant_alpha", "one_minus_constant_alpha", "src_alpha_saturate"])
_COMPARE = _table(["never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"])
_CAPABILITIES = _table(["depth_test", "blend", "alpha_test", "scissor_test", "cull_face",
                        "fog", "stencil_test", "lighting", "normalize", "color_material"])
# texgl's extension: the lighting equation per fragment (kernels/perpixel.py).
_CAPABILITIES["per_pixel_lighting"] = _gl.GL_PER_FRAGMENT_LIGHTING_TEXGL
_FACES = _table(["front", "back", "front_and_back"])
# Client formats by component count, for images given without a format.
_BY_COMPONENTS = {1: "luminance", 2: "luminance_alpha", 3: "rgb", 4: "rgba"}


def choices(kind: str) -> list[str]:
    """The valid keyword strings of ``kind``.

    Parameters
    ----------
    kind : {'wrap', 'filter', 'env', 'format', 'primitive', 'blend', 'compare', 'capability', 'face'}

    Raises
    ------
    ValueError
        For another kind (the message lists the kinds).
    """
    if not isinstance(kind, str):
        raise TypeError(f"choices: kind must be a string, one of {', '.join(_KINDS)}; "
                        f"got {type(kind).__name__}")
    if kind not in _KINDS:
        raise ValueError(f"choices: unknown kind {kind!r}; the kinds are {', '.join(_KINDS)}")
    return sorted(_KINDS[kind])


def _pick(kind: str, value, where: str = "texgl.api", arg: str | None = None) -> int:
    table = _KINDS[kind]
    arg = arg or kind
    if not isinstance(value, str):
        raise TypeError(f"{where}: {arg} must be a string, one of {', '.join(sorted(table))}; "
                        f"got {type(value).__name__} {value!r}")
    key = value.strip().lower().replace("-", "_").replace(" ", "_")
    if key not in table:
        raise ValueError(f"{where}: unknown {arg} {value!r}; valid choices are "
                         f"{', '.join(sorted(table))}")
    return table[key]


_MIPMAP_FILTERS = {"nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear",
                   "linear_mipmap_linear"}


def _key(value) -> str:
    return value.strip().lower().replace("-", "_").replace(" ", "_")


def _numeric(where: str, arg: str, value, shape_text: str) -> np.ndarray:
    """``value`` as a float32 array, or a TypeError naming the argument."""
    try:
        a = np.asarray(value)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{where}: {arg} must be numbers shaped {shape_text} ({e})") from None
    if a.dtype.kind not in "biuf":
        raise TypeError(f"{where}: {arg} must be numbers shaped {shape_text}, "
                        f"got an array of {a.dtype}")
    return a.astype(np.float32)


def _check_renderer(where: str, texture, renderer) -> None:
    if not isinstance(texture, Texture):
        raise TypeError(f"{where}: texture must be a Texture made by Renderer.texture() "
                        f"(or None), got {type(texture).__name__} {texture!r}")
    if texture.renderer is not renderer:
        raise ValueError(f"{where}: {texture!r} belongs to another Renderer; each Renderer "
                         "has its own textures (upload the image again with this one's "
                         "texture())")


_KINDS = {"wrap": _WRAPS, "filter": _FILTERS, "env": _ENV_MODES, "format": _FORMATS,
          "primitive": _PRIMITIVES, "blend": _BLEND_FACTORS, "compare": _COMPARE,
          "capability": _CAPABILITIES, "face": _FACES}


class Texture:
    """A 2D texture object of a :class:`Renderer`.

    Attributes
    ----------
    name : int
        The GL texture name.
    width, height : int
        Size of level 0.
    format : str
        Base internal format ('rgba', 'luminance', ...).
    """

    def __init__(self, renderer: "Renderer", name: int, width: int, height: int, format: str):
        self.renderer = renderer
        self.name = int(name)
        self.width, self.height, self.format = width, height, format
        self.mipmapped = False

    #: The GL target the texture is bound to.
    _target = _gl.GL_TEXTURE_2D

    def _bind(self):
        self.renderer.context.make_current()
        _gl.glBindTexture(self._target, self.name)

    def set_wrap(self, s: str = "repeat", t: str | None = None) -> "Texture":
        """Wrap modes for s and t ('repeat', 'clamp', 'clamp_to_edge', 'clamp_to_border',
        'mirrored_repeat'); ``t`` defaults to ``s``."""
        ws = _pick("wrap", s, "Texture.set_wrap", "s")
        wt = _pick("wrap", s if t is None else t, "Texture.set_wrap", "t")
        self._bind()
        _gl.glTexParameteri(self._target, _gl.GL_TEXTURE_WRAP_S, ws)
        _gl.glTexParameteri(self._target, _gl.GL_TEXTURE_WRAP_T, wt)
        return self

    def set_filter(self, min: str = "linear", mag: str | None = None, *,
                   mipmaps: bool | None = None) -> "Texture":
        """Minification and magnification filters; ``mag`` defaults to the
        non-mipmap part of ``min``.

        A mipmap ``min`` filter needs mipmaps: unless ``mipmaps=False`` they are
        generated now (:meth:`generate_mipmaps`) if the texture has none;
        with ``mipmaps=False`` and none present it is a ValueError (the GL
        would silently turn texturing off for an incomplete texture).
        """
        where = "Texture.set_filter"
        mn = _pick("filter", min, where, "min")
        if mag is None:
            mag = "linear" if _key(min).startswith("linear") else "nearest"
        mg = _pick("filter", mag, where, "mag")
        if _key(mag) not in ("nearest", "linear"):
            raise ValueError(f"{where}: mag must be 'nearest' or 'linear' (magnification "
                             f"has no mipmaps), not {mag!r}")
        if mipmaps not in (None, True, False):
            raise TypeError(f"{where}: mipmaps must be True, False or None, got {mipmaps!r}")
        if _key(min) in _MIPMAP_FILTERS and not self.mipmapped:
            if mipmaps is False:
                raise ValueError(f"{where}: min filter {min!r} samples mipmaps and this texture "
                                 "has none: pass mipmaps=True (or leave it out) to build them, "
                                 "or use 'nearest' or 'linear'")
            self.generate_mipmaps()
        self._bind()
        _gl.glTexParameteri(self._target, _gl.GL_TEXTURE_MIN_FILTER, mn)
        _gl.glTexParameteri(self._target, _gl.GL_TEXTURE_MAG_FILTER, mg)
        return self

    def generate_mipmaps(self) -> "Texture":
        """Build every mipmap level from level 0 (``glGenerateMipmap``, softpipe's filter)."""
        self._bind()
        _gl.glGenerateMipmap(self._target)
        self.mipmapped = True
        return self

    def set_border_color(self, rgba) -> "Texture":
        """The border colour (4 floats in [0, 1]) used by 'clamp' and 'clamp_to_border'."""
        color = _vec4(rgba, "Texture.set_border_color", "rgba")
        self._bind()
        _gl.glTexParameterfv(self._target, _gl.GL_TEXTURE_BORDER_COLOR, color)
        return self

    @property
    def levels(self) -> list[tuple[int, int]]:
        """(width, height) of every defined mipmap level, from level 0."""
        self._bind()
        out = []
        for level in range(32):
            w = int(_gl.glGetTexLevelParameteriv(self._target, level, _gl.GL_TEXTURE_WIDTH))
            if w == 0:
                break
            h = int(_gl.glGetTexLevelParameteriv(self._target, level, _gl.GL_TEXTURE_HEIGHT))
            out.append((w, h))
        return out

    @property
    def level_nbytes(self) -> list[int]:
        """Bytes stored per level (texels x bytes per texel of the stored format)."""
        obj = self.renderer.context.state.texture.objects[self.name]
        return [obj.faces[0][level].nbytes for level in sorted(obj.faces[0])]

    @property
    def nbytes(self) -> int:
        """Total bytes of all levels: a full mip chain costs about 1/3 more than level 0."""
        return sum(self.level_nbytes)

    def __repr__(self):
        return f"<texgl.api.Texture {self.name}: {self.width}x{self.height} {self.format}>"


_PROCEDURAL_TARGETS = {1: _gl.GL_TEXTURE_1D, 2: _gl.GL_TEXTURE_2D, 3: _gl.GL_TEXTURE_3D}


class ProceduralTexture(Texture):
    """A texture whose texels a procedural function computes per fragment (texgl extension).

    Made by :meth:`Renderer.procedural_texture`; drawn like any :class:`Texture`.
    It has no images: ``generate_mipmaps`` and the level queries do not apply.

    Attributes
    ----------
    pattern : str
        The texgl.procedural pattern ('wood', 'marble', ...).
    dims : int
        1, 2 or 3: the function is evaluated at s, (s, t) or (s, t, r).
    antialias : bool
        Band limited by each pixel's footprint (a mipmap min filter), or the
        exact function at the pixel centre.
    """

    def __init__(self, renderer, name, pattern, dims, format, antialias):
        super().__init__(renderer, name, 0, 0, format)
        self.pattern, self.dims, self.antialias = pattern, dims, antialias
        self._target = _PROCEDURAL_TARGETS[dims]

    def set_filter(self, min: str = "linear", mag: str | None = None, *,
                   mipmaps: bool | None = None) -> "Texture":
        """Filters as for an image texture: a mipmap ``min`` filter band limits the
        function (``mipmaps`` does not apply: nothing is generated)."""
        if mipmaps is not None:
            raise ValueError("ProceduralTexture.set_filter: a procedural texture has no "
                             "mipmaps to build; leave mipmaps out")
        self.mipmapped = True
        super().set_filter(min, mag)
        self.antialias = _key(min) in _MIPMAP_FILTERS
        return self

    def generate_mipmaps(self):
        raise TypeError("ProceduralTexture.generate_mipmaps: a procedural texture has no "
                        "images; its filter ('linear_mipmap_linear' or 'nearest') decides "
                        "whether it is band limited")

    @property
    def levels(self) -> list:
        """No image levels: []."""
        return []

    @property
    def level_nbytes(self) -> list:
        return []

    def __repr__(self):
        return (f"<texgl.api.ProceduralTexture {self.name}: {self.pattern} {self.dims}D "
                f"{self.format}>")


def _vector(where: str, arg: str, value, n: int) -> np.ndarray:
    """``value`` as n finite floats, or a TypeError / ValueError naming the argument."""
    a = _numeric(where, arg, value, f"({n},)").reshape(-1)
    if a.shape != (n,):
        raise ValueError(f"{where}: {arg} must be {n} numbers, got shape {np.shape(value)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{where}: {arg} must be finite, got {a.tolist()}")
    return a


def _scalar(where: str, arg: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{where}: {arg} must be a number, got {type(value).__name__} {value!r}")
    v = float(value)
    if not np.isfinite(v):
        raise ValueError(f"{where}: {arg} must be finite, got {v}")
    return v


def _vec4(v, where: str = "texgl.api", arg: str = "color") -> list[float]:
    """An RGB or RGBA colour as 4 floats (alpha 1 when not given)."""
    try:
        a = np.asarray(v, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise TypeError(f"{where}: {arg} must be 3 or 4 numbers (RGB or RGBA), "
                        f"got {type(v).__name__} {v!r}") from None
    if a.size not in (3, 4):
        raise ValueError(f"{where}: {arg} must be 3 or 4 numbers (RGB or RGBA), got {a.size}")
    return [float(x) for x in a] + [1.0] * (4 - a.size)


def _gl_pixels(where: str, image, arr: np.ndarray):
    """(data, GL type) for an image array: integer types normalised by their range."""
    kind, size = arr.dtype.kind, arr.dtype.itemsize
    if kind == "b":
        return np.ascontiguousarray(arr, np.uint8) * np.uint8(255), _gl.GL_UNSIGNED_BYTE
    if kind == "f":
        return np.ascontiguousarray(arr, np.float32), _gl.GL_FLOAT
    if not isinstance(image, np.ndarray):
        # Plain nested lists of ints are 8-bit values, as everywhere else (not int64's range).
        if arr.size and (arr.min() < 0 or arr.max() > 255):
            raise ValueError(f"{where}: a list image of integers holds 0..255 values, got "
                             f"{arr.min()}..{arr.max()}; pass a numpy array with an explicit "
                             "dtype (uint16, float32, ...) for other ranges")
        return np.ascontiguousarray(arr, np.uint8), _gl.GL_UNSIGNED_BYTE
    gltypes = {("u", 1): _gl.GL_UNSIGNED_BYTE, ("i", 1): _gl.GL_BYTE,
               ("u", 2): _gl.GL_UNSIGNED_SHORT, ("i", 2): _gl.GL_SHORT,
               ("u", 4): _gl.GL_UNSIGNED_INT, ("i", 4): _gl.GL_INT}
    gltype = gltypes.get((kind, size))
    if gltype is not None:
        # The GL normalises: c / (2**bits - 1) unsigned, c / (2**(bits-1) - 1) signed.
        return np.ascontiguousarray(arr, arr.dtype.newbyteorder("=")), gltype
    # 64-bit integers: no GL type; normalise by the type's range the same way.
    info = np.iinfo(arr.dtype)
    return np.ascontiguousarray(np.clip(arr.astype(np.float64) / float(info.max), 0.0, 1.0),
                                np.float32), _gl.GL_FLOAT


class Renderer:
    """An offscreen renderer with keyword-string settings.

    Parameters
    ----------
    width, height : int
        Framebuffer size.
    projection : {'ortho', 'perspective'}
        Initial projection: 'ortho' maps [-1, 1]^2 to the window (default);
        'perspective' is a 45 degree frustum looking down -z from the origin.
    """

    def __init__(self, width: int, height: int, projection: str = "ortho"):
        for arg, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"Renderer: {arg} must be an integer 1..16384, "
                                f"got {type(v).__name__} {v!r}")
            if not 1 <= int(v) <= 16384:
                raise ValueError(f"Renderer: {arg} must be an integer 1..16384, got {v}")
        if projection not in ("ortho", "perspective"):
            raise ValueError(f"Renderer: projection must be 'ortho' or 'perspective', "
                             f"got {projection!r}")
        self.context = Context(width, height)
        _gl.glMatrixMode(_gl.GL_PROJECTION)
        _gl.glLoadIdentity()
        if projection == "perspective":
            from .GLU import gluPerspective
            gluPerspective(45.0, width / height, 0.1, 100.0)
        _gl.glMatrixMode(_gl.GL_MODELVIEW)

    def _use(self):
        self.context.make_current()

    def clear(self, color=(0.0, 0.0, 0.0, 1.0), depth: float | None = 1.0) -> None:
        """Clear the colour buffer to ``color`` and, unless None, the depth buffer."""
        rgba = _vec4(color, "Renderer.clear", "color")
        if depth is not None and (isinstance(depth, bool) or not isinstance(
                depth, (int, float, np.integer, np.floating))):
            raise TypeError(f"Renderer.clear: depth must be a number in [0, 1] or None, "
                            f"got {type(depth).__name__} {depth!r}")
        self._use()
        _gl.glClearColor(*rgba)
        mask = _gl.GL_COLOR_BUFFER_BIT
        if depth is not None:
            _gl.glClearDepth(float(depth))
            mask |= _gl.GL_DEPTH_BUFFER_BIT
        _gl.glClear(mask)

    def enable(self, *capabilities: str) -> None:
        """Enable capabilities: 'depth_test', 'blend', 'alpha_test', 'scissor_test',
        'cull_face', 'fog', 'stencil_test', 'lighting', 'normalize', 'color_material',
        and 'per_pixel_lighting' (texgl's extension: the lighting equation per
        fragment with the interpolated normal, docs/procedural_and_bump.md)."""
        caps = [_pick("capability", c, "Renderer.enable") for c in capabilities]
        self._use()
        for c in caps:
            _gl.glEnable(c)

    def disable(self, *capabilities: str) -> None:
        """Disable capabilities (see :meth:`enable`)."""
        caps = [_pick("capability", c, "Renderer.disable") for c in capabilities]
        self._use()
        for c in caps:
            _gl.glDisable(c)

    def blend(self, src: str = "src_alpha", dst: str = "one_minus_src_alpha") -> None:
        """Enable blending with factors such as 'src_alpha', 'one_minus_src_alpha', 'zero'."""
        s = _pick("blend", src, "Renderer.blend", "src")
        d = _pick("blend", dst, "Renderer.blend", "dst")
        self._use()
        _gl.glBlendFunc(s, d)
        _gl.glEnable(_gl.GL_BLEND)

    def depth(self, func: str = "less", write: bool = True) -> None:
        """Enable the depth test with ``func`` ('less', 'lequal', ...)."""
        f = _pick("compare", func, "Renderer.depth", "func")
        self._use()
        _gl.glDepthFunc(f)
        _gl.glDepthMask(bool(write))
        _gl.glEnable(_gl.GL_DEPTH_TEST)

    def texture(self, image, *, format: str | None = None, wrap: str = "repeat",
                filter: str = "linear", border_color=None, mipmaps: bool | None = None) -> Texture:
        """Upload ``image`` as a 2D texture.

        Parameters
        ----------
        image : array_like, shape (h, w) or (h, w, c), or a path
            Texels, top row first (as images are stored on disk); c in 1..4.
            Floats are 0..1; integer arrays are normalised by their type's
            range (uint8 / 255, uint16 / 65535, int16 / 32767 with negatives
            clamped to 0, ..., also for 64-bit types); bool is 0 or 1; a
            nested list of ints holds 0..255 values.  A str or path is read
            with :func:`texgl.imagefile.read_image` (PPM/PGM, SGI .rgb, PNG).
        format : str, optional
            Base internal format: 'alpha', 'luminance', 'luminance_alpha',
            'intensity', 'rgb', 'rgba'.  By default from the number of channels.
        wrap, filter : str
            As :meth:`Texture.set_wrap` and :meth:`Texture.set_filter`.
        border_color : sequence of float, optional
        mipmaps : bool, optional
            Build the mipmap levels (``glGenerateMipmap``).  Default: when the
            filter needs them.  ``False`` with a mipmap filter is a ValueError.
        """
        where = "Renderer.texture"
        if isinstance(image, (str, os.PathLike)):
            from .imagefile import read_image
            image = read_image(image)
        if image is None:
            raise TypeError(f"{where}: image must be an array shaped (h, w) or (h, w, c), or a "
                            "path, got None")
        try:
            arr = np.asarray(image)
        except (TypeError, ValueError) as e:
            raise TypeError(f"{where}: image must be an array shaped (h, w) or (h, w, c) ({e})") \
                from None
        if arr.dtype.kind not in "buif":
            raise TypeError(f"{where}: image must be numeric (uint8, uint16, float, ...), got "
                            f"dtype {arr.dtype}")
        if arr.ndim == 2:
            arr = arr[:, :, None]
        if arr.ndim != 3 or not 1 <= arr.shape[2] <= 4:
            raise ValueError(f"{where}: image must have shape (h, w) or (h, w, c) with c in "
                             f"1..4, got {np.shape(image)}")
        if arr.shape[0] == 0 or arr.shape[1] == 0:
            raise ValueError(f"{where}: image has no texels (shape {arr.shape})")
        comps = arr.shape[2]
        if format is not None and not isinstance(format, str):
            raise TypeError(f"{where}: format must be a string, one of "
                            f"{', '.join(sorted(_FORMATS))}; got {type(format).__name__}")
        fmt = _key(format) if format is not None else _BY_COMPONENTS[comps]
        internal = _pick("format", fmt, where)
        _pick("filter", filter, where, "filter")
        _pick("wrap", wrap, where, "wrap")
        if mipmaps not in (None, True, False):
            raise TypeError(f"{where}: mipmaps must be True, False or None, got {mipmaps!r}")
        needs = _key(filter) in _MIPMAP_FILTERS
        if needs and mipmaps is False:
            raise ValueError(f"{where}: filter {filter!r} samples mipmaps: pass mipmaps=True (or "
                             "leave it out), or use 'nearest' or 'linear'")
        color = None if border_color is None else _vec4(border_color, where, "border_color")
        client = {1: ("alpha" if fmt == "alpha" else "luminance"), 2: "luminance_alpha",
                  3: "rgb", 4: "rgba"}[comps]
        data, gltype = _gl_pixels(where, image, arr[::-1])      # GL's first row is the bottom one
        self._use()
        name = int(_gl.glGenTextures(1))
        _gl.glBindTexture(_gl.GL_TEXTURE_2D, name)
        _gl.glPixelStorei(_gl.GL_UNPACK_ALIGNMENT, 1)
        try:
            _gl.glTexImage2D(_gl.GL_TEXTURE_2D, 0, internal, arr.shape[1], arr.shape[0], 0,
                             getattr(_gl, "GL_" + client.upper()), gltype, data)
        except Exception:
            _gl.glDeleteTextures([name])
            raise
        tex = Texture(self, name, arr.shape[1], arr.shape[0], fmt)
        if mipmaps or needs:
            tex.generate_mipmaps()
        tex.set_wrap(wrap).set_filter(filter)
        if color is not None:
            tex.set_border_color(color)
        return tex

    def procedural_texture(self, pattern: str, *, colormap=None, dims: int = 3,
                           wrap: str = "repeat", antialias: bool = True, border_color=None,
                           **options) -> ProceduralTexture:
        """A texture that evaluates a procedural pattern per fragment (texgl extension).

        The pattern (:mod:`texgl.procedural`) is computed at each fragment's
        texture coordinates (s, t, r) / q, after texgen and the texture matrix,
        and enters the texture environment like a texel
        (docs/procedural_and_bump.md).

        Parameters
        ----------
        pattern : {'wood', 'block', 'marble', 'checker', 'noise', 'fbm', 'turbulence'}
        colormap : str or stops, optional
            A name of :data:`texgl.procedural.COLORMAPS` ('wood', 'marble',
            'block', 'gray') or stops as :func:`texgl.procedural.colormap`
            takes them; its channels (1..4) give the base format.  Default:
            the value as a luminance.
        dims : {1, 2, 3}
            Evaluate at s, (s, t) or (s, t, r); draw with that many texture
            coordinates.
        wrap : str
            Wrap mode of every axis, as for image textures: 'repeat' takes
            the fraction of each coordinate, 'clamp_to_edge' clamps it to [0, 1].
        antialias : bool
            Band limit the pattern by each pixel's footprint (the derivatives
            the LOD uses): noise octaves above the pixel frequency are dropped
            and edges box filtered.  False evaluates the exact pattern at the
            pixel centre (it aliases when minified).
        border_color : sequence of 4 floats, optional
            Colour outside [0, 1] under 'clamp_to_border'.
        **options
            The pattern's options (``frequency=``, ``noise=``, ``seed=``,
            ``octaves=``, ...; :func:`texgl.procedural.pattern_options`).

        Examples
        --------
        >>> r = Renderer(32, 32)
        >>> wood = r.procedural_texture("wood", colormap="wood", frequency=8, noise=0.2)
        >>> r.draw("quads", [[-1, -1], [1, -1], [1, 1], [-1, 1]],
        ...        texcoords=[[0, 0, 0.5], [1, 0, 0.5], [1, 1, 0.5], [0, 1, 0.5]],
        ...        texture=wood, env="replace")
        """
        from .gl import procedural as glp
        from .procedural import PATTERNS, colormap_stops, pattern_spec
        where = "Renderer.procedural_texture"
        if not isinstance(pattern, str) or _key(pattern) not in PATTERNS:
            raise ValueError(f"{where}: pattern must be one of {', '.join(sorted(PATTERNS))}; "
                             f"got {pattern!r}")
        pattern = _key(pattern)
        pattern_spec(pattern, where, **options)          # TypeError/ValueError naming the option
        seed = options.get("seed", 0)
        if not 0 <= seed <= 2**31 - 1:
            raise ValueError(f"{where}: seed must be in 0..2**31 - 1 for a texture, got {seed}")
        if isinstance(dims, bool) or dims not in _PROCEDURAL_TARGETS:
            raise ValueError(f"{where}: dims must be 1, 2 or 3, got {dims!r}")
        if antialias not in (True, False):
            raise TypeError(f"{where}: antialias must be True or False, got {antialias!r}")
        wmode = _pick("wrap", wrap, where, "wrap")
        stops = None if colormap is None else colormap_stops(colormap, where)
        if stops is not None and (np.any(stops[1] < 0) or np.any(stops[1] > 1)):
            raise ValueError(f"{where}: colormap colours must be in [0, 1]")
        color = None if border_color is None else _vec4(border_color, where, "border_color")
        fmt = _BY_COMPONENTS[1 if stops is None else stops[1].shape[1]]
        target = _PROCEDURAL_TARGETS[dims]
        pnames = {name: pname for pname, (name, _, _) in glp.OPTIONS.items()}
        self._use()
        name = int(_gl.glGenTextures(1))
        _gl.glBindTexture(target, name)
        _gl.glTexParameteri(target, _gl.GL_TEXTURE_PROCEDURAL_TEXGL,
                            {v: k for k, v in glp.PATTERN_ENUMS.items()}[pattern])
        for option, value in options.items():
            _gl.glTexParameterf(target, pnames[option], float(value))
        if stops is not None:
            _gl.glProceduralColormapTEXGL(target, stops[0], stops[1])
        for pname in (_gl.GL_TEXTURE_WRAP_S, _gl.GL_TEXTURE_WRAP_T, _gl.GL_TEXTURE_WRAP_R):
            _gl.glTexParameteri(target, pname, wmode)
        if color is not None:
            _gl.glTexParameterfv(target, _gl.GL_TEXTURE_BORDER_COLOR, color)
        tex = ProceduralTexture(self, name, pattern, dims, fmt, antialias)
        tex.set_filter("linear_mipmap_linear" if antialias else "nearest", "linear")
        return tex

    def light(self, index: int = 0, *, position=None, ambient=None, diffuse=None, specular=None,
              spot_direction=None, spot_cutoff=None, spot_exponent=None,
              attenuation=None) -> None:
        """Set light ``index`` (0..7) and switch it on; arguments left out keep their values.

        Parameters
        ----------
        position : 4 floats
            Homogeneous, in the current modelview's eye space (w = 0: a
            directional light towards the origin).
        ambient, diffuse, specular : 4 floats
        spot_direction : 3 floats
        spot_cutoff : float
            0..90, or 180 (no spot).
        spot_exponent : float
            0..128.
        attenuation : 3 floats
            Constant, linear and quadratic factors, >= 0.
        """
        where = "Renderer.light"
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) \
                or not 0 <= int(index) <= 7:
            raise ValueError(f"{where}: index must be a light number 0..7, got {index!r}")
        vecs = {}
        for arg, value, n in (("position", position, 4), ("ambient", ambient, 4),
                              ("diffuse", diffuse, 4), ("specular", specular, 4),
                              ("spot_direction", spot_direction, 3),
                              ("attenuation", attenuation, 3)):
            if value is not None:
                vecs[arg] = _vector(where, arg, value, n)
        if "attenuation" in vecs and np.any(vecs["attenuation"] < 0):
            raise ValueError(f"{where}: attenuation factors must be >= 0")
        scalars = {}
        for arg, value, ok, text in (
                ("spot_cutoff", spot_cutoff, lambda v: 0 <= v <= 90 or v == 180, "0..90 or 180"),
                ("spot_exponent", spot_exponent, lambda v: 0 <= v <= 128, "0..128")):
            if value is not None:
                v = _scalar(where, arg, value)
                if not ok(v):
                    raise ValueError(f"{where}: {arg} must be {text}, got {v}")
                scalars[arg] = v
        names = {"position": _gl.GL_POSITION, "ambient": _gl.GL_AMBIENT,
                 "diffuse": _gl.GL_DIFFUSE, "specular": _gl.GL_SPECULAR,
                 "spot_direction": _gl.GL_SPOT_DIRECTION, "spot_cutoff": _gl.GL_SPOT_CUTOFF,
                 "spot_exponent": _gl.GL_SPOT_EXPONENT}
        self._use()
        light = _gl.GL_LIGHT0 + int(index)
        for arg, v in vecs.items():
            if arg == "attenuation":
                for pname, f in zip((_gl.GL_CONSTANT_ATTENUATION, _gl.GL_LINEAR_ATTENUATION,
                                     _gl.GL_QUADRATIC_ATTENUATION), v):
                    _gl.glLightf(light, pname, float(f))
            else:
                _gl.glLightfv(light, names[arg], v)
        for arg, v in scalars.items():
            _gl.glLightf(light, names[arg], v)
        _gl.glEnable(light)

    def material(self, face: str = "front_and_back", *, ambient=None, diffuse=None,
                 specular=None, emission=None, shininess=None) -> None:
        """Set the material of ``face`` ('front', 'back', 'front_and_back');
        colours are 4 floats, ``shininess`` 0..128."""
        where = "Renderer.material"
        f = _pick("face", face, where, "face")
        vecs = {arg: _vector(where, arg, v, 4) for arg, v in
                (("ambient", ambient), ("diffuse", diffuse), ("specular", specular),
                 ("emission", emission)) if v is not None}
        shin = None
        if shininess is not None:
            shin = _scalar(where, "shininess", shininess)
            if not 0 <= shin <= 128:
                raise ValueError(f"{where}: shininess must be 0..128, got {shin}")
        self._use()
        for arg, v in vecs.items():
            _gl.glMaterialfv(f, getattr(_gl, "GL_" + arg.upper()), v)
        if shin is not None:
            _gl.glMaterialf(f, _gl.GL_SHININESS, shin)

    def draw(self, primitive: str, vertices, *, colors=None, texcoords=None, indices=None,
             texture: Texture | None = None, env: str = "modulate", env_color=None,
             normals=None, normal_map: Texture | None = None) -> None:
        """Draw ``vertices`` (n, 2..4) as ``primitive`` ('triangles', 'quads', ...).

        Parameters
        ----------
        colors : array_like (n, 3 or 4), optional
            One RGB or RGBA colour per vertex.
        texcoords : array_like (n, 1..4), optional
        indices : array_like of int, optional
            Draw these elements (each in 0 .. n - 1) instead of all vertices in order.
        texture : Texture, optional
            A texture of *this* renderer, combined with the colour by ``env``
            ('replace', 'modulate', 'decal', 'blend', 'add'; 'blend' uses ``env_color``).
        normals : array_like (n, 3), optional
            One normal per vertex, for lighting (:meth:`light`, :meth:`enable`).
        normal_map : Texture, optional
            A normal map (``texgl.bump.normal_map``) sampled at ``texcoords``: under
            'per_pixel_lighting' it turns each fragment's normal in the tangent
            frame of (s, t) (texgl's GL_NORMAL_MAP_TEXGL, on texture unit 1).
        """
        where = "Renderer.draw"
        mode = _pick("primitive", primitive, where, "primitive")
        v = _numeric(where, "vertices", vertices, "(n, 2..4)")
        if v.ndim != 2 or not 2 <= v.shape[1] <= 4:
            raise ValueError(f"{where}: vertices must have shape (n, 2..4), got {v.shape}")
        n = v.shape[0]
        envmode = _pick("env", env, where, "env")
        c = t = idx = None
        if colors is not None:
            c = _numeric(where, "colors", colors, f"({n}, 3 or 4)")
            if c.ndim != 2 or c.shape[0] != n or c.shape[1] not in (3, 4):
                raise ValueError(f"{where}: colors must have shape ({n}, 3) or ({n}, 4) -- one "
                                 f"RGB or RGBA colour per vertex -- got {c.shape}")
        if texcoords is not None:
            t = _numeric(where, "texcoords", texcoords, f"({n}, 1..4)")
            if t.ndim != 2 or t.shape[0] != n or not 1 <= t.shape[1] <= 4:
                raise ValueError(f"{where}: texcoords must have shape ({n}, 1..4), got {t.shape}")
        if indices is not None:
            try:
                raw = np.asarray(indices)
            except (TypeError, ValueError):
                raise TypeError(f"{where}: indices must be integers in 0..{n - 1}") from None
            if raw.dtype.kind == "f" and raw.size and not np.all(np.isfinite(raw) & (raw == np.round(raw))):
                raise TypeError(f"{where}: indices must be integers in 0..{n - 1}, got "
                                "non-integral values")
            if raw.size and raw.dtype.kind not in "biuf":
                raise TypeError(f"{where}: indices must be integers in 0..{n - 1}, got dtype "
                                f"{raw.dtype}")
            raw = raw.reshape(-1)
            if raw.size and (raw.min() < 0 or raw.max() > n - 1):
                raise ValueError(f"{where}: indices must be in 0..{n - 1} (there are {n} "
                                 f"vertices), got {raw.min()}..{raw.max()}")
            idx = raw.astype(np.uint32)
        nrm = None
        if normals is not None:
            nrm = _numeric(where, "normals", normals, f"({n}, 3)")
            if nrm.shape != (n, 3):
                raise ValueError(f"{where}: normals must have shape ({n}, 3) -- one normal per "
                                 f"vertex -- got {nrm.shape}")
        if texture is not None:
            _check_renderer(where, texture, self)
        if normal_map is not None:
            _check_renderer(where, normal_map, self)
            if t is None:
                raise ValueError(f"{where}: normal_map needs texcoords (it is sampled at them)")
        ec = None if env_color is None else _vec4(env_color, where, "env_color")
        self._use()
        arrays = [(_gl.GL_VERTEX_ARRAY, lambda: _gl.glVertexPointer(v.shape[1], _gl.GL_FLOAT, 0, v))]
        if c is not None:
            arrays.append((_gl.GL_COLOR_ARRAY, lambda: _gl.glColorPointer(c.shape[1], _gl.GL_FLOAT, 0, c)))
        if t is not None:
            arrays.append((_gl.GL_TEXTURE_COORD_ARRAY, lambda: _gl.glTexCoordPointer(t.shape[1], _gl.GL_FLOAT, 0, t)))
        if nrm is not None:
            arrays.append((_gl.GL_NORMAL_ARRAY, lambda: _gl.glNormalPointer(_gl.GL_FLOAT, 0, nrm)))
        for cap, setup in arrays:
            setup()
            _gl.glEnableClientState(cap)
        if normal_map is not None:
            self._bind_normal_map(normal_map, t)
        if texture is not None:
            _gl.glBindTexture(texture._target, texture.name)
            _gl.glTexEnvi(_gl.GL_TEXTURE_ENV, _gl.GL_TEXTURE_ENV_MODE, envmode)
            if ec is not None:
                _gl.glTexEnvfv(_gl.GL_TEXTURE_ENV, _gl.GL_TEXTURE_ENV_COLOR, ec)
            _gl.glEnable(texture._target)
        try:
            if idx is None:
                _gl.glDrawArrays(mode, 0, n)
            else:
                _gl.glDrawElements(mode, idx.size, _gl.GL_UNSIGNED_INT, idx)
        finally:
            for cap, _ in arrays:
                _gl.glDisableClientState(cap)
            if texture is not None:
                _gl.glDisable(texture._target)
            if normal_map is not None:
                self._unbind_normal_map(normal_map)

    def _bind_normal_map(self, tex: Texture, t: np.ndarray) -> None:
        _gl.glActiveTexture(_gl.GL_TEXTURE1)
        _gl.glBindTexture(tex._target, tex.name)
        _gl.glTexEnvi(_gl.GL_TEXTURE_ENV, _gl.GL_TEXTURE_ENV_MODE, _gl.GL_NORMAL_MAP_TEXGL)
        _gl.glEnable(tex._target)
        _gl.glClientActiveTexture(_gl.GL_TEXTURE1)
        _gl.glTexCoordPointer(t.shape[1], _gl.GL_FLOAT, 0, t)
        _gl.glEnableClientState(_gl.GL_TEXTURE_COORD_ARRAY)
        _gl.glClientActiveTexture(_gl.GL_TEXTURE0)
        _gl.glActiveTexture(_gl.GL_TEXTURE0)

    def _unbind_normal_map(self, tex: Texture) -> None:
        _gl.glActiveTexture(_gl.GL_TEXTURE1)
        _gl.glDisable(tex._target)
        _gl.glClientActiveTexture(_gl.GL_TEXTURE1)
        _gl.glDisableClientState(_gl.GL_TEXTURE_COORD_ARRAY)
        _gl.glClientActiveTexture(_gl.GL_TEXTURE0)
        _gl.glActiveTexture(_gl.GL_TEXTURE0)

    def image(self) -> np.ndarray:
        """The framebuffer as an (h, w, 4) uint8 array, top row first."""
        return self.context.image()

    def save(self, path) -> None:
        """Write the framebuffer as a PNG."""
        self.context.save(path)

    def _repr_png_(self) -> bytes:
        """The framebuffer as PNG bytes: Jupyter and IPython show a renderer as its picture."""
        return self.context._repr_png_()


def _install_guards() -> None:
    """Methods go through texgl's entry-point guard too: no raw Python error escapes."""
    import types

    from .gl._guard import guard
    for cls in (Renderer, Texture):
        for name, fn in list(vars(cls).items()):
            if isinstance(fn, types.FunctionType) and (not name.startswith("_") or name == "__init__"):
                label = cls.__name__ if name == "__init__" else f"{cls.__name__}.{name}"
                setattr(cls, name, guard(fn, label))
    globals()["choices"] = guard(choices, "choices")


_install_guards()
