"""Triangulating one rectangular cell of a surface's domain as libGLU does.

A rectangle of the parameter domain (a Bezier patch, or the part of one a
sampling subdivision left) is bounded by four sampled edges and filled with
a grid of the interior step sizes.  This follows internals/slicer.cc
(``Slicer::slice_new``: the line counts; ``triangulateRectGen``: the
interior grid as one glMapGrid2/glEvalMesh2 and a strip of triangle fans
between each edge and the grid; ``triangulateRect``/``triangulateRectAux``:
a rectangle with fewer than three lines in a direction) and
interface/glsurfeval.cc (``evalUStrip``/``evalVStrip``: the fans between an
edge and a grid line, scanning from left to right / bottom to top), and
internals/arctess.cc (``pwl_left/right/top/bottom``: the edge samples).

Output is a list of operations for a backend:
``("fan", uv)``, ``("qstrip", uv)``, ``("grid", u0, u1, nu, v0, v1, nv)`` and
``("mesh", umin, umax, vmin, vmax)``.  ``uv`` is float32 (n, 2).
"""

from __future__ import annotations

import numpy as np

f32 = np.float32


def _accumulate(start, step, n: int) -> np.ndarray:
    """start, start + step, ... (n values) accumulated in float as arctess.cc does."""
    seq = np.empty(n, f32)
    seq[0] = start
    if n > 1:
        seq[1:] = step
    return np.add.accumulate(seq, dtype=f32)


def steps(large, small, rate) -> int:
    """arctess.cc ``steps_function``: max(1, 1 + (int)((large - small) / rate))."""
    return max(1, 1 + int(f32(f32(large) - f32(small)) / f32(rate)))


def edge(side: str, fixed, a, b, rate) -> np.ndarray:
    """The samples of one edge of a cell, in the loop's (counter-clockwise) order.

    Parameters
    ----------
    side : {"bottom", "right", "top", "left"}
    fixed : float
        The edge's constant coordinate (t for bottom/top, s for left/right).
    a, b : float
        Its start and end in the varying coordinate (bottom: s0 -> s1,
        right: t0 -> t1, top: s1 -> s0, left: t1 -> t0).
    rate : float
        The step size.

    Returns
    -------
    numpy.ndarray
        float32 (n, 2) (s, t) points, first ``a`` and last ``b``.
    """
    a, b = f32(a), f32(b)
    hi, lo = (b, a) if side in ("bottom", "right") else (a, b)
    n = steps(hi, lo, rate)
    step = f32(f32(hi - lo) / f32(n))
    run = _accumulate(lo, step, n + 1)     # lo, lo + step, ... (n + 1 values)
    if side in ("bottom", "right"):
        vals = run.copy()
        vals[-1] = hi                       # pwl_bottom/pwl_right: last point exact
    else:
        vals = run[::-1].copy()             # pwl_top/pwl_left fill from the end
        vals[0] = hi
    pts = np.empty((n + 1, 2), f32)
    if side in ("bottom", "top"):
        pts[:, 0], pts[:, 1] = vals, f32(fixed)
    else:
        pts[:, 0], pts[:, 1] = f32(fixed), vals
    return pts


def eval_u_strip(n_upper, v_upper, upper, n_lower, v_lower, lower, out):
    """glsurfeval.cc ``evalUStrip``: fans between two rows of u values."""
    fans = []
    if upper[0] <= lower[0]:
        i, j = 1, 0
        left = (upper[0], v_upper)
    else:
        i, j = 0, 1
        left = (lower[0], v_lower)
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                fans.append([left] + [(lower[k], v_lower) for k in range(j, n_lower)])
            break
        if j >= n_lower:
            if i < n_upper - 1:
                fans.append([left] + [(upper[k], v_upper) for k in range(n_upper - 1, i - 1, -1)])
            break
        if upper[i] <= lower[j]:
            k = i
            while k < n_upper and not upper[k] > lower[j]:
                k += 1
            k -= 1
            fans.append([(lower[j], v_lower)] + [(upper[m], v_upper) for m in range(k, i - 1, -1)]
                        + [left])
            i = k + 1
            left = (upper[k], v_upper)
        else:
            fan = [(upper[i], v_upper), left]
            k = j
            while k < n_lower and not lower[k] >= upper[i]:
                fan.append((lower[k], v_lower))
                k += 1
            fans.append(fan)
            j = k
            left = (lower[j - 1], v_lower)
    for f in fans:
        out.append(("fan", np.asarray(f, f32)))


def eval_v_strip(n_left, u_left, left, n_right, u_right, right, out):
    """glsurfeval.cc ``evalVStrip``: fans between two columns of v values."""
    fans = []
    if left[0] <= right[0]:
        i, j = 1, 0
        bot = (u_left, left[0])
    else:
        i, j = 0, 1
        bot = (u_right, right[0])
    while True:
        if i >= n_left:
            if j < n_right - 1:
                fans.append([bot] + [(u_right, right[k]) for k in range(j, n_right)])
            break
        if j >= n_right:
            if i < n_left - 1:
                fans.append([bot] + [(u_left, left[k]) for k in range(n_left - 1, i - 1, -1)])
            break
        if left[i] <= right[j]:
            k = i
            while k < n_left and not left[k] > right[j]:
                k += 1
            k -= 1
            fans.append([(u_right, right[j])] + [(u_left, left[m]) for m in range(k, i - 1, -1)]
                        + [bot])
            i = k + 1
            bot = (u_left, left[k])
        else:
            fan = [(u_left, left[i]), bot]
            k = j
            while k < n_right and not right[k] >= left[i]:
                fan.append((u_right, right[k]))
                k += 1
            fans.append(fan)
            j = k
            bot = (u_right, right[j - 1])
    for f in fans:
        out.append(("fan", np.asarray(f, f32)))


def rect_gen(sides: dict, n_ulines: int, n_vlines: int, out: list) -> None:
    """slicer.cc ``triangulateRectGen``: interior grid plus four edge strips.

    ``n_ulines``/``n_vlines`` count the interior lines only.
    """
    top, left, bot, right = sides["top"], sides["left"], sides["bottom"], sides["right"]
    u_step = f32(f32(right[0, 0] - left[0, 0]) / f32(n_ulines + 1))
    v_step = f32(f32(top[0, 1] - bot[0, 1]) / f32(n_vlines + 1))
    u_val = _accumulate(f32(left[0, 0] + u_step), u_step, n_ulines)
    v_val = _accumulate(f32(bot[0, 1] + v_step), v_step, n_vlines)
    # top (dir 1: the edge reversed into increasing s) above the last v line
    eval_u_strip(len(top), top[0, 1], top[::-1, 0], n_ulines, v_val[-1], u_val, out)
    # bottom (dir 0) below the first v line
    eval_u_strip(n_ulines, v_val[0], u_val, len(bot), bot[0, 1], bot[:, 0], out)
    # left (dir 1) and right (dir 0) edges against the first and last u lines
    eval_v_strip(len(left), left[0, 0], left[::-1, 1], n_vlines, u_val[0], v_val, out)
    eval_v_strip(n_vlines, u_val[-1], v_val, len(right), right[0, 0], right[:, 1], out)
    if n_ulines > 1 and n_vlines > 1:      # triangulateRectCenter
        out.append(("grid", u_val[0], u_val[-1], n_ulines - 1, v_val[-1], v_val[0], n_vlines - 1))
        out.append(("mesh", 0, n_ulines - 1, 0, n_vlines - 1))


def _rect_aux(top, bot, left, right, out):
    """slicer.cc ``triangulateRectAux`` (arcs in the loop's order)."""
    fans = []
    d = len(left) // 2
    if len(top) == 2:
        fans.append([top[0]] + list(left) + list(bot[1:len(bot) - 1]))
        fans.append([bot[-2]] + list(right))
    elif len(bot) == 2:
        fans.append([bot[0]] + list(right) + list(top[1:len(top) - 1]))
        fans.append([top[-2]] + list(left))
    else:
        nt, nb = len(top), len(bot)
        fans.append([top[nt - 2]] + list(left[:d + 1]))
        fans.append([bot[1], top[nt - 2]] + list(left[d:]))
        d = len(right) // 2
        if d < len(right) - 1:
            fans.append([top[1]] + list(right[d:]))
        fans.append([bot[nb - 2]] + list(right[:d + 1]) + [top[1]])
        topd_left, topd_right = nt - 2, 1
        botd_left, botd_right = 1, nb - 2
        if nt < nb:
            delta = nb - nt
            u = delta // 2
            botd_left = 1 + u
            botd_right = nb - 2 - (delta - u)
            if botd_left > 1:
                fans.append([top[nt - 2]] + list(bot[1:botd_left + 1]))
            if botd_right < nb - 2:
                fans.append([top[1]] + list(bot[botd_right:nb - 1]))
        elif nt > nb:
            delta = nt - nb
            u = delta // 2
            topd_left = nt - 2 - u
            topd_right = 1 + delta - u
            if topd_left < nt - 2:
                fans.append([bot[1]] + list(top[topd_left:nt - 1]))
            if topd_right > 1:
                fans.append([bot[nb - 2]] + list(top[1:topd_right + 1]))
        for f in fans:
            out.append(("fan", np.asarray(f, f32)))
        if topd_left <= topd_right:
            return
        strip = []
        j = botd_left
        for i in range(topd_left, topd_right - 1, -1):
            strip += [top[i], bot[j]]
            j += 1
        out.append(("qstrip", np.asarray(strip, f32)))
        return
    for f in fans:
        out.append(("fan", np.asarray(f, f32)))


def rect(sides: dict, tb_or_lr: int, out: list) -> None:
    """slicer.cc ``triangulateRect``: a rectangle too small for an interior grid."""
    top, left, bot, right = sides["top"], sides["left"], sides["bottom"], sides["right"]
    if tb_or_lr == 1:
        _rect_aux(top, bot, left, right, out)
    elif tb_or_lr == -1:
        _rect_aux(left, right, bot, top, out)
    elif len(top) + len(bot) < len(left) + len(right):
        _rect_aux(left, right, bot, top, out)
    else:
        _rect_aux(top, bot, left, right, out)


def slice_rect(sides: dict, du, dv, ulinear: bool, vlinear: bool, out: list) -> None:
    """``Slicer::slice_new`` for a rectangular loop: choose and run the triangulation."""
    s0, s1 = sides["bottom"][0, 0], sides["bottom"][-1, 0]
    t0, t1 = sides["right"][0, 1], sides["right"][-1, 1]
    du, dv = abs(f32(du)), abs(f32(dv))
    if s1 == s0:
        return
    wu, wv = f32(s1 - s0), f32(t1 - t0)
    nu = 2 if du > wu else 3 + int(f32(wu / du))
    nv = 2 if dv >= wv else 2 + int(f32(wv / dv))
    if nu <= 2 or nv <= 2:
        rect(sides, 1 if vlinear else (-1 if ulinear else 0), out)
    else:
        rect_gen(sides, nu - 2, nv - 2, out)
