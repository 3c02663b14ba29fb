"""4x4 matrix products for the matrix stacks (spec 2.11.2), in a fixed order.

NumPy's ``@`` hands 4x4 products to BLAS, whose kernels fuse and reorder the
multiply-adds differently from build to build; these sum each element
left to right, like Mesa's matmul4 (``P(i,j) = A(i,0) B(0,j) + A(i,1) B(1,j)
+ A(i,2) B(2,j) + A(i,3) B(3,j)``), in float64, so a matrix stack's values
do not depend on the BLAS in use.  glTranslate, glRotate and glScale build
their matrix and multiply in one call, which keeps a matrix change a few
microseconds.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def multiply(a, b):
    """``a @ b`` for 4x4 float64 matrices, each element summed left to right."""
    out = np.empty((4, 4), np.float64)
    for i in range(4):
        a0, a1, a2, a3 = a[i, 0], a[i, 1], a[i, 2], a[i, 3]
        for j in range(4):
            out[i, j] = a0 * b[0, j] + a1 * b[1, j] + a2 * b[2, j] + a3 * b[3, j]
    return out


@njit(cache=True, error_model="numpy")
def translate(a, x, y, z):
    """``a @ translation(x, y, z)`` (glTranslate)."""
    t = np.eye(4)
    t[0, 3] = x
    t[1, 3] = y
    t[2, 3] = z
    return multiply(a, t)


@njit(cache=True, error_model="numpy")
def scale(a, x, y, z):
    """``a @ diag(x, y, z, 1)`` (glScale)."""
    t = np.eye(4)
    t[0, 0] = x
    t[1, 1] = y
    t[2, 2] = z
    return multiply(a, t)


@njit(cache=True, error_model="numpy")
def rotation(angle_deg, x, y, z):
    """glRotate's matrix: ``angle_deg`` about (x, y, z), normalised (the identity for a zero axis)."""
    m = np.eye(4)
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0:
        return m
    x = x / n
    y = y / n
    z = z / n
    a = math.radians(angle_deg)
    c = math.cos(a)
    s = math.sin(a)
    t = 1.0 - c
    m[0, 0] = x * x * t + c
    m[0, 1] = x * y * t - z * s
    m[0, 2] = x * z * t + y * s
    m[1, 0] = y * x * t + z * s
    m[1, 1] = y * y * t + c
    m[1, 2] = y * z * t - x * s
    m[2, 0] = x * z * t - y * s
    m[2, 1] = y * z * t + x * s
    m[2, 2] = z * z * t + c
    return m


@njit(cache=True, error_model="numpy")
def rotate(a, angle_deg, x, y, z):
    """``a @ rotation(angle_deg, x, y, z)`` (glRotate)."""
    return multiply(a, rotation(angle_deg, x, y, z))
