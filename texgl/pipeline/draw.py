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
from . import fragment_ops, texgen, texture_sample
from . import lighting as lighting_stage
from .fragments import VaryingLayout
from .kernels import frontend as FE
from .kernels import layout as L
from .kernels import primitives as PR
from .kernels import vertex as VX
from .linalg import safe_inverse
from .procedural_texture import ProceduralImages
from .modes import BaseFormat, Face, PolygonMode, ShadeModel, TextureTarget, Winding
from .scene import BackendState
from .vertex import VertexRecord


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
    # A depth texture: (DEPTH_TEXTURE_MODE as a BaseFormat, the compare function of
    # COMPARE_R_TO_TEXTURE or None); None for other textures.
    depth: tuple | None = None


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
    # Antialiasing (spec 3.3.2, 3.4.3) as softpipe draws it: GL_POINT_SMOOTH (not
    # for sprites) and GL_LINE_SMOOTH.
    point_smooth: bool = False
    line_smooth: bool = False
    units: list = field(default_factory=list)          # [UnitParams], in unit order
    fog: FogParams | None = None
    clip_planes: np.ndarray | None = None              # (p, 4) eye-space planes
    n_units_total: int = 8
    lighting: object | None = None     # lighting.LightingParams; None: GL_LIGHTING off
    color_sum: bool = False            # add the secondary colour after texturing (spec 3.9)
    # Polygon offset (spec 3.5.5): (factor, units in depth units, modes) with modes a
    # set of PolygonMode whose GL_POLYGON_OFFSET_* is on; None when none is.
    polygon_offset: tuple | None = None
    # Line stipple (spec 3.4.2): (factor, pattern), None when GL_LINE_STIPPLE is off.
    line_stipple: tuple | None = None
    # Polygon stipple (spec 3.5.2): 32 row words, None when GL_POLYGON_STIPPLE is off.
    polygon_stipple: tuple | None = None
    # Point parameters and sprites (GL 1.4 3.3, ARB_point_sprite): PointParams, or None
    # for plain points of ``point_size``.
    points: object = None
    # Derived once per state (the state layer reuses a DrawParams until the
    # state changes; the matrices are filled in per draw):
    _backend: object = field(default=None, repr=False, compare=False)    # BackendState
    _backend_unstippled: object = field(default=None, repr=False, compare=False)
    _backend_smooth: dict = field(default_factory=dict, repr=False, compare=False)
    _point_params: object = field(default=None, repr=False, compare=False)
    _static: object = field(default=None, repr=False, compare=False)     # front-end constants
    _link_state: object = field(default=None, repr=False, compare=False)  # _links' key parts
    _per_matrix: dict = field(default_factory=dict, repr=False, compare=False)


#: The edge flags of a batch whose edges are all boundary edges.
NO_EDGE_FLAGS = np.zeros(0, np.bool_)


def draw_batch(fb, kind: int, modes, starts, positions: np.ndarray, records: np.ndarray,
               params: DrawParams, edges: np.ndarray = NO_EDGE_FLAGS) -> None:
    """Run a batch through the front end and record its primitives in the frame.

    Parameters
    ----------
    fb : Framebuffer
    kind : int
        0 points, 1 lines, 2 triangles (every segment of the batch is one kind).
    modes, starts : ndarray of int64
        Segment i is glBegin mode ``modes[i]`` over vertices starts[i]..starts[i+1].
    positions : ndarray of float64, shape (n, 4)
        Object coordinates.
    records : ndarray of float32, shape (n, VertexRecord.WIDTH)
        Per-vertex attributes.
    params : DrawParams
    edges : ndarray of bool, shape (n,) or (0,)
        The vertices' edge flags (glEdgeFlag, spec 2.6.2); empty when every
        edge is a boundary edge.
    """
    scene = fb.scene
    consts = front_end_constants(params)
    k = varying_width(params)
    flat = _flat(params, k)
    polygons = kind == 2                 # draw kinds: 0 points, 1 lines, 2 polygons
    smooth = smoothing(params, kind)
    if polygons and (params.line_smooth or params.point_smooth):
        _warn_unsmoothed_polygon_edges(params)
    row = scene.state_row(backend_state(params, fb, polygons, smooth))
    args = (kind, modes, starts, positions, records, *consts, flat, float(params.line_width),
            point_params(params, smooth), params.fb_height, fb.width, _KIND_CODES)
    n, words = FE.draw(*args, row, scene.n, scene.n_planes, scene.kind, scene.state, scene.geom,
                       scene.info, scene.box, scene.planes, _links(kind, params), edges)
    if n < 0:
        # The frame's arrays are full: grow them (or run the frame) and draw again.
        scene.reserve(-n, words)
        row = scene.state_row(backend_state(params, fb, polygons, smooth))
        n, words = FE.draw(*args, row, scene.n, scene.n_planes, scene.kind, scene.state,
                           scene.geom, scene.info, scene.box, scene.planes, _links(kind, params),
                           edges)
    scene.commit(n, words)


@dataclass(frozen=True)
class PointParams:
    """GL 1.4 point parameters and ARB_point_sprite of a draw.

    Attributes
    ----------
    min_size, max_size, fade_threshold : float
    attenuation : (a, b, c)
        The size is divided by sqrt(a + b d + c d^2), d = |z_eye|.
    sprite : bool
        GL_POINT_SPRITE: points are textured squares.
    lower_left : bool
        GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT.
    replace : tuple of int
        Texture units whose coordinates GL_COORD_REPLACE replaces.
    """

    min_size: float = 0.0
    max_size: float = 255.0
    fade_threshold: float = 1.0
    attenuation: tuple = (1.0, 0.0, 0.0)
    sprite: bool = False
    lower_left: bool = False
    replace: tuple = ()

    @property
    def attenuated(self) -> bool:
        return tuple(self.attenuation) != (1.0, 0.0, 0.0)


def _warn_unsmoothed_polygon_edges(params: DrawParams) -> None:
    """Warn (once per state) that polygons drawn as lines or points are not smoothed."""
    modes = set(params.polygon_mode)
    if "warned" in params._backend_smooth or not (
            (params.line_smooth and PolygonMode.LINE in modes)
            or (params.point_smooth and PolygonMode.POINT in modes)):
        return
    params._backend_smooth["warned"] = True
    import warnings
    warnings.warn("texgl draws the edges and vertices of polygons in glPolygonMode GL_LINE / "
                  "GL_POINT without GL_LINE_SMOOTH / GL_POINT_SMOOTH antialiasing (Mesa "
                  "smooths them)", RuntimeWarning, stacklevel=2)


def smoothing(params: DrawParams, kind: int) -> int:
    """layout.SMOOTH_POINTS or SMOOTH_LINES when a draw of ``kind`` (0 points,
    1 lines, 2 polygons) is antialiased, else 0.

    Polygons are not (softpipe draws no GL_POLYGON_SMOOTH either); their edges
    and vertices in glPolygonMode GL_LINE / GL_POINT are drawn aliased, with a
    warning (texgl.state.draw), where Mesa would smooth them."""
    if kind == 0 and params.point_smooth:
        return L.SMOOTH_POINTS
    if kind == 1 and params.line_smooth:
        return L.SMOOTH_LINES
    return 0


def point_params(params: DrawParams, smooth: int = 0) -> np.ndarray:
    """The record kernel's point parameters (kernels/setup.py PP_*), made once per
    state, with the draw's antialiasing (:func:`smoothing`)."""
    if smooth:
        got = params._backend_smooth.get(("pp", smooth))
        if got is None:
            from .kernels import setup as S
            got = point_params(params).copy()
            got[S.PP_SMOOTH] = smooth
            params._backend_smooth[("pp", smooth)] = got
        return got
    if params._point_params is not None:
        return params._point_params
    from .kernels import setup as S
    pp = np.zeros(S.N_PP, np.float64)
    p = params.points
    pp[S.PP_SIZE] = params.point_size
    pp[S.PP_DIST_COL] = -1
    if p is not None:
        if p.attenuated:
            pp[S.PP_ATTEN:S.PP_ATTEN + 3] = p.attenuation
            pp[S.PP_DIST_COL] = varying_width(params) - 1
        else:
            # Mesa's _mesa_update_point: the size clamped to [min, max].
            pp[S.PP_SIZE] = min(max(params.point_size, p.min_size), p.max_size)
        pp[S.PP_MIN], pp[S.PP_MAX], pp[S.PP_FADE] = p.min_size, p.max_size, p.fade_threshold
        if p.sprite:
            pp[S.PP_SPRITE] = 1
            pp[S.PP_LOWER_LEFT] = 1 if p.lower_left else 0
            cols = [VaryingLayout.texcoord(i).start for i, u in enumerate(params.units)
                    if u.unit in p.replace]
            pp[S.PP_NREPLACE] = len(cols)
            pp[S.PP_COLUMNS:S.PP_COLUMNS + len(cols)] = cols
    params._point_params = pp
    return pp


def point_distance(params: DrawParams) -> bool:
    """Whether the varyings end with |z_eye| (attenuated point sizes)."""
    return params.points is not None and params.points.attenuated


def per_fragment_lighting(params: DrawParams) -> bool:
    """Whether the draw lights per fragment (GL_PER_FRAGMENT_LIGHTING_TEXGL with lighting on)."""
    return params.lighting is not None and params.lighting.per_fragment


def varying_width(params: DrawParams) -> int:
    """Columns of the draw's varyings (fragments.VaryingLayout)."""
    return (VaryingLayout.width(len(params.units), per_fragment_lighting(params))
            + (1 if point_distance(params) else 0))


def _flat(params: DrawParams, k: int) -> np.ndarray:
    """The draw's flat columns (:func:`_flat_columns`), made once per state."""
    got = params._per_matrix.get("flat")
    if got is None or got.shape[0] != k:
        got = params._per_matrix["flat"] = _flat_columns(k, params)
    return got


_KIND_CODES = np.array([L.TRIANGLE, L.LINE, L.POINT], np.int64)
_NO_UNITS = (np.zeros(0, np.int64), np.zeros((0, 4), np.int64), np.zeros((0, 4, 4)),
             np.zeros((0, 4, 4)), np.zeros((0, 4, 4)))


def _static_constants(params: DrawParams) -> tuple:
    """The front-end constants that do not depend on the matrices (made once per state)."""
    if params._static is not None:
        return params._static
    lit = params.lighting
    texgens = [u.texgen for u in params.units if u.texgen is not None]
    needs_normals = lit is not None or any(t.needs_normals for t in texgens)
    normalize = lit.normalize if lit is not None else any(t.normalize for t in texgens)
    rescale_on = lit.rescale_normal if lit is not None else any(t.rescale_normal for t in texgens)
    lights_f, lights_i, mats, ambient, lflags = lighting_stage.pack_lighting(lit)
    lflags[VX.LG_NORMALIZE] = bool(normalize)
    lflags[VX.LG_RESCALE] = bool(rescale_on) and not normalize
    lflags[VX.LG_FOG_COORD] = params.fog is not None and params.fog.use_fog_coord
    lflags[VX.LG_POINT_DISTANCE] = point_distance(params)
    if params.units:
        nu = len(params.units)
        unit_cols = np.array([VertexRecord.texcoord(u.unit).start for u in params.units], np.int64)
        modes = np.full((nu, 4), -1, np.int64)
        obj = np.zeros((nu, 4, 4))
        eye = np.zeros((nu, 4, 4))
        for i, u in enumerate(params.units):
            if u.texgen is not None:
                modes[i] = [-1 if m is None else int(m) for m in u.texgen.modes]
                obj[i] = u.texgen.object_planes
                eye[i] = u.texgen.eye_planes
        units = (unit_cols, modes, obj, eye)
    else:
        units = _NO_UNITS[:4]
    rflags = np.zeros(PR.RFLAGS, np.int64)
    rflags[PR.RF_FLAT] = params.shade_model == ShadeModel.FLAT
    if params.cull_face is not None:
        rflags[PR.RF_CULL] = {Face.FRONT: 1, Face.BACK: 2, Face.FRONT_AND_BACK: 3}[params.cull_face]
    rflags[PR.RF_CW] = params.front_face == Winding.CW
    rflags[PR.RF_MODE_FRONT] = int(params.polygon_mode[0])
    rflags[PR.RF_MODE_BACK] = int(params.polygon_mode[1])
    nplanes = clipping.VIEW_VOLUME_PLANES.shape[0]
    if params.clip_planes is not None:
        nplanes += len(params.clip_planes)
    rflags[PR.RF_NPLANES] = nplanes
    if params.line_stipple is not None:
        rflags[PR.RF_STIPPLE_FACTOR], rflags[PR.RF_STIPPLE_PATTERN] = params.line_stipple
    rflags[PR.RF_SMOOTH_LINES] = params.line_smooth
    vp = np.asarray(params.viewport, np.float64)
    dr = np.zeros(4, np.float64)
    dr[PR.DR_NEAR:PR.DR_FAR + 1] = params.depth_range
    if params.polygon_offset is not None:
        factor, offset_units, offset_modes = params.polygon_offset
        rflags[PR.RF_OFFSET] = sum(1 << int(m) for m in offset_modes)
        dr[PR.DR_OFFSET_FACTOR] = factor
        dr[PR.DR_OFFSET_UNITS] = offset_units
    params._static = (needs_normals, (lights_f, lights_i, mats, ambient, lflags), units, rflags,
                      vp, dr)
    return params._static


def _matrix_derived(params: DrawParams, name: str, matrices: tuple, make):
    """A value derived from the draw's matrices, kept while the same matrix arrays are
    current (a matrix stack replaces its top array on every change; the cache holds
    the arrays, so an identical one is the same matrix)."""
    got = params._per_matrix.get(name)
    if got is None or len(got[0]) != len(matrices) or any(
            a is not b for a, b in zip(got[0], matrices)):
        got = params._per_matrix[name] = (matrices, make())
    return got[1]


def front_end_constants(params: DrawParams) -> tuple:
    """The per-draw constants of kernels/frontend.process, after its vertex arrays.

    What a light or a texgen plane contributes independently of the vertex
    is computed once per state (:func:`_static_constants`), with the same
    NumPy expressions the stage functions use (pipeline/lighting.py,
    texgen.py), so the kernel's results equal theirs; the normal matrices,
    texture matrices and clip-space user planes are kept while the same
    matrices are current.
    """
    needs_normals, lighting, units, rflags, vp, dr = _static_constants(params)
    mv = params.modelview
    proj = params.projection
    # The stage kernels take C-ordered matrices (kernels/frontend.py's signatures);
    # a loaded transposed matrix may arrive in Fortran order.
    if not mv.flags.c_contiguous:
        mv = np.ascontiguousarray(mv)
    if not proj.flags.c_contiguous:
        proj = np.ascontiguousarray(proj)
    if needs_normals:
        nm, rescale, nm3, rescale64 = _matrix_derived(params, "normals", (mv,),
                                                      lambda: _normal_matrices(mv))
    else:
        nm, rescale, nm3, rescale64 = _NO_NORMALS
    if params.units:
        mats = tuple(u.matrix for u in params.units)
        tex_mats = _matrix_derived(params, "texture", mats, lambda: np.ascontiguousarray(
            np.stack([np.asarray(m, np.float64) for m in mats])))
    else:
        tex_mats = _NO_UNITS[4]
    if params.clip_planes is not None:
        planes = _matrix_derived(params, "planes", (proj,), lambda: np.ascontiguousarray(
            np.vstack([clipping.VIEW_VOLUME_PLANES, _clip_planes(params)])))
    else:
        planes = clipping.VIEW_VOLUME_PLANES
    return (mv, proj, nm, rescale, nm3, rescale64, *lighting, *units, tex_mats, rflags, planes,
            vp, dr)


_NO_NORMALS = (np.eye(3, dtype=np.float32), np.float32(1.0), np.eye(3), 1.0)


def _normal_matrices(mv: np.ndarray) -> tuple:
    """The lighting's and texgen's normal matrices and rescale factors, from one
    inverse of the modelview (both take the same M^-1)."""
    inv = safe_inverse(mv)
    return (*lighting_stage._normal_matrix(mv, inv), *texgen.normal_matrix(mv, inv))


def check_same_state(cached: DrawParams, fresh: DrawParams, fb) -> None:
    """Raise AssertionError when reused draw parameters differ from a fresh build
    (texgl.config.CHECK_DERIVED_STATE): a state change that was not counted."""
    a, b = backend_state(cached, fb), backend_state(fresh, fb)
    same = (np.array_equal(a.ints, b.ints) and np.array_equal(a.floats, b.floats, equal_nan=True)
            and all(x is y for x, y in zip(a.blobs, b.blobs)))
    sa, sb = _static_constants(cached), _static_constants(fresh)
    same = same and sa[0] == sb[0]
    for x, y in zip((*sa[1], *sa[2], *sa[3:]), (*sb[1], *sb[2], *sb[3:])):
        same = same and np.array_equal(x, y, equal_nan=True)
    same = same and _arrays_equal(cached.clip_planes, fresh.clip_planes)
    if not same:
        raise AssertionError("texgl: the cached draw state differs from the GL state "
                             "(a state change was not counted; see texgl.state.versioned)")


def _arrays_equal(x, y) -> bool:
    if x is None or y is None:
        return x is None and y is None
    return np.array_equal(x, y, equal_nan=True)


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
        if per_fragment_lighting(params):
            # Flat shading lights per fragment with the provoking vertex's
            # normal and colour (the position still varies).
            c0 = VaryingLayout.lighting(len(params.units))
            flat[c0 + 4:c0 + VaryingLayout.LIGHTING_WIDTH] = True
    if not params.color_sum:
        flat[VaryingLayout.SECONDARY] = True
    if params.fog is None:
        flat[VaryingLayout.FOG] = True
    for i, u in enumerate(params.units):
        compares = u.depth is not None and u.depth[1] is not None
        if u.sampler.target in (TextureTarget.TEXTURE_1D, TextureTarget.TEXTURE_2D) \
                and not compares:
            flat[VaryingLayout.texcoord(i).start + 2] = True      # r is not looked at
    return flat


# --- back-end state ------------------------------------------------------------------

def backend_state(params: DrawParams, fb, polygons: bool = True, smooth: int = 0) -> BackendState:
    """The draw's row of back-end state (kernels/layout.py S_* / F_*), made once per params.

    Texturing: every enabled unit's sampler, filter choice and combiner
    (legacy modes already lowered to COMBINE, spec 3.8.13); colour sum
    (3.9); fog (3.10); the per-fragment operations (4.1); the draw bounds
    (framebuffer ∩ scissor) and the varyings' layout.
    """
    if params._backend is None:
        params._backend = _backend_row(params, fb)
    if smooth:
        # Antialiased points and lines (kernels/tile.py _smooth_coverage): their quads
        # are never polygon-stippled (draw's AA stages bind a no-stipple rasterizer);
        # a point's fragments may be killed, so its tests cannot run early.
        got = params._backend_smooth.get(smooth)
        if got is None:
            b = params._backend
            ints = b.ints.copy()
            ints[L.S_SMOOTH] = smooth
            ints[L.S_POLY_STIPPLE] = 0
            if smooth == L.SMOOTH_POINTS:
                ints[L.S_EARLY] = 0
            got = params._backend_smooth[smooth] = BackendState(ints, b.floats, b.blobs)
        return got
    if polygons or params.polygon_stipple is None:
        return params._backend
    # Lines and points are never polygon-stippled (spec 3.5.2), wide lines though
    # they become triangles: their row has the stipple off.
    if params._backend_unstippled is None:
        b = params._backend
        ints = b.ints.copy()
        ints[L.S_POLY_STIPPLE] = 0
        params._backend_unstippled = BackendState(ints, b.floats, b.blobs)
    return params._backend_unstippled


def _backend_row(params: DrawParams, fb) -> BackendState:
    ints = np.zeros(L.N_STATE_I, np.int64)
    floats = np.zeros(L.N_STATE_F, np.float32)
    k = varying_width(params)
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
        if isinstance(u.images, ProceduralImages):
            # Band limited by the quad's derivatives under a mipmap filter, else
            # evaluated at the point (kernels/procedural.py).
            ints[ub + L.U_PROCEDURAL] = 1
            ints[ub + L.U_ANISO] = 0
            ints[ub + L.U_SINGLE] = 0 if u.sampler.min_filter in texture_sample.MIPMAP_FILTERS else 1
        if u.depth is not None:
            mode, func = u.depth
            ints[ub + L.U_DEPTH] = _DEPTH_MODES[mode]
            ints[ub + L.U_COMPARE] = 0 if func is None else 1 + int(func)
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
    ints[L.S_NORMAL_MAP] = -1
    if per_fragment_lighting(params):
        _pack_fragment_lighting(params, ints, floats)
    if params.polygon_stipple is not None:
        ints[L.S_POLY_STIPPLE] = 1
        ints[L.S_STIPPLE_ROWS:L.S_STIPPLE_ROWS + 32] = params.polygon_stipple
    return BackendState(ints, floats, tuple(blobs))


_DEPTH_MODES = {BaseFormat.LUMINANCE: 1, BaseFormat.INTENSITY: 2, BaseFormat.ALPHA: 3}


def _pack_fragment_lighting(params: DrawParams, ints: np.ndarray, floats: np.ndarray) -> None:
    """Per-fragment lighting's constants in the state row (layout.S_LIGHTING ...): the
    same lights, materials and flags the per-vertex stage gets (lighting.pack_lighting)."""
    lights_f, lights_i, mats, ambient, lflags = _static_constants(params)[1]
    nl = lights_f.shape[0]
    ints[L.S_LIGHTING] = 1
    ints[L.S_LIGHT_COLUMN] = VaryingLayout.lighting(len(params.units))
    ints[L.S_LFLAGS:L.S_LFLAGS + VX.LFLAGS] = lflags
    ints[L.S_LIGHTS_I:L.S_LIGHTS_I + nl * VX.LIGHT_I] = lights_i.reshape(-1)
    floats[L.F_LIGHTS:L.F_LIGHTS + nl * VX.LIGHT_F] = lights_f.reshape(-1)
    floats[L.F_MATS:L.F_MATS + 2 * VX.MAT_F] = mats.reshape(-1)
    floats[L.F_MODEL_AMBIENT:L.F_MODEL_AMBIENT + 4] = ambient
    for u in params.units:
        if u.combine.normal_map:
            ints[L.S_NORMAL_MAP] = u.unit
            break


# --- the current raster position and pixel rectangles (spec 2.13, 3.6.4, 3.7) ---------

def raster_position(position: np.ndarray, record: np.ndarray, params: DrawParams):
    """Transform a raster position like a vertex (spec 2.13).

    Returns ``(valid, window (xw, yw, zw, 1/wc), varyings (k,))``: the varyings
    (colour after lighting, fog coordinate, texture coordinates after texgen and
    the texture matrix) are the raster colour, distance and texture coordinates.
    """
    pos = np.ascontiguousarray(np.asarray(position, np.float64).reshape(1, 4))
    rec = np.ascontiguousarray(np.asarray(record, np.float32).reshape(1, -1))
    with np.errstate(all="ignore"):
        win, attrs, _, _, points, _ = FE.process(0, _ONE_POINT, _ONE_POINT_STARTS, pos, rec,
                                                 *front_end_constants(params), _links(0, params),
                                                 NO_EDGE_FLAGS)
    if points.shape[0] == 0:
        return False, None, attrs[0]
    return True, win[0], attrs[0]


_LINKS = np.zeros(FE.N_LINKS, np.int64)
_LINKED_KINDS = set()
_FILLED = (PolygonMode.FILL, PolygonMode.FILL)


def _per_face(params: DrawParams) -> bool:
    """Whether triangles need their corners per face: two-sided lighting, or a
    polygon offset for some polygon mode (kernels/primitives.by_face)."""
    lit = params.lighting
    offset = params.polygon_offset
    return (lit is not None and lit.two_side) or (offset is not None and bool(offset[2]))


def _link_state(params: DrawParams) -> tuple:
    """What decides the front end's links under ``params`` (made once per state):
    lighting, the runs of unfilled polygons, texgen, flat shading, per-face corners."""
    if params._link_state is None:
        runs = ()
        if params.polygon_mode != _FILLED:
            # Polygons in glPolygonMode GL_POINT / GL_LINE become runs of points / lines.
            runs = tuple(sorted({0 if m == PolygonMode.POINT else 1
                                 for m in params.polygon_mode if m != PolygonMode.FILL}))
        params._link_state = (params.lighting is not None, runs,
                              any(u.texgen is not None for u in params.units),
                              params.shade_model == ShadeModel.FLAT, _per_face(params))
    return params._link_state


def _links(kind: int, params: DrawParams) -> np.ndarray:
    """The front end's entry points for draws of ``kind`` under ``params``
    (kernels/frontend.link: compiled the first time they are needed)."""
    lit, runs, texgen, flat, per_face = _link_state(params)
    key = (kind, lit, runs if kind == 2 else (), texgen, flat, per_face)
    if key not in _LINKED_KINDS:
        FE.link(_LINKS, *key)
        _LINKED_KINDS.add(key)
    return _LINKS


_ONE_POINT = np.zeros(1, np.int64)
_ONE_POINT_STARTS = np.array([0, 1], np.int64)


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
