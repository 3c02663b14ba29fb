"""From GL state to a pipeline draw: the derived, draw-time parameters.

Called by glEnd, glDrawArrays, glDrawElements, ... with the batch's object
positions and attribute records.
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import config
from ..pipeline import draw as pipeline_draw
from ..pipeline.fragment_ops import BlendParams, FragmentOpsParams, StencilParams
from ..pipeline.modes import Face, PolygonMode, Primitive
from . import limits, versioned
from .gl_state import pad_records
from ..pipeline.vertex import VertexRecord


def fragment_ops_params(st) -> FragmentOpsParams:
    """The per-fragment operation parameters of the current state (spec 4.1)."""
    fr = st.fragment
    return FragmentOpsParams(
        scissor=tuple(fr.scissor_box) if fr.scissor_test else None,
        alpha_test=(fr.alpha_func, fr.alpha_ref) if fr.alpha_test else None,
        stencil=StencilParams(fr.stencil_func, fr.stencil_ref, fr.stencil_value_mask,
                              fr.stencil_fail, fr.stencil_zfail, fr.stencil_zpass,
                              fr.stencil_write_mask) if fr.stencil_test else None,
        depth_func=fr.depth_func if fr.depth_test else None,
        depth_mask=fr.depth_mask,
        blend=BlendParams(fr.blend_src_rgb, fr.blend_dst_rgb, fr.blend_src_alpha,
                          fr.blend_dst_alpha, fr.blend_eq_rgb, fr.blend_eq_alpha,
                          tuple(fr.blend_color)) if fr.blend else None,
        color_mask=_written_channels(fr),
        logic_op=fr.logic_op if fr.color_logic_op else None,
        query_slot=fr.query_slot,
    )


_GL_NONE = 0


def _written_channels(fr) -> tuple:
    """The colour mask, or no channel at all when glDrawBuffer(GL_NONE) selected no
    colour buffer (spec 4.2.1: fragments still update depth and stencil)."""
    if fr.draw_buffer == _GL_NONE:
        return (False, False, False, False)
    return tuple(fr.color_mask)


def draw_bounds(ctx) -> tuple:
    """Framebuffer rectangle intersected with the scissor box (x0, y0, x1, y1)."""
    st = ctx.state
    x0, y0, x1, y1 = 0, 0, ctx.framebuffer.width, ctx.framebuffer.height
    if st.fragment.scissor_test:
        sx, sy, sw, sh = st.fragment.scissor_box
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return (x0, y0, max(x0, x1), max(y0, y1))


def _build_params(ctx) -> pipeline_draw.DrawParams:
    """Everything a draw needs from the state (the matrices are filled in per draw)."""
    st = ctx.state
    tr, ra = st.transform, st.raster
    units = []
    for i, setup in enumerate(st.texture.draw_units()):
        if setup is not None:
            units.append(pipeline_draw.UnitParams(
                unit=i, images=setup.images, sampler=setup.sampler, combine=setup.combine,
                env_color=tuple(setup.env_color), matrix=setup.matrix,
                lod_bias=getattr(setup, "lod_bias", 0.0), depth=setup.depth,
                texgen=st.texture.units[i].texgen_params(tr.normalize, tr.rescale_normal)))
    fog = None
    if st.fog.enabled:
        f = st.fog
        fog = pipeline_draw.FogParams(f.mode, f.density, f.start, f.end, tuple(f.color),
                                      f.coord_src == "fog_coord")
    planes = [p for p, on in zip(tr.clip_planes, tr.clip_plane_enabled) if on]
    ops = fragment_ops_params(st)
    lt = st.lighting
    lighting = lt.params(tr.normalize, tr.rescale_normal) if lt.enabled else None
    # Colour sum (spec 3.9): GL_COLOR_SUM, or lighting with a separate specular colour.
    color_sum = lt.color_sum or (lt.enabled and lt.separate_specular)
    return pipeline_draw.DrawParams(
        polygon_offset=_polygon_offset(ra, ctx.depth_bits),
        line_stipple=_line_stipple(ra),
        polygon_stipple=ra.polygon_stipple_pattern if ra.poly_stipple else None,
        points=_point_params(ra, st.texture),
        modelview=tr.modelview.top,
        projection=tr.projection.top,
        viewport=tr.viewport,
        depth_range=tr.depth_range,
        bounds=draw_bounds(ctx),
        fb_height=ctx.framebuffer.height,
        fragment_ops=ops,
        shade_model=ra.shade_model,
        cull_face=ra.cull_face if ra.cull_face_enabled else None,
        front_face=ra.front_face,
        polygon_mode=(ra.polygon_mode[Face.FRONT], ra.polygon_mode[Face.BACK]),
        point_size=ra.point_size,
        line_width=ra.line_width,
        # GL_POINT_SMOOTH does nothing to point sprites (Mesa's state tracker turns
        # smoothing off for them).
        point_smooth=bool(ra.point_smooth) and not ra.point_sprite,
        line_smooth=bool(ra.line_smooth),
        units=units,
        fog=fog,
        clip_planes=np.array(planes) if planes else None,
        n_units_total=limits.MAX_TEXTURE_UNITS,
        lighting=lighting,
        color_sum=color_sum,
    )


_DEFAULT_POINTS = pipeline_draw.PointParams()


def _point_params(ra, textures):
    """The draw's PointParams, or None when the points are GL 1.0's."""
    p = pipeline_draw.PointParams(
        min_size=ra.point_size_min, max_size=ra.point_size_max,
        fade_threshold=ra.point_fade_threshold_size,
        attenuation=tuple(ra.point_distance_attenuation), sprite=bool(ra.point_sprite),
        lower_left=ra.point_sprite_coord_origin == "lower_left",
        replace=tuple(i for i, u in enumerate(textures.units) if u.coord_replace)
        if ra.point_sprite else ())
    if p == _DEFAULT_POINTS or (not p.sprite and not p.attenuated
                                and p.min_size <= ra.point_size <= p.max_size):
        return None
    return p


def _line_stipple(ra):
    """(factor, pattern) under GL_LINE_STIPPLE, else None (spec 3.4.2)."""
    if not ra.line_stipple:
        return None
    if PolygonMode.LINE in ra.polygon_mode.values():
        warnings.warn("texgl does not stipple the edges of polygons drawn in GL_LINE mode; "
                      "GL_LINE_STIPPLE applies to line primitives only", RuntimeWarning,
                      stacklevel=4)
    return (ra.line_stipple_factor, ra.line_stipple_pattern)


def _polygon_offset(ra, depth_bits: int):
    """(factor, units in depth, modes) of glPolygonOffset, or None (spec 3.5.5).

    The units are scaled as softpipe scales them: 2 x its minimum resolvable
    difference, 1e-7 for a depth buffer of more than 16 bits, 2e-5 otherwise
    (sp_state_surface.c); with no depth buffer it is 0.
    """
    modes = {m for m, on in ((PolygonMode.POINT, ra.polygon_offset_point),
                             (PolygonMode.LINE, ra.polygon_offset_line),
                             (PolygonMode.FILL, ra.polygon_offset_fill)) if on}
    if not modes:
        return None
    mrd = 0.0 if depth_bits == 0 else (1e-7 if depth_bits > 16 else 2e-5)
    return (ra.polygon_offset_factor, ra.polygon_offset_units * mrd * 2.0, frozenset(modes))


def _state_key(ctx) -> tuple:
    """The versions of everything :func:`_build_params` reads, except the matrices.

    State groups count their own changes (texgl.state.versioned); a texture
    object counts its images and parameters.  Colour material first brings
    the tracked material properties up to date, so a new current colour
    shows as a material change.
    """
    st = ctx.state
    lt = st.lighting
    lt.sync_color_material()
    units = st.texture.units
    uv = tuple([u.version for u in units])
    bound = st.__dict__.get("_bound_cache")
    if bound is None or bound[0] != uv:
        # The objects the enabled units texture with, until a unit changes.
        objs = []
        for u in units:
            t = u.current_target()
            if t is not None:
                objs.append(u.bindings[t])
        bound = st._bound_cache = (uv, tuple(objs))
    mats = lt.materials
    return (st.transform.version, st.raster.version, st.fragment.version, st.fog.version,
            lt.version, tuple([light.version for light in lt.lights]),
            mats[Face.FRONT].version, mats[Face.BACK].version, uv, bound[1],
            tuple([o.version for o in bound[1]]), ctx.framebuffer, config.GL1_LAMBDA_SWITCH)


def draw_params(ctx) -> pipeline_draw.DrawParams:
    """The DrawParams of the current state, rebuilt only when the state changed.

    The cached parameters (and the packed rows the pipeline derives from
    them, which live on the same object) are reused until a version in
    :func:`_state_key` moves; the matrices are taken fresh at every draw.
    With ``texgl.config.CHECK_DERIVED_STATE`` every reuse is checked against a
    fresh build.
    """
    st = ctx.state
    st.lighting.sync_color_material()
    # While no versioned state changed anywhere (versioned.epoch), the key
    # cannot have moved: skip building it.
    quick = (versioned.epoch(), ctx.framebuffer, config.GL1_LAMBDA_SWITCH)
    cached = st.__dict__.get("_draw_cache")
    reused = cached is not None and cached[0] == quick
    if not reused:
        key = _state_key(ctx)
        reused = cached is not None and cached[1] == key
        params = cached[2] if reused else _build_params(ctx)
        st._draw_cache = (quick, key, params)
    params = st._draw_cache[2]
    if reused and config.CHECK_DERIVED_STATE:
        pipeline_draw.check_same_state(params, _build_params(ctx), ctx.framebuffer)
    tr = st.transform
    params.modelview = tr.modelview.top
    params.projection = tr.projection.top
    units = st.texture.units
    for u in params.units:
        u.matrix = units[u.unit].matrix.top
    return params


_KIND = {Primitive.POINTS: 0, Primitive.LINES: 1, Primitive.LINE_LOOP: 1,
         Primitive.LINE_STRIP: 1}          # every other glBegin mode: triangles (2)


def draw_segments(ctx, segments) -> None:
    """Draw consecutive primitives ``[(mode, positions, records), ...]`` as few batches.

    Exactly as drawing each in turn (primitive order is kept), but runs of
    segments of the same kind (points, lines, triangles) go down the
    pipeline together: an evaluator mesh's strips cost one pass.
    """
    segments = [seg for seg in segments if seg[1].shape[0]]
    if not segments:
        return
    runs, positions, records = segment_runs(segments)
    draw_runs(ctx, runs, positions, records)


def segment_runs(segments) -> tuple:
    """``(runs, positions, records)``: the segments' vertices concatenated, and
    ``runs`` a list of ``(kind, modes, starts, rows)``, one per stretch of
    segments of one kind (points, lines, triangles); ``starts`` count from the
    run's first row, ``rows`` is the run's slice of the arrays."""
    runs, first = [], 0
    i = 0
    while i < len(segments):
        kind = _KIND.get(segments[i][0], 2)
        j = i
        while j < len(segments) and _KIND.get(segments[j][0], 2) == kind:
            j += 1
        counts = np.array([seg[1].shape[0] for seg in segments[i:j]], np.int64)
        starts = np.zeros(j - i + 1, np.int64)
        np.cumsum(counts, out=starts[1:])
        modes = np.array([int(seg[0]) for seg in segments[i:j]], np.int64)
        runs.append((kind, modes, starts, slice(first, first + int(starts[-1]))))
        first += int(starts[-1])
        i = j
    width = max(seg[2].shape[1] for seg in segments)
    positions = np.concatenate([seg[1] for seg in segments]).astype(np.float64, copy=False)
    records = np.concatenate([pad_records(np.asarray(seg[2], np.float32), width)
                              for seg in segments])
    return runs, positions, records


def draw_runs(ctx, runs, positions: np.ndarray, records: np.ndarray) -> None:
    """Draw :func:`segment_runs`' runs over ``positions`` float64 (n, 4) and
    ``records`` float32 (n, w), in order."""
    for kind, modes, starts, rows in runs:
        params = draw_params(ctx)
        _dispatch(ctx, kind, modes, starts, np.ascontiguousarray(positions[rows], np.float64),
                  _wide_enough(records[rows], params), params)


def draw(ctx, mode, positions: np.ndarray, records: np.ndarray, edges=None) -> None:
    """Draw a batch: ``positions`` float64 (n, 4), ``records`` float32 (n, w): the
    VertexRecord columns up to the last texture unit given (at least unit 0);
    ``edges`` the vertices' edge flags (bool (n,)), None when all are boundary."""
    n = positions.shape[0]
    if n == 0:
        return
    params = draw_params(ctx)
    modes, starts = _one_segment(int(mode), n)
    edges = pipeline_draw.NO_EDGE_FLAGS if edges is None else np.ascontiguousarray(edges, np.bool_)
    _dispatch(ctx, _KIND.get(mode, 2), modes, starts, np.ascontiguousarray(positions, np.float64),
              _wide_enough(records, params), params, edges)


def _dispatch(ctx, kind, modes, starts, positions, records, params,
              edges=pipeline_draw.NO_EDGE_FLAGS) -> None:
    """Rasterize the batch, or in GL_SELECT / GL_FEEDBACK mode report its primitives."""
    if ctx.state.selection.mode != "render":
        from ..gl import selection
        selection.draw_batch(ctx, kind, modes, starts, positions, records, params, edges)
        return
    pipeline_draw.draw_batch(ctx.framebuffer, kind, modes, starts, positions, records, params,
                             edges)


_SEGMENTS: dict = {}


def _one_segment(mode: int, n: int) -> tuple:
    """The (modes, starts) arrays of a one-segment batch, shared between draws (the
    pipeline only reads them; not flagged read-only, which Numba would type apart): most draws of a program repeat a few sizes."""
    got = _SEGMENTS.get((mode, n))
    if got is None:
        if len(_SEGMENTS) > 1024:
            _SEGMENTS.clear()
        got = _SEGMENTS[(mode, n)] = (np.array([mode], np.int64), np.array([0, n], np.int64))
    return got


def _wide_enough(records: np.ndarray, params) -> np.ndarray:
    """``records`` with the columns of every unit the draw textures with."""
    need = VertexRecord.TEX0 + 4 * (max((u.unit for u in params.units), default=0) + 1)
    records = np.ascontiguousarray(records, np.float32)
    return pad_records(records, need) if records.shape[1] < need else records
