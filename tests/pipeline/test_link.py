"""Kernels calling kernels through entry points (pipeline/kernels/link.py)."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit, types

from texgl.pipeline.kernels.link import KernelSignature

_SIG = KernelSignature("demo", types.int64(types.int64))
_call = _SIG.call


@njit
def _leaf(x):
    return x + 1


@njit(nogil=True)
def _caller(addresses, x):
    return _call(addresses[0])(x)


def test_a_call_through_an_entry_point_is_the_call():
    assert _caller(np.array([_SIG.address(_leaf)], np.int64), 41) == 42
    assert _SIG.address(_leaf) == _SIG.address(_leaf)           # compiled once


def test_an_entry_point_not_linked_raises_instead_of_hanging():
    with pytest.raises(RuntimeError, match="before it was linked"):
        _caller(np.zeros(1, np.int64), 1)


def test_without_the_jit_the_error_says_so():
    with pytest.raises(RuntimeError, match="NUMBA_DISABLE_JIT"):
        _SIG.address(_leaf.py_func)
