"""Texture sampling: wrap, filter, level of detail, mipmaps (spec 3.8.6-3.8.9).

Arrays in, arrays out.  The state layer packs a complete texture once per
state change (:func:`pack_levels`) and describes the sampler with a frozen
:class:`SamplerParams`; :func:`sample_texture` then filters a whole fragment
stream in one Numba kernel (``texgl/pipeline/kernels/sample.py``), chosen
once per ``SamplerParams``, never per fragment.

Conventions are Mesa softpipe's (sp_tex_sample.c), see the kernel module and
/work/shared/REFERENCE.md.  Points where texgl had a choice:

* **log2 for lambda.**  softpipe's ``util_fast_log2`` (8-bit mantissa
  table) is reproduced bit for bit rather than an exact log2; it is as cheap
  and removes up to 0.003 levels of disagreement near mipmap boundaries.
* **Biases.**  Like Mesa (texparam.c / util_quantize_lod_bias) each of the
  object and unit biases is clamped to [-16, 16] and rounded to 1/256; the
  sum is then clamped to +-MAX_TEXTURE_LOD_BIAS (16) as spec 3.8.8 asks
  (Mesa leaves the sum unclamped; the two only differ when the sum exceeds
  16 levels, which selects the last level either way for any real texture).
* **MIN_LOD** is raised to 0 as Mesa does (texparam.c); this never changes
  which filter applies, since lambda <= c is magnification either way.
* **REPEAT** uses a true modulo; softpipe's ``(i + 1024 N) % N`` in unsigned
  arithmetic differs only for non-power-of-two sizes beyond 1024 repeats.
* **Anisotropy** follows softpipe, our oracle: when max_anisotropy > 1 and
  the min filter is ``*_MIPMAP_LINEAR`` a 2D texture is filtered with
  softpipe's elliptical weighted average (img_filter_2d_ewa) on one level.
  Other targets ignore anisotropy.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from texgl.pipeline.modes import BaseFormat, Filter, TextureTarget, Wrap
from texgl.pipeline.kernels import layout as L
from texgl.pipeline.kernels import sample as K

MAX_TEXTURE_LOD_BIAS = 16.0

MIPMAP_FILTERS = (
    Filter.NEAREST_MIPMAP_NEAREST,
    Filter.LINEAR_MIPMAP_NEAREST,
    Filter.NEAREST_MIPMAP_LINEAR,
    Filter.LINEAR_MIPMAP_LINEAR,
)


def quantize_lod_bias(bias: float) -> float:
    """Mesa's util_quantize_lod_bias: clamp to [-16, 16], round to 1/256.

    Parameters
    ----------
    bias : float
        A GL_TEXTURE_LOD_BIAS value (object or unit).

    Returns
    -------
    float
        The bias Mesa actually uses.
    """
    b = min(max(float(bias), -MAX_TEXTURE_LOD_BIAS), MAX_TEXTURE_LOD_BIAS)
    # roundf rounds half away from zero.
    return float(np.sign(b) * np.floor(abs(b) * 256.0 + 0.5) / 256.0)


def image_filter(f: Filter) -> Filter:
    """The within-level filter (NEAREST or LINEAR) of a min filter (spec 3.8.8)."""
    if f in (Filter.NEAREST, Filter.NEAREST_MIPMAP_NEAREST, Filter.NEAREST_MIPMAP_LINEAR):
        return Filter.NEAREST
    return Filter.LINEAR


def border_color_for_base(color, base: BaseFormat) -> tuple:
    """Border colour as Mesa sees it for a base format (st_translate_color).

    The border colour is interpreted like a texel of the texture's base
    format: ALPHA -> (0, 0, 0, A), LUMINANCE -> (R, R, R, 1),
    LUMINANCE_ALPHA -> (R, R, R, A), INTENSITY -> (R, R, R, R),
    RGB -> (R, G, B, 1).  Components are clamped to [0, 1] first.

    Parameters
    ----------
    color : sequence of 4 floats
        GL_TEXTURE_BORDER_COLOR.
    base : BaseFormat
        Base internal format of the texture.

    Returns
    -------
    tuple of 4 floats
    """
    r, g, b, a = (min(max(float(c), 0.0), 1.0) for c in color)
    if base == BaseFormat.ALPHA:
        return (0.0, 0.0, 0.0, a)
    if base in (BaseFormat.LUMINANCE, BaseFormat.DEPTH_COMPONENT):
        return (r, r, r, 1.0)
    if base == BaseFormat.LUMINANCE_ALPHA:
        return (r, r, r, a)
    if base == BaseFormat.INTENSITY:
        return (r, r, r, r)
    if base == BaseFormat.RGB:
        return (r, g, b, 1.0)
    return (r, g, b, a)


@dataclass(frozen=True)
class SamplerParams:
    """Everything the sampler needs besides the images (spec 3.8.4 state).

    Attributes
    ----------
    target : TextureTarget
    min_filter, mag_filter : Filter
        ``mag_filter`` must be NEAREST or LINEAR.
    wrap_s, wrap_t, wrap_r : Wrap
    border_color : tuple of 4 floats
        Clamped to [0, 1] on construction (Mesa clamps it for unorm formats).
    min_lod, max_lod : float
        GL_TEXTURE_MIN_LOD / MAX_LOD.
    lod_bias : float
        GL_TEXTURE_LOD_BIAS of the texture object.
    max_anisotropy : float
        GL_TEXTURE_MAX_ANISOTROPY_EXT, >= 1.
    mag_min_switch : float
        c of spec 3.8.8: lambda <= c magnifies.  Mesa's gallium drivers use
        0; GL 1.x asked 0.5 for MAG = LINEAR with MIN = *_MIPMAP_NEAREST or
        NEAREST_MIPMAP_* (use :meth:`gl1x_switch` for that rule).
    """

    target: TextureTarget
    min_filter: Filter
    mag_filter: Filter
    wrap_s: Wrap
    wrap_t: Wrap
    wrap_r: Wrap
    border_color: tuple
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    lod_bias: float = 0.0
    max_anisotropy: float = 1.0
    mag_min_switch: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "target", TextureTarget(self.target))
        object.__setattr__(self, "min_filter", Filter(self.min_filter))
        object.__setattr__(self, "mag_filter", Filter(self.mag_filter))
        object.__setattr__(self, "wrap_s", Wrap(self.wrap_s))
        object.__setattr__(self, "wrap_t", Wrap(self.wrap_t))
        object.__setattr__(self, "wrap_r", Wrap(self.wrap_r))
        if self.mag_filter not in (Filter.NEAREST, Filter.LINEAR):
            raise ValueError(
                f"mag_filter must be 'nearest' or 'linear', got {self.mag_filter.name.lower()!r}"
            )
        bc = tuple(min(max(float(c), 0.0), 1.0) for c in self.border_color)
        if len(bc) != 4:
            raise ValueError("border_color needs 4 components")
        object.__setattr__(self, "border_color", bc)
        if self.max_anisotropy < 1.0:
            raise ValueError("max_anisotropy must be >= 1")

    @staticmethod
    def gl1x_switch(min_filter: Filter, mag_filter: Filter) -> float:
        """The GL 1.x value of c (spec 1.5 section 3.8.8).

        Returns 0.5 when MAG is LINEAR and MIN is NEAREST_MIPMAP_NEAREST or
        NEAREST_MIPMAP_LINEAR, else 0 (Mesa uses 0 always).
        """
        if Filter(mag_filter) == Filter.LINEAR and Filter(min_filter) in (
            Filter.NEAREST_MIPMAP_NEAREST,
            Filter.NEAREST_MIPMAP_LINEAR,
        ):
            return 0.5
        return 0.0


@dataclass(frozen=True, eq=False)
class MipmapImages:
    """The levels of a complete texture packed into one blob (kernels/layout.py TB_*).

    Texels whose components are all stored with at most 8 bits are packed
    as one RGBA code word each, decoded exactly at fetch (8-bit channels as
    ``code / 255``, others through a per-channel table); wider formats keep
    float32 RGBA.  Either way the sampler sees the values texture_format
    stored.

    Attributes
    ----------
    target : TextureTarget
    blob : ndarray of uint32
        Header, level table, code table and texels (see kernels/layout.py).
    offsets : ndarray of int64, shape (F * L,)
        First texel of level l of face f at index f * L + l.
    sizes : ndarray of int32, shape (F * L, 3)
        (width, height, depth) of each level.
    nfaces, nlevels : int
        F (6 for cube maps, else 1) and L (levels base..last).
    """

    target: TextureTarget
    blob: np.ndarray
    offsets: np.ndarray
    sizes: np.ndarray
    nfaces: int
    nlevels: int

    @property
    def base_size(self) -> tuple:
        """(width, height, depth) of the base level."""
        return tuple(int(v) for v in self.sizes[0])

    @property
    def storage(self) -> int:
        """layout.STORAGE_* of the texels."""
        return int(self.blob[L.TB_STORAGE])

    @property
    def nbytes(self) -> int:
        return int(self.blob.nbytes)


def _channel_codes(values: np.ndarray, bits: int):
    """Codes and code->value table of one channel stored with ``bits`` <= 8 bits,
    or None when some value is not exactly code / (2^bits - 1)."""
    m = np.float32((1 << bits) - 1)
    codes = np.rint(values * m)
    if not np.isfinite(codes).all() or codes.min(initial=0) < 0 or codes.max(initial=0) > m:
        return None
    codes = codes.astype(np.uint32)
    table = np.zeros(256, np.float32)
    table[: int(m) + 1] = np.arange(int(m) + 1, dtype=np.float32) / m
    if not np.array_equal(table[codes], values):
        return None
    return codes, table


def _pack_codes(texels: np.ndarray, bits):
    """(storage, words (T,), table (4, 256)) for texels (T, 4), or None to keep floats."""
    words = np.zeros(texels.shape[0], np.uint32)
    table = np.zeros((4, 256), np.float32)
    all8 = True
    for c in range(4):
        b = 8 if bits is None or bits[c] <= 0 else int(bits[c])   # constant channels: 0 or 1
        if b > 8:
            return None
        got = _channel_codes(texels[:, c], b)
        if got is None and b != 8:
            b, got = 8, _channel_codes(texels[:, c], 8)
        if got is None:
            return None
        codes, table[c] = got
        all8 &= b == 8
        words |= codes << np.uint32(8 * c)
    return (L.STORAGE_CODES8 if all8 else L.STORAGE_LUT), words, table


def pack_levels(target: TextureTarget, faces: list, bits=None) -> MipmapImages:
    """Pack the levels of a complete texture for the sampler.

    Parameters
    ----------
    target : TextureTarget
        Texture target.
    faces : list of list of ndarray
        ``faces[f][i]`` is level base+i of face f (one face, or six for cube
        maps in the order +X, -X, +Y, -Y, +Z, -Z): a float32 (d, h, w, 4)
        RGBA array already expanded from its base format (d = 1 for 1D/2D,
        h = 1 for 1D).
    bits : sequence of 4 int, optional
        Bits stored per expanded component (TexFormat.rgba_bits; 0 = constant).
        Components of at most 8 bits are packed as codes when every value is
        exactly representable; otherwise (or for wider components) the
        texels stay float32.

    Returns
    -------
    MipmapImages

    Raises
    ------
    ValueError
        On a wrong number of faces, faces with different level counts, or
        arrays not shaped (d, h, w, 4).
    """
    target = TextureTarget(target)
    nf = 6 if target == TextureTarget.TEXTURE_CUBE_MAP else 1
    if len(faces) != nf:
        raise ValueError(f"{target.name.lower()} needs {nf} face(s), got {len(faces)}")
    nl = len(faces[0])
    if nl == 0 or any(len(f) != nl for f in faces):
        raise ValueError("every face needs the same, non-zero number of levels")
    offsets = np.empty(nf * nl, np.int64)
    sizes = np.empty((nf * nl, 3), np.int32)
    chunks = []
    total = 0
    for f, levels in enumerate(faces):
        for i, img in enumerate(levels):
            a = np.asarray(img, dtype=np.float32)
            if a.ndim != 4 or a.shape[3] != 4:
                raise ValueError(f"level arrays must be (d, h, w, 4), got {a.shape}")
            d, h, w = a.shape[:3]
            offsets[f * nl + i] = total
            sizes[f * nl + i] = (w, h, d)
            chunks.append(a.reshape(-1, 4))
            total += d * h * w
    texels = np.concatenate(chunks, axis=0) if len(chunks) > 1 else chunks[0]
    packed = _pack_codes(texels, bits)
    levels_at = L.TB_HEADER
    lut_at = levels_at + 4 * nf * nl
    data_at = lut_at + 4 * 256
    if packed is None:
        storage, table = L.STORAGE_FLOAT, np.zeros((4, 256), np.float32)
        data = np.ascontiguousarray(texels, np.float32).view(np.uint32).reshape(-1)
    else:
        storage, data, table = packed
    blob = np.empty(data_at + data.size, np.uint32)
    blob[: L.TB_HEADER] = 0
    blob[L.TB_STORAGE] = storage
    blob[L.TB_TARGET] = int(target)
    blob[L.TB_NFACES] = nf
    blob[L.TB_NLEVELS] = nl
    blob[L.TB_LEVELS] = levels_at
    blob[L.TB_LUT] = lut_at
    blob[L.TB_DATA] = data_at
    table_rows = np.empty((nf * nl, 4), np.uint32)
    table_rows[:, 0] = offsets
    table_rows[:, 1:] = sizes
    blob[levels_at:lut_at] = table_rows.reshape(-1)
    blob[lut_at:data_at] = table.view(np.uint32).reshape(-1)
    blob[data_at:] = data
    return MipmapImages(target, blob, offsets, sizes, nf, nl)


@lru_cache(maxsize=256)
def _plan(params: SamplerParams, nlevels: int):
    """The sampler's kernel parameters (K.IP_*), chosen once per state."""
    min_img = image_filter(params.min_filter)
    mipmapped = params.min_filter in MIPMAP_FILTERS
    aniso = (
        params.max_anisotropy > 1.0
        and params.min_filter in (Filter.NEAREST_MIPMAP_LINEAR, Filter.LINEAR_MIPMAP_LINEAR)
        and params.target == TextureTarget.TEXTURE_2D
    )
    # With no mipmap choice and matching image filters, lambda cannot change
    # the result (softpipe funcs_none_no_filter_select): skip it.
    single = (not aniso) and min_img == params.mag_filter and (not mipmapped or nlevels == 1)
    ip = np.zeros(K.IP_COUNT, np.int64)
    ip[K.IP_TARGET] = int(params.target)
    ip[K.IP_MIN_FILTER] = int(params.min_filter)
    ip[K.IP_MAG_FILTER] = int(params.mag_filter)
    ip[K.IP_WRAP_S] = int(params.wrap_s)
    ip[K.IP_WRAP_T] = int(params.wrap_t)
    ip[K.IP_WRAP_R] = int(params.wrap_r)
    ip[K.IP_ANISO] = int(aniso)
    ip[K.IP_SINGLE] = int(single)
    ip.setflags(write=False)
    return single, ip


def sampler_floats(params: SamplerParams, unit_lod_bias: float = 0.0) -> np.ndarray:
    """The sampler's float parameters (K.FP_*): border, LOD range, bias, switch, anisotropy."""
    fp = np.zeros(K.FP_COUNT, np.float32)
    fp[0:4] = params.border_color
    min_lod = max(float(params.min_lod), 0.0)  # Mesa: "only positive values"
    max_lod = float(params.max_lod)
    if max_lod < min_lod:
        # Mesa's state tracker swaps them; the spec leaves this undefined.
        min_lod, max_lod = max_lod, min_lod
    fp[K.FP_MIN_LOD] = min_lod
    fp[K.FP_MAX_LOD] = max_lod
    bias = quantize_lod_bias(params.lod_bias) + quantize_lod_bias(unit_lod_bias)
    fp[K.FP_BIAS] = min(max(bias, -MAX_TEXTURE_LOD_BIAS), MAX_TEXTURE_LOD_BIAS)
    fp[K.FP_SWITCH] = params.mag_min_switch
    fp[K.FP_MAX_ANISO] = params.max_anisotropy
    return fp


def sampler_ints(images: MipmapImages, params: SamplerParams) -> np.ndarray:
    """The sampler's integer parameters (K.IP_*) for ``images``."""
    _check(images, params)
    return _plan(params, images.nlevels)[1]


def _check(images: MipmapImages, params: SamplerParams):
    if images.target != params.target:
        raise ValueError(
            f"images are {images.target.name.lower()} but the sampler is "
            f"{params.target.name.lower()}"
        )


def sample_texture(images: MipmapImages, params: SamplerParams, coords, derivs,
                   unit_lod_bias: float = 0.0) -> np.ndarray:
    """Filter a texture at every fragment (spec 3.8.6-3.8.9).

    The same kernel (``kernels.sample.sample_unit``) samples the fragments
    of a tile in the renderer; this runs it over a stream.

    Parameters
    ----------
    images : MipmapImages
        From :func:`pack_levels`.
    params : SamplerParams
        Sampler state; its target must match ``images``.
    coords : array_like of float32, shape (n, 4)
        Interpolated (s, t, r, q).  The lookup divides by q (as Mesa's
        lowered TXP, by multiplying with 1/q): 1D uses s/q, 2D s/q, t/q, 3D
        all three, cube maps the direction (s, t, r)/q.
    derivs : array_like of float32, shape (n, 6)
        d(s/q)/dx, d(t/q)/dx, d(r/q)/dx, d(s/q)/dy, d(t/q)/dy, d(r/q)/dy per
        fragment (constant over each 2x2 quad, softpipe style).  May be None
        when the sampler needs no level of detail.
    unit_lod_bias : float
        GL_TEXTURE_LOD_BIAS of the texture unit (texture environment).

    Returns
    -------
    ndarray of float32, shape (n, 4)
        Filtered RGBA.
    """
    _check(images, params)
    coords = np.ascontiguousarray(coords, dtype=np.float32)
    n = coords.shape[0]
    if coords.ndim != 2 or coords.shape[1] != 4:
        raise ValueError(f"coords must be (n, 4), got {coords.shape}")
    out = np.empty((n, 4), np.float32)
    if n == 0:
        return out
    single, ip = _plan(params, images.nlevels)
    if single:
        derivs = np.zeros((0, 6), np.float32)
    elif derivs is None:
        raise ValueError("this sampler needs derivatives for its level of detail")
    else:
        derivs = np.ascontiguousarray(derivs, dtype=np.float32)
        if derivs.shape != (n, 6):
            raise ValueError(f"derivs must be ({n}, 6), got {derivs.shape}")
    K.sample_stream(images.blob, ip, sampler_floats(params, unit_lod_bias), coords, derivs,
                    out, K.levels_address(), K.aniso_address() if ip[K.IP_ANISO] else 0)
    return out


def needs_derivatives(images: MipmapImages, params: SamplerParams) -> bool:
    """Whether sampling needs texture-coordinate derivatives (a level of detail).

    False when one image filter applies everywhere (MIN and MAG the same, no
    mipmaps, no anisotropy): the rasterizer can then skip the derivatives.
    """
    single, _ = _plan(params, images.nlevels)
    return not single


def compute_lambda(images: MipmapImages, params: SamplerParams, derivs) -> np.ndarray:
    """Unbiased, unclamped lambda per fragment (softpipe compute_lambda_*).

    Parameters
    ----------
    images : MipmapImages
        Supplies the base level's size.
    params : SamplerParams
        Supplies the target.
    derivs : array_like of float32, shape (n, 6)

    Returns
    -------
    ndarray of float32, shape (n,)
        log2(rho) with softpipe's table log2.
    """
    derivs = np.ascontiguousarray(derivs, dtype=np.float32)
    out = np.empty(derivs.shape[0], np.float32)
    w0, h0, d0 = images.base_size
    K.lambda_kernel(int(params.target), derivs, w0, h0, d0, out)
    return out
