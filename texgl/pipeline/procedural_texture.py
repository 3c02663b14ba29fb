"""Procedural textures for the fragment kernel (the GL_TEXGL_procedural_texture extension).

A texture object can hold a procedural function instead of images
(texgl.procedural's patterns).  What the kernel needs is packed into a
blob like the image blobs (kernels/layout.py PB_*): the pattern code, its
float64 parameters, its permutation table and its colour map.  The
arithmetic is kernels/procedural.py.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kernels import layout as L
from .kernels import noise as N
from .modes import BaseFormat, TextureTarget

#: Base format of a colour map with 1..4 channels (how its values expand, spec table 3.15).
BASE_BY_CHANNELS = {1: BaseFormat.LUMINANCE, 2: BaseFormat.LUMINANCE_ALPHA, 3: BaseFormat.RGB,
                    4: BaseFormat.RGBA}


@dataclass(frozen=True, eq=False)
class ProceduralImages:
    """A procedural texture as the draw sees it: the target and the blob.

    Attributes
    ----------
    target : TextureTarget
        TEXTURE_1D, 2D or 3D: the function is evaluated at s, (s, t) or (s, t, r).
    blob : ndarray of uint32
        kernels/layout.py TB_* header with STORAGE_PROCEDURAL, then PB_*.
    base : BaseFormat
        What the colour map's channels are (LUMINANCE without a map).
    """

    target: TextureTarget
    blob: np.ndarray
    base: BaseFormat
    nlevels: int = 1

    @property
    def nbytes(self) -> int:
        return int(self.blob.nbytes)


def pack_procedural(target, kind: int, params: np.ndarray, seed: int, signed: bool,
                    stops=None) -> ProceduralImages:
    """Pack a pattern for the fragment kernel.

    Parameters
    ----------
    target : TextureTarget
    kind : int
        kernels/noise.py pattern code.
    params : ndarray
        float64 (N_PARAMS,) as texgl.procedural.pattern_spec gives them.
    seed : int
        Lattice permutation seed.
    signed : bool
        The pattern's values are in [-1, 1] (noise, fbm).
    stops : (positions (k,), colours (k, c)) or None
        Validated colour map (texgl.procedural.colormap_stops); None: the
        value is a luminance.
    """
    target = TextureTarget(target)
    if target == TextureTarget.TEXTURE_CUBE_MAP:
        raise ValueError("procedural textures are 1D, 2D or 3D, not cube maps")
    if stops is None:
        pos = np.zeros(1)
        cols = np.zeros((1, 4))
        nstops, channels = 0, 1
    else:
        pos = np.asarray(stops[0], np.float64)
        c = np.asarray(stops[1], np.float64)
        nstops, channels = c.shape
        cols = np.zeros((nstops, 4))
        cols[:, :channels] = c
    perm = N.permutation_table(np.uint64(seed), N.PERLIN_PERMUTATION).astype(np.int32)
    params_at = L.PB_HEADER
    perm_at = params_at + 2 * N.N_PARAMS
    stops_at = perm_at + 512
    n = stops_at + 2 * (pos.size + cols.size)
    blob = np.zeros(n, np.uint32)
    blob[L.TB_STORAGE] = L.STORAGE_PROCEDURAL
    blob[L.TB_TARGET] = int(target)
    blob[L.TB_NFACES] = 1
    blob[L.TB_NLEVELS] = 1
    blob[L.PB_KIND] = kind
    blob[L.PB_SIGNED] = 1 if signed else 0
    blob[L.PB_NSTOPS] = nstops
    blob[L.PB_CHANNELS] = channels
    blob[L.PB_PARAMS] = params_at
    blob[L.PB_PERM] = perm_at
    blob[L.PB_STOPS] = stops_at
    blob[params_at:perm_at] = np.ascontiguousarray(params, np.float64).view(np.uint32)
    blob[perm_at:stops_at] = perm.view(np.uint32)
    blob[stops_at:] = np.concatenate([pos, cols.reshape(-1)]).view(np.uint32)
    return ProceduralImages(target, blob, BASE_BY_CHANNELS[channels])
