"""Vectorised procedural functions: noise, fbm, turbulence, wood, block, marble, checker.

Arguments are validated here (clear TypeError/ValueError naming the
function and argument); the Numba kernels in
:mod:`texgl.pipeline.kernels.noise` do the arithmetic, one point at a time.
"""

from __future__ import annotations

import inspect
import numbers
from functools import lru_cache

import numpy as np

from ..pipeline.kernels import noise as _k

__all__ = ["noise", "fbm", "turbulence", "wood", "block", "marble", "checker",
           "permutation", "PATTERNS", "evaluate", "pattern_options", "pattern_spec"]

_MAX_OCTAVES = 32
_UINT64_LIMIT = 1 << 64


# --- validation ---------------------------------------------------------------------

def _where(func: str) -> str:
    """The caller named in messages: a function of this module, or a dotted name given."""
    return func if "." in func else f"texgl.procedural.{func}"


def _seed(seed, func: str) -> int:
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"{_where(func)}: seed must be an int in [0, 2**64), got {seed!r}")
    seed = int(seed)
    if not 0 <= seed < _UINT64_LIMIT:
        raise ValueError(f"{_where(func)}: seed must be in [0, 2**64), got {seed}")
    return seed


def _real(value, name: str, func: str, lo=None, lo_open=False) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{_where(func)}: {name} must be a real number, got {value!r}")
    v = float(value)
    if not np.isfinite(v):
        raise ValueError(f"{_where(func)}: {name} must be finite, got {v}")
    if lo is not None and (v <= lo if lo_open else v < lo):
        rel = ">" if lo_open else ">="
        raise ValueError(f"{_where(func)}: {name} must be {rel} {lo}, got {v}")
    return v


def _octaves(value, func: str) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{_where(func)}: octaves must be an int in 0..{_MAX_OCTAVES}, "
                        f"got {value!r}")
    v = int(value)
    if not 0 <= v <= _MAX_OCTAVES:
        raise ValueError(f"{_where(func)}: octaves must be in 0..{_MAX_OCTAVES}, got {v}")
    return v


def _coords(arrays, names, func: str):
    out = []
    for a, name in zip(arrays, names):
        try:
            arr = np.asarray(a)
        except Exception as e:               # ragged lists and the like
            raise TypeError(f"texgl.procedural.{func}: {name} is not an array of numbers ({e})") from None
        if arr.dtype == object or not (np.issubdtype(arr.dtype, np.number) or arr.dtype == np.bool_) \
                or np.issubdtype(arr.dtype, np.complexfloating):
            raise TypeError(f"texgl.procedural.{func}: {name} must hold real numbers, "
                            f"got dtype {arr.dtype}")
        arr = arr.astype(np.float64, copy=False)
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"texgl.procedural.{func}: {name} has non-finite values")
        out.append(arr)
    return out


def _widths(filter_width, func: str):
    """filter_width -> [wx, wy, wz] arrays (a scalar/array, or a tuple of three)."""
    if isinstance(filter_width, tuple):
        if len(filter_width) != 3:
            raise ValueError(f"texgl.procedural.{func}: filter_width as a tuple must be "
                             f"(wx, wy, wz), got {len(filter_width)} entries")
        ws = _coords(filter_width, ("filter_width[0]", "filter_width[1]", "filter_width[2]"), func)
    else:
        ws = _coords((filter_width,) * 3, ("filter_width",) * 3, func)
    for w in ws:
        if np.any(w < 0):
            raise ValueError(f"texgl.procedural.{func}: filter_width must be >= 0")
    return ws


@lru_cache(maxsize=64)
def _table(seed: int) -> np.ndarray:
    t = _k.permutation_table(np.uint64(seed), _k.PERLIN_PERMUTATION)
    t.setflags(write=False)
    return t


def permutation(seed: int = 0) -> np.ndarray:
    """The doubled hash table a ``seed`` selects, as the kernels use it.

    Parameters
    ----------
    seed : int
        0 gives Ken Perlin's permutation; any other value in [0, 2**64) a
        reproducible shuffle of it (Fisher-Yates driven by SplitMix64, the
        same on every platform and NumPy version).

    Returns
    -------
    numpy.ndarray
        int32 (512,), read-only; entries 256..511 repeat 0..255.
    """
    return _table(_seed(seed, "permutation"))


# --- evaluation -----------------------------------------------------------------------

#: Pattern names and their kernel codes.
PATTERNS = {"noise": _k.NOISE, "fbm": _k.FBM, "turbulence": _k.TURBULENCE, "wood": _k.WOOD,
            "block": _k.BLOCK, "marble": _k.MARBLE, "checker": _k.CHECKER}


def _params(frequency=0.0, amount=0.0, octaves=0, lacunarity=2.0, gain=0.5, scale=1.0):
    p = np.zeros(_k.N_PARAMS, np.float64)
    p[_k.P_FREQUENCY] = frequency
    p[_k.P_AMOUNT] = amount
    p[_k.P_OCTAVES] = octaves
    p[_k.P_LACUNARITY] = lacunarity
    p[_k.P_GAIN] = gain
    p[_k.P_SCALE] = scale
    return p


def _run(kind: int, func: str, x, y, z, filter_width, seed, params):
    xs = _coords((x, y, z), ("x", "y", "z"), func)
    ws = _widths(filter_width, func)
    try:
        b = np.broadcast_arrays(*xs, *ws)
    except ValueError:
        shapes = [np.shape(a) for a in xs + ws]
        raise ValueError(f"texgl.procedural.{func}: x, y, z and filter_width do not broadcast "
                         f"together (shapes {shapes})") from None
    shape = b[0].shape
    flat = [np.ascontiguousarray(a, np.float64).reshape(-1) for a in b]
    out = np.empty(flat[0].shape[0], np.float64)
    _k.evaluate_array(kind, *flat, _table(seed), params, out)
    out = out.reshape(shape)
    return float(out) if out.ndim == 0 else out


def evaluate(pattern: str, x, y, z=0.0, *, filter_width=0.0, **options):
    """Evaluate the pattern named ``pattern`` (a key of :data:`PATTERNS`) with its options.

    ``evaluate("wood", x, y, z, noise=0.2)`` is ``wood(x, y, z, noise=0.2)``.
    """
    if not isinstance(pattern, str) or pattern not in PATTERNS:
        raise ValueError(f"texgl.procedural.evaluate: pattern must be one of "
                         f"{sorted(PATTERNS)}, got {pattern!r}")
    return _FUNCS[pattern](x, y, z, filter_width=filter_width, **options)


_FW_DOC = """filter_width : float, array or (wx, wy, wz), optional
        Width of the filter footprint in the units of x, y, z (a pixel's
        footprint, or one texel when baking); a tuple gives the widths along
        x, y and z separately (the axis-aligned box around a footprint).
        0 (default) is the exact, unfiltered function."""


def noise(x, y, z=0.0, *, seed: int = 0, filter_width=0.0):
    """Ken Perlin's improved noise (2002) at (x, y, z), vectorised.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates (broadcast together), one lattice cell per unit.
    seed : int, optional
        Lattice permutation (:func:`permutation`); 0 is Perlin's table.
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64 in [-1, 1], 0 at every lattice point; a float for scalar input.
        With a filter width w (cells) the value is faded by
        1 - smoothstep(0.2, 0.75, w).

    Examples
    --------
    >>> noise(3.14, 42, 7)
    0.13691995878400012
    """
    seed = _seed(seed, "noise")
    return _run(_k.NOISE, "noise", x, y, z, filter_width, seed, _params())


def fbm(x, y, z=0.0, *, octaves: int = 6, lacunarity: float = 2.0, gain: float = 0.5,
        seed: int = 0, filter_width=0.0):
    """Fractional Brownian motion: sum over i < octaves of gain^i noise(lacunarity^i p).

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together.
    octaves : int, optional
        Number of octaves, 0..32 (default 6).
    lacunarity : float, optional
        Frequency ratio of successive octaves (> 0, default 2).
    gain : float, optional
        Amplitude ratio of successive octaves (default 0.5).
    seed : int, optional
        Lattice permutation; 0 is Perlin's table.
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64, signed, |fbm| <= sum of |gain|^i.  Band limited, octaves whose
        lattice frequency puts more than 0.75 cells under the filter are
        dropped and the ones above 0.2 cells faded.
    """
    func = "fbm"
    p = _params(octaves=_octaves(octaves, func), lacunarity=_real(lacunarity, "lacunarity", func, 0, True),
                gain=_real(gain, "gain", func))
    return _run(_k.FBM, func, x, y, z, filter_width, _seed(seed, func), p)


def turbulence(x, y, z=0.0, *, octaves: int = 6, lacunarity: float = 2.0, gain: float = 0.5,
               seed: int = 0, filter_width=0.0):
    """Perlin's turbulence: sum over i < octaves of gain^i |noise(lacunarity^i p)|.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together.
    octaves : int, optional
        Number of octaves, 0..32 (default 6).
    lacunarity : float, optional
        Frequency ratio of successive octaves (> 0, default 2).
    gain : float, optional
        Amplitude ratio of successive octaves (default 0.5).
    seed : int, optional
        Lattice permutation; 0 is Perlin's table.
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64 >= 0 (for gain >= 0).  Band limited like :func:`fbm`, except
        that a faded octave is replaced by its mean amplitude (mean |noise|
        = 0.22), so minified turbulence keeps its average.
    """
    func = "turbulence"
    p = _params(octaves=_octaves(octaves, func), lacunarity=_real(lacunarity, "lacunarity", func, 0, True),
                gain=_real(gain, "gain", func))
    return _run(_k.TURBULENCE, func, x, y, z, filter_width, _seed(seed, func), p)


def _pattern_params(func, frequency, noise_, scale, octaves, lacunarity, gain):
    return _params(frequency=_real(frequency, "frequency", func, 0),
                   amount=_real(noise_, "noise", func),
                   octaves=_octaves(octaves, func),
                   lacunarity=_real(lacunarity, "lacunarity", func, 0, True),
                   gain=_real(gain, "gain", func),
                   scale=_real(scale, "scale", func, 0, True))


def wood(x, y, z=0.0, frequency: float = 32.0, noise: float = 0.0, seed: int = 0, *,
         scale: float = 4.0, octaves: int = 4, lacunarity: float = 2.0, gain: float = 0.5,
         filter_width=0.0):
    """Wood rings about the z axis through (0.5, 0.5): int(frequency r) % 2.

    r = sqrt((x - 0.5)^2 + (y - 0.5)^2), plus ``noise`` * turbulence(scale p)
    when ``noise`` != 0.  A solid block of it shows rings on a face z = const
    and straight grain on a face x = const or y = const.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together (the block is usually [0, 1]^3).
    frequency : float, optional
        Rings per unit of radius (default 32).
    noise : float, optional
        Amount of turbulence added to the radius (0 = the plain formula).
    seed : int, optional
        Lattice permutation of the turbulence.
    scale : float, optional
        Lattice frequency of the turbulence (default 4: 4 cells per unit).
    octaves, lacunarity, gain : optional
        Turbulence octaves (default 4), frequency and amplitude ratios.
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64: exactly 0.0 or 1.0 without filtering; with a filter width the
        ring edges ramp linearly over the width (an exact box filter of the
        square wave across the rings).
    """
    func = "wood"
    p = _pattern_params(func, frequency, noise, scale, octaves, lacunarity, gain)
    return _run(_k.WOOD, func, x, y, z, filter_width, _seed(seed, func), p)


def block(x, y, z=0.0, frequency: float = 5.0, noise: float = 0.0, seed: int = 0, *,
          scale: float = 4.0, octaves: int = 4, lacunarity: float = 2.0, gain: float = 0.5,
          filter_width=0.0):
    """Solid blocks: (int(f x) + int(f y) + int(f z)) % 2, with f = ``frequency``.

    ``int`` truncates towards zero, as in the classic formula (so the cells
    touching 0 are twice as wide for negative coordinates; :func:`checker`
    uses floor instead).  With ``noise`` != 0 each coordinate is first moved
    by ``noise`` * turbulence(scale p + offset), a different offset per axis.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together.
    frequency : float, optional
        Blocks per unit (default 5).
    noise : float, optional
        Amount of turbulence added to the coordinates (0 = the plain formula).
    seed : int, optional
        Lattice permutation of the turbulence.
    scale, octaves, lacunarity, gain : optional
        Turbulence lattice frequency (default 4) and octaves (default 4).
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64: exactly 0.0 or 1.0 without filtering; filtered, the exact 3D
        box filter of the pattern (of the perturbed coordinates).
    """
    func = "block"
    p = _pattern_params(func, frequency, noise, scale, octaves, lacunarity, gain)
    return _run(_k.BLOCK, func, x, y, z, filter_width, _seed(seed, func), p)


def marble(x, y, z=0.0, frequency: float = 2.0, noise: float = 0.6, seed: int = 0, *,
           scale: float = 3.0, octaves: int = 6, lacunarity: float = 2.0, gain: float = 0.5,
           filter_width=0.0):
    """Marble: 0.5 + 0.5 sin(2 pi (frequency x + noise turbulence(scale p))).

    Perlin's marble (SIGGRAPH 1985): stripes across x whose phase is bent by
    turbulence into veins.  Map it through the ``"marble"`` colour map.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together.
    frequency : float, optional
        Stripes per unit along x (default 2).
    noise : float, optional
        Turbulence added to the phase, in stripes (default 0.6).
    seed : int, optional
        Lattice permutation of the turbulence.
    scale, octaves, lacunarity, gain : optional
        Turbulence lattice frequency (default 3) and octaves (default 6).
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64 in [0, 1].  Filtered, the sine is averaged over the width
        along x (a sinc factor) and the turbulence band limited.
    """
    func = "marble"
    p = _pattern_params(func, frequency, noise, scale, octaves, lacunarity, gain)
    return _run(_k.MARBLE, func, x, y, z, filter_width, _seed(seed, func), p)


def checker(x, y, z=0.0, frequency: float = 8.0, *, filter_width=0.0):
    """3D checkerboard: (floor(f x) + floor(f y) + floor(f z)) % 2.

    Parameters
    ----------
    x, y, z : float or array_like
        Coordinates, broadcast together (z = 0 gives a 2D checkerboard).
    frequency : float, optional
        Cells per unit (default 8).
    {fw}

    Returns
    -------
    float or numpy.ndarray
        float64, exactly 0.0 or 1.0 without filtering; filtered, the exact
        box filter (0.5 where the footprint covers many cells).
    """
    func = "checker"
    p = _params(frequency=_real(frequency, "frequency", func, 0))
    return _run(_k.CHECKER, func, x, y, z, filter_width, 0, p)


for _f in (noise, fbm, turbulence, wood, block, marble, checker):
    _f.__doc__ = _f.__doc__.replace("{fw}", _FW_DOC)
del _f

_FUNCS = {"noise": noise, "fbm": fbm, "turbulence": turbulence, "wood": wood, "block": block,
          "marble": marble, "checker": checker}


# --- a pattern as fixed state (texture units evaluate it per fragment) ----------------

_POINT_ARGS = ("x", "y", "z", "filter_width")


def pattern_options(pattern: str) -> dict:
    """The options of ``pattern`` and their defaults (its function's keywords).

    >>> pattern_options("wood")["frequency"]
    32.0
    """
    sig = inspect.signature(_FUNCS[pattern])
    return {n: p.default for n, p in sig.parameters.items() if n not in _POINT_ARGS}


def pattern_spec(pattern: str, where: str = "texgl.procedural.pattern_spec", *,
                 strict: bool = True, **options):
    """What the kernels need to evaluate ``pattern``: ``(kind, params, seed, signed)``.

    Parameters
    ----------
    pattern : str
        A key of :data:`PATTERNS`.
    where : str
        The caller named in error messages.
    strict : bool
        Reject options ``pattern`` does not take (TypeError naming the valid
        ones); with False they are ignored (GL state may hold options of
        another pattern).
    **options
        The pattern's keywords (:func:`pattern_options`); missing ones take
        their defaults.  Validated as the functions validate them.

    Returns
    -------
    kind : int
        The kernels' pattern code.
    params : numpy.ndarray
        float64 (N_PARAMS,), as the functions pass them.
    seed : int
    signed : bool
        True for noise and fbm (values in [-1, 1]; the rest are 0..1).
    """
    if not isinstance(pattern, str) or pattern not in PATTERNS:
        raise ValueError(f"{where}: pattern must be one of {sorted(PATTERNS)}, got {pattern!r}")
    allowed = pattern_options(pattern)
    unknown = sorted(set(options) - set(allowed))
    if unknown and strict:
        raise TypeError(f"{where}: {pattern} takes no option {', '.join(unknown)}; its options "
                        f"are {', '.join(allowed)}")
    o = {**allowed, **{k: v for k, v in options.items() if k in allowed}}
    seed = _seed(o.get("seed", 0), where)
    if pattern == "noise":
        p = _params()
    elif pattern == "checker":
        p = _params(frequency=_real(o["frequency"], "frequency", where, 0))
    elif pattern in ("fbm", "turbulence"):
        p = _params(octaves=_octaves(o["octaves"], where),
                    lacunarity=_real(o["lacunarity"], "lacunarity", where, 0, True),
                    gain=_real(o["gain"], "gain", where))
    else:
        p = _pattern_params(where, o["frequency"], o["noise"], o["scale"], o["octaves"],
                            o["lacunarity"], o["gain"])
    return PATTERNS[pattern], p, seed, pattern in ("noise", "fbm")
