"""The front end of a draw: one kernel call between the GL call and the deferred frame.

:func:`draw` runs

1. :func:`process` -- the vertex stage (kernels/vertex.py) and the
   primitive stage (kernels/primitives.py): window-space vertices and runs
   of primitives, in drawing order;
2. :func:`record` -- primitive set-up (kernels/setup.py) of every run into
   the frame's arrays,

and returns how much it wrote, or how much room it would need when the
frame's arrays are too small (the caller grows them and calls again).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL, KernelSignature
from .primitives import (BY_FACE, CLIP_LINES, CLIP_TRIANGLES, POLYGON_MODES, PROVOKE, RUN_FILL,
                         RUN_LINES, by_face, clip_lines, clip_triangles, line_stage, point_stage,
                         polygon_modes, provoke, triangle_stage)
from .layout import AA_WORDS, SMOOTH_LINES, SMOOTH_POINTS
from .setup import (PP_SMOOTH, PP_SPRITE, setup_lines, setup_points, setup_smooth_lines,
                    setup_smooth_points, setup_sprites, setup_triangles)
from .vertex import LIGHT_PASS, TEXGEN_PASS, light_pass, texgen_pass, vertex_stage

# The stages are called through their addresses (kernels/link.py), so each
# compiles once instead of again inside every caller.
_C1 = {t: f"{t}[::1]" for t in ("int64", "float64", "float32", "int8", "int32", "boolean")}
_C2 = {t: f"{t}[:, ::1]" for t in ("int64", "float64", "float32", "int32")}
_C3 = "float64[:, :, ::1]"
_RUNS = (f"Tuple(({_C2['float64']}, {_C2['float32']}, {_C2['int64']}, {_C2['int64']}, "
         f"{_C1['int64']}, {_C2['int64']}))")
_VERTEX_ARGS = (f"{_C2['float64']}, {_C2['float32']}, {_C2['float64']}, {_C2['float64']}, "
                f"{_C2['float32']}, float32, {_C2['float64']}, float64, {_C2['float32']}, "
                f"{_C2['int64']}, {_C2['float32']}, {_C1['float32']}, {_C1['int64']}, "
                f"{_C1['int64']}, {_C2['int64']}, {_C3}, {_C3}, {_C3}, int64, int64")
VERTEX = KernelSignature.parse("vertex stage", (
    f"Tuple(({_C2['float64']}, {_C2['float32']}, {_C2['float32']}))({_VERTEX_ARGS})"))
TRIANGLES = KernelSignature.parse("triangle stage", (
    f"{_RUNS}({_C1['int64']}, {_C1['int64']}, {_C2['float64']}, {_C2['float32']}, "
    f"{_C2['float32']}, {_C1['int64']}, {_C2['float64']}, {_C1['float64']}, {_C1['float64']}, "
    f"int64, {_C1['boolean']}, int64, int64, int64)"))
LINES = KernelSignature.parse("line stage", (
    f"{_RUNS}({_C1['int64']}, {_C1['int64']}, {_C2['float64']}, {_C2['float32']}, "
    f"{_C1['int64']}, {_C2['float64']}, {_C1['float64']}, {_C1['float64']}, int64, int64)"))
POINTS = KernelSignature.parse("point stage", (
    f"{_RUNS}({_C1['int64']}, {_C2['float64']}, {_C2['float32']}, {_C2['float64']}, "
    f"{_C1['float64']}, {_C1['float64']})"))
# A set-up returns (primitives, plane words) written, reads (win, attrs, flat)
# and writes the frame at (kinds_code, state, start, pstart, kinds, states,
# geoms, infos, boxes, planes).
_SETUP = f"UniTuple(int64, 2)({_C2['float64']}, {_C2['float32']}, {_C1['boolean']}, "
_FRAME_ARGS = (f"{_C1['int64']}, int64, int64, int64, {_C1['int8']}, {_C1['int32']}, "
               f"{_C2['float64']}, {_C2['int64']}, {_C2['int32']}, {_C1['float64']}")
RECORD = KernelSignature.parse("primitive set-up", (
    f"{_SETUP}{_C2['int64']}, {_C2['int64']}, {_C1['int64']}, {_C2['int64']}, float64, "
    f"{_C1['float64']}, int64, int64, {_FRAME_ARGS}, int64, int64)"))
LINE_SETUP = KernelSignature.parse("line set-up", (
    f"{_SETUP}{_C2['int64']}, int64, int64, float64, {_C1['float64']}, int64, int64, "
    f"{_FRAME_ARGS})"))
POINT_SETUP = KernelSignature.parse("point set-up", (
    f"{_SETUP}{_C1['int64']}, int64, int64, {_C1['float64']}, int64, int64, {_FRAME_ARGS})"))
_vertex = VERTEX.call
_triangles = TRIANGLES.call
_lines = LINES.call
_points = POINTS.call
_record = RECORD.call
_line_setup = LINE_SETUP.call
_point_setup = POINT_SETUP.call

#: Entry points in ``links`` (:func:`link`).
LINK_VERTEX = 0
LINK_TRIANGLES = 1
LINK_LINES = 2
LINK_POINTS = 3
LINK_RECORD = 4
LINK_CLIP_TRIANGLES = 5
LINK_CLIP_LINES = 6
LINK_LIGHT = 7
LINK_LINE_SETUP = 8
LINK_POINT_SETUP = 9
LINK_TEXGEN = 10
LINK_PROVOKE = 11
LINK_BY_FACE = 12
LINK_POLYGON_MODES = 13


@njit(cache=True, error_model="numpy")
def process(kind, seg_modes, seg_starts, pos, rec, mv, proj, nm, rescale, nm3, rescale64, lights_f, lights_i, mats,
            model_ambient, lflags, unit_cols, modes, obj_planes, eye_planes, tex_mats,
            rflags, planes, vp, depth_range, links, edges):
    """Vertex and primitive stages of one batch (``links``: :func:`link`).

    The batch is consecutive segments of one ``kind`` (0 points, 1 lines,
    2 triangles): segment i is glBegin mode ``seg_modes[i]`` over vertices
    seg_starts[i]..seg_starts[i+1]; ``edges`` the vertices' edge flags (empty:
    all boundary).  Returns ``(win, attrs, tris, lines, points, runs)``
    (kernels/primitives.py).
    """
    clip, attrs, back = _vertex(links[LINK_VERTEX])(
        pos, rec, mv, proj, nm, rescale, nm3, rescale64, lights_f, lights_i, mats,
        model_ambient, lflags, unit_cols, modes, obj_planes, eye_planes, tex_mats,
        links[LINK_LIGHT], links[LINK_TEXGEN])
    if kind == 0:
        return _points(links[LINK_POINTS])(seg_starts, clip, attrs, planes, vp, depth_range)
    if kind == 1:
        return _lines(links[LINK_LINES])(seg_modes, seg_starts, clip, attrs, rflags, planes, vp,
                                        depth_range, links[LINK_CLIP_LINES], links[LINK_PROVOKE])
    return _triangles(links[LINK_TRIANGLES])(seg_modes, seg_starts, clip, attrs, back, rflags,
                                            planes, vp, depth_range, links[LINK_CLIP_TRIANGLES],
                                            edges, links[LINK_PROVOKE], links[LINK_BY_FACE],
                                            links[LINK_POLYGON_MODES])


N_LINKS = 14


def link(out: np.ndarray, kind: int, lighting: bool, runs: tuple = (),
         texgen: bool = False, flat: bool = False, per_face: bool = False) -> None:
    """Fill ``out`` (int64 (N_LINKS,)) with the entry points a draw of ``kind``
    (0 points, 1 lines, 2 triangles) calls, with lighting, texgen, flat
    shading and a per-face step (two-sided lighting, polygon offset) or not,
    compiling them on first use: a program that draws no lines never compiles
    the line stage, one that never lights never compiles lighting.  ``runs``
    holds 0 and/or 1 when a triangle draw also makes points or lines
    (glPolygonMode)."""
    out[LINK_VERTEX] = VERTEX.address(vertex_stage)
    if lighting:
        out[LINK_LIGHT] = LIGHT_PASS.address(light_pass)
    if texgen:
        out[LINK_TEXGEN] = TEXGEN_PASS.address(texgen_pass)
    if flat and kind != 0:
        out[LINK_PROVOKE] = PROVOKE.address(provoke)
    if per_face and kind == 2:
        out[LINK_BY_FACE] = BY_FACE.address(by_face)
    if runs:
        out[LINK_POLYGON_MODES] = POLYGON_MODES.address(polygon_modes)
    out[LINK_RECORD] = RECORD.address(record)
    if kind == 0:
        out[LINK_POINTS] = POINTS.address(point_stage)
    elif kind == 1:
        out[LINK_LINES] = LINES.address(line_stage)
        out[LINK_CLIP_LINES] = CLIP_LINES.address(clip_lines)
    else:
        out[LINK_TRIANGLES] = TRIANGLES.address(triangle_stage)
        out[LINK_CLIP_TRIANGLES] = CLIP_TRIANGLES.address(clip_triangles)
    if kind == 0 or 0 in runs:
        out[LINK_POINT_SETUP] = POINT_SETUP.address(record_points)
    if kind == 1 or 1 in runs:
        out[LINK_LINE_SETUP] = LINE_SETUP.address(record_lines)


@njit(cache=True, error_model="numpy")
def wide_line_quads(win, lines, width):
    """Mesa draw_pipe_wide_line.c: each line as two triangles (corners P, vertices pv).

    A rectangle of the (unrounded) width, stretched across the minor axis,
    moved half a pixel back along the major axis and nudged by 1/8 pixel;
    mirrored into texgl's y-up frame (Mesa works y-down: its "-bias" on y is
    "+bias" here and its top-to-bottom test is y0 > y1 here).
    """
    half = np.float32(0.5) * np.float32(width)
    bias = np.float32(0.125)          # half_pixel_center
    up = np.float64(half + bias)      # float32 sums, as NumPy forms them
    down = np.float64(-half + bias)
    m = lines.shape[0]
    P = np.empty((2 * m, 3, 2), np.float64)
    pv = np.empty((2 * m, 3), np.int32)
    c = np.empty((4, 2), np.float64)
    for i in range(m):
        a = lines[i, 0]
        e = lines[i, 1]
        p0x, p0y = win[a, 0], win[a, 1]
        p1x, p1y = win[e, 0], win[e, 1]
        c[0, 0] = p0x
        c[0, 1] = p0y
        c[1, 0] = p0x
        c[1, 1] = p0y
        c[2, 0] = p1x
        c[2, 1] = p1y
        c[3, 0] = p1x
        c[3, 1] = p1y
        if abs(p0x - p1x) > abs(p0y - p1y):
            # x-major: stretch in y; Mesa's y - hw - bias becomes y + hw + bias here.
            c[0, 1] += up
            c[1, 1] += down
            c[2, 1] += up
            c[3, 1] += down
            shift = -0.5 if p0x < p1x else 0.5
            for j in range(4):
                c[j, 0] += shift
        else:
            # y-major: stretch in x, shift half a pixel back along y.
            c[0, 0] += down
            c[1, 0] += up
            c[2, 0] += down
            c[3, 0] += up
            yshift = 0.5 if p0y > p1y else -0.5
            for j in range(4):
                c[j, 1] += yshift
        # triangles (c0, c2, c3) and (c0, c3, c1), interleaved to keep line order
        for q in range(2):
            P[2 * i, 0, q] = c[0, q]
            P[2 * i, 1, q] = c[2, q]
            P[2 * i, 2, q] = c[3, q]
            P[2 * i + 1, 0, q] = c[0, q]
            P[2 * i + 1, 1, q] = c[3, q]
            P[2 * i + 1, 2, q] = c[1, q]
        pv[2 * i, 0] = a
        pv[2 * i, 1] = e
        pv[2 * i, 2] = e
        pv[2 * i + 1, 0] = a
        pv[2 * i + 1, 1] = e
        pv[2 * i + 1, 2] = a
    return P, pv


@njit(cache=True, error_model="numpy")
def record(win, attrs, flat, tris, lines, points, runs, line_width, point_params, hs, width,
           kinds_code, state, start, pstart, kinds, states, geoms, infos, boxes, planes,
           line_setup, point_setup):
    """Set up every run into the frame's arrays from primitive ``start`` and plane
    word ``pstart``; returns (primitives, plane words) written.

    ``kinds_code`` holds the layout codes of (TRIANGLE, LINE, POINT).  Runs of
    lines and points go to :func:`record_lines` and :func:`record_points`
    through their entry points ``line_setup`` and ``point_setup``
    (:data:`LINE_SETUP`, :data:`POINT_SETUP`): a program that draws only
    triangles never compiles them.
    """
    n = 0
    w = 0
    for r in range(runs.shape[0]):
        kind = runs[r, 0]
        s0 = runs[r, 1]
        cnt = runs[r, 2]
        if cnt == 0:
            continue
        if kind == RUN_FILL:
            P = np.empty((cnt, 3, 2), np.float64)
            pv = np.empty((cnt, 3), np.int32)
            for i in range(cnt):
                for j in range(3):
                    v = tris[s0 + i, j]
                    pv[i, j] = v
                    P[i, j, 0] = win[v, 0]
                    P[i, j, 1] = win[v, 1]
            a, b = setup_triangles(P, pv, win, attrs, flat, hs, width, kinds_code[0], state,
                                   start + n, pstart + w, kinds, states, geoms, infos, boxes,
                                   planes)
        elif kind == RUN_LINES:
            a, b = _line_setup(line_setup)(
                win, attrs, flat, lines, s0, cnt, line_width, point_params, hs, width,
                kinds_code, state, start + n, pstart + w, kinds, states, geoms, infos, boxes,
                planes)
        else:
            a, b = _point_setup(point_setup)(
                win, attrs, flat, points, s0, cnt, point_params, hs, width, kinds_code, state,
                start + n, pstart + w, kinds, states, geoms, infos, boxes, planes)
        n += a
        w += b
    return n, w


@njit(cache=True, error_model="numpy")
def record_lines(win, attrs, flat, lines, s0, cnt, line_width, point_params, hs, width,
                 kinds_code, state, start, pstart, kinds, states, geoms, infos, boxes, planes):
    """Set up lines ``s0 .. s0 + cnt``: smooth (two triangles each, with their
    coverage planes), wide (two triangles each) or as lines."""
    sel = np.empty((cnt, 2), np.int32)
    for i in range(cnt):
        sel[i, 0] = lines[s0 + i, 0]
        sel[i, 1] = lines[s0 + i, 1]
    if point_params[PP_SMOOTH] == SMOOTH_LINES:
        return setup_smooth_lines(sel, win, attrs, flat, line_width, hs, width, kinds_code[0],
                                  state, start, pstart, kinds, states, geoms, infos, boxes,
                                  planes)
    if line_width > 1.0:
        P, pv = wide_line_quads(win, sel, line_width)
        return setup_triangles(P, pv, win, attrs, flat, hs, width, kinds_code[0], state, start,
                               pstart, kinds, states, geoms, infos, boxes, planes)
    return setup_lines(sel, win, attrs, flat, hs, width, kinds_code[1], state, start, pstart,
                       kinds, states, geoms, infos, boxes, planes)


@njit(cache=True, error_model="numpy")
def record_points(win, attrs, flat, points, s0, cnt, point_params, hs, width, kinds_code, state,
                  start, pstart, kinds, states, geoms, infos, boxes, planes):
    """Set up points ``s0 .. s0 + cnt``: smooth, sprites (two triangles each) or
    as points."""
    sel = np.empty(cnt, np.int32)
    for i in range(cnt):
        sel[i] = points[s0 + i]
    if point_params[PP_SMOOTH] == SMOOTH_POINTS:
        return setup_smooth_points(sel, win, attrs, flat, point_params, hs, width,
                                   kinds_code[0], state, start, pstart, kinds, states, geoms,
                                   infos, boxes, planes)
    if point_params[PP_SPRITE] != 0:
        return setup_sprites(sel, win, attrs, flat, point_params, hs, width, kinds_code[0],
                             state, start, pstart, kinds, states, geoms, infos, boxes, planes)
    return setup_points(sel, win, attrs, point_params, hs, width, kinds_code[2], state, start,
                        pstart, kinds, states, geoms, infos, boxes, planes)


@njit(cache=True, error_model="numpy")
def _needs(runs, wide, sprites):
    """Primitives the runs set up: two triangles for each wide line and each sprite
    (``wide`` and ``sprites`` also stand for smooth lines and points)."""
    prims = 0
    for r in range(runs.shape[0]):
        c = runs[r, 2]
        two = (wide and runs[r, 0] == RUN_LINES) or (sprites and runs[r, 0] != RUN_FILL
                                                     and runs[r, 0] != RUN_LINES)
        prims += 2 * c if two else c
    return prims


@njit(cache=True, error_model="numpy")
def draw(kind, seg_modes, seg_starts, pos, rec, mv, proj, nm, rescale, nm3, rescale64, lights_f,
         lights_i, mats, model_ambient, lflags, unit_cols, modes, obj_planes, eye_planes,
         tex_mats, rflags, planes, vp, depth_range, flat, line_width, point_params, hs, width,
         kinds_code, state, start, pstart, kinds, states, geoms, infos, boxes, plane_words, links,
         edges):
    """:func:`process` then :func:`record` into the frame's arrays (``links``: :func:`link`).

    Returns ``(primitives, plane words)`` written, or ``(-primitives needed,
    plane words needed)`` with nothing written when the arrays lack room.
    """
    win, attrs, tris, lines, points, runs = process(
        kind, seg_modes, seg_starts, pos, rec, mv, proj, nm, rescale, nm3, rescale64, lights_f,
        lights_i, mats, model_ambient, lflags, unit_cols, modes, obj_planes, eye_planes,
        tex_mats, rflags, planes, vp, depth_range, links, edges)
    smooth = point_params[PP_SMOOTH] != 0
    prims = _needs(runs, line_width > 1.0 or smooth, point_params[PP_SPRITE] != 0 or smooth)
    words = prims * (3 * (attrs.shape[1] + 2) + (AA_WORDS if smooth else 0))
    if prims == 0:
        return 0, 0
    if start + prims > kinds.shape[0] or pstart + words > plane_words.shape[0]:
        return -prims, words
    return _record(links[LINK_RECORD])(
        win, attrs, flat, tris, lines, points, runs, line_width, point_params, hs, width,
        kinds_code, state, start, pstart, kinds, states, geoms, infos, boxes, plane_words,
        links[LINK_LINE_SETUP], links[LINK_POINT_SETUP])
