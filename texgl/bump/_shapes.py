"""Meshes with tangent frames for the GLU quadrics and the GLUT shapes.

The quadric meshes have the vertices gluSphere, gluCylinder, gluDisk and
gluPartialDisk draw with GLU_FILL, GLU_SMOOTH normals and texturing on: the
same float32 positions, normals and texture coordinates (SGI quad.c's
arithmetic, as :mod:`texgl.glu.quadric` reproduces it), on the (slices + 1)
x (stacks + 1) vertex grid the quad strips run over, as indexed triangles
with the strips' winding (zero-area triangles at poles and disk centres
dropped).  Their frames are analytic: T = dP/ds and B = dP/dt of the
parametrisation, made orthonormal to the normal.  Drawing the mesh with
glDrawElements gives the same triangles as the quadric's quad strips (up
to the diagonal each quad is split along), so per-vertex colours such as
tangent-space light vectors can be attached to it.

The GLUT meshes are freeglut's own arrays (:mod:`texgl.glut.shapes`,
:mod:`texgl.glut.teapot`) with their triangles in draw order; frames come
from :func:`tangent_frames` over texture coordinates, which only the solid
teapot has: for the other shapes pass the OBJECT_LINEAR texgen planes the
texture is applied with.

Nothing here changes how the quadrics or shapes draw.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from ._tangent import TangentFrames, orthonormal_frames, tangent_frames

__all__ = ["Mesh", "quadric_mesh", "shape_mesh", "QUADRICS", "SHAPES"]

f32 = np.float32
_PI = 3.14159265358979323846
_CACHE_SIZE = 240


@dataclass(frozen=True)
class Mesh:
    """An indexed triangle mesh with texture coordinates and tangent frames.

    Attributes
    ----------
    positions, normals : numpy.ndarray
        float64 (n, 3) (the float32 values GLU/GLUT compute).
    texcoords : numpy.ndarray
        float64 (n, 2) (s, t).
    triangles : numpy.ndarray
        int64 (m, 3) vertex indices, counter-clockwise as the shape's front
        faces wind (freeglut's teapot winds clockwise, as it draws).
    frames : TangentFrames
        Per-vertex tangent frames.
    """

    positions: np.ndarray
    normals: np.ndarray
    texcoords: np.ndarray
    triangles: np.ndarray
    frames: TangentFrames

    @property
    def indices(self) -> np.ndarray:
        """Flat uint32 triangle indices for glDrawElements(GL_TRIANGLES, ...)."""
        return np.ascontiguousarray(self.triangles.reshape(-1), np.uint32)


def _num(v, name, func):
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real) or not math.isfinite(v):
        raise TypeError(f"texgl.bump.{func}: {name} must be a finite real number, got {v!r}")
    return float(v)


def _int(v, name, func):
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Integral):
        raise TypeError(f"texgl.bump.{func}: {name} must be an int, got {v!r}")
    return int(v)


def _grid_triangles(n_i, n_j, outside_first_low):
    """Triangles of the quads between columns i, i+1 and rows j, j+1 of an (n_j, n_i) grid.

    ``outside_first_low``: the strip's first vertex of each pair is row j
    (cylinder, disk) rather than row j + 1 (sphere); GLU_INSIDE flips it.
    Quad (v0, v1, v3, v2) of a quad strip (spec 2.6.1) is split (v0, v1, v3),
    (v0, v3, v2).
    """
    i = np.arange(n_i - 1)[None, :]
    j = np.arange(n_j - 1)[:, None]
    lo0, lo1 = j * n_i + i, j * n_i + i + 1
    hi0, hi1 = (j + 1) * n_i + i, (j + 1) * n_i + i + 1
    if outside_first_low:
        a, b, c, d = lo0, hi0, hi1, lo1          # strip pair (lo, hi)
    else:
        a, b, c, d = hi0, lo0, lo1, hi1          # strip pair (hi, lo)
    t1 = np.stack([a, b, c], axis=-1).reshape(-1, 3)
    t2 = np.stack([a, c, d], axis=-1).reshape(-1, 3)
    return np.stack([t1, t2], axis=1).reshape(-1, 3).astype(np.int64)


def _drop_degenerate(pos, tri):
    p0, p1, p2 = pos[tri[:, 0]], pos[tri[:, 1]], pos[tri[:, 2]]
    area = np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)
    return tri[area > 0.0]


def _sincos32(angles):
    a = np.asarray(angles, np.float32).astype(np.float64)
    return np.sin(a).astype(np.float32), np.cos(a).astype(np.float32)


def _sphere(func, radius, slices, stacks, outside):
    radius = _num(radius, "radius", func)
    slices, stacks = _int(slices, "slices", func), _int(stacks, "stacks", func)
    slices, stacks = min(slices, _CACHE_SIZE - 1), min(stacks, _CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        raise ValueError(f"texgl.bump.{func}: gluSphere needs slices >= 2, stacks >= 1 and "
                         f"radius >= 0 (GLU_INVALID_VALUE), got {radius}, {slices}, {stacks}")
    sign = 1.0 if outside else -1.0
    i = np.arange(slices + 1)
    j = np.arange(stacks + 1)
    ang_a = (2 * _PI * i[:slices].astype(np.float64) / slices).astype(np.float32)
    sa, ca = _sincos32(ang_a)
    sa, ca = np.append(sa, sa[0]), np.append(ca, ca[0])
    ang_b = (_PI * j.astype(np.float64) / stacks).astype(np.float32).astype(np.float64)
    sin2b = (sign * np.sin(ang_b)).astype(np.float32)
    cos2b = (sign * np.cos(ang_b)).astype(np.float32)
    sin1b = (radius * np.sin(ang_b)).astype(np.float32)
    cos1b = (radius * np.cos(ang_b)).astype(np.float32)
    sin1b[0] = 0.0
    sin1b[stacks] = 0.0
    pos = np.stack(np.broadcast_arrays(sin1b[:, None] * sa[None, :], sin1b[:, None] * ca[None, :],
                                       cos1b[:, None]), axis=-1).reshape(-1, 3)
    nrm = np.stack(np.broadcast_arrays(sa[None, :] * sin2b[:, None], ca[None, :] * sin2b[:, None],
                                       cos2b[:, None]), axis=-1).reshape(-1, 3)
    s = f32(1) - i.astype(np.float32) / f32(slices)
    t = f32(1) - j.astype(np.float32) / f32(stacks)
    tex = np.stack(np.broadcast_arrays(s[None, :], t[:, None]), axis=-1).reshape(-1, 2)
    # P = r (sin a sin b, cos a sin b, cos b), s = 1 - a / 2pi, t = 1 - b / pi.
    a = 2 * np.pi * i / slices
    b = np.pi * j / stacks
    a2, b2 = np.meshgrid(a, b)
    tdir = np.stack([-np.cos(a2), np.sin(a2), np.zeros_like(a2)], axis=-1).reshape(-1, 3)
    bdir = np.stack([-np.sin(a2) * np.cos(b2), -np.cos(a2) * np.cos(b2), np.sin(b2)],
                    axis=-1).reshape(-1, 3)
    tri = _grid_triangles(slices + 1, stacks + 1, outside_first_low=not outside)
    return pos, nrm, tex, tri, tdir, bdir


def _cylinder(func, base, top, height, slices, stacks, outside):
    base, top, height = (_num(base, "base", func), _num(top, "top", func),
                         _num(height, "height", func))
    slices, stacks = _int(slices, "slices", func), _int(stacks, "stacks", func)
    slices = min(slices, _CACHE_SIZE - 1)
    delta = f32(base - top)
    length = f32(math.sqrt(float(f32(delta * delta)) + height * height))
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0 or length == 0.0:
        raise ValueError(f"texgl.bump.{func}: gluCylinder needs slices >= 2, stacks >= 1, radii "
                         f"and height >= 0, not all zero (GLU_INVALID_VALUE)")
    sign = 1.0 if outside else -1.0
    z_normal = f32(delta / length)
    xy_ratio = f32(height / float(length))
    i = np.arange(slices + 1)
    ang = (2 * _PI * i[:slices].astype(np.float64) / slices).astype(np.float32)
    sa, ca = _sincos32(ang)
    sa, ca = np.append(sa, sa[0]), np.append(ca, ca[0])
    a64 = ang.astype(np.float64)
    sin2 = (sign * float(xy_ratio) * np.sin(a64)).astype(np.float32)
    cos2 = (sign * float(xy_ratio) * np.cos(a64)).astype(np.float32)
    sin2, cos2 = np.append(sin2, sin2[0]), np.append(cos2, cos2[0])
    j = np.arange(stacks + 1)
    z = np.array([f32(jj * height / stacks) for jj in j], np.float32)        # one per stack
    r = np.array([f32(base - float(f32(delta * (f32(jj) / f32(stacks))))) for jj in j], np.float32)
    pos = np.stack(np.broadcast_arrays(r[:, None] * sa[None, :], r[:, None] * ca[None, :],
                                       z[:, None]), axis=-1).reshape(-1, 3)
    nrm_row = np.stack([sin2, cos2, np.full(slices + 1, z_normal, np.float32)], axis=-1)
    nrm = np.tile(nrm_row, (stacks + 1, 1))
    s = f32(1) - i.astype(np.float32) / f32(slices)
    t = j.astype(np.float32) / f32(stacks)
    tex = np.stack(np.broadcast_arrays(s[None, :], t[:, None]), axis=-1).reshape(-1, 2)
    # P = (r(t) sin a, r(t) cos a, h t), s = 1 - a / 2pi.
    a2 = np.broadcast_to((2 * np.pi * i / slices)[None, :], (stacks + 1, slices + 1))
    tdir = np.stack([-np.cos(a2), np.sin(a2), np.zeros_like(a2)], axis=-1).reshape(-1, 3)
    dr = top - base
    bdir = np.stack([dr * np.sin(a2), dr * np.cos(a2), np.full_like(a2, height)],
                    axis=-1).reshape(-1, 3)
    tri = _grid_triangles(slices + 1, stacks + 1, outside_first_low=outside)
    return pos, nrm, tex, tri, tdir, bdir


def _disk(func, inner, outer, slices, loops, start, sweep, outside):
    inner, outer = _num(inner, "inner", func), _num(outer, "outer", func)
    start, sweep = _num(start, "start", func), _num(sweep, "sweep", func)
    slices, loops = _int(slices, "slices", func), _int(loops, "loops", func)
    slices = min(slices, _CACHE_SIZE - 1)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        raise ValueError(f"texgl.bump.{func}: gluDisk needs slices >= 2, loops >= 1, "
                         f"0 <= inner <= outer, outer > 0 (GLU_INVALID_VALUE)")
    if sweep < -360.0:
        sweep = 360.0                    # quad.c, sic
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    delta = f32(outer - inner)
    i = np.arange(slices + 1)
    offset = f32(start / 180.0 * _PI)
    ang = (float(offset) + ((_PI * sweep) / 180.0) * i / slices).astype(np.float32)
    sa, ca = _sincos32(ang)
    if full:
        sa[slices], ca[slices] = sa[0], ca[0]
    j = np.arange(loops + 1)
    r = np.array([f32(outer - float(f32(delta * (f32(jj) / f32(loops))))) for jj in j], np.float32)
    pos = np.stack(np.broadcast_arrays(r[:, None] * sa[None, :], r[:, None] * ca[None, :],
                                       f32(0)), axis=-1).reshape(-1, 3)
    tl = np.array([f32(float(rr) / outer / 2) for rr in r], np.float32)
    s = (tl[:, None] * sa[None, :]).astype(np.float64) + 0.5
    t = (tl[:, None] * ca[None, :]).astype(np.float64) + 0.5
    tex = np.stack([s, t], axis=-1).reshape(-1, 2).astype(np.float32)
    nz = 1.0 if outside else -1.0
    nrm = np.broadcast_to(np.array([0.0, 0.0, nz], np.float32), pos.shape)
    # s = 1/2 + x / (2 outer), t = 1/2 + y / (2 outer).
    tdir = np.broadcast_to([1.0, 0.0, 0.0], pos.shape)
    bdir = np.broadcast_to([0.0, 1.0, 0.0], pos.shape)
    tri = _grid_triangles(slices + 1, loops + 1, outside_first_low=outside)
    return pos, nrm, tex, tri, tdir, bdir


#: Quadric names and their arguments (those of the GLU call after the quadric).
QUADRICS = {
    "sphere": ("radius", "slices", "stacks"),
    "cylinder": ("base", "top", "height", "slices", "stacks"),
    "disk": ("inner", "outer", "slices", "loops"),
    "partial_disk": ("inner", "outer", "slices", "loops", "start", "sweep"),
}


def quadric_mesh(kind: str, *args, orientation: str = "outside") -> Mesh:
    """The mesh a GLU quadric draws, with tangent frames for its vertices.

    Parameters
    ----------
    kind : {'sphere', 'cylinder', 'disk', 'partial_disk'}
        gluSphere, gluCylinder, gluDisk or gluPartialDisk.
    *args
        That call's arguments after the quadric, e.g. ``quadric_mesh("sphere",
        1.0, 24, 12)`` for ``gluSphere(q, 1.0, 24, 12)``.
    orientation : {'outside', 'inside'}, optional
        gluQuadricOrientation: GLU_INSIDE negates the normals and reverses
        the winding (the frames then have handedness -1: the texture is
        seen mirrored from inside).

    Returns
    -------
    Mesh
        GLU_FILL, GLU_SMOOTH, texture coordinates on.  Grid vertex (i, j)
        (slice i, stack or loop j) is row ``j * (slices + 1) + i``.

    Raises
    ------
    ValueError
        Unknown kind/orientation, the wrong number of arguments, or the
        arguments for which GLU reports GLU_INVALID_VALUE.
    """
    func = "quadric_mesh"
    if not isinstance(kind, str) or kind not in QUADRICS:
        raise ValueError(f"texgl.bump.{func}: kind must be one of {sorted(QUADRICS)}, got {kind!r}")
    if orientation not in ("outside", "inside"):
        raise ValueError(f"texgl.bump.{func}: orientation must be 'outside' or 'inside', "
                         f"got {orientation!r}")
    names = QUADRICS[kind]
    if len(args) != len(names):
        raise ValueError(f"texgl.bump.{func}: {kind} takes ({', '.join(names)}), "
                         f"got {len(args)} arguments")
    outside = orientation == "outside"
    if kind == "sphere":
        pos, nrm, tex, tri, tdir, bdir = _sphere(func, *args, outside)
    elif kind == "cylinder":
        pos, nrm, tex, tri, tdir, bdir = _cylinder(func, *args, outside)
    elif kind == "disk":
        pos, nrm, tex, tri, tdir, bdir = _disk(func, *args, 0.0, 360.0, outside)
    else:
        pos, nrm, tex, tri, tdir, bdir = _disk(func, *args, outside)
    pos = np.asarray(pos, np.float32).astype(np.float64)
    nrm = np.asarray(nrm, np.float32).astype(np.float64)
    tex = np.asarray(tex, np.float32).astype(np.float64)
    tri = _drop_degenerate(pos, tri)
    # The poles' normals are exact (0, 0, +-1); the analytic T there is the
    # limit along the meridian the vertex belongs to.
    frames = orthonormal_frames(nrm, tdir, bdir)
    return Mesh(pos, nrm, tex, tri, frames)


#: GLUT shape names and their arguments (those of glutSolid*).
SHAPES = {
    "sphere": ("radius", "slices", "stacks"),
    "cone": ("base", "height", "slices", "stacks"),
    "cylinder": ("radius", "height", "slices", "stacks"),
    "torus": ("inner_radius", "outer_radius", "sides", "rings"),
    "cube": ("size",),
    "teapot": ("size",),
    "tetrahedron": (), "octahedron": (), "dodecahedron": (), "icosahedron": (),
    "rhombic_dodecahedron": (),
}


def _geometry(kind, args, func):
    from ..glut import shapes, teapot
    nums = [(_int if a in ("slices", "stacks", "sides", "rings") else _num)(v, a, func)
            for v, a in zip(args, SHAPES[kind])]
    if kind == "sphere":
        return shapes.sphere(*nums, False)
    if kind == "cone":
        return shapes.cone(*nums, False)
    if kind == "cylinder":
        return shapes.cylinder(*nums, False)
    if kind == "torus":
        return shapes.torus(*nums, False)
    if kind == "cube":
        return shapes.cube(*nums, False)
    if kind == "teapot":
        return teapot.freeglut_teapot(*nums, False)
    return shapes.polyhedron(kind, False)


def shape_mesh(kind: str, *args, planes=None) -> Mesh:
    """A freeglut solid as a mesh with tangent frames for its vertices.

    Parameters
    ----------
    kind : str
        ``'sphere'``, ``'cone'``, ``'cylinder'``, ``'torus'``, ``'cube'``,
        ``'teapot'`` (freeglut 3.x's, with texture coordinates (r/7, c/7)) or
        a polyhedron (``'tetrahedron'``, ``'octahedron'``, ``'dodecahedron'``,
        ``'icosahedron'``, ``'rhombic_dodecahedron'``).
    *args
        The glutSolid* call's arguments, e.g. ``shape_mesh("torus", 0.3, 1, 16, 24)``.
    planes : ((4,), (4,)), optional
        The GL_OBJECT_LINEAR texgen planes for s and t (spec 2.11.4:
        s = plane . (x, y, z, 1)).  Required for every shape but the teapot,
        which freeglut draws with its own texture coordinates (used unless
        planes are given).

    Returns
    -------
    Mesh
        freeglut's arrays (positions, normals) and triangles in its draw
        order; frames from :func:`tangent_frames`.

    Raises
    ------
    ValueError
        Unknown kind, wrong argument count, or no texture coordinates.
    """
    func = "shape_mesh"
    if not isinstance(kind, str) or kind not in SHAPES:
        raise ValueError(f"texgl.bump.{func}: kind must be one of {sorted(SHAPES)}, got {kind!r}")
    names = SHAPES[kind]
    if len(args) != len(names):
        raise ValueError(f"texgl.bump.{func}: {kind} takes ({', '.join(names)}), "
                         f"got {len(args)} arguments")
    geom = _geometry(kind, args, func)
    _mode, order = geom.batch()
    pos = geom.vertices.astype(np.float64)
    nrm = geom.normals.astype(np.float64)
    tri = order.reshape(-1, 3).astype(np.int64)
    if planes is not None:
        try:
            pl = np.asarray(planes, np.float64)
        except (TypeError, ValueError):
            pl = None
        if pl is None or pl.shape != (2, 4) or not np.all(np.isfinite(pl)):
            raise ValueError(f"texgl.bump.{func}: planes must be two finite 4-vectors "
                             f"(s plane, t plane), got {planes!r}")
        tex = pos @ pl[:, :3].T + pl[:, 3]
    elif geom.texcoords is not None:
        tex = geom.texcoords.astype(np.float64)
    else:
        raise ValueError(f"texgl.bump.{func}: glutSolid{kind.title().replace('_', '')} has no texture "
                         f"coordinates; pass planes=(s_plane, t_plane), the GL_OBJECT_LINEAR "
                         f"texgen planes its texture is applied with")
    used = np.unique(tri)
    if used.size and np.any(np.linalg.norm(nrm[used], axis=1) == 0.0):
        raise ValueError(f"texgl.bump.{func}: {kind} has zero normals")
    frames = tangent_frames(pos, np.where(np.linalg.norm(nrm, axis=1, keepdims=True) > 0, nrm,
                                          [0.0, 0.0, 1.0]), tex, tri)
    return Mesh(pos, nrm, tex, tri, frames)
