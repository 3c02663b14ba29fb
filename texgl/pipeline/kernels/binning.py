"""Binning: the deferred frame's primitives sorted into tiles, in submission order.

Like llvmpipe's scene (lp_scene_bin.c), every primitive is listed in each
tile its bounding box touches; a counting sort over tiles keeps the
submission order inside every tile's bin, which is what per-fragment
operations need (spec 4.1).  Tiles are then shared out to the lanes
(threads) largest first, each to the least loaded lane, by an estimate of
their pixels.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL


@njit(cache=True, error_model="numpy", **INTERNAL)
def _tile_range(box, tile, height, ntx, nty):
    """Tiles [tx0, tx1) x [ty0, ty1) a y-up pixel box touches (tiles count rows from the top)."""
    tx0 = box[0] // tile
    tx1 = min((box[2] - 1) // tile + 1, ntx)
    ty0 = (height - box[3]) // tile
    ty1 = min((height - 1 - box[1]) // tile + 1, nty)
    return tx0, tx1, ty0, ty1


@njit(cache=True, error_model="numpy", **INTERNAL)
def _by_cost(cost):
    """Tile numbers, highest ``cost`` first, ties in tile order (a bottom-up merge
    sort: np.argsort would compile Numba's quicksort, seconds on an empty cache)."""
    n = cost.shape[0]
    order = np.empty(n, np.int64)
    for i in range(n):
        order[i] = i
    tmp = np.empty(n, np.int64)
    width = 1
    while width < n:
        for lo in range(0, n, 2 * width):
            mid = min(lo + width, n)
            hi = min(lo + 2 * width, n)
            a = lo
            b = mid
            for k in range(lo, hi):
                if a < mid and (b >= hi or cost[order[a]] >= cost[order[b]]):
                    tmp[k] = order[a]
                    a += 1
                else:
                    tmp[k] = order[b]
                    b += 1
        order, tmp = tmp, order
        width *= 2
    return order


@njit(cache=True, error_model="numpy")
def bin_primitives(boxes, n, tile, height, ntx, nty, nlanes):
    """Bins of the first ``n`` primitives and the lanes' tile lists.

    Returns ``(bin_start, bin_items, lane_start, lane_tiles)``: tile t's
    primitives are ``bin_items[bin_start[t]:bin_start[t + 1]]`` in order;
    lane l runs ``lane_tiles[lane_start[l]:lane_start[l + 1]]``.
    """
    ntiles = ntx * nty
    counts = np.zeros(ntiles + 1, np.int64)
    cost = np.zeros(ntiles, np.float64)
    for p in range(n):
        b = boxes[p]
        tx0, tx1, ty0, ty1 = _tile_range(b, tile, height, ntx, nty)
        for ty in range(ty0, ty1):
            # overlap with the tile, in pixels: the work estimate
            top = height - ty * tile
            oy = min(b[3], top) - max(b[1], top - tile)
            for tx in range(tx0, tx1):
                t = ty * ntx + tx
                counts[t + 1] += 1
                ox = min(b[2], (tx + 1) * tile) - max(b[0], tx * tile)
                cost[t] += 16.0 + max(ox, 0) * max(oy, 0)
    for t in range(ntiles):
        counts[t + 1] += counts[t]
    items = np.empty(counts[ntiles], np.int32)
    fill = np.empty(ntiles, np.int64)
    for t in range(ntiles):
        fill[t] = counts[t]
    for p in range(n):
        tx0, tx1, ty0, ty1 = _tile_range(boxes[p], tile, height, ntx, nty)
        for ty in range(ty0, ty1):
            for tx in range(tx0, tx1):
                t = ty * ntx + tx
                items[fill[t]] = p
                fill[t] += 1
    # Lanes: non-empty tiles, largest first, each to the least loaded lane.
    busy = 0
    for t in range(ntiles):
        if counts[t + 1] > counts[t]:
            busy += 1
    order = _by_cost(cost)
    lane_of = np.empty(busy, np.int64)
    tiles = np.empty(busy, np.int64)
    load = np.zeros(nlanes, np.float64)
    k = 0
    for j in range(ntiles):
        t = order[j]
        if counts[t + 1] == counts[t]:
            continue
        best = 0
        for lane in range(1, nlanes):
            if load[lane] < load[best]:
                best = lane
        load[best] += cost[t]
        lane_of[k] = best
        tiles[k] = t
        k += 1
    lane_start = np.zeros(nlanes + 1, np.int64)
    for j in range(busy):
        lane_start[lane_of[j] + 1] += 1
    for lane in range(nlanes):
        lane_start[lane + 1] += lane_start[lane]
    lane_tiles = np.empty(busy, np.int64)
    pos = np.empty(nlanes, np.int64)
    for lane in range(nlanes):
        pos[lane] = lane_start[lane]
    for j in range(busy):
        lane = lane_of[j]
        lane_tiles[pos[lane]] = tiles[j]
        pos[lane] += 1
    pixels = 0.0
    for t in range(ntiles):
        pixels += cost[t]
    return counts, items, lane_start, lane_tiles, pixels
