"""The front end of one draw, stage by stage in the spec's order (docs/ARCHITECTURE.md).

:func:`draw_batch` takes object-space positions and per-vertex attribute
records (:class:`~texgl.pipeline.vertex.VertexRecord`) plus a
:class:`DrawParams` built from the GL state at draw time: it transforms,
lights, clips and sets up the primitives, and records them in the
framebuffer's pending frame (texgl/pipeline/scene.py) with the draw's
back-end state (:func:`backend_state`).  Rasterization, texturing and the
per-fragment operations run later, tile by tile, at a flush point.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import clip as clipping
from . import fog as fogging
from . import fragment_ops, primitive, rasterize, texgen, texture_sample
from . import lighting as lighting_stage
from .fragments import VaryingLayout
from .kernels import layout as L
from .kernels import setup as S
from .linalg import safe_inverse
from .modes import Face, PolygonMode, Primitive, ShadeModel, TextureTarget, Winding
from .scene import BackendState
from .vertex import VertexRecord, transform_points, viewport_transform


@dataclass
class UnitParams:
    """What one enabled, complete texture unit contributes to a draw."""

    unit: int
    images: object              # texture_sample.MipmapImages
    sampler: object             # texture_sample.SamplerParams
    combine: object             # texture_env.CombineParams
    env_color: tuple
    matrix: np.ndarray          # the unit's texture matrix (4x4)
    lod_bias: float = 0.0       # GL_TEXTURE_LOD_BIAS of the unit (TEXTURE_FILTER_CONTROL)
    texgen: object = None       # texgen.TexGenParams; None: no coordinate generated


@dataclass
class FogParams:
    mode: object
    density: float
    start: float
    end: float
    color: tuple
    use_fog_coord: bool = False


@dataclass
class DrawParams:
    """Everything a draw needs, taken from the GL state at draw time."""

    modelview: np.ndarray
    projection: np.ndarray
    viewport: tuple
    depth_range: tuple
    bounds: tuple                      # (x0, y0, x1, y1) framebuffer ∩ scissor
    fb_height: int                     # softpipe's y-down quad alignment needs it
    fragment_ops: object               # fragment_ops.FragmentOpsParams
    shade_model: ShadeModel = ShadeModel.SMOOTH
    cull_face: Face | None = None      # None: culling off
    front_face: Winding = Winding.CCW
    polygon_mode: tuple = (PolygonMode.FILL, PolygonMode.FILL)   # (front, back)
    point_size: float = 1.0
    line_width: float = 1.0
    units: list = field(default_factory=list)          # [UnitParams], in unit order
    fog: FogParams | None = None
    clip_planes: np.ndarray | None = None              # (p, 4) eye-space planes
    n_units_total: int = 8
    lighting: object | None = None     # lighting.LightingParams; None: GL_LIGHTING off
    color_sum: bool = False            # add the secondary colour after texturing (spec 3.9)
    _backend: object = field(default=None, repr=False)   # BackendState, made on first use


def draw_batch(fb, mode: Primitive, positions: np.ndarray, records: np.ndarray,
               params: DrawParams, assembly: primitive.Assembly | None = None) -> None:
    """Run ``positions`` (float64 (n, 4)) and ``records`` through the pipeline.

    ``assembly`` replaces the decomposition of ``mode`` when the batch joins
    several primitives (see :func:`texgl.state.draw.draw_segments`).
    """
    n = positions.shape[0]
    asm = primitive.assemble(mode, n) if assembly is None else assembly
    if not (len(asm.triangles) or len(asm.lines) or len(asm.points)):
        return
    # Vertex stage (spec 2.11): eye and clip coordinates.
    eye = transform_points(params.modelview, positions)
    clip = transform_points(params.projection, eye)
    attrs, back = _varyings(records, eye, params, positions)
    planes = _clip_planes(params)
    if len(asm.triangles):
        _draw_triangles(fb, clip, attrs, asm, planes, params, back)
    elif len(asm.lines):
        _draw_lines(fb, clip, attrs, asm.lines, planes, params)
    else:
        _draw_points(fb, clip, attrs, asm.points, planes, params)


# --- vertex attributes -------------------------------------------------------

def _varyings(records, eye, params, positions=None):
    """Per-vertex varyings in VaryingLayout: colours, fog coordinate, texcoords.

    Returns ``(attrs, back)``: ``back`` is None or, with two-sided lighting,
    float32 (n, 8) back primary and secondary colours (spec 2.14.1).
    """
    n = records.shape[0]
    attrs = np.empty((n, VaryingLayout.width(len(params.units))), np.float32)
    back = None
    if params.lighting is not None:
        lit = lighting_stage.light_vertices(params.lighting, eye, records[:, VertexRecord.NORMAL],
                                            records[:, VertexRecord.COLOR], params.modelview)
        attrs[:, VaryingLayout.COLOR] = lit.primary
        attrs[:, VaryingLayout.SECONDARY] = lit.secondary
        if lit.back_primary is not None:
            back = np.concatenate([lit.back_primary, lit.back_secondary], axis=1)
    else:
        # Lighting off: the current colour, clamped (spec 2.14.6).
        attrs[:, VaryingLayout.COLOR] = np.clip(records[:, VertexRecord.COLOR], 0.0, 1.0)
        attrs[:, VaryingLayout.SECONDARY] = np.clip(records[:, VertexRecord.SECONDARY], 0.0, 1.0)
    # Fog coordinate (spec 3.10): Mesa uses the eye-space |z| per vertex.
    if params.fog is not None and params.fog.use_fog_coord:
        attrs[:, VaryingLayout.FOG] = records[:, VertexRecord.FOG]
    else:
        attrs[:, VaryingLayout.FOG] = np.abs(eye[:, 2] / np.where(eye[:, 3] == 0, 1.0, eye[:, 3]))
    for i, u in enumerate(params.units):
        tc = records[:, VertexRecord.texcoord(u.unit)].astype(np.float64)
        if u.texgen is not None:
            # Texgen, then the texture matrix (spec 2.11.4).
            tc = texgen.generate_texcoords(u.texgen, tc, positions, eye,
                                           records[:, VertexRecord.NORMAL], params.modelview)
        attrs[:, VaryingLayout.texcoord(i)] = transform_points(u.matrix, tc)   # spec 2.11.4
    return attrs, back


def _clip_planes(params):
    """User clip planes (eye space) expressed in clip space: p_clip = p_eye P^-1."""
    if params.clip_planes is None or len(params.clip_planes) == 0:
        return None
    return params.clip_planes @ safe_inverse(params.projection)


def _flat_columns(k: int, params) -> np.ndarray:
    """Columns the rasterizer takes from vertex 0 instead of interpolating:
    colours under flat shading (spec 2.14.7), and the secondary colour and
    fog coordinate when no later stage reads them (interpolating them would
    only cost time)."""
    flat = np.zeros(k, bool)
    if params.shade_model == ShadeModel.FLAT:
        flat[VaryingLayout.COLOR] = True
        flat[VaryingLayout.SECONDARY] = True
    if not params.color_sum:
        flat[VaryingLayout.SECONDARY] = True
    if params.fog is None:
        flat[VaryingLayout.FOG] = True
    for i, u in enumerate(params.units):
        if u.sampler.target in (TextureTarget.TEXTURE_1D, TextureTarget.TEXTURE_2D):
            flat[VaryingLayout.texcoord(i).start + 2] = True      # r is not looked at
    return flat


def _provoke(clip, attrs, prims, params, back_start=None):
    """Flat shading: give every corner its own vertex carrying the provoking
    (last) vertex's colours (spec 2.14.7), so clipping cannot lose them.
    ``back_start``: first of 8 back-colour columns appended to ``attrs``."""
    if params.shade_model != ShadeModel.FLAT:
        return clip, attrs, prims
    k = prims.shape[1]
    flat_idx = prims.reshape(-1)
    clip2 = clip[flat_idx]
    attrs2 = attrs[flat_idx]
    prov = attrs[prims[:, -1]]
    cols = np.r_[np.arange(0, 8)]
    if back_start is not None:
        cols = np.r_[cols, np.arange(back_start, back_start + 8)]
    attrs2[:, cols] = np.repeat(prov[:, cols], k, axis=0)
    return clip2, attrs2, np.arange(flat_idx.size, dtype=np.int32).reshape(-1, k)


# --- primitives ----------------------------------------------------------------

def _draw_triangles(fb, clip, attrs, asm, planes, params, back=None):
    base = attrs.shape[1]
    if back is not None:
        # Two-sided lighting: the back colours ride along through clipping.
        attrs = np.concatenate([attrs, back], axis=1)
    clip, attrs, tris = _provoke(clip, attrs, asm.triangles, params, base if back is not None else None)
    clip2, attrs2, tris2, src, flags2 = clipping.clip_triangles(
        clip, attrs, tris, planes, asm.edge_flags)
    if len(tris2) == 0:
        return
    win = viewport_transform(clip2, params.viewport, params.depth_range)
    # Facing from the window-space signed area (spec 2.14.1, eq. 2.6).
    p0, p1, p2 = win[tris2[:, 0], :2], win[tris2[:, 1], :2], win[tris2[:, 2], :2]
    area = (p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p2[:, 0] - p0[:, 0]) * (p1[:, 1] - p0[:, 1])
    ccw = area > 0
    front = ccw if params.front_face == Winding.CCW else ~ccw
    keep = area != 0
    if params.cull_face is not None:
        if params.cull_face == Face.FRONT_AND_BACK:
            return
        keep &= ~front if params.cull_face == Face.FRONT else front
    if back is not None:
        win, attrs2, tris2 = _select_face_colors(win, attrs2, tris2, front, base)
    flat = _flat_columns(attrs2.shape[1], params)
    front_mode, back_mode = params.polygon_mode
    if front_mode == back_mode:
        groups_by_mode = [(keep, front_mode)]
    else:
        groups_by_mode = [(keep & front, front_mode), (keep & ~front, back_mode)]
    for sel, mode in groups_by_mode:
        if sel.any():
            _setup_polygons(fb, win, attrs2, tris2[sel], flags2[sel], mode, flat, params)


def _select_face_colors(win, attrs, tris, front, base):
    """Two-sided lighting (spec 2.14.1): each triangle takes the front or the
    back colours by its facing.  Corners are de-indexed first (as _provoke
    does), since a vertex may be shared by front- and back-facing triangles;
    the back-colour columns are dropped afterwards."""
    idx = tris.reshape(-1)
    win2 = win[idx]
    attrs2 = attrs[idx]
    back_corner = np.repeat(~front, tris.shape[1])
    attrs2[back_corner, 0:8] = attrs2[back_corner, base:base + 8]
    tris2 = np.arange(idx.size, dtype=tris.dtype).reshape(tris.shape)
    return win2, np.ascontiguousarray(attrs2[:, :base]), tris2


def _setup_polygons(fb, win, attrs, tris, flags, mode, flat, params):
    """Polygon mode (spec 3.5.4): fill, outline the flagged edges, or the vertices.

    Unfilled triangles emit their edges in the order of Mesa's unfilled stage
    (draw_pipe_unfilled.c): v2-v0, v0-v1, v1-v2, triangle by triangle, and
    their points v0, v1, v2; overlapping edges are then drawn in Mesa's order.
    """
    if mode == PolygonMode.FILL:
        _record(fb, params, S.setup_triangles, len(tris), attrs.shape[1],
                np.ascontiguousarray(win[tris][:, :, :2]), np.ascontiguousarray(tris, np.int32),
                win, attrs, flat, L.TRIANGLE)
    elif mode == PolygonMode.LINE:
        edges = np.stack([tris[:, [2, 0]], tris[:, [0, 1]], tris[:, [1, 2]]], axis=1)   # (m, 3, 2)
        drawn = flags[:, [2, 0, 1]]
        _setup_lines(fb, win, attrs, edges[drawn].astype(np.int32), flat, params)
    else:
        _setup_points(fb, win, attrs, tris[flags].astype(np.int32), params)


def _record(fb, params, kernel, count, k, *args):
    """Run a set-up kernel (kernels/setup.py) into the pending frame."""
    if count == 0:
        return
    scene = fb.scene
    args = tuple(np.ascontiguousarray(a) if isinstance(a, np.ndarray) else a for a in args)
    scene.reserve(count, count * 3 * (k + 2))
    row = scene.state_row(backend_state(params, fb))
    *lead, kind = args
    n, words = kernel(*lead, params.fb_height, fb.width, kind, row, scene.n, scene.n_planes,
                      scene.kind, scene.state, scene.geom, scene.info, scene.box, scene.planes)
    scene.commit(n, words)


def _setup_lines(fb, win, attrs, lines, flat, params):
    win = np.ascontiguousarray(win, np.float64)
    attrs = np.ascontiguousarray(attrs, np.float32)
    lines = np.ascontiguousarray(lines, np.int32).reshape(-1, 2)
    if float(params.line_width) > 1.0:
        P, pv = rasterize._wide_line_quads(win, lines, params.line_width)
        _record(fb, params, S.setup_triangles, len(P), attrs.shape[1], np.ascontiguousarray(P),
                pv, win, attrs, flat, L.TRIANGLE)
    else:
        _record(fb, params, S.setup_lines, len(lines), attrs.shape[1], lines, win, attrs, flat,
                L.LINE)


def _setup_points(fb, win, attrs, points, params):
    _record(fb, params, S.setup_points, len(points), np.asarray(attrs).shape[1],
            np.ascontiguousarray(points, np.int32), np.ascontiguousarray(win, np.float64),
            np.ascontiguousarray(attrs, np.float32), float(params.point_size), L.POINT)


def _draw_lines(fb, clip, attrs, lines, planes, params):
    clip, attrs, lines = _provoke(clip, attrs, lines, params)
    clip2, attrs2, lines2, _ = clipping.clip_lines(clip, attrs, lines, planes)
    if len(lines2) == 0:
        return
    win = viewport_transform(clip2, params.viewport, params.depth_range)
    _setup_lines(fb, win, attrs2, lines2, _flat_columns(attrs2.shape[1], params), params)


def _draw_points(fb, clip, attrs, points, planes, params):
    kept = clipping.clip_points(clip, points, planes)
    if len(kept) == 0:
        return
    win = viewport_transform(clip, params.viewport, params.depth_range)
    _setup_points(fb, win, attrs, kept.astype(np.int32), params)


# --- back-end state ------------------------------------------------------------------

def backend_state(params: DrawParams, fb) -> BackendState:
    """The draw's row of back-end state (kernels/layout.py S_* / F_*), made once per params.

    Texturing: every enabled unit's sampler, filter choice and combiner
    (legacy modes already lowered to COMBINE, spec 3.8.13); colour sum
    (3.9); fog (3.10); the per-fragment operations (4.1); the draw bounds
    (framebuffer ∩ scissor) and the varyings' layout.
    """
    if params._backend is not None:
        return params._backend
    ints = np.zeros(L.N_STATE_I, np.int64)
    floats = np.zeros(L.N_STATE_F, np.float32)
    k = VaryingLayout.width(len(params.units))
    ints[L.S_K] = k
    flat = _flat_columns(k, params)
    ints[L.S_FLAT] = int(sum(1 << c for c in np.flatnonzero(flat)))
    ints[L.S_X0:L.S_Y1 + 1] = params.bounds
    fragment_ops.pack_fragment_ops(params.fragment_ops, ints, floats, fb.has_depth,
                                   fb.has_stencil)
    ints[L.S_COLOR_SUM] = 1 if params.color_sum else 0
    if params.fog is not None:
        f = params.fog
        ints[L.S_FOG_ON] = 1
        ints[L.S_FOG_MODE] = int(f.mode)
        floats[L.F_FOG:L.F_FOG + 4] = fogging.fog_params(f.mode, f.density, f.start, f.end)
        floats[L.F_FOG_COLOR:L.F_FOG_COLOR + 3] = np.asarray(f.color, np.float32)[:3]
    blobs = [None] * L.MAX_UNITS
    for i, u in enumerate(params.units):
        ub = L.S_UNIT0 + u.unit * L.U_STRIDE
        fb_ = L.F_UNIT0 + u.unit * L.FU_STRIDE
        ip = texture_sample.sampler_ints(u.images, u.sampler)
        ints[ub + L.U_ON] = 1
        ints[ub + L.U_TARGET] = ip[texture_sample.K.IP_TARGET]
        ints[ub + L.U_MIN] = ip[texture_sample.K.IP_MIN_FILTER]
        ints[ub + L.U_MAG] = ip[texture_sample.K.IP_MAG_FILTER]
        ints[ub + L.U_WRAP_S] = ip[texture_sample.K.IP_WRAP_S]
        ints[ub + L.U_WRAP_T] = ip[texture_sample.K.IP_WRAP_T]
        ints[ub + L.U_WRAP_R] = ip[texture_sample.K.IP_WRAP_R]
        ints[ub + L.U_ANISO] = ip[texture_sample.K.IP_ANISO]
        ints[ub + L.U_SINGLE] = ip[texture_sample.K.IP_SINGLE]
        ints[ub + L.U_COLUMN] = VaryingLayout.texcoord(i).start
        c = u.combine
        ints[ub + L.U_RGB_FUNC] = int(c.rgb_func)
        ints[ub + L.U_ALPHA_FUNC] = int(c.alpha_func)
        ints[ub + L.U_RGB_OP:ub + L.U_RGB_OP + 3] = [int(o) for o in c.rgb_operands]
        ints[ub + L.U_ALPHA_OP:ub + L.U_ALPHA_OP + 3] = [int(o) for o in c.alpha_operands]
        ints[ub + L.U_RGB_SRC:ub + L.U_RGB_SRC + 3] = [int(x) for x in c.rgb_sources]
        ints[ub + L.U_ALPHA_SRC:ub + L.U_ALPHA_SRC + 3] = [int(x) for x in c.alpha_sources]
        fp = texture_sample.sampler_floats(u.sampler, u.lod_bias)
        floats[fb_ + L.FU_BORDER:fb_ + L.FU_BORDER + 4] = fp[texture_sample.K.FP_BORDER:
                                                             texture_sample.K.FP_BORDER + 4]
        floats[fb_ + L.FU_MIN_LOD] = fp[texture_sample.K.FP_MIN_LOD]
        floats[fb_ + L.FU_MAX_LOD] = fp[texture_sample.K.FP_MAX_LOD]
        floats[fb_ + L.FU_BIAS] = fp[texture_sample.K.FP_BIAS]
        floats[fb_ + L.FU_SWITCH] = fp[texture_sample.K.FP_SWITCH]
        floats[fb_ + L.FU_MAX_ANISO] = fp[texture_sample.K.FP_MAX_ANISO]
        floats[fb_ + L.FU_ENV:fb_ + L.FU_ENV + 4] = np.asarray(u.env_color, np.float32)
        floats[fb_ + L.FU_RGB_SCALE] = c.rgb_scale
        floats[fb_ + L.FU_ALPHA_SCALE] = c.alpha_scale
        blobs[u.unit] = u.images.blob
    ints[L.S_NUNITS] = max((u.unit for u in params.units), default=-1) + 1
    params._backend = BackendState(ints, floats, tuple(blobs))
    return params._backend


# --- the current raster position and pixel rectangles (spec 2.13, 3.6.4, 3.7) ---------

def raster_position(position: np.ndarray, record: np.ndarray, params: DrawParams):
    """Transform a raster position like a vertex (spec 2.13).

    Returns ``(valid, window (xw, yw, zw, 1/wc), varyings (k,))``: the varyings
    (colour after lighting, fog coordinate, texture coordinates after texgen and
    the texture matrix) are the raster colour, distance and texture coordinates.
    """
    pos = np.asarray(position, np.float64).reshape(1, 4)
    rec = np.asarray(record, np.float32).reshape(1, -1)
    eye = transform_points(params.modelview, pos)
    clip = transform_points(params.projection, eye)
    attrs, _ = _varyings(rec, eye, params, pos)
    with np.errstate(all="ignore"):
        kept = clipping.clip_points(clip, np.zeros(1, np.int32), _clip_planes(params))
        if len(kept) == 0 or not np.isfinite(clip).all():
            return False, None, attrs[0]
        win = viewport_transform(clip, params.viewport, params.depth_range)[0]
    return True, win, attrs[0]


def draw_pixel_fragments(fb, x, y, z, colors, raster_attrs, params: DrawParams) -> None:
    """Fragments of glDrawPixels / glBitmap: window pixels ``x``, ``y`` (int32 (n,)) at depth
    ``z`` with the raster position's varyings; ``colors`` (float32 (n, 4)) replaces the
    colour when given (spec 3.6.4: the image supplies it).  Texturing, fog and the
    per-fragment operations then run as for any primitive (spec 3.6.5, 3.7); a pixel
    rectangle has no texture-coordinate derivatives (lambda is -inf: magnification)."""
    x = np.asarray(x, np.int32)
    n = x.shape[0]
    if n == 0:
        return
    raster_attrs = np.asarray(raster_attrs, np.float32)
    if colors is None:
        colors = np.broadcast_to(raster_attrs[VaryingLayout.COLOR], (n, 4))
    fb.scene.add_fragments(backend_state(params, fb), x, y, np.broadcast_to(z, (n,)), colors,
                           raster_attrs)
