"""Argument forms of the Python GL API, converted the way PyOpenGL converts them.

Pixel data (glTexImage*, glTexSubImage*, glDrawPixels):

* ``bytes``, ``bytearray``, ``memoryview``: raw client memory, used as is
  whatever the GL type (PyOpenGL passes them straight to C);
* numpy arrays: PyOpenGL converts the array's *values* to the GL type's
  dtype (``astype``: floats are truncated towards zero), then uses the
  bytes; a non-contiguous array is copied to a contiguous one (PyOpenGL's
  default ``ERROR_ON_COPY = False``);
* lists, tuples and scalars: values, converted like a numpy array;
* ctypes arrays and other buffer objects: raw memory;
* ``None``: no data (glTexImage then defines a level of undefined content;
  texgl fills it with zeros).
"""

from __future__ import annotations

import ctypes

import numpy as np

__all__ = ["pixel_bytes", "as_floats", "as_ints", "as_int", "as_float", "as_names", "pad_params"]


def pixel_bytes(data, dtype) -> np.ndarray | None:
    """Client pixel data as a flat uint8 array (or None), PyOpenGL style.

    Parameters
    ----------
    data : bytes-like, ndarray, list, ctypes array or None
    dtype : numpy dtype
        The element dtype PyOpenGL uses for the GL type (``GL_UNSIGNED_BYTE``
        -> uint8, ``GL_UNSIGNED_SHORT_5_6_5`` -> uint16, ``GL_FLOAT`` ->
        float32, ...).

    Returns
    -------
    ndarray of uint8, shape (nbytes,), or None

    Raises
    ------
    TypeError
        For an object that is none of the accepted forms.
    """
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(bytes(data), np.uint8)
    if isinstance(data, memoryview):
        return np.frombuffer(data.tobytes(), np.uint8)
    if isinstance(data, np.ndarray):
        arr = data.astype(dtype, copy=False)
        return np.ascontiguousarray(arr).reshape(-1).view(np.uint8)
    if isinstance(data, ctypes.Array) or isinstance(data, ctypes._SimpleCData):
        return np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    if isinstance(data, (list, tuple, int, float, np.generic)):
        try:
            with np.errstate(invalid="ignore"):    # NaN / inf into an integer type, as C casts
                arr = np.array(data, dtype=dtype)
        except (OverflowError, ValueError):
            with np.errstate(invalid="ignore"):
                arr = np.array(data).astype(dtype)
        return np.ascontiguousarray(arr).reshape(-1).view(np.uint8)
    try:
        mv = memoryview(data)
    except TypeError:
        raise TypeError(
            "pixel data must be bytes, a numpy array, a (nested) list, a ctypes "
            f"array or None, not {type(data).__name__}") from None
    return np.frombuffer(mv.tobytes(), np.uint8)


def _flat(v):
    if isinstance(v, np.ndarray):
        return v.reshape(-1).tolist()
    if isinstance(v, ctypes.Array):
        return list(v)
    if isinstance(v, (list, tuple)):
        out = []
        for x in v:
            out.extend(_flat(x) if isinstance(x, (list, tuple, np.ndarray)) else [x])
        return out
    return [v]


def as_floats(v, n: int) -> tuple:
    """The first ``n`` values of a vector argument as Python floats.

    Accepts scalars, sequences, numpy arrays and ctypes arrays.

    Raises
    ------
    ValueError
        If fewer than ``n`` values are given.
    """
    vals = _flat(v)
    if len(vals) < n:
        raise ValueError(f"expected {n} values, got {len(vals)}")
    return tuple(float(x) for x in vals[:n])


def as_ints(v, n: int) -> tuple:
    """The first ``n`` values of a vector argument as Python ints (truncating)."""
    vals = _flat(v)
    if len(vals) < n:
        raise ValueError(f"expected {n} values, got {len(vals)}")
    return tuple(int(x) for x in vals[:n])


def as_int(v) -> int:
    """A scalar (or the first element of a vector) as an int."""
    return int(_flat(v)[0])


def as_float(v) -> float:
    """A scalar (or the first element of a vector) as a float."""
    return float(_flat(v)[0])


def as_names(v) -> list:
    """A texture-name argument (int, sequence or array) as a list of ints."""
    return [int(x) for x in _flat(v)]


def pad_params(values, n: int) -> list:
    """A ``params`` vector of glLightfv, glMaterialfv, glFogfv, glTexEnvfv or
    glTexParameterfv, completed to ``n`` values with zeros.

    PyOpenGL hands GL a pointer to exactly the values given (a 3-value
    GL_POSITION or colour is accepted); GL then reads ``n`` values, the
    missing ones from past the end of the array.  In PyOpenGL on Mesa that
    memory reads as 0 (e.g. glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3))
    then glGetLightfv gives (1, 2, 3, 0)); texgl uses 0, deterministically.
    An empty vector is still an error for the caller to report.
    """
    values = list(values)
    if 0 < len(values) < n:
        values = values + [0] * (n - len(values))
    return values
