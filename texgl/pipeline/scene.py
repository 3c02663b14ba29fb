"""The deferred frame: draws recorded now, rasterized and shaded tile by tile at a flush point.

Like llvmpipe's scene (lp_scene.c, lp_setup.c), every draw only *records*:
the front end (texgl/pipeline/draw.py) transforms, lights, clips and sets
up its primitives and appends them here with a row of back-end state; a
clear is recorded as a command.  Nothing touches the framebuffer until the
frame is executed:

* a **GL flush point** -- glFinish, glFlush, any read-back (glReadPixels,
  glCopyTex*Image, glGetTexImage is not one: textures are not drawn into),
  ``Context.image()``, a GLUT buffer swap -- calls
  :meth:`Framebuffer.flush`, which executes and then drops softpipe's float
  colour shadow;
* a **size limit**: a scene holding more than ``MAX_PRIMITIVES`` primitives
  or ``MAX_PLANE_WORDS`` plane coefficients executes itself before growing
  further (the float shadow stays valid: not a GL flush).

A change to a texture the pending frame uses needs no flush: texture
objects are copy-on-write (each version has its own packed blob, see
texgl/state/texture.py) and the scene keeps the version each draw used.

Executing bins the primitives to tiles in submission order
(kernels/binning.py) and runs the fused tile kernel (kernels/tile.py) on
lanes of tiles, one per thread (Python threads; the kernel releases the
GIL); a tile belongs to one lane, so the result is the same for any number
of threads.  Each state row names the shader it uses by entry point
(kernels/link.py).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor, wait

import numpy as np
import numba
from numba import typed, types

from . import prefetch
from .kernels import layout as L
from .kernels.binning import bin_primitives
from .kernels.link import collector_paused
from .kernels.tile import (CFG_FLAGS, N_LINKS, SHADE, _shade_batch, execute_lane, link_anisotropy,
                           link_blending, link_depth_textures, link_fog, link_lighting,
                           link_lines, link_points, link_procedural, link_smooth, link_texturing)

#: Size limits of one pending frame; past them it executes and starts again.
MAX_PRIMITIVES = 1 << 20
MAX_PLANE_WORDS = 1 << 25        # 256 MiB of float64 plane coefficients

#: Below this estimated pixel count a frame runs on the calling thread only:
#: waking the other threads would cost more than it saves.
SERIAL_PIXELS = 1 << 15

_BLOB_LIST = types.uint32[::1]


class _Grow:
    """Capacity doubling for a set of parallel arrays (first axis)."""

    @staticmethod
    def grow(a: np.ndarray, need: int) -> np.ndarray:
        cap = max(need, 2 * a.shape[0], 64)
        b = np.empty((cap,) + a.shape[1:], a.dtype)
        b[: a.shape[0]] = a
        return b


class SampleCounter:
    """What an occlusion query counts: the samples that passed (spec 4.1.7)."""

    def __init__(self):
        self.samples = 0


class Scene:
    """The primitives, clears and states of one framebuffer's pending frame.

    The arrays are filled by the set-up kernels (kernels/setup.py) through
    :meth:`reserve`, and by :meth:`add_clear` / :meth:`add_fragments`.

    Attributes
    ----------
    n : int
        Primitives recorded.
    kind, state, geom, info, box : ndarray
        Per primitive: kind (layout.TRIANGLE ...), state row, walk
        parameters (float64 (12,)), info (layout.I_*), y-up pixel box.
    planes : ndarray of float64
        Plane coefficients; ``n_planes`` words used.
    """

    def __init__(self, fb):
        self.fb = fb
        self.kind = np.empty(256, np.int8)
        self.state = np.empty(256, np.int32)
        self.geom = np.empty((256, 12), np.float64)
        self.info = np.empty((256, L.N_INFO), np.int64)
        self.box = np.empty((256, 4), np.int32)
        self.planes = np.empty(4096, np.float64)
        self.state_i = np.empty((16, L.N_STATE_I), np.int64)
        self.state_f = np.empty((16, L.N_STATE_F), np.float32)
        self.clear_i = np.empty((8, L.N_CLEAR_I), np.int64)
        self.clear_f = np.empty((8, 4), np.float32)
        self.frag_xy = np.empty((0, 2), np.int32)
        self.frag_z = np.empty(0, np.float64)
        self.frag_rgba = np.empty((0, 4), np.float32)
        self._tex_lists = {}             # tuple of blob ids -> typed List (kept while used)
        # Occlusion queries: the counter each slot adds to (state rows name the
        # slot, layout.S_QUERY), and the slots of ended queries whose draws may
        # still be pending (freed after the next execution).
        self.query_counters = [None] * L.MAX_QUERY_SLOTS
        self._ended_queries = set()
        self._reset()

    def _reset(self):
        self.n = 0
        self.n_planes = 0
        self.n_states = 0
        self.n_clears = 0
        self.n_frags = 0
        self._last_state = None
        self.blobs = []                  # texture blobs the states use, by slot
        self._slot = {}                  # id(blob) -> slot

    def __len__(self) -> int:
        return self.n

    # --- recording ------------------------------------------------------------------

    def reserve(self, prims: int, plane_words: int) -> None:
        """Make room for ``prims`` more primitives and ``plane_words`` more plane words."""
        if self.n + prims > MAX_PRIMITIVES or self.n_planes + plane_words > MAX_PLANE_WORDS:
            if self.n:
                self.fb.execute()
        need = self.n + prims
        if need > self.kind.shape[0]:
            self.kind = _Grow.grow(self.kind, need)
            self.state = _Grow.grow(self.state, need)
            self.geom = _Grow.grow(self.geom, need)
            self.info = _Grow.grow(self.info, need)
            self.box = _Grow.grow(self.box, need)
        if self.n_planes + plane_words > self.planes.shape[0]:
            self.planes = _Grow.grow(self.planes, self.n_planes + plane_words)

    def commit(self, prims: int, plane_words: int) -> None:
        """Count what a set-up kernel wrote after :meth:`reserve`."""
        self.n += int(prims)
        self.n_planes += int(plane_words)

    def state_row(self, state) -> int:
        """The row of back-end state ``state`` (a :class:`BackendState`) in this frame.

        Consecutive draws with the same state object share one row.
        """
        if self._last_state is state and self.n_states:
            return self.n_states - 1
        if self.n_states == self.state_i.shape[0]:
            self.state_i = _Grow.grow(self.state_i, self.n_states + 1)
            self.state_f = _Grow.grow(self.state_f, self.n_states + 1)
        row = self.n_states
        self.state_i[row] = state.ints
        self.state_f[row] = state.floats
        for u, blob in enumerate(state.blobs):
            if blob is not None:
                self.state_i[row, L.S_UNIT0 + u * L.U_STRIDE + L.U_SLOT] = self._blob_slot(blob)
        self.n_states += 1
        self._last_state = state
        return row

    def _blob_slot(self, blob) -> int:
        slot = self._slot.get(id(blob))
        if slot is None:
            slot = self._slot[id(blob)] = len(self.blobs)
            self.blobs.append(blob)
        return slot

    def add_clear(self, ints: np.ndarray, color: np.ndarray) -> None:
        """Record a clear (layout.C_* fields, and the exact clear colour)."""
        box = (int(ints[L.C_X0]), int(ints[L.C_Y0]), int(ints[L.C_X1]), int(ints[L.C_Y1]))
        if box[2] <= box[0] or box[3] <= box[1]:
            return
        self.reserve(1, 0)              # first: a full frame runs now and starts anew
        if self.n_clears == self.clear_i.shape[0]:
            self.clear_i = _Grow.grow(self.clear_i, self.n_clears + 1)
            self.clear_f = _Grow.grow(self.clear_f, self.n_clears + 1)
        self.clear_i[self.n_clears] = ints
        self.clear_f[self.n_clears] = color
        n = self.n
        self.kind[n] = L.CLEAR
        self.state[n] = -1
        self.info[n] = (self.n_clears, 0, 0)
        self.box[n] = box
        self.n_clears += 1
        self.n += 1

    def add_fragments(self, state, x, y, z, rgba, flat_varyings) -> None:
        """Record explicit fragments (glDrawPixels, glBitmap, and stage tests).

        ``x``, ``y`` int (n,) window pixels in the order given, ``z`` float64
        (n,) depths, ``rgba`` float32 (n, 4) colours; ``flat_varyings``
        float32 (k,) holds every other varying (the raster position's).
        Fragments are split by tile here, keeping their order in each tile.
        """
        fb = self.fb
        x = np.asarray(x, np.int64)
        y = np.asarray(y, np.int64)
        inside = (x >= 0) & (x < fb.width) & (y >= 0) & (y < fb.height)
        if not inside.all():
            x, y = x[inside], y[inside]
            z = np.asarray(z)[inside]
            rgba = np.asarray(rgba)[inside]
        n = x.shape[0]
        if n == 0:
            return
        tile_of = ((fb.height - 1 - y) // fb.tile) * fb.tiles_x + x // fb.tile
        order = np.argsort(tile_of, kind="stable")
        tiles, first = np.unique(tile_of[order], return_index=True)
        counts = np.diff(np.append(first, n))
        k = int(np.asarray(flat_varyings).shape[0])
        self.reserve(len(tiles), 3 * (k + 2))   # first: a full frame runs now and starts anew
        base = self.n_frags
        need = base + n
        if need > self.frag_z.shape[0]:
            self.frag_xy = _Grow.grow(self.frag_xy, need)
            self.frag_z = _Grow.grow(self.frag_z, need)
            self.frag_rgba = _Grow.grow(self.frag_rgba, need)
        self.frag_xy[base:need, 0] = x[order]
        self.frag_xy[base:need, 1] = y[order]
        self.frag_z[base:need] = np.broadcast_to(np.asarray(z, np.float64), (n,))[order]
        self.frag_rgba[base:need] = np.asarray(rgba, np.float32)[order]
        self.n_frags = need
        row = self.state_row(state)
        o = self.n_planes
        pl = np.zeros((k + 2, 3))
        pl[2:, 0] = np.asarray(flat_varyings, np.float32)
        self.planes[o:o + pl.size] = pl.reshape(-1)
        self.n_planes += pl.size
        for t, f0, c in zip(tiles.tolist(), first.tolist(), counts.tolist()):
            p = self.n
            tx, ty = t % fb.tiles_x, t // fb.tiles_x
            self.kind[p] = L.FRAGMENTS
            self.state[p] = row
            self.info[p] = (o, base + f0, c)
            x0 = tx * fb.tile
            y1 = fb.height - ty * fb.tile
            self.box[p] = (x0, max(y1 - fb.tile, 0), min(x0 + fb.tile, fb.width), y1)
            self.n += 1

    # --- occlusion queries (spec 4.1.7) ------------------------------------------------

    def open_query(self, counter: SampleCounter) -> int:
        """A slot whose passing fragments are added to ``counter``; executes the
        pending frame first when every slot is taken."""
        if None not in self.query_counters:
            self.fb.execute()
        slot = self.query_counters.index(None)
        self.query_counters[slot] = counter
        return slot

    def close_query(self, slot: int) -> None:
        """No more draws count into ``slot``; it is reused once the draws already
        recorded for it have run."""
        if self.n == 0:
            self.query_counters[slot] = None
        else:
            self._ended_queries.add(slot)

    def _count_samples(self, lane_samples) -> None:
        totals = np.sum(lane_samples, axis=0) if len(lane_samples) else ()
        for slot, total in enumerate(totals):
            if total and self.query_counters[slot] is not None:
                self.query_counters[slot].samples += int(total)
        for slot in self._ended_queries:
            self.query_counters[slot] = None
        self._ended_queries.clear()

    # --- execution --------------------------------------------------------------------

    def _texture_list(self):
        key = tuple(id(b) for b in self.blobs)
        lst = self._tex_lists.get(key)
        if lst is None:
            lst = typed.List.empty_list(_BLOB_LIST)
            for b in self.blobs:
                lst.append(b)
            if len(self._tex_lists) >= 8:
                self._tex_lists.pop(next(iter(self._tex_lists)))
            # The list holds the blobs; keep them alive with the key's ids.
            self._tex_lists[key] = lst
        return lst

    def execute(self, flush: bool = False) -> None:
        """Run the frame: bin, then shade every tile (kernels/tile.py); then start anew.

        ``flush``: a GL flush point follows, which drops the float colour shadow
        (Framebuffer.flush); then a frame that never reads it does not write it.
        """
        if self.n == 0:
            self._count_samples([])
            return
        # A helper may be compiling the kernels below (prefetch.py).
        prefetch.wait(_texturing(self), self._compile_tiles)
        self._run(flush)

    def _binning_arguments(self) -> tuple:
        fb = self.fb
        return (self.box, self.n, fb.tile, fb.height, fb.tiles_x, fb.tiles_y,
                numba.get_num_threads())

    def _lane_arguments(self, bins: tuple, skip_shadow: bool) -> tuple:
        """execute_lane's arguments after ``tiles``, but for the entry points."""
        fb = self.fb
        scene_t = (*bins, self.kind, self.state, self.geom, self.info,
                   self.planes, self.frag_xy, self.frag_z, self.frag_rgba,
                   self.clear_i, self.clear_f)
        state_t = (self.state_i, self.state_f)
        config = fb.config.copy()
        config[CFG_FLAGS] |= L.FB_SKIP_SHADOW if skip_shadow else 0
        fb_t = (fb.color32, fb.color_float, fb.depth, fb.stencil, fb.shadow_valid, config)
        return scene_t, state_t, fb_t, self._texture_list()

    def _compile_tiles(self) -> None:
        """Compile binning and the tile kernel for this frame's argument types without
        running the tiles, so they compile while a helper still builds the shader
        (prefetch.py); the shader's entry point is only an ``int64`` to them."""
        with collector_paused():
            bin_start, bin_items, _, lane_tiles, _ = bin_primitives(*self._binning_arguments())
            entries = np.zeros(1, np.int64)       # shaders, links, samples: int64 rows
            args = (lane_tiles, *self._lane_arguments((bin_start, bin_items), False),
                    entries, entries, entries)
            execute_lane.compile(tuple(numba.typeof(a) for a in args))

    def _run(self, flush: bool) -> None:
        """Bin the frame's primitives and run its tiles on lanes of threads."""
        binning = self._binning_arguments()
        nthreads = binning[-1]
        bin_start, bin_items, lane_start, lane_tiles, pixels = bin_primitives(*binning)
        serial = nthreads == 1 or pixels < SERIAL_PIXELS
        if serial and lane_start.shape[0] > 2:
            lane_start = np.array([0, lane_tiles.shape[0]], np.int64)
            lane_tiles = np.sort(lane_tiles)
        skip_shadow = flush and not _reads_shadow(self)
        if skip_shadow:
            self.state_i[:self.n_states, L.S_SKIP_SHADOW] = 1
        scene_t, state_t, fb_t, tex = self._lane_arguments((bin_start, bin_items), skip_shadow)
        # A frame of clears only needs no shader (the helper's "tiles" unit, prefetch.py).
        shaders = np.full(self.n_states, SHADE.address(_shade_batch) if self.n_states else 0,
                          np.int64)
        link = _links(self)
        futures = []
        samples = []           # each lane counts query samples into its own row
        try:
            if serial:
                samples.append(np.zeros(L.MAX_QUERY_SLOTS, np.int64))
                execute_lane(lane_tiles, scene_t, state_t, fb_t, tex, shaders, link, samples[0])
            else:
                lanes = [lane_tiles[lane_start[i]:lane_start[i + 1]]
                         for i in range(lane_start.shape[0] - 1)]
                lanes = [lane for lane in lanes if lane.shape[0]]
                samples = [np.zeros(L.MAX_QUERY_SLOTS, np.int64) for _ in lanes]
                futures = [_pool().submit(execute_lane, lane, scene_t, state_t, fb_t, tex,
                                          shaders, link, counts)
                           for lane, counts in zip(lanes, samples)]
                for f in futures:
                    f.result()
            self._count_samples(samples)
        finally:
            # Whatever happened (an error, Ctrl-C), no lane is left writing and the
            # frame is not run a second time by the next flush.
            wait(futures)
            self._reset()


_POOL = None
_LINKS = np.zeros(N_LINKS, np.int64)


def _pool() -> ThreadPoolExecutor:
    """The threads that run lanes (the tile kernel releases the GIL)."""
    global _POOL
    if _POOL is None:
        _POOL = ThreadPoolExecutor(max_workers=numba.config.NUMBA_NUM_THREADS,
                                   thread_name_prefix="texgl-tiles")
    return _POOL


def _forget_pool() -> None:
    # A forked child has the pool object but none of its threads: make a new one.
    global _POOL
    _POOL = None


os.register_at_fork(after_in_child=_forget_pool)


def _reads_shadow(scene) -> bool:
    """Whether a draw of the pending frame reads the float colour shadow:
    blending, logic ops and partial colour masks combine with the destination.
    (A clear of some channels only writes; its 8-bit result is the same.)"""
    rows = scene.state_i[:scene.n_states]
    mask = rows[:, L.S_COLOR_MASK]
    return bool(np.any((rows[:, L.S_BLEND_ON] != 0) | (rows[:, L.S_LOGIC_ON] != 0)
                       | ((mask != 0) & (mask != 15))))


def _texturing(scene) -> bool:
    return bool(scene.blobs)


def _blending(scene) -> bool:
    rows = scene.state_i[:scene.n_states]
    return bool(((rows[:, L.S_BLEND_ON] != 0) | (rows[:, L.S_LOGIC_ON] != 0)).any())


def _unit_column(scene, column: int) -> np.ndarray:
    """Column ``column`` (L.U_*) of every unit block of the frame's state rows."""
    end = L.S_UNIT0 + L.MAX_UNITS * L.U_STRIDE
    return scene.state_i[:scene.n_states, L.S_UNIT0 + column:end:L.U_STRIDE]


def _anisotropy(scene) -> bool:
    return bool((_unit_column(scene, L.U_ANISO) != 0).any())


def _fog(scene) -> bool:
    return bool((scene.state_i[:scene.n_states, L.S_FOG_ON] != 0).any())


def _smooth(scene) -> bool:
    return bool((scene.state_i[:scene.n_states, L.S_SMOOTH] != 0).any())


def _depth_textures(scene) -> bool:
    return bool((_unit_column(scene, L.U_DEPTH) != 0).any())


def _lines(scene) -> bool:
    return bool((scene.kind[:scene.n] == L.LINE).any())


def _points(scene) -> bool:
    return bool((scene.kind[:scene.n] == L.POINT).any())


def _procedural(scene) -> bool:
    return bool((_unit_column(scene, L.U_PROCEDURAL) != 0).any())


def _fragment_lighting(scene) -> bool:
    return bool((scene.state_i[:scene.n_states, L.S_LIGHTING] != 0).any())


#: What the shaders may call, when a frame needs it, and what compiles it.
_OPTIONAL_LINKS = [(_texturing, link_texturing), (_blending, link_blending),
                   (_anisotropy, link_anisotropy), (_procedural, link_procedural),
                   (_fragment_lighting, link_lighting), (_lines, link_lines),
                   (_points, link_points), (_fog, link_fog), (_smooth, link_smooth),
                   (_depth_textures, link_depth_textures)]


def _links(scene) -> np.ndarray:
    """The entry points the shaders call, each compiled (once) when a frame first
    needs it: texture sampling when it textures, blending when it blends,
    anisotropic filtering when a unit filters anisotropically.  Once all are
    linked, nothing is checked."""
    for entry in list(_OPTIONAL_LINKS):
        needed, link = entry
        if needed(scene):
            link(_LINKS)
            try:
                _OPTIONAL_LINKS.remove(entry)
            except ValueError:          # another thread linked it at the same time
                pass
    return _LINKS


class BackendState:
    """One row of back-end state (layout.S_* / F_*), and the texture blob of each unit.

    Built by the state layer when the GL state changed (texgl/state/draw.py)
    and reused by every draw until then; the scene copies it into its state
    table once per run of draws that share it.
    """

    __slots__ = ("ints", "floats", "blobs")

    def __init__(self, ints: np.ndarray, floats: np.ndarray, blobs: tuple):
        self.ints = ints
        self.floats = floats
        self.blobs = blobs
