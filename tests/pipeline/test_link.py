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


def test_a_frame_links_what_its_state_rows_use_and_no_more():
    # scene._links' predicates read each unit's column of the unit blocks only:
    # a column past them (per-fragment lighting, stipple rows) is no unit's.
    from types import SimpleNamespace

    from texgl.pipeline import scene
    from texgl.pipeline.kernels import layout as L
    rows = np.zeros((2, L.N_STATE_I), np.int64)
    frame = SimpleNamespace(n_states=2, state_i=rows)
    rows[:, L.S_UNIT0 + L.MAX_UNITS * L.U_STRIDE:] = 1
    predicates = (scene._depth_textures, scene._anisotropy, scene._procedural)
    assert not any(p(frame) for p in predicates)
    rows[1, L.S_UNIT0 + (L.MAX_UNITS - 1) * L.U_STRIDE + L.U_DEPTH] = 1
    assert scene._depth_textures(frame)
    assert not scene._anisotropy(frame) and not scene._procedural(frame)
