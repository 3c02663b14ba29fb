"""Parameter grids and sizes for batch rendering (no Dask needed here).

A grid is either a dict of value lists, whose Cartesian product is taken in
the dict's key order (the last key varies fastest, as ``itertools.product``),
or a list of dicts, taken as it is.  The command line spells a dict grid as
``'angle=0:360:15,filter=nearest,linear'``: a token with ``=`` starts a
parameter, tokens without one add values to the parameter before them, and
``start:stop[:step]`` is a range with the stop excluded, as ``range()``.
"""

from __future__ import annotations

import itertools
import json
import keyword
import math
from decimal import Decimal, InvalidOperation

__all__ = ["GridError", "expand_grid", "parse_grid", "parse_size", "check_size",
           "jsonable_params", "RESERVED"]

#: Argument names render_sweep fills itself (see :func:`texgl.batch.render_point`).
RESERVED = ("renderer", "context")

#: Points a grid may expand to; a typo like ``0:1e9`` should not eat the memory.
MAX_POINTS = 10_000_000


class GridError(ValueError):
    """A grid, size or function specification that cannot be used (one-line message)."""


def _check_name(where: str, name) -> str:
    if not isinstance(name, str):
        raise GridError(f"{where}: parameter names must be strings, got {type(name).__name__} {name!r}")
    if not name.isidentifier() or keyword.iskeyword(name):
        raise GridError(f"{where}: parameter name {name!r} is not a Python identifier")
    if name in RESERVED:
        raise GridError(f"{where}: {name!r} is reserved (render_sweep passes the "
                        f"{name} itself); rename the parameter")
    return name


def _values(where: str, name: str, value) -> list:
    """A dict grid's entry as a list: sequences as they are, a lone scalar or string as one value."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        return [value]
    if isinstance(value, dict):
        raise GridError(f"{where}: {name!r} must be a list of values, got a dict")
    try:
        import numpy as np
        if isinstance(value, np.ndarray) and value.ndim != 1:
            raise GridError(f"{where}: {name!r} must be a 1-D list of values, "
                            f"got an array of shape {value.shape}")
    except ImportError:                               # pragma: no cover - numpy is a dependency
        pass
    out = list(value)
    if not out:
        raise GridError(f"{where}: {name!r} has no values")
    return out


def expand_grid(grid, where: str = "render_sweep") -> list[dict]:
    """The points of ``grid``, in grid order.

    Parameters
    ----------
    grid : dict of lists, or list of dicts
        A dict maps parameter names to value lists (a lone scalar or string
        is one value); its points are the Cartesian product, the last key
        varying fastest.  A list of dicts gives the points as they are.
    where : str
        Name used in error messages.

    Returns
    -------
    list of dict

    Raises
    ------
    GridError
        An empty grid or value list, a name that is not an identifier or is
        reserved ('renderer', 'context'), or more than ten million points.
    TypeError
        ``grid`` is neither a dict nor a list of dicts.
    """
    if isinstance(grid, dict):
        if not grid:
            raise GridError(f"{where}: the grid has no parameters")
        names = [_check_name(where, k) for k in grid]
        lists = [_values(where, k, grid[k]) for k in names]
        n = math.prod(len(v) for v in lists)
        if n > MAX_POINTS:
            raise GridError(f"{where}: the grid has {n} points, more than {MAX_POINTS}")
        return [dict(zip(names, combo)) for combo in itertools.product(*lists)]
    if isinstance(grid, (list, tuple)):
        if not grid:
            raise GridError(f"{where}: the grid has no points")
        points = []
        for i, p in enumerate(grid):
            if not isinstance(p, dict):
                raise TypeError(f"{where}: grid point {i} must be a dict of parameters, "
                                f"got {type(p).__name__} {p!r}")
            for k in p:
                _check_name(where, k)
            points.append(dict(p))
        return points
    raise TypeError(f"{where}: grid must be a dict of value lists or a list of dicts, "
                    f"got {type(grid).__name__}")


def _scalar(text: str):
    """A command-line value: int, float, true/false, none, or else the string itself."""
    t = text.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "'\"":
        return t[1:-1]
    low = t.lower()
    if low in ("true", "false"):
        return low == "true"
    if low == "none":
        return None
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def _number(spec: str, text: str):
    try:
        d = Decimal(text.strip())
    except InvalidOperation:
        raise GridError(f"bad --grid {spec!r}: {text.strip()!r} in a range is not a number") from None
    if not d.is_finite():
        raise GridError(f"bad --grid {spec!r}: range bounds must be finite, got {text.strip()!r}")
    return d


def _range(spec: str, name: str, text: str) -> list:
    parts = text.split(":")
    if len(parts) not in (2, 3):
        raise GridError(f"bad --grid {spec!r}: {name}={text} must be start:stop or start:stop:step")
    start, stop = _number(spec, parts[0]), _number(spec, parts[1])
    step = _number(spec, parts[2]) if len(parts) == 3 else Decimal(1)
    if step == 0:
        raise GridError(f"bad --grid {spec!r}: {name}={text} has step 0")
    count = math.ceil((stop - start) / step)
    if count <= 0:
        raise GridError(f"bad --grid {spec!r}: {name}={text} is empty (the stop is excluded)")
    if count > MAX_POINTS:
        raise GridError(f"bad --grid {spec!r}: {name}={text} has {count} values, more than {MAX_POINTS}")
    integral = all(x == x.to_integral_value() for x in (start, step))
    # Decimal arithmetic, so 0:1:0.1 gives 0.3, not 0.30000000000000004.
    vals = [start + k * step for k in range(count)]
    return [int(v) for v in vals] if integral else [float(v) for v in vals]


def parse_grid(spec: str) -> dict:
    """Parse the command line's grid syntax into a dict grid.

    Parameters
    ----------
    spec : str
        ``'angle=0:360:15,filter=nearest,linear'``: ``name=values`` items
        separated by commas; a token without ``=`` adds a value to the
        parameter before it; ``start:stop[:step]`` is a range (stop
        excluded); values are ints, floats, true/false, none or strings
        (quote a value to keep it a string).

    Returns
    -------
    dict

    Raises
    ------
    GridError
        With a one-line message naming the problem.
    """
    if not isinstance(spec, str) or not spec.strip():
        raise GridError("bad --grid: it is empty (expected e.g. 'angle=0:360:15,filter=nearest,linear')")
    grid: dict[str, list] = {}
    current = None
    for token in spec.split(","):
        if not token.strip():
            raise GridError(f"bad --grid {spec!r}: empty item (two commas in a row?)")
        if "=" in token:
            name, _, value = token.partition("=")
            name = name.strip()
            if not name.isidentifier() or keyword.iskeyword(name):
                raise GridError(f"bad --grid {spec!r}: {name!r} is not a parameter name")
            if name in RESERVED:
                raise GridError(f"bad --grid {spec!r}: {name!r} is reserved")
            if name in grid:
                raise GridError(f"bad --grid {spec!r}: {name!r} is given twice")
            if not value.strip():
                raise GridError(f"bad --grid {spec!r}: {name}= has no value")
            grid[name] = []
            current = name
        else:
            if current is None:
                raise GridError(f"bad --grid {spec!r}: {token.strip()!r} comes before any name=")
            value = token
        v = value.strip()
        if ":" in v and not (v[0] in "'\"" and v[-1] == v[0]):
            grid[current].extend(_range(spec, current, v))
        else:
            grid[current].append(_scalar(v))
    return grid


def check_size(size, where: str = "render_sweep") -> tuple[int, int]:
    """``size`` as a (width, height) pair of ints in 1..16384, or a clear error."""
    try:
        w, h = size
    except (TypeError, ValueError):
        raise TypeError(f"{where}: size must be a (width, height) pair, got {size!r}") from None
    out = []
    for arg, v in (("width", w), ("height", h)):
        if isinstance(v, bool) or not hasattr(v, "__index__"):
            raise TypeError(f"{where}: size {arg} must be an integer 1..16384, "
                            f"got {type(v).__name__} {v!r}")
        v = int(v)
        if not 1 <= v <= 16384:
            raise ValueError(f"{where}: size {arg} must be an integer 1..16384, got {v}")
        out.append(v)
    return out[0], out[1]


def parse_size(text: str) -> tuple[int, int]:
    """``'256x128'`` -> (256, 128); a GridError names what is wrong."""
    parts = str(text).lower().split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
        raise GridError(f"bad --size {text!r}: expected WxH, e.g. 256x256")
    w, h = int(parts[0]), int(parts[1])
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise GridError(f"bad --size {text!r}: width and height must be 1..16384")
    return w, h


def _plain(v):
    """NumPy scalars and arrays as Python values (exact: tolist keeps every digit)."""
    if hasattr(v, "tolist") and type(v).__module__ == "numpy":
        return v.tolist()
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    return v


def jsonable_params(points: list[dict], where: str = "render_sweep") -> list[dict]:
    """The points as JSON values (for manifests and Zarr attributes), or a GridError."""
    out = []
    for i, p in enumerate(points):
        q = {k: _plain(v) for k, v in p.items()}
        try:
            json.dumps(q, allow_nan=True)
        except (TypeError, ValueError) as e:
            raise GridError(f"{where}: the parameters of point {i} cannot be written to the "
                            f"manifest ({e}); use plain numbers, strings, bools or lists") from None
        out.append(q)
    return out
