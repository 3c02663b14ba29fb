"""Everything the user set, grouped as the spec's state tables group it (spec 6.2).

Plain objects only: the API layer (texgl.gl) validates and writes them; the
draw path reads them through :mod:`texgl.state.derived`, which turns them into
the frozen parameter objects the pipeline stages take.
"""

from __future__ import annotations

import array

import numpy as np

from ..pipeline.modes import (
    BlendEquation, BlendFactor, CompareFunc, Face, FogMode, LogicOp, PolygonMode, Primitive,
    ShadeModel, TextureTarget, Winding,
)
from ..pipeline.pixel_transfer import PixelStore, PixelTransfer
from ..pipeline.vertex import VertexRecord
from . import limits
from .matrix_stack import MatrixStack
from .versioned import Versioned


class TransformState(Versioned):
    """Matrices, viewport, depth range, normal handling, clip planes (spec 2.11-2.12).

    The matrix stacks count their own changes; which stack is current is no
    draw state.
    """

    _unversioned = frozenset({"matrix_mode"})

    def __init__(self, width: int, height: int):
        self.matrix_mode = "modelview"          # 'modelview' | 'projection' | 'texture' | 'color'
        self.modelview = MatrixStack(limits.MAX_MODELVIEW_STACK_DEPTH)
        self.projection = MatrixStack(limits.MAX_PROJECTION_STACK_DEPTH)
        self.viewport = (0, 0, int(width), int(height))
        self.depth_range = (0.0, 1.0)
        self.normalize = False
        self.rescale_normal = False
        # Eye-space clip planes (stored transformed by the inverse modelview at set time).
        self.clip_planes = [np.zeros(4) for _ in range(limits.MAX_CLIP_PLANES)]
        self.clip_plane_enabled = [False] * limits.MAX_CLIP_PLANES


_DEFAULT_TEXCOORD = (0.0, 0.0, 0.0, 1.0)
_DEFAULT_UPPER_UNITS = [_DEFAULT_TEXCOORD] * (limits.MAX_TEXTURE_UNITS - 1)


class CurrentState:
    """Current vertex attributes (spec 2.7)."""

    def __init__(self):
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.secondary_color = (0.0, 0.0, 0.0, 1.0)
        self.normal = (0.0, 0.0, 1.0)
        self.fog_coord = 0.0
        self.index = 1.0                 # the current colour index (unused in RGBA mode)
        self.texcoords = [(0.0, 0.0, 0.0, 1.0) for _ in range(limits.MAX_TEXTURE_UNITS)]
        self.edge_flag = True
        self._record = None

    # The per-vertex attribute record glVertex snapshots, rebuilt only after an
    # attribute changed (writers set ``_record = None``, or call changed()).  It
    # is cut after the last texture unit whose coordinates are not the default
    # (0, 0, 0, 1): most programs texture with unit 0 only, and draws pad the
    # other units back (gl_state.pad_records).
    def short_record(self) -> tuple:
        """The current attributes in VertexRecord layout, up to the last texture unit
        in use (at least unit 0)."""
        rec = self._record
        if rec is None:
            t = self.texcoords
            if t[1:] == _DEFAULT_UPPER_UNITS:
                rec = (*self.color, *self.secondary_color, *self.normal, self.fog_coord,
                       *t[0])
            else:
                units = max(u for u in range(len(t)) if u == 0 or tuple(t[u]) != _DEFAULT_TEXCOORD)
                rec = (*self.color, *self.secondary_color, *self.normal, self.fog_coord,
                       *[c for u in range(units + 1) for c in t[u]])
            self._record = rec
        return rec

    def record(self) -> tuple:
        """The current attributes in VertexRecord layout (VertexRecord.WIDTH floats)."""
        rec = self.short_record()
        return rec + _DEFAULT_TEXCOORD * ((VertexRecord.WIDTH - len(rec)) // 4)

    def changed(self) -> None:
        self._record = None


class RasterState(Versioned):
    """Points, lines, polygons and shading (spec 3.3-3.5, 2.14.7)."""

    def __init__(self):
        self.point_size = 1.0
        # GL 1.4 point parameters and ARB_point_sprite (spec 3.3).
        self.point_size_min = 0.0
        self.point_size_max = 255.0
        self.point_fade_threshold_size = 1.0
        self.point_distance_attenuation = (1.0, 0.0, 0.0)
        self.point_sprite = False
        self.point_sprite_coord_origin = "upper_left"
        self.line_width = 1.0
        self.line_stipple = False                # GL_LINE_STIPPLE (spec 3.4.2)
        self.line_stipple_factor = 1
        self.line_stipple_pattern = 0xFFFF
        self.poly_stipple = False                # GL_POLYGON_STIPPLE (spec 3.5.2)
        # glPolygonStipple: 32 rows from the bottom, bit x of row y = pixel (x, y).
        self.polygon_stipple_pattern = (0xFFFFFFFF,) * 32
        self.cull_face_enabled = False
        self.cull_face = Face.BACK
        self.front_face = Winding.CCW
        self.polygon_mode = {Face.FRONT: PolygonMode.FILL, Face.BACK: PolygonMode.FILL}
        self.shade_model = ShadeModel.SMOOTH
        self.polygon_offset_factor = 0.0
        self.polygon_offset_units = 0.0
        self.polygon_offset_fill = False
        self.polygon_offset_line = False
        self.polygon_offset_point = False
        self.point_smooth = False
        self.line_smooth = False
        self.polygon_smooth = False


class FragmentState(Versioned):
    """Per-fragment operations and framebuffer control (spec 4.1-4.2)."""

    def __init__(self, width: int, height: int):
        self.scissor_test = False
        self.scissor_box = (0, 0, int(width), int(height))
        self.alpha_test = False
        self.alpha_func = CompareFunc.ALWAYS
        self.alpha_ref = 0.0
        self.stencil_test = False
        self.stencil_func = CompareFunc.ALWAYS
        self.stencil_ref = 0
        self.stencil_value_mask = 0xFF
        self.stencil_fail = 0               # StencilOp ints (KEEP=0)
        self.stencil_zfail = 0
        self.stencil_zpass = 0
        self.stencil_write_mask = 0xFF
        self.depth_test = False
        self.depth_func = CompareFunc.LESS
        self.depth_mask = True
        self.blend = False
        self.blend_src_rgb = BlendFactor.ONE
        self.blend_dst_rgb = BlendFactor.ZERO
        self.blend_src_alpha = BlendFactor.ONE
        self.blend_dst_alpha = BlendFactor.ZERO
        self.blend_eq_rgb = BlendEquation.ADD
        self.blend_eq_alpha = BlendEquation.ADD
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        self.color_logic_op = False             # GL_COLOR_LOGIC_OP (spec 4.1.10)
        self.logic_op = LogicOp.COPY
        self.color_mask = (True, True, True, True)
        self.dither = True
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_accum = (0.0, 0.0, 0.0, 0.0)     # glClearAccum (spec 4.2.3)
        self.clear_depth = 1.0
        self.clear_stencil = 0
        # Colour-index buffer state (spec 4.2.2-4.2.3): kept and queryable; an RGBA
        # context has no index buffer for it to act on.
        self.clear_index = 0.0
        self.index_mask = 0xFFFFFFFF
        # The scene slot of the active occlusion query (texgl.gl.queries), or -1:
        # draws count their passing samples into it.  Not attribute state.
        self.query_slot = -1
        self.draw_buffer = 0x0404            # GL_FRONT (single-buffered offscreen context)
        self.read_buffer = 0x0404


class FogState(Versioned):
    """Fog (spec 3.10)."""

    def __init__(self):
        self.enabled = False
        self.mode = FogMode.EXP
        self.density = 1.0
        self.start = 0.0
        self.end = 1.0
        self.color = (0.0, 0.0, 0.0, 0.0)
        self.index = 0.0
        self.coord_src = "fragment_depth"      # or 'fog_coord'
        self.hint = "dont_care"


class ClientArray:
    """One client-side vertex array (spec 2.8)."""

    def __init__(self, size: int, dtype=np.float32):
        self.enabled = False
        self.size = size
        self.type_name = "float"
        self.stride = 0
        self.data = None          # numpy array (count, size), already decoded
        # With a buffer object bound at gl*Pointer time (spec 2.9): the buffer and
        # the byte offset into it; the data is decoded at draw time.
        self.buffer = None
        self.offset = 0
        self.pointer = None       # the client argument, for glGetPointerv

    def snapshot(self):
        return (self.enabled, self.size, self.type_name, self.stride, self.data,
                self.buffer, self.offset, self.pointer)

    def restore(self, snap):
        """Set from :meth:`snapshot`, or from a 7-tuple without the pointer (a
        display list's captured array, whose pointer stays unset)."""
        (self.enabled, self.size, self.type_name, self.stride, self.data,
         self.buffer, self.offset) = snap[:7]
        self.pointer = snap[7] if len(snap) > 7 else None


class ClientArrays:
    """Vertex array state (spec 2.8)."""

    def __init__(self):
        self.vertex = ClientArray(4)
        self.color = ClientArray(4)
        self.secondary_color = ClientArray(3)
        self.normal = ClientArray(3)
        self.fog_coord = ClientArray(1)
        self.edge_flag = ClientArray(1)
        self.texcoord = [ClientArray(4) for _ in range(limits.MAX_TEXTURE_UNITS)]
        self.index = ClientArray(1)
        self.client_active_texture = 0


class BufferObject:
    """A buffer object (spec 2.9): bytes plus their usage hint."""

    def __init__(self, name: int):
        self.name = int(name)
        self.data = np.zeros(0, np.uint8)
        self.usage = 0x88E4           # GL_STATIC_DRAW
        self.access = 0x88BA          # GL_READ_WRITE
        self.mapped = None            # glMapBuffer's numpy view while mapped


class BufferState:
    """Buffer object names and the ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER bindings."""

    def __init__(self):
        self.objects: dict[int, BufferObject] = {}
        self.array_buffer: BufferObject | None = None
        self.element_array_buffer: BufferObject | None = None
        self.next_name = 1


class SelectionState:
    """glRenderMode's selection and feedback state (spec 5.2, 5.3).

    Attributes
    ----------
    mode : str
        ``"render"``, ``"select"`` or ``"feedback"``.
    select_buffer : ndarray of uint32 or None
        glSelectBuffer's array (written in place), ``select_size`` its size.
    names : list of int
        The name stack.
    hit, hit_min, hit_max : bool, float, float
        Whether a primitive hit since the last record, and its depth range.
    hits, select_used, select_overflow : int, int, bool
        Records written, words written, and whether some did not fit.
    feedback_buffer, feedback_size, feedback_type, feedback_used, feedback_overflow
        glFeedbackBuffer's array (float32), its size, the vertex type
        ("2d", "3d", "3d_color", "3d_color_texture", "4d_color_texture"),
        values written, overflow.
    """

    MAX_NAME_STACK_DEPTH = 64

    def __init__(self):
        self.mode = "render"
        self.select_buffer = None
        self.select_size = 0
        self.names = []
        self.hit = False
        self.hit_min = 1.0
        self.hit_max = 0.0
        self.hits = 0
        self.select_used = 0
        self.select_overflow = False
        self.feedback_buffer = None
        self.feedback_size = 0
        self.feedback_type = None
        self.feedback_used = 0
        self.feedback_overflow = False


class MultisampleState:
    """glSampleCoverage (spec 3.2.1, 4.1.3).

    texgl's contexts have no multisample buffer (GL_SAMPLE_BUFFERS is 0, as on
    Mesa's OSMesa contexts), and then the spec performs no multisample
    rasterization or coverage operations: the values are kept and queried.
    """

    def __init__(self):
        self.coverage_value = 1.0
        self.coverage_invert = False


class PixelStoreState:
    """GL_PACK_* and GL_UNPACK_* (spec table 6.17) as two frozen PixelStore values."""

    def __init__(self):
        self.pack = PixelStore()
        self.unpack = PixelStore()


class RasterPosState:
    """The current raster position (spec 2.13, table 6.5) and the pixel zoom."""

    def __init__(self):
        self.window = (0.0, 0.0, 0.0, 1.0)
        self.valid = True
        self.attrs = None            # varyings at the raster position (VaryingLayout)
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.distance = 0.0
        self.texcoords = (0.0, 0.0, 0.0, 1.0)
        self.zoom = (1.0, 1.0)


class ImmediateBatch:
    """Vertices collected between glBegin and glEnd.

    glVertex appends the position and the current attribute record to two
    flat C arrays (``array.array``: a C-level copy per vertex); glEnd views
    them as the (n, 4) float64 positions and (n, VertexRecord.WIDTH) float32
    records of the batch without converting value by value.
    """

    __slots__ = ("mode", "positions", "records", "width", "edge_changes")

    def __init__(self, mode: Primitive, edge_flag: bool = True):
        self.mode = mode
        self.positions = array.array("d")
        self.records = array.array("f")
        self.width = 0
        # glEdgeFlag between glBegin and glEnd: (vertex number, flag) from which the
        # flag holds, starting with the flag current at glBegin (edge_flags()).
        self.edge_changes = [(0, bool(edge_flag))]

    def set_edge_flag(self, flag: bool) -> None:
        """glEdgeFlag inside the batch: the flag of the vertices from the next one on."""
        self.edge_changes.append((len(self), bool(flag)))

    def edge_flags(self):
        """The vertices' edge flags, bool (n,), or None when every one is a boundary."""
        if all(f for _, f in self.edge_changes):
            return None
        out = np.ones(len(self), np.bool_)
        for start, flag in self.edge_changes:
            out[start:] = flag
        return out

    def add(self, position, record) -> None:
        """Append one vertex: ``position`` 4 floats, ``record`` a VertexRecord prefix
        (colours, normal, fog coordinate and the texture units up to the last one in
        use).  A wider record than the batch's so far widens the batch."""
        n = len(self.positions) // 4
        self.positions.extend(position)
        if n and len(record) != self.width:
            self._widen(max(len(record), self.width))
            record = tuple(record) + _DEFAULT_TEXCOORD * ((self.width - len(record)) // 4)
        elif not n:
            self.width = len(record)
        self.records.extend(record)

    def _widen(self, width: int) -> None:
        old = np.frombuffer(self.records, np.float32).reshape(-1, self.width)
        self.records = array.array("f", pad_records(old, width).tobytes())
        self.width = width

    def __len__(self) -> int:
        return len(self.positions) // 4

    def arrays(self):
        """(positions float64 (n, 4), records float32 (n, width)): views of the batch's
        buffers, which can no longer grow while the views exist (glEnd drops the batch)."""
        pos = np.frombuffer(self.positions, np.float64).reshape(-1, 4)
        rec = np.frombuffer(self.records, np.float32).reshape(-1, self.width)
        return pos, rec


def pad_records(records: np.ndarray, width: int) -> np.ndarray:
    """Records widened to ``width`` columns, the texture units added at their default."""
    n, w = records.shape
    if w >= width:
        return records
    out = np.empty((n, width), np.float32)
    out[:, :w] = records
    out[:, w:] = np.tile(np.asarray(_DEFAULT_TEXCOORD, np.float32), (width - w) // 4)
    return out


class GLState:
    """The complete GL state of one context."""

    def __init__(self, width: int, height: int):
        self.transform = TransformState(width, height)
        self.current = CurrentState()
        self.raster = RasterState()
        self.fragment = FragmentState(width, height)
        self.fog = FogState()
        self.arrays = ClientArrays()
        self.pixel_store = PixelStoreState()
        self.buffers = BufferState()
        self.raster_pos = RasterPosState()
        self.selection = SelectionState()     # glRenderMode (spec 5.2, 5.3)
        self.multisample = MultisampleState()  # glSampleCoverage (spec 4.1.3)
        from .queries import QueryState
        self.queries = QueryState()           # occlusion queries (spec 4.1.7)
        self.pixel_transfer = PixelTransfer()  # glPixelTransfer, glPixelMap (spec 3.6.5)
        self.error = 0                    # first unreported GL error (spec 2.5)
        self.error_origin = None          # (call text, hint) of an error inside glBegin/glEnd
        self.batch: ImmediateBatch | None = None   # not None between glBegin/glEnd
        self.hints = {}
        # Capabilities accepted and stored whose stages come in later issues.
        self.stored_enables: dict[int, bool] = {}
        # Texturing state lives in texgl.state.texture (objects, units).
        from .texture import TextureState
        self.texture = TextureState()
        from .attrib import AttribStacks
        from .lists import ListState
        self.lists = ListState()                    # display lists (spec 5.4)
        self.attrib = AttribStacks(limits.MAX_ATTRIB_STACK_DEPTH,
                                   limits.MAX_CLIENT_ATTRIB_STACK_DEPTH)   # spec 6.1.14
        # Evaluator maps, grids and enables (spec 5.1).
        from .evaluator import EvaluatorState
        self.evaluator = EvaluatorState()
        # Lights, materials, colour material, colour sum (texgl.state.lighting).
        from .lighting import LightingState
        self.lighting = LightingState(self.current)
