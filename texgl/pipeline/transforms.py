"""Matrix constructors of glFrustum and glOrtho (spec 2.11.2).

All matrices are float64 4x4 acting on column vectors.  glRotate,
glTranslate and glScale build theirs in kernels/matrix.py, where the
products are.
"""

from __future__ import annotations

import numpy as np


def frustum(l, r, b, t, n, f) -> np.ndarray:
    """glFrustum (caller validates n > 0, f > 0, l != r, b != t, n != f)."""
    m = np.zeros((4, 4))
    m[0, 0] = 2 * n / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = 2 * n / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2 * f * n / (f - n)
    m[3, 2] = -1.0
    return m


def ortho(l, r, b, t, n, f) -> np.ndarray:
    """glOrtho (caller validates l != r, b != t, n != f)."""
    m = np.eye(4)
    m[0, 0] = 2 / (r - l)
    m[1, 1] = 2 / (t - b)
    m[2, 2] = -2 / (f - n)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 3] = -(f + n) / (f - n)
    return m
