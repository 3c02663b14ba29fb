"""Texture internal formats: what a texel stores and how precisely (spec 3.8.1).

An internal format is a small frozen :class:`TexFormat`: its base format
(spec table 3.15) and the bits Mesa keeps per component.  texgl stores
every texel as float32 RGBA already expanded from its base format, but
quantised to those bits, so sampling sees the values Mesa samples.

Bits per component are the ones Mesa softpipe picks (st_format.c
``st_choose_format``'s format table, then the first format softpipe
supports) -- measured with glGetTexLevelParameter on Mesa 22 softpipe:

* unsized RGB/RGBA/1-4, *8 formats, ALPHA4, LUMINANCE4, INTENSITY4,
  LUMINANCE6_ALPHA2 -> 8 bits;
* RGBA2 and RGBA4 -> B4G4R4A4 (4 bits), RGB4 -> 4 bits, RGB5 -> B5G5R5X1,
  RGB5_A1 -> 5/5/5/1, R3_G3_B2 -> 3/3/2, RGB10 -> 10 bits,
  RGB10_A2 -> 10/10/10/2, LUMINANCE4_ALPHA4 -> 4/4;
* the 12- and 16-bit formats -> 16 bits per component.

Quantisation is Mesa's float-to-unorm: ``round(clamp(x, 0, 1) * (2^b - 1))``
with ties to even (``_mesa_float_to_unorm``).  Mesa's integer paths
(``_mesa_unorm_to_unorm``) round to nearest too and agree with this for
every 8- and 16-bit input (they never hit a tie).

Deliberate deviation: the generic ``COMPRESSED_*`` formats are stored
uncompressed at 8 bits (Mesa softpipe compresses COMPRESSED_RGB/RGBA with
S3TC, a lossy encoding texgl does not reproduce; the spec lets an
implementation choose not to compress).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .modes import BaseFormat

__all__ = ["TexFormat", "FORMATS", "get_format", "choose_matching", "expand_to_base", "quantize",
           "store_texels", "texels_for_readback"]


@dataclass(frozen=True)
class TexFormat:
    """One texture internal format.

    Attributes
    ----------
    name : str
        Upper-case GL name without the ``GL_`` prefix, e.g. ``'RGBA8'``.
    base : BaseFormat
        Base internal format (spec table 3.15).
    red, green, blue, alpha, luminance, intensity, depth : int
        Stored bits per component, as glGetTexLevelParameter reports them.
    """

    name: str
    base: BaseFormat
    red: int = 0
    green: int = 0
    blue: int = 0
    alpha: int = 0
    luminance: int = 0
    intensity: int = 0
    depth: int = 0

    @property
    def rgba_bits(self) -> tuple:
        """Bits of each component of the expanded RGBA texel (0 = constant)."""
        b = self.base
        if b == BaseFormat.ALPHA:
            return (0, 0, 0, self.alpha)
        if b == BaseFormat.LUMINANCE:
            return (self.luminance,) * 3 + (0,)
        if b == BaseFormat.LUMINANCE_ALPHA:
            return (self.luminance,) * 3 + (self.alpha,)
        if b == BaseFormat.INTENSITY:
            return (self.intensity,) * 4
        if b == BaseFormat.DEPTH_COMPONENT:
            return (self.depth,) * 3 + (0,)
        if b == BaseFormat.RGB:
            return (self.red, self.green, self.blue, 0)
        return (self.red, self.green, self.blue, self.alpha)

    def __repr__(self):
        return f"TexFormat({self.name}, base={self.base.name.lower()}, bits={self.rgba_bits})"


def _f(name, base, **bits):
    return TexFormat(name, base, **bits)


_A, _L, _LA, _I, _RGB, _RGBA, _D = (BaseFormat.ALPHA, BaseFormat.LUMINANCE,
                                    BaseFormat.LUMINANCE_ALPHA, BaseFormat.INTENSITY,
                                    BaseFormat.RGB, BaseFormat.RGBA,
                                    BaseFormat.DEPTH_COMPONENT)


def _rgb(n, r, g=None, b=None):
    g = r if g is None else g
    b = r if b is None else b
    return _f(n, _RGB, red=r, green=g, blue=b)


def _rgba(n, r, a, g=None, b=None):
    g = r if g is None else g
    b = r if b is None else b
    return _f(n, _RGBA, red=r, green=g, blue=b, alpha=a)


_LIST = [
    _f("1", _L, luminance=8), _f("2", _LA, luminance=8, alpha=8),
    _rgb("3", 8), _rgba("4", 8, 8),
    _f("ALPHA", _A, alpha=8), _f("ALPHA4", _A, alpha=8), _f("ALPHA8", _A, alpha=8),
    _f("ALPHA12", _A, alpha=16), _f("ALPHA16", _A, alpha=16),
    _f("LUMINANCE", _L, luminance=8), _f("LUMINANCE4", _L, luminance=8),
    _f("LUMINANCE8", _L, luminance=8), _f("LUMINANCE12", _L, luminance=16),
    _f("LUMINANCE16", _L, luminance=16),
    _f("LUMINANCE_ALPHA", _LA, luminance=8, alpha=8),
    _f("LUMINANCE4_ALPHA4", _LA, luminance=4, alpha=4),
    _f("LUMINANCE6_ALPHA2", _LA, luminance=8, alpha=8),
    _f("LUMINANCE8_ALPHA8", _LA, luminance=8, alpha=8),
    _f("LUMINANCE12_ALPHA4", _LA, luminance=16, alpha=16),
    _f("LUMINANCE12_ALPHA12", _LA, luminance=16, alpha=16),
    _f("LUMINANCE16_ALPHA16", _LA, luminance=16, alpha=16),
    _f("INTENSITY", _I, intensity=8), _f("INTENSITY4", _I, intensity=8),
    _f("INTENSITY8", _I, intensity=8), _f("INTENSITY12", _I, intensity=16),
    _f("INTENSITY16", _I, intensity=16),
    _rgb("R3_G3_B2", 3, 3, 2), _rgb("RGB", 8), _rgb("RGB4", 4), _rgb("RGB5", 5),
    _rgb("RGB8", 8), _rgb("RGB10", 10), _rgb("RGB12", 16), _rgb("RGB16", 16),
    _rgba("RGBA", 8, 8), _rgba("RGBA2", 4, 4), _rgba("RGBA4", 4, 4), _rgba("RGB5_A1", 5, 1),
    _rgba("RGBA8", 8, 8), _rgba("RGB10_A2", 10, 2), _rgba("RGBA12", 16, 16),
    _rgba("RGBA16", 16, 16),
    # Stored formats Mesa picks for unsized formats with matching packed data
    # (see choose_matching); not accepted as internal formats by GL 1.5.
    _rgb("RGB565", 5, 6, 5),
    # Generic compressed formats: stored uncompressed (see the module docstring).
    _f("COMPRESSED_ALPHA", _A, alpha=8), _f("COMPRESSED_LUMINANCE", _L, luminance=8),
    _f("COMPRESSED_LUMINANCE_ALPHA", _LA, luminance=8, alpha=8),
    _f("COMPRESSED_INTENSITY", _I, intensity=8),
    _rgb("COMPRESSED_RGB", 8), _rgba("COMPRESSED_RGBA", 8, 8),
    # S3TC: images given compressed are decoded to these (texture_compression.py);
    # glTexImage with one of them stores the image uncompressed (and warns).
    _rgb("COMPRESSED_RGB_S3TC_DXT1_EXT", 8), _rgba("COMPRESSED_RGBA_S3TC_DXT1_EXT", 8, 8),
    _rgba("COMPRESSED_RGBA_S3TC_DXT3_EXT", 8, 8), _rgba("COMPRESSED_RGBA_S3TC_DXT5_EXT", 8, 8),
    _f("DEPTH_COMPONENT", _D, depth=24), _f("DEPTH_COMPONENT16", _D, depth=16),
    _f("DEPTH_COMPONENT24", _D, depth=24), _f("DEPTH_COMPONENT32", _D, depth=32),
]

#: Every internal format texgl accepts, by name.
FORMATS: dict = {f.name: f for f in _LIST}


def get_format(name: str) -> TexFormat:
    """The :class:`TexFormat` called ``name`` (e.g. ``'rgba8'``, ``'GL_RGB5_A1'``).

    Raises
    ------
    ValueError
        For an unknown name; the message lists the valid ones.
    """
    key = str(name).upper()
    if key.startswith("GL_"):
        key = key[3:]
    try:
        return FORMATS[key]
    except KeyError:
        raise ValueError(
            f"unknown internal format {name!r}; valid choices are "
            + ", ".join(sorted(FORMATS))) from None


# Mesa st_format.c picks, for an *unsized* internal format, the stored format
# that matches the client format/type exactly when softpipe has one
# (st_choose_matching_format).  Measured on Mesa 22 softpipe with
# glGetTexLevelParameter: (unsized base, client format, client type) -> stored.
_MATCHING = {
    ("RGB", "RGB", "UNSIGNED_BYTE_3_3_2"): "R3_G3_B2",
    ("RGB", "RGB", "UNSIGNED_BYTE_2_3_3_REV"): "R3_G3_B2",
    ("RGB", "RGB", "UNSIGNED_SHORT_5_6_5"): "RGB565",
    ("RGB", "RGB", "UNSIGNED_SHORT_5_6_5_REV"): "RGB565",
    ("RGB", "RGBA", "UNSIGNED_SHORT_5_5_5_1"): "RGB5",
    ("RGB", "BGRA", "UNSIGNED_SHORT_5_5_5_1"): "RGB5",
    ("RGB", "RGBA", "UNSIGNED_INT_2_10_10_10_REV"): "RGB10",
    ("RGB", "BGRA", "UNSIGNED_INT_2_10_10_10_REV"): "RGB10",
    ("RGBA", "RGBA", "UNSIGNED_SHORT"): "RGBA16",
    ("ALPHA", "ALPHA", "UNSIGNED_SHORT"): "ALPHA16",
    ("LUMINANCE", "LUMINANCE", "UNSIGNED_SHORT"): "LUMINANCE16",
    ("LUMINANCE_ALPHA", "LUMINANCE_ALPHA", "UNSIGNED_SHORT"): "LUMINANCE16_ALPHA16",
}
for _fmt in ("RGBA", "BGRA"):
    for _t, _s in (("UNSIGNED_SHORT_4_4_4_4", "RGBA4"), ("UNSIGNED_SHORT_4_4_4_4_REV", "RGBA4"),
                   ("UNSIGNED_SHORT_5_5_5_1", "RGB5_A1"), ("UNSIGNED_SHORT_1_5_5_5_REV", "RGB5_A1"),
                   ("UNSIGNED_INT_10_10_10_2", "RGB10_A2"),
                   ("UNSIGNED_INT_2_10_10_10_REV", "RGB10_A2")):
        _MATCHING[("RGBA", _fmt, _t)] = _s


def choose_matching(fmt: TexFormat, client_format: str, client_type: str) -> TexFormat:
    """The format Mesa stores an unsized internal format in, given the client data.

    Mesa softpipe stores e.g. GL_RGB with GL_UNSIGNED_SHORT_5_6_5 data as
    RGB565 and GL_RGBA with GL_UNSIGNED_SHORT data at 16 bits.  Sized
    formats and the GL 1.0 counts 1-4 are never changed.

    Parameters
    ----------
    fmt : TexFormat
        The internal format's descriptor.
    client_format, client_type : str
        Names of the client PixelFormat / PixelType (e.g. 'RGB', 'UNSIGNED_SHORT_5_6_5').

    Returns
    -------
    TexFormat
    """
    name = _MATCHING.get((fmt.name, client_format, client_type))
    return fmt if name is None else FORMATS[name]


def expand_to_base(rgba: np.ndarray, base: BaseFormat) -> np.ndarray:
    """Keep the components of a base format and fill the rest (spec table 3.15, 3.8.13).

    ALPHA -> (0, 0, 0, A); LUMINANCE -> (R, R, R, 1); LUMINANCE_ALPHA ->
    (R, R, R, A); INTENSITY -> (R, R, R, R); RGB -> (R, G, B, 1); RGBA as is;
    DEPTH_COMPONENT (with DEPTH_TEXTURE_MODE = LUMINANCE) -> (D, D, D, 1)
    where D is the R component.

    Parameters
    ----------
    rgba : ndarray of float32, shape (..., 4)
    base : BaseFormat

    Returns
    -------
    ndarray of float32, shape (..., 4), a new array.
    """
    base = BaseFormat(base)
    out = np.empty(rgba.shape, np.float32)
    r = rgba[..., 0]
    if base == BaseFormat.ALPHA:
        out[..., 0:3] = 0.0
        out[..., 3] = rgba[..., 3]
    elif base in (BaseFormat.LUMINANCE, BaseFormat.DEPTH_COMPONENT):
        out[..., 0:3] = r[..., None]
        out[..., 3] = 1.0
    elif base == BaseFormat.LUMINANCE_ALPHA:
        out[..., 0:3] = r[..., None]
        out[..., 3] = rgba[..., 3]
    elif base == BaseFormat.INTENSITY:
        out[...] = r[..., None]
    elif base == BaseFormat.RGB:
        out[..., 0:3] = rgba[..., 0:3]
        out[..., 3] = 1.0
    else:
        out[...] = rgba
    return out


def quantize(texels: np.ndarray, fmt: TexFormat) -> np.ndarray:
    """Round expanded RGBA texels to the stored precision of ``fmt``, in place.

    Each component with b bits becomes ``round(clamp(x, 0, 1) * (2^b - 1)) /
    (2^b - 1)``, ties to even for 8 bits and up otherwise (as softpipe).  Components the base format
    fixes (the 0s and 1s of :func:`expand_to_base`) are left alone.

    Parameters
    ----------
    texels : ndarray of float32, shape (..., 4)
    fmt : TexFormat

    Returns
    -------
    ndarray
        ``texels``.
    """
    # In float32, after clamping, as softpipe stores them (measured): 8-bit
    # components round half to even (_mesa_float_to_unorm), the other sizes
    # round half up (util_format's float-to-unorm packing).
    groups: dict = {}
    for c, bits in enumerate(fmt.rgba_bits):
        if bits > 0:
            groups.setdefault(bits, []).append(c)
    for bits, chans in groups.items():
        sel = slice(chans[0], chans[-1] + 1) if chans == list(range(chans[0], chans[-1] + 1)) else chans
        x = np.clip(texels[..., sel], np.float32(0.0), np.float32(1.0))
        if bits < 24:
            m = np.float32((1 << bits) - 1)
            if bits == 8:
                np.rint(x * m, out=x)
            else:
                np.floor(x * m + np.float32(0.5), out=x)
            x /= m
        texels[..., sel] = x
    return texels


def store_texels(rgba: np.ndarray, fmt: TexFormat) -> np.ndarray:
    """What a texture of format ``fmt`` stores for incoming RGBA (spec 3.8.1).

    :func:`expand_to_base`, then :func:`quantize`.

    Parameters
    ----------
    rgba : ndarray of float32, shape (..., 4)
        Unpacked pixels (spec 3.6.4 "Final Expansion to RGBA").
    fmt : TexFormat

    Returns
    -------
    ndarray of float32, shape (..., 4)
    """
    return quantize(expand_to_base(rgba, fmt.base), fmt)


def texels_for_readback(texels: np.ndarray, base: BaseFormat) -> np.ndarray:
    """The RGBA glGetTexImage packs from (Mesa texgetimage.c).

    Mesa reads luminance and intensity textures with L or I in R only:
    LUMINANCE -> (L, 0, 0, 1), LUMINANCE_ALPHA -> (L, 0, 0, A),
    INTENSITY -> (I, 0, 0, 1); ALPHA is (0, 0, 0, A).  Measured on softpipe.

    Parameters
    ----------
    texels : ndarray of float32, shape (..., 4)
        Stored (expanded) texels.
    base : BaseFormat

    Returns
    -------
    ndarray of float32, shape (..., 4)
    """
    base = BaseFormat(base)
    out = np.array(texels, np.float32, copy=True)
    if base in (BaseFormat.LUMINANCE, BaseFormat.LUMINANCE_ALPHA, BaseFormat.INTENSITY,
                BaseFormat.DEPTH_COMPONENT):
        out[..., 1:3] = 0.0
        if base != BaseFormat.LUMINANCE_ALPHA:
            out[..., 3] = 1.0
    return out
