"""Matrix stacks (spec 2.11.2)."""

from __future__ import annotations

import numpy as np

from ..pipeline.kernels import matrix as K


class MatrixStack:
    """A stack of 4x4 float64 matrices acting on column vectors (v' = M @ v).

    Parameters
    ----------
    max_depth : int
        The GL_MAX_*_STACK_DEPTH of this stack.
    """

    def __init__(self, max_depth: int):
        self.max_depth = max_depth
        self._stack = [np.eye(4)]
        self.version = 0

    @property
    def top(self) -> np.ndarray:
        """The current matrix (do not modify in place)."""
        return self._stack[-1]

    @property
    def depth(self) -> int:
        return len(self._stack)

    def load(self, m: np.ndarray) -> None:
        self._stack[-1] = np.array(m, dtype=np.float64).reshape(4, 4)
        self.version += 1

    def multiply(self, m: np.ndarray) -> None:
        """top = top @ m (each product summed left to right: kernels/matrix.py)."""
        self._stack[-1] = K.multiply(self._stack[-1], np.ascontiguousarray(m, np.float64))
        self.version += 1

    def translate(self, x: float, y: float, z: float) -> None:
        """glTranslate: top = top @ T(x, y, z)."""
        self._stack[-1] = K.translate(self._stack[-1], x, y, z)
        self.version += 1

    def rotate(self, angle: float, x: float, y: float, z: float) -> None:
        """glRotate: top = top @ R(angle, axis)."""
        self._stack[-1] = K.rotate(self._stack[-1], angle, x, y, z)
        self.version += 1

    def scale(self, x: float, y: float, z: float) -> None:
        """glScale: top = top @ S(x, y, z)."""
        self._stack[-1] = K.scale(self._stack[-1], x, y, z)
        self.version += 1

    def push(self) -> bool:
        """Duplicate the top; False on overflow (nothing changes)."""
        if len(self._stack) >= self.max_depth:
            return False
        self._stack.append(self._stack[-1].copy())
        return True

    def pop(self) -> bool:
        """Drop the top; False on underflow (nothing changes)."""
        if len(self._stack) <= 1:
            return False
        self._stack.pop()
        self.version += 1
        return True
