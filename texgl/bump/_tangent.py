"""Per-vertex tangent frames from texture coordinates, and tangent-space light vectors.

The tangent frame of a vertex is (T, B, N): T points along +s and B along +t
of the texture mapped onto the surface, N is the vertex normal.  A normal
map stores its normals in that frame (x along +s, y along +t, z out of the
surface), so a vector v in object space reads (T.v, B.v, N.v) in the map's
frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._normal_map import encode_vectors

__all__ = ["TangentFrames", "tangent_frames", "light_to_tangent_space", "orthonormal_frames"]

_TINY = 1e-12


@dataclass(frozen=True)
class TangentFrames:
    """Orthonormal per-vertex frames.

    Attributes
    ----------
    tangents : numpy.ndarray
        float64 (n, 3) unit T, along +s, orthogonal to N.
    bitangents : numpy.ndarray
        float64 (n, 3) unit B = handedness * (N x T), along +t.
    normals : numpy.ndarray
        float64 (n, 3) unit N.
    handedness : numpy.ndarray
        float64 (n,): +1 where (T, B, N) is right-handed (s, t, n as x, y, z),
        -1 where the texture is mirrored on the surface.
    """

    tangents: np.ndarray
    bitangents: np.ndarray
    normals: np.ndarray
    handedness: np.ndarray

    def __len__(self) -> int:
        return int(self.normals.shape[0])

    def to_tangent_space(self, vectors) -> np.ndarray:
        """(n, 3) object-space vectors -> (T.v, B.v, N.v) per vertex."""
        v = np.asarray(vectors, np.float64)
        return np.stack([np.einsum("ij,ij->i", self.tangents, v),
                         np.einsum("ij,ij->i", self.bitangents, v),
                         np.einsum("ij,ij->i", self.normals, v)], axis=1)


def _array(a, name, func, cols, n=None):
    try:
        arr = np.asarray(a, np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"texgl.bump.{func}: {name} must be a float array") from None
    if arr.ndim != 2 or arr.shape[1] not in cols:
        raise ValueError(f"texgl.bump.{func}: {name} must be (n, {'|'.join(map(str, cols))}), "
                         f"got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"texgl.bump.{func}: {name} has {arr.shape[0]} rows, positions has {n}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"texgl.bump.{func}: {name} has non-finite values")
    return arr


def _triangles(indices, n, func):
    if indices is None:
        if n % 3:
            raise ValueError(f"texgl.bump.{func}: without indices the vertex count must be a "
                             f"multiple of 3 (consecutive triangles), got {n}")
        return np.arange(n, dtype=np.int64).reshape(-1, 3)
    idx = np.asarray(indices)
    if idx.dtype == np.bool_ or not np.issubdtype(idx.dtype, np.integer):
        raise TypeError(f"texgl.bump.{func}: indices must be integers, got dtype {idx.dtype}")
    if idx.ndim == 1:
        if idx.shape[0] % 3:
            raise ValueError(f"texgl.bump.{func}: flat indices must hold whole triangles, "
                             f"got {idx.shape[0]}")
        idx = idx.reshape(-1, 3)
    if idx.ndim != 2 or idx.shape[1] != 3:
        raise ValueError(f"texgl.bump.{func}: indices must be (m, 3) triangles or a flat list, "
                         f"got shape {idx.shape}")
    if idx.size and (idx.min() < 0 or idx.max() >= n):
        raise ValueError(f"texgl.bump.{func}: indices must be in 0..{n - 1}, "
                         f"got {idx.min()}..{idx.max()}")
    return idx.astype(np.int64)


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > _TINY), n[..., 0]


def _any_perpendicular(n):
    """A unit vector orthogonal to each unit row of ``n`` (crossed with the least aligned axis)."""
    axis = np.zeros_like(n)
    axis[np.arange(n.shape[0]), np.argmin(np.abs(n), axis=1)] = 1.0
    return _unit(np.cross(n, axis))[0]


def orthonormal_frames(normals, tangent_dirs, bitangent_dirs) -> TangentFrames:
    """Frames from normals and (not necessarily orthogonal) +s / +t directions.

    T is the +s direction made orthogonal to N (Gram-Schmidt), the
    handedness the sign of (N x T).B_dir, and B = handedness (N x T).
    Where the +s direction is parallel to N it is rebuilt from the +t
    direction (T = B_dir x N), and where both are, an arbitrary
    perpendicular is used with handedness +1.

    Parameters
    ----------
    normals, tangent_dirs, bitangent_dirs : array_like
        (n, 3) each.

    Returns
    -------
    TangentFrames
    """
    func = "orthonormal_frames"
    nrm = _array(normals, "normals", func, (3,))
    n = nrm.shape[0]
    tdir = _array(tangent_dirs, "tangent_dirs", func, (3,), n)
    bdir = _array(bitangent_dirs, "bitangent_dirs", func, (3,), n)
    N, nlen = _unit(nrm)
    if np.any(nlen <= _TINY):
        raise ValueError(f"texgl.bump.{func}: normals has zero-length rows")
    t = tdir - N * np.einsum("ij,ij->i", N, tdir)[:, None]
    T, tlen = _unit(t)
    b = bdir - N * np.einsum("ij,ij->i", N, bdir)[:, None]
    Bd, blen = _unit(b)
    scale = np.maximum(np.linalg.norm(tdir, axis=1), np.linalg.norm(bdir, axis=1))
    bad_t = tlen <= 1e-9 * np.maximum(scale, _TINY)
    bad_b = blen <= 1e-9 * np.maximum(scale, _TINY)
    from_b = bad_t & ~bad_b
    T[from_b] = np.cross(Bd[from_b], N[from_b])
    neither = bad_t & bad_b
    if np.any(neither):
        T[neither] = _any_perpendicular(N[neither])
    NxT = np.cross(N, T)
    hand = np.where(np.einsum("ij,ij->i", NxT, Bd) < 0.0, -1.0, 1.0)
    hand[neither] = 1.0
    return TangentFrames(T, hand[:, None] * NxT, N, hand)


def tangent_frames(positions, normals, texcoords, indices=None) -> TangentFrames:
    """Per-vertex tangent frames of a triangle mesh from its texture coordinates.

    For each triangle with edges e1 = p1 - p0, e2 = p2 - p0 and texture
    deltas (s1, t1), (s2, t2), the surface derivatives are (Lengyel 2001,
    "Computing Tangent Space Basis Vectors for an Arbitrary Mesh")

        dP/ds = (t2 e1 - t1 e2) / r,   dP/dt = (s1 e2 - s2 e1) / r,
        r = s1 t2 - s2 t1.

    Their directions, weighted by the triangle's area, are summed at its
    three vertices; each vertex's sum is then made orthonormal to its normal
    (:func:`orthonormal_frames`).

    Mirroring: a triangle whose texture is mirrored on the surface (the sign
    of r disagrees with the winding, taken against the vertex normals) has
    handedness -1.  Sums are kept per handedness, and a vertex shared by
    mirrored and unmirrored triangles (an unsplit mirror seam) takes the
    frame of the side with more area instead of a cancelled mixture.
    Triangles with r = 0 (degenerate texture mapping) or zero area add
    nothing; a vertex no triangle defines gets an arbitrary perpendicular T
    and handedness +1.

    Parameters
    ----------
    positions : array_like
        (n, 3) vertex positions.
    normals : array_like
        (n, 3) vertex normals (normalised here); the frames follow them.
    texcoords : array_like
        (n, 2) (s, t); further columns (r, q) are ignored.
    indices : array_like, optional
        (m, 3) or flat (3 m,) vertex indices of triangles; default
        consecutive triples.  Triangulate strips and quads first.

    Returns
    -------
    TangentFrames
    """
    func = "tangent_frames"
    P = _array(positions, "positions", func, (3,))
    n = P.shape[0]
    Nin = _array(normals, "normals", func, (3,), n)
    uv = _array(texcoords, "texcoords", func, (2, 3, 4), n)[:, :2]
    tri = _triangles(indices, n, func)
    N, nlen = _unit(Nin)
    if tri.size and np.any(nlen[np.unique(tri)] <= _TINY):
        raise ValueError(f"texgl.bump.{func}: normals has zero-length rows")

    p0, p1, p2 = P[tri[:, 0]], P[tri[:, 1]], P[tri[:, 2]]
    e1, e2 = p1 - p0, p2 - p0
    d1, d2 = uv[tri[:, 1]] - uv[tri[:, 0]], uv[tri[:, 2]] - uv[tri[:, 0]]
    s1, t1, s2, t2 = d1[:, 0], d1[:, 1], d2[:, 0], d2[:, 1]
    r = s1 * t2 - s2 * t1
    face = np.cross(e1, e2)
    area2 = np.linalg.norm(face, axis=1)
    ok = (r != 0.0) & (area2 > _TINY * np.maximum(1.0, np.abs(P).max(initial=0.0)) ** 2)
    rs = np.where(ok, r, 1.0)
    sdir = (t2[:, None] * e1 - t1[:, None] * e2) / rs[:, None]
    tdir = (s1[:, None] * e2 - s2[:, None] * e1) / rs[:, None]
    su, _ = _unit(sdir)
    tu, _ = _unit(tdir)
    # Winding against the normals: the triangle's own normal may face either way.
    orient = np.sign(np.einsum("ij,ij->i", face, N[tri[:, 0]] + N[tri[:, 1]] + N[tri[:, 2]]))
    orient[orient == 0] = 1.0
    hand = np.sign(r) * orient
    weight = np.where(ok, 0.5 * area2, 0.0)

    acc = np.zeros((2, n, 3, 2))            # [side, vertex, xyz, (T, B)]
    area = np.zeros((2, n))
    side = (hand < 0).astype(np.int64)
    for k in range(3):                       # three corners, vectorised over triangles
        v = tri[:, k]
        np.add.at(acc, (side, v, slice(None), 0), weight[:, None] * su)
        np.add.at(acc, (side, v, slice(None), 1), weight[:, None] * tu)
        np.add.at(area, (side, v), weight)
    pick = (area[1] > area[0]).astype(np.int64)
    rows = np.arange(n)
    T = acc[pick, rows, :, 0]
    B = acc[pick, rows, :, 1]
    # Vertices no triangle uses may have any normal; they get an arbitrary frame.
    return orthonormal_frames(np.where(nlen[:, None] > _TINY, N, [0.0, 0.0, 1.0]), T, B)


def light_to_tangent_space(positions, frames: TangentFrames, light, *, encode: bool = True) -> np.ndarray:
    """The per-vertex unit vector towards a light, in each vertex's tangent frame.

    L = light.xyz / w - p for a positional light (w != 0), L = light.xyz for a
    directional one (w = 0, or a 3-vector), as GL's GL_POSITION; then
    (T.L, B.L, N.L) normalised.  Everything must be in one coordinate system
    (usually object space: transform the light by the inverse modelview first).

    For the DOT3 recipe this is sent as the primary colour (encoded
    (v + 1)/2, the range DOT3_RGB maps back with 2 c - 1) and dotted with the
    normal map's texel: 4 sum (c - 1/2)(n - 1/2) = L.n, the diffuse term.

    Parameters
    ----------
    positions : array_like
        (n, 3) vertex positions.
    frames : TangentFrames
        The vertices' frames (:func:`tangent_frames`, :func:`texgl.bump.quadric_mesh`, ...).
    light : array_like
        (3,) direction towards the light, or (4,) homogeneous position.
    encode : bool, optional
        True (default): colours (L + 1)/2 in [0, 1], float64, for glColor3f or
        a GL_FLOAT colour array; False: the unit vectors.

    Returns
    -------
    numpy.ndarray
        float64 (n, 3).  A vertex at the light itself gets (0, 0, 1).
    """
    func = "light_to_tangent_space"
    if not isinstance(frames, TangentFrames):
        raise TypeError(f"texgl.bump.{func}: frames must be a TangentFrames, got {type(frames).__name__}")
    P = _array(positions, "positions", func, (3,), len(frames))
    try:
        L = np.asarray(light, np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"texgl.bump.{func}: light must be 3 or 4 numbers, got {light!r}") from None
    if L.shape not in ((3,), (4,)) or not np.all(np.isfinite(L)):
        raise ValueError(f"texgl.bump.{func}: light must be 3 or 4 finite numbers, got {light!r}")
    if L.shape == (4,) and L[3] != 0.0:
        vec = L[:3] / L[3] - P
    else:
        vec = np.broadcast_to(L[:3], P.shape)
    ts, length = _unit(frames.to_tangent_space(vec))
    ts[length <= _TINY] = (0.0, 0.0, 1.0)
    if not isinstance(encode, (bool, np.bool_)):
        raise TypeError(f"texgl.bump.{func}: encode must be a bool, got {encode!r}")
    return 0.5 * (ts + 1.0) if encode else ts
