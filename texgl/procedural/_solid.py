"""Colour maps and baking procedural functions into texture images.

A colour map turns 0..1 values into colours by piecewise-linear
interpolation between stops.  :func:`solid_texture` samples a function at
the texel centres of a 3D (or 2D) image and returns uint8 texels laid out
for glTexImage3D / glTexImage2D; :func:`solid_mipmaps` bakes a whole mipmap
chain, each level band limited to its own texel size.
"""

from __future__ import annotations

import numbers

import numpy as np

from ._functions import PATTERNS, _where, evaluate

__all__ = ["COLORMAPS", "colormap", "colormap_stops", "solid_texture", "solid_mipmaps",
           "texel_centres"]

#: Named colour maps: (positions, RGB colours) stops, values in [0, 1].
COLORMAPS = {
    "gray": ((0.0, 1.0), ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))),
    # Light early wood (0) to the dark late-wood ring (1).
    "wood": ((0.0, 0.55, 1.0), ((0.88, 0.68, 0.42), (0.74, 0.52, 0.30), (0.46, 0.27, 0.12))),
    # Dark veins at low values, white stone elsewhere.
    "marble": ((0.0, 0.08, 0.3, 1.0), ((0.16, 0.16, 0.24), (0.42, 0.42, 0.50),
                                       (0.85, 0.85, 0.86), (0.98, 0.97, 0.94))),
    # Two-colour blocks: cream (0) and brick red (1).
    "block": ((0.0, 1.0), ((0.95, 0.92, 0.82), (0.72, 0.14, 0.10))),
}


def _stops(cmap, func: str):
    if isinstance(cmap, str):
        if cmap not in COLORMAPS:
            raise ValueError(f"{_where(func)}: colormap must be one of "
                             f"{sorted(COLORMAPS)} or a stop list, got {cmap!r}")
        pos, cols = COLORMAPS[cmap]
        return np.asarray(pos, np.float64), np.asarray(cols, np.float64)
    if isinstance(cmap, tuple) and len(cmap) == 2 and np.ndim(cmap[0]) == 1 and np.ndim(cmap[1]) == 2:
        pos, cols = (np.asarray(cmap[0], np.float64), np.asarray(cmap[1], np.float64))
    else:
        try:
            cols = np.asarray(cmap, np.float64)
        except (TypeError, ValueError):
            raise TypeError(f"{_where(func)}: colormap must be a name, a (k, c) array "
                            f"of colours or a (positions, colours) pair, got {cmap!r}") from None
        if cols.ndim != 2:
            raise ValueError(f"{_where(func)}: a colormap array must be (k, c) colours, "
                             f"got shape {cols.shape}")
        pos = np.linspace(0.0, 1.0, cols.shape[0])
    if cols.ndim != 2 or not 1 <= cols.shape[1] <= 4 or cols.shape[0] < 1 or pos.shape != cols.shape[:1]:
        raise ValueError(f"{_where(func)}: colormap needs k positions and (k, c) colours "
                         f"with c in 1..4, got {pos.shape} and {cols.shape}")
    if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(cols))) or np.any(np.diff(pos) < 0):
        raise ValueError(f"{_where(func)}: colormap positions must be finite and "
                         f"increasing, colours finite")
    return pos, cols


def colormap_stops(cmap, where: str = "texgl.procedural.colormap_stops"):
    """A colour map as validated stops: ``(positions (k,), colours (k, c))`` float64.

    ``cmap`` takes the forms :func:`colormap` accepts; ``where`` names the
    caller in the TypeError / ValueError a bad map raises.
    """
    return _stops(cmap, where)


def colormap(values, cmap="gray") -> np.ndarray:
    """Map 0..1 values to colours by linear interpolation between stops.

    Parameters
    ----------
    values : array_like
        Values; clipped to [0, 1] (and to the first/last stop).
    cmap : str, (k, c) array_like or (positions, colours)
        A name of :data:`COLORMAPS` (``"gray"``, ``"wood"``, ``"marble"``,
        ``"block"``), k colours spread evenly over [0, 1], or explicit
        increasing positions with their colours (c = 1..4 channels, 0..1).

    Returns
    -------
    numpy.ndarray
        float64, ``values.shape + (c,)``, in the colours' range.
    """
    return _apply_colormap(values, cmap, "colormap")


def _apply_colormap(values, cmap, func):
    pos, cols = _stops(cmap, func)
    v = np.asarray(values, np.float64)
    if not np.all(np.isfinite(v)):
        raise ValueError(f"texgl.procedural.{func}: values has non-finite values")
    v = np.clip(v, 0.0, 1.0)
    out = np.empty(v.shape + (cols.shape[1],), np.float64)
    for c in range(cols.shape[1]):          # one np.interp per channel
        out[..., c] = np.interp(v, pos, cols[:, c])
    return out


def _size(size, func: str):
    if isinstance(size, numbers.Integral) and not isinstance(size, bool):
        dims = (int(size),) * 3
    else:
        try:
            dims = tuple(size)
        except TypeError:
            raise TypeError(f"texgl.procedural.{func}: size must be an int or (width, height[, depth]), "
                            f"got {size!r}") from None
        if len(dims) not in (2, 3) or not all(isinstance(d, numbers.Integral) and not isinstance(d, bool)
                                              for d in dims):
            raise TypeError(f"texgl.procedural.{func}: size must be an int or 2 or 3 ints "
                            f"(width, height[, depth]), got {size!r}")
        dims = tuple(int(d) for d in dims)
    if not all(1 <= d <= 4096 for d in dims):
        raise ValueError(f"texgl.procedural.{func}: every size must be in 1..4096, got {dims}")
    return dims


def texel_centres(size):
    """Coordinates of the texel centres of a (width, height[, depth]) image.

    Texel (i, j, k) is centred at ((i + 1/2)/w, (j + 1/2)/h, (k + 1/2)/d);
    the returned arrays are shaped (d, h, w) (or (h, w)) like the image,
    so row j is t = (j + 1/2)/h, GL's first row the bottom.

    Returns
    -------
    tuple of numpy.ndarray
        (x, y) or (x, y, z), float64, broadcastable to the image shape.
    """
    dims = _size(size, "texel_centres")
    c = [(np.arange(n, dtype=np.float64) + 0.5) / n for n in dims]
    if len(dims) == 2:
        return c[0][None, :], c[1][:, None]
    return c[0][None, None, :], c[1][None, :, None], c[2][:, None, None]


_SIGNED = {"noise", "fbm"}


def _values(func, dims, z, filter_width, params, name):
    """Evaluate ``func`` on the texel centres -> (shape) values or (shape, c) colours."""
    if len(dims) == 2:
        x, y = texel_centres(dims)
        zz = z
    else:
        x, y, zz = texel_centres(dims)
    if isinstance(filter_width, str):
        if filter_width != "texel":
            raise ValueError(f"texgl.procedural.{name}: filter_width must be a number, an array, "
                             f"(wx, wy, wz) or 'texel', got {filter_width!r}")
        filter_width = (1.0 / dims[0], 1.0 / dims[1], 1.0 / dims[2] if len(dims) == 3 else 0.0)
    shape = tuple(reversed(dims))
    if isinstance(func, str):
        if func not in PATTERNS:
            raise ValueError(f"texgl.procedural.{name}: func must be one of {sorted(PATTERNS)} "
                             f"or a callable, got {func!r}")
        v = np.broadcast_to(evaluate(func, x, y, zz, filter_width=filter_width, **params), shape)
        if func in _SIGNED:
            v = 0.5 + 0.5 * v
        return v
    if not callable(func):
        raise TypeError(f"texgl.procedural.{name}: func must be a pattern name or a callable, "
                        f"got {func!r}")
    kw = dict(params)
    if not (np.isscalar(filter_width) and filter_width == 0):
        kw["filter_width"] = filter_width
    v = np.asarray(func(x, y, zz, **kw), np.float64)
    if v.shape[:len(shape)] == shape and v.ndim == len(shape) + 1:
        return v
    try:
        return np.broadcast_to(v, shape)
    except ValueError:
        raise ValueError(f"texgl.procedural.{name}: func returned shape {v.shape}, expected "
                         f"{shape} values or {shape + ('c',)} colours") from None


def solid_texture(func, size, colormap=None, *, z: float = 0.0, filter_width=0.0, **params):
    """Bake a procedural function into a 3D (or 2D) uint8 texture image.

    Parameters
    ----------
    func : str or callable
        A pattern name (``"wood"``, ``"block"``, ``"marble"``, ``"checker"``,
        ``"turbulence"``, ``"noise"``, ``"fbm"``; the signed noise and fbm
        are mapped by 0.5 + 0.5 v), or ``func(x, y, z, **params)`` returning
        values (0..1) or colours with a last axis of 1..4 channels.  It is
        given ``filter_width=`` only when that is not 0.
    size : int or (width, height) or (width, height, depth)
        In glTexImage's argument order; an int is a cube.
    colormap : str or stops, optional
        Colour map of the values (see :func:`colormap`); default: one
        luminance channel.
    z : float, optional
        The slice of space a 2D image shows (default 0).
    filter_width : float, (wx, wy, wz) or 'texel', optional
        Band limit; ``'texel'`` filters over one texel (1/w, 1/h, 1/d), which
        prefilters the image for its own resolution (an area average for
        block and checker).  Default 0: point samples at the texel centres.
    **params
        Options of the pattern (``frequency=``, ``noise=``, ``seed=``, ...).

    Returns
    -------
    numpy.ndarray
        uint8 (depth, height, width, c) for 3D, (height, width, c) for 2D,
        texel (i, j, k) at ((i + 1/2)/w, (j + 1/2)/h, (k + 1/2)/d), row 0
        first as glTexImage reads it; values round(255 v) clipped.

    Examples
    --------
    >>> img = solid_texture("wood", 32, colormap="wood", frequency=8)
    >>> img.shape
    (32, 32, 32, 3)
    """
    dims = _size(size, "solid_texture")
    zf = float(z) if isinstance(z, numbers.Real) and not isinstance(z, bool) else None
    if zf is None or not np.isfinite(zf):
        raise TypeError(f"texgl.procedural.solid_texture: z must be a finite real number, got {z!r}")
    v = _values(func, dims, zf, filter_width, params, "solid_texture")
    shape = tuple(reversed(dims))
    if v.ndim == len(shape) + 1:
        if colormap is not None:
            raise ValueError("texgl.procedural.solid_texture: func returned colours; "
                             "colormap must be None")
        if not 1 <= v.shape[-1] <= 4:
            raise ValueError(f"texgl.procedural.solid_texture: func returned {v.shape[-1]} "
                             f"channels, expected 1..4")
        col = v
    elif colormap is None:
        col = v[..., None]
    else:
        col = _apply_colormap(v, colormap, "solid_texture")
    if not np.all(np.isfinite(col)):
        raise ValueError("texgl.procedural.solid_texture: func returned non-finite values")
    return np.floor(np.clip(col, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def solid_mipmaps(func, size, colormap=None, *, z: float = 0.0, **params) -> list:
    """Every mipmap level of :func:`solid_texture`, each band limited to its texel.

    Level L has size max(1, floor(n / 2^L)) per axis (spec 3.8.10) and is
    evaluated with ``filter_width='texel'`` at its own texel centres, so it
    is the function prefiltered for that resolution rather than a box
    reduction of level 0.

    Returns
    -------
    list of numpy.ndarray
        Levels 0, 1, ... down to 1 x 1 (x 1), shaped as by :func:`solid_texture`.
    """
    dims = _size(size, "solid_mipmaps")
    levels = []
    while True:
        levels.append(solid_texture(func, dims, colormap, z=z, filter_width="texel", **params))
        if all(d == 1 for d in dims):
            return levels
        dims = tuple(max(1, d // 2) for d in dims)
