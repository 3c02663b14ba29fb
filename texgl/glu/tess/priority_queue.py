"""The sweep's event queue (SGI libtess priorityq.c and priorityq-heap.c).

The input vertices are sorted once into a descending array (popped from the
end); vertices created later (edge intersections) go into a binary heap.
Both are keyed by :func:`~texgl.glu.tess.geometry.vert_leq`.  Which of two
equal keys comes out first depends on the exact quicksort and heap moves, so
both are libtess's: its quicksort with the same pseudo-random pivots (a
64-bit linear congruential generator with its seed and multiplier) and
insertion sort for short runs, and its heap's float-up/float-down with the
free-list of handles.

Handles: >= 1 for heap entries, negative for entries of the sorted array.
"""

from __future__ import annotations

from .geometry import vert_leq

__all__ = ["PriorityQueue"]

_MASK64 = (1 << 64) - 1


class _Heap:
    """A 1-based binary min-heap of vertices with deletable handles."""

    def __init__(self):
        self.size = 0
        self.nodes = [0, 1]               # nodes[i] -> handle; nodes[1] = 1 so an empty min is None
        self.keys = [None, None]          # handle -> key
        self.where = [0, 0]               # handle -> node
        self.free_list = 0
        self.initialized = False

    def _float_down(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        h_curr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and vert_leq(k[n[child + 1]], k[n[child]]):
                child += 1
            if child > self.size or vert_leq(k[h_curr], k[n[child]]):
                n[curr] = h_curr
                h[h_curr] = curr
                break
            h_child = n[child]
            n[curr] = h_child
            h[h_child] = curr
            curr = child

    def _float_up(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        h_curr = n[curr]
        while True:
            parent = curr >> 1
            h_parent = n[parent]
            if parent == 0 or vert_leq(k[h_parent], k[h_curr]):
                n[curr] = h_curr
                h[h_curr] = curr
                break
            n[curr] = h_parent
            h[h_parent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, key) -> int:
        self.size += 1
        curr = self.size
        while len(self.nodes) <= curr:
            self.nodes.append(0)
        if self.free_list == 0:
            handle = curr
            while len(self.keys) <= handle:
                self.keys.append(None)
                self.where.append(0)
        else:
            handle = self.free_list
            self.free_list = self.where[handle]
        self.nodes[curr] = handle
        self.where[handle] = curr
        self.keys[handle] = key
        if self.initialized:
            self._float_up(curr)
        return handle

    def is_empty(self) -> bool:
        return self.size == 0

    def minimum(self):
        return self.keys[self.nodes[1]]

    def extract_min(self):
        n, h = self.nodes, self.where
        h_min = n[1]
        key = self.keys[h_min]
        if self.size > 0:
            n[1] = n[self.size]
            h[n[1]] = 1
            self.keys[h_min] = None
            h[h_min] = self.free_list
            self.free_list = h_min
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return key

    def delete(self, h_curr):
        n, h, k = self.nodes, self.where, self.keys
        curr = h[h_curr]
        n[curr] = n[self.size]
        h[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or vert_leq(k[n[curr >> 1]], k[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        k[h_curr] = None
        h[h_curr] = self.free_list
        self.free_list = h_curr


class PriorityQueue:
    """Sorted array of the initial vertices plus a heap of later ones."""

    def __init__(self):
        self.heap = _Heap()
        self.keys = []            # the initial keys; None once deleted
        self.order = []           # indices into keys, sorted descending after init()
        self.size = 0
        self.initialized = False

    def insert(self, key) -> int:
        if self.initialized:
            return self.heap.insert(key)
        self.keys.append(key)
        self.size += 1
        return -len(self.keys)

    def init(self) -> None:
        """Sort the initial keys (libtess's randomised quicksort, descending)."""
        keys = self.keys
        order = list(range(len(keys)))
        leq = vert_leq
        seed = 2016473283
        stack = [(0, len(order) - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _MASK64
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i = p - 1
                j = r + 1
                kp = keys[piv]
                while True:
                    i += 1
                    while not leq(keys[order[i]], kp):      # order[i] > piv
                        i += 1
                    j -= 1
                    while not leq(kp, keys[order[j]]):      # order[j] < piv
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]     # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            # Insertion sort of the short run.
            for i in range(p + 1, r + 1):
                piv = order[i]
                kp = keys[piv]
                j = i
                while j > p and not leq(kp, keys[order[j - 1]]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.size = len(order)
        self.initialized = True
        self.heap.init()

    def _sort_min(self):
        return self.keys[self.order[self.size - 1]]

    def is_empty(self) -> bool:
        return self.size == 0 and self.heap.is_empty()

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sort_min = self._sort_min()
        if not self.heap.is_empty():
            heap_min = self.heap.minimum()
            if vert_leq(heap_min, sort_min):
                return heap_min
        return sort_min

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        sort_min = self._sort_min()
        if not self.heap.is_empty():
            heap_min = self.heap.minimum()
            if vert_leq(heap_min, sort_min):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and self.keys[self.order[self.size - 1]] is None):
                break
        return sort_min

    def delete(self, handle: int) -> None:
        if handle >= 0:
            self.heap.delete(handle)
            return
        self.keys[-(handle + 1)] = None
        while self.size > 0 and self.keys[self.order[self.size - 1]] is None:
            self.size -= 1
