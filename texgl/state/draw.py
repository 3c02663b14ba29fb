"""From GL state to a pipeline draw: the derived, draw-time parameters.

Called by glEnd, glDrawArrays, glDrawElements, ... with the batch's object
positions and attribute records.
"""

from __future__ import annotations

import numpy as np

from ..pipeline import draw as pipeline_draw
from ..pipeline.fragment_ops import BlendParams, FragmentOpsParams, StencilParams
from ..pipeline.modes import Face, Primitive
from . import limits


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
        color_mask=tuple(fr.color_mask),
    )


def draw_bounds(ctx) -> tuple:
    """Framebuffer rectangle intersected with the scissor box (x0, y0, x1, y1)."""
    st = ctx.state
    x0, y0, x1, y1 = 0, 0, ctx.framebuffer.width, ctx.framebuffer.height
    if st.fragment.scissor_test:
        sx, sy, sw, sh = st.fragment.scissor_box
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return (x0, y0, max(x0, x1), max(y0, y1))


def draw_params(ctx) -> pipeline_draw.DrawParams:
    st = ctx.state
    tr, ra = st.transform, st.raster
    units = []
    for i, setup in enumerate(st.texture.draw_units()):
        if setup is not None:
            units.append(pipeline_draw.UnitParams(
                unit=i, images=setup.images, sampler=setup.sampler, combine=setup.combine,
                env_color=tuple(setup.env_color), matrix=setup.matrix,
                lod_bias=getattr(setup, "lod_bias", 0.0),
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
        units=units,
        fog=fog,
        clip_planes=np.array(planes) if planes else None,
        n_units_total=limits.MAX_TEXTURE_UNITS,
        lighting=lighting,
        color_sum=color_sum,
    )


_KIND = {Primitive.POINTS: 0, Primitive.LINES: 1, Primitive.LINE_LOOP: 1,
         Primitive.LINE_STRIP: 1}          # every other glBegin mode: triangles (2)


def draw_segments(ctx, segments) -> None:
    """Draw consecutive primitives ``[(mode, positions, records), ...]`` as few batches.

    Exactly as drawing each in turn (primitive order is kept), but runs of
    segments of the same kind (points, lines, triangles) go down the
    pipeline together: a quadric's 128 quad strips cost one pass.
    """
    run, kind = [], None

    def flush():
        if not run:
            return
        counts = np.array([seg[1].shape[0] for seg in run], np.int64)
        starts = np.zeros(len(run) + 1, np.int64)
        np.cumsum(counts, out=starts[1:])
        modes = np.array([int(seg[0]) for seg in run], np.int64)
        positions = np.concatenate([seg[1] for seg in run])
        records = np.concatenate([seg[2] for seg in run])
        pipeline_draw.draw_batch(ctx.framebuffer, kind, modes, starts,
                                 np.ascontiguousarray(positions, np.float64),
                                 np.ascontiguousarray(records, np.float32), draw_params(ctx))
        run.clear()

    for mode, positions, records in segments:
        if positions.shape[0] == 0:
            continue
        k = _KIND.get(Primitive(mode), 2)
        if k != kind:
            flush()
            kind = k
        run.append((mode, positions, records))
    flush()


def draw(ctx, mode, positions: np.ndarray, records: np.ndarray) -> None:
    """Draw a batch: ``positions`` float64 (n, 4), ``records`` float32 (n, VertexRecord.WIDTH)."""
    n = positions.shape[0]
    if n == 0:
        return
    mode = Primitive(mode)
    pipeline_draw.draw_batch(ctx.framebuffer, _KIND.get(mode, 2), np.array([int(mode)], np.int64),
                             np.array([0, n], np.int64), np.ascontiguousarray(positions, np.float64),
                             np.ascontiguousarray(records, np.float32), draw_params(ctx))
