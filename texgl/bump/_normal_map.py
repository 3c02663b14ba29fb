"""Height maps, normal maps, the colour encoding of vectors, the normalization cube map.

Image arrays follow glTexImage's order: element ``[j, i]`` is texel (i, j),
row 0 is t = 0, so +i is the +s direction and +j the +t direction of the
surface's tangent frame.
"""

from __future__ import annotations

import numbers
import os

import numpy as np

__all__ = ["encode_vectors", "decode_vectors", "height_from_image", "normal_map",
           "normalization_cube_map"]

# Rec. 601 luma weights (the ones GL's RGB -> luminance conversions use nowhere,
# but the usual choice for a grey height from a photo).
_LUMA = np.array([0.299, 0.587, 0.114])


def encode_vectors(v) -> np.ndarray:
    """Encode vectors with components in [-1, 1] as uint8: round((v + 1) * 127.5).

    Rounding is half up (floor(x + 1/2)), so 0 -> 128, 1 -> 255, -1 -> 0;
    components outside [-1, 1] are clipped.

    Parameters
    ----------
    v : array_like
        (..., k) float vectors.

    Returns
    -------
    numpy.ndarray
        uint8, same shape.
    """
    a = np.asarray(v, np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError("texgl.bump.encode_vectors: v has non-finite values")
    return np.floor(np.clip((a + 1.0) * 127.5, 0.0, 255.0) + 0.5).astype(np.uint8)


def decode_vectors(rgb) -> np.ndarray:
    """Inverse of :func:`encode_vectors` as GL's DOT3 combiner sees it: 2 c/255 - 1.

    Parameters
    ----------
    rgb : array_like
        uint8 (..., k) encoded vectors.

    Returns
    -------
    numpy.ndarray
        float64 (..., k), not renormalised.
    """
    a = np.asarray(rgb)
    if a.dtype != np.uint8:
        raise TypeError(f"texgl.bump.decode_vectors: rgb must be uint8, got {a.dtype}")
    return a.astype(np.float64) * (2.0 / 255.0) - 1.0


def height_from_image(img) -> np.ndarray:
    """A height map in [0, 1] from a grey or colour image (or an image file).

    Parameters
    ----------
    img : array_like or str or os.PathLike
        (h, w) or (h, w, c) with c = 1 (grey), 2 (grey, alpha), 3 (RGB) or
        4 (RGBA); uint8 (/255), uint16 (/65535), bool, or float (taken as
        0..1 heights, not clipped).  Colour images give their Rec. 601 luma
        0.299 R + 0.587 G + 0.114 B; alpha is ignored.  A path is read with
        :func:`texgl.imagefile.read_image` and flipped to GL's row order
        (bottom row first, row 0 = t = 0); an array is taken as given.

    Returns
    -------
    numpy.ndarray
        float64 (h, w).
    """
    if isinstance(img, (str, os.PathLike)):
        from ..imagefile import gl_rows, read_image
        img = gl_rows(read_image(img))
    a = np.asarray(img)
    if a.dtype == object or not (np.issubdtype(a.dtype, np.number) or a.dtype == np.bool_) \
            or np.issubdtype(a.dtype, np.complexfloating):
        raise TypeError(f"texgl.bump.height_from_image: img must be a numeric image, got dtype {a.dtype}")
    if a.ndim == 3 and 1 <= a.shape[2] <= 4:
        pass
    elif a.ndim == 2:
        a = a[:, :, None]
    else:
        raise ValueError(f"texgl.bump.height_from_image: img must be (h, w) or (h, w, c) with "
                         f"c in 1..4, got shape {a.shape}")
    if a.shape[0] == 0 or a.shape[1] == 0:
        raise ValueError("texgl.bump.height_from_image: img has no pixels")
    if a.dtype == np.uint8:
        f = a.astype(np.float64) / 255.0
    elif a.dtype == np.uint16:
        f = a.astype(np.float64) / 65535.0
    elif a.dtype == np.bool_:
        f = a.astype(np.float64)
    elif np.issubdtype(a.dtype, np.floating):
        f = a.astype(np.float64)
    else:
        raise TypeError(f"texgl.bump.height_from_image: integer images must be uint8 or uint16, "
                        f"got {a.dtype}")
    if not np.all(np.isfinite(f)):
        raise ValueError("texgl.bump.height_from_image: img has non-finite values")
    if f.shape[2] >= 3:
        return f[:, :, :3] @ _LUMA
    return f[:, :, 0].copy()


def _wrap_pair(wrap):
    if isinstance(wrap, (bool, np.bool_)):
        return bool(wrap), bool(wrap)
    if isinstance(wrap, tuple) and len(wrap) == 2 and all(isinstance(w, (bool, np.bool_)) for w in wrap):
        return bool(wrap[0]), bool(wrap[1])
    raise TypeError(f"texgl.bump.normal_map: wrap must be a bool or (wrap_s, wrap_t) bools, got {wrap!r}")


def _derivative(h, axis, wrap):
    """Central difference along ``axis`` in texel units; one-sided at clamped edges."""
    if wrap:
        return 0.5 * (np.roll(h, -1, axis=axis) - np.roll(h, 1, axis=axis))
    if h.shape[axis] < 2:
        return np.zeros_like(h)
    return np.gradient(h, axis=axis)     # central inside, one-sided first order at the edges


def normal_map(height, strength: float = 1.0, wrap=True, *, encode: bool = True) -> np.ndarray:
    """Tangent-space normal map of a height field by central differences.

    n = normalize(-strength dh/ds, -strength dh/dt, 1), with the derivatives
    in height units per texel: (h[j, i+1] - h[j, i-1]) / 2 and
    (h[j+1, i] - h[j-1, i]) / 2.  Encoded as round((n + 1) 127.5) per
    component, the layout DOT3 texture combiners expect (2 c - 1 in 0..1
    units), so a flat map is (128, 128, 255).

    Parameters
    ----------
    height : array_like
        (h, w) or (h, w, 1) heights, row 0 = t = 0; uint8/uint16/bool images are
        scaled to 0..1 as by :func:`height_from_image`, floats are used as they are.
    strength : float, optional
        Slope scale (default 1: a height step of 1 per texel is 45 degrees).
        Negative values invert the relief.
    wrap : bool or (bool, bool), optional
        Periodic differences across the edges in s and t (default True,
        for REPEAT textures); False uses one-sided differences at that edge.
    encode : bool, optional
        Return uint8 RGB (default); False returns the float unit normals.

    Returns
    -------
    numpy.ndarray
        uint8 (h, w, 3), or float64 (h, w, 3) with ``encode=False``.
    """
    if isinstance(strength, (bool, np.bool_)) or not isinstance(strength, numbers.Real) \
            or not np.isfinite(strength):
        raise TypeError(f"texgl.bump.normal_map: strength must be a finite real number, got {strength!r}")
    ws, wt = _wrap_pair(wrap)
    a = np.asarray(height)
    if a.ndim == 3 and a.shape[2] == 1:
        a = a[:, :, 0]
    if a.ndim != 2:
        raise ValueError(f"texgl.bump.normal_map: height must be (h, w) or (h, w, 1), got shape "
                         f"{a.shape}; use height_from_image for colour images")
    h = height_from_image(a)
    dhds = _derivative(h, 1, ws)
    dhdt = _derivative(h, 0, wt)
    n = np.empty(h.shape + (3,), np.float64)
    n[..., 0] = -float(strength) * dhds
    n[..., 1] = -float(strength) * dhdt
    n[..., 2] = 1.0
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return encode_vectors(n) if encode else n


def normalization_cube_map(size: int) -> np.ndarray:
    """Cube map whose texels encode their own unit lookup direction.

    Looked up with an unnormalised vector as (s, t, r) texture coordinates,
    it returns that vector normalised and encoded for DOT3 (the classic
    fix for a light vector shortened by interpolation).  Faces follow the
    spec 3.8.6 selection table (as :func:`texgl.envmap.directions`).

    Parameters
    ----------
    size : int
        Face edge, 1..4096.

    Returns
    -------
    numpy.ndarray
        uint8 (6, size, size, 3): faces +X, -X, +Y, -Y, +Z, -Z, each in
        glTexImage2D row order; texel (i, j) encodes the direction of
        s = (i + 1/2)/size, t = (j + 1/2)/size.
    """
    if isinstance(size, (bool, np.bool_)) or not isinstance(size, numbers.Integral):
        raise TypeError(f"texgl.bump.normalization_cube_map: size must be an int, got {size!r}")
    if not 1 <= int(size) <= 4096:
        raise ValueError(f"texgl.bump.normalization_cube_map: size must be in 1..4096, got {size}")
    from .. import envmap
    return encode_vectors(envmap.directions("cube", int(size)))
