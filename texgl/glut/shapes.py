"""freeglut 3.x's solids and wireframes (``src/fg_geometry.c``), built with NumPy.

Every generator returns a :class:`~texgl.glut.geometry.Geometry` holding the
arrays and draw calls freeglut issues, in its order:

* Polyhedra (tetrahedron, cube, octahedron, dodecahedron, icosahedron,
  rhombic dodecahedron): one vertex per face corner with the face normal.
  Solids are GL_TRIANGLES (quads split 0,1,2 / 0,2,3; pentagons 0,1,2 /
  0,2,4 / 4,2,3); wires are one GL_LINE_LOOP per face.
* Round shapes (sphere, cone, cylinder, torus): unique vertices with smooth
  normals from float sine/cosine tables (``fghCircleTable``: the slices run
  *clockwise* seen from +z, the table's n is negated); solids are one
  GL_TRIANGLE_STRIP per stack (torus: per side), wires GL_LINE_STRIP /
  GL_LINES plus GL_LINE_LOOPs.

Arithmetic follows freeglut's: float32 throughout, sin/cos evaluated in
double on float arguments, running sums (cone radius, stack heights)
accumulated in float32, so the arrays match freeglut's bit for bit.
Indices are GLushort in freeglut and wrap above 65535 vertices; so do ours.

Degenerate arguments behave as in freeglut: sphere with slices == 0 or
stacks < 2, cone/cylinder with slices == 0 or stacks < 1 and torus with
sides or rings < 2 draw nothing; a negative slice count makes freeglut's
vertex allocation fail, which is fatal (:func:`freeglut_error`); negative
sizes and radii simply scale the shape through the origin.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..pipeline.modes import Primitive
from .geometry import Geometry, freeglut_error

f32 = np.float32

__all__ = [
    "circle_table", "sphere", "cone", "cylinder", "torus", "cube", "polyhedron",
    "POLYHEDRA",
]


# --- helpers -------------------------------------------------------------------

def circle_table(n: int, half: bool = False):
    """freeglut's fghCircleTable: (sin, cos), float32 (|n| + 1,).

    angle = (1 or 2) * (float)pi / n in float; entry i = (float)sin(angle * i);
    the last entry repeats the first (or is exactly (0, -1) for a half circle).
    """
    size = abs(int(n))
    angle = f32(1 if half else 2) * f32(np.pi) / f32(n if n != 0 else 1)
    a = (angle * np.arange(size + 1, dtype=f32)).astype(np.float64)
    sint = np.sin(a).astype(f32)
    cost = np.cos(a).astype(f32)
    sint[0], cost[0] = 0.0, 1.0
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _running(start, step, count):
    """start, start+step, ... accumulated in float32 (freeglut's ``z += zStep``)."""
    vals = np.empty(count, f32)
    acc = f32(start)
    step = f32(step)
    for k in range(count):          # one iteration per stack, not per vertex
        vals[k] = acc
        acc = f32(acc + step)
    return vals, acc


def _ushort(idx) -> np.ndarray:
    """Vertex indices as freeglut stores them: GLushort (wrapping above 65535)."""
    return (np.asarray(idx, np.int64) & 0xFFFF)


def _check_slices(slices, what):
    if slices < 0:
        # nVert goes negative; freeglut's malloc of it fails and fgError exits.
        freeglut_error(f"Failed to allocate memory in fghGenerate{what}")


def _empty() -> Geometry:
    z = np.zeros((0, 3), f32)
    return Geometry(z, z.copy(), None, [])


# --- sphere ----------------------------------------------------------------------

@lru_cache(maxsize=64)
def sphere(radius: float, slices: int, stacks: int, wire: bool) -> Geometry:
    """glutSolidSphere / glutWireSphere (fghGenerateSphere, fghSphere)."""
    slices, stacks = int(slices), int(stacks)
    r = f32(radius)
    if slices == 0 or stacks < 2:
        return _empty()
    _check_slices(slices, "Sphere")
    n_vert = slices * (stacks - 1) + 2
    sint1, cost1 = circle_table(-slices, False)
    sint2, cost2 = circle_table(stacks, True)
    # Rings i = 1 .. stacks-1, slices j = 0 .. slices-1.
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3).astype(f32)
    normals = np.vstack([[0, 0, 1], ring_n, [0, 0, -1]]).astype(f32)
    vertices = np.vstack([[0, 0, r], ring_n * r, [0, 0, -r]]).astype(f32)
    last = n_vert - 1
    parts = []
    if wire:
        j = np.arange(stacks - 1)
        for i in range(slices):
            parts.append((Primitive.LINE_STRIP,
                          _ushort(np.concatenate([[0], 1 + i + j * slices, [last]]))))
        for i in range(stacks - 1):
            parts.append((Primitive.LINE_LOOP, _ushort(1 + i * slices + np.arange(slices))))
    else:
        j = np.arange(slices)
        top = np.empty((slices + 1, 2), np.int64)
        top[:slices, 0], top[:slices, 1] = j + 1, 0
        top[slices] = (1, 0)
        parts.append((Primitive.TRIANGLE_STRIP, _ushort(top.reshape(-1))))
        for i in range(stacks - 2):
            off = 1 + i * slices
            s = np.empty((slices + 1, 2), np.int64)
            s[:slices, 0], s[:slices, 1] = off + j + slices, off + j
            s[slices] = (off + slices, off)
            parts.append((Primitive.TRIANGLE_STRIP, _ushort(s.reshape(-1))))
        off = 1 + (stacks - 2) * slices
        b = np.empty((slices + 1, 2), np.int64)
        b[:slices, 0], b[:slices, 1] = last, off + j
        b[slices] = (last, off)
        parts.append((Primitive.TRIANGLE_STRIP, _ushort(b.reshape(-1))))
    return Geometry(vertices, normals, None, parts)


# --- cone and cylinder -----------------------------------------------------------

def _side_strips(slices, stacks, first_ring_offset):
    """Strips between consecutive rings: (off+j, off+j+slices) ... (off, off+slices)."""
    parts = []
    j = np.arange(slices)
    for i in range(stacks):
        off = first_ring_offset + i * slices
        s = np.empty((slices + 1, 2), np.int64)
        s[:slices, 0], s[:slices, 1] = off + j, off + j + slices
        s[slices] = (off, off + slices)
        parts.append((Primitive.TRIANGLE_STRIP, _ushort(s.reshape(-1))))
    return parts


def _cap_strip(center, ring_off, slices, center_first):
    j = np.arange(slices)
    s = np.empty((slices + 1, 2), np.int64)
    if center_first:
        s[:slices, 0], s[:slices, 1] = center, ring_off + j
        s[slices] = (center, ring_off)
    else:
        s[:slices, 0], s[:slices, 1] = ring_off + j, center
        s[slices] = (ring_off, center)
    return (Primitive.TRIANGLE_STRIP, _ushort(s.reshape(-1)))


@lru_cache(maxsize=64)
def cone(base: float, height: float, slices: int, stacks: int, wire: bool) -> Geometry:
    """glutSolidCone / glutWireCone (fghGenerateCone, fghCone): base disk at z = 0."""
    slices, stacks = int(slices), int(stacks)
    b, h = f32(base), f32(height)
    if slices == 0 or stacks < 1:
        return _empty()
    _check_slices(slices, "Cone")
    z_step = f32(h / f32(stacks))
    r_step = f32(b / f32(stacks))
    hyp = np.sqrt(np.float64(f32(h * h + b * b)))
    cosn = f32(np.float64(h) / hyp)
    sinn = f32(np.float64(b) / hyp)
    n_vert = slices * (stacks + 2) + 1
    sint, cost = circle_table(-slices, False)
    c, s = cost[:slices], sint[:slices]
    zs, _ = _running(0.0, z_step, stacks + 1)
    rs, _ = _running(b, -r_step, stacks + 1)
    verts = [np.array([[0, 0, 0]], f32),
             np.stack([c * b, s * b, np.zeros(slices, f32)], axis=1)]
    norms = [np.array([[0, 0, -1]], f32), np.tile(np.array([0, 0, -1], f32), (slices, 1))]
    side_n = np.stack([c * cosn, s * cosn, np.full(slices, sinn, f32)], axis=1)
    for i in range(stacks + 1):
        verts.append(np.stack([c * rs[i], s * rs[i], np.full(slices, zs[i], f32)], axis=1))
        norms.append(side_n)
    vertices = np.vstack(verts).astype(f32)
    normals = np.vstack(norms).astype(f32)
    assert vertices.shape[0] == n_vert
    parts = []
    if wire:
        i = np.arange(slices)
        lines = np.stack([1 + i + slices, 1 + i + (stacks + 1) * slices], axis=1)
        parts.append((Primitive.LINES, _ushort(lines.reshape(-1))))
        for k in range(stacks):
            parts.append((Primitive.LINE_LOOP, _ushort(1 + (k + 1) * slices + np.arange(slices))))
    else:
        parts.append(_cap_strip(0, 1, slices, center_first=True))
        parts += _side_strips(slices, stacks, 1 + slices)
    return Geometry(vertices, normals, None, parts)


@lru_cache(maxsize=64)
def cylinder(radius: float, height: float, slices: int, stacks: int, wire: bool) -> Geometry:
    """glutSolidCylinder / glutWireCylinder (fghGenerateCylinder, fghCylinder)."""
    slices, stacks = int(slices), int(stacks)
    r, h = f32(radius), f32(height)
    if slices == 0 or stacks < 1:
        return _empty()
    _check_slices(slices, "Cylinder")
    z_step = f32(h / f32(stacks))
    n_vert = slices * (stacks + 3) + 2
    sint, cost = circle_table(-slices, False)
    c, s = cost[:slices], sint[:slices]
    zs, z_end = _running(0.0, z_step, stacks + 1)
    z_top = f32(z_end - z_step)          # freeglut's "z -= zStep" after the loop
    zero = np.zeros(slices, f32)
    verts = [np.array([[0, 0, 0]], f32), np.stack([c * r, s * r, zero], axis=1)]
    norms = [np.array([[0, 0, -1]], f32), np.tile(np.array([0, 0, -1], f32), (slices, 1))]
    side_n = np.stack([c, s, zero], axis=1)
    for i in range(stacks + 1):
        verts.append(np.stack([c * r, s * r, np.full(slices, zs[i], f32)], axis=1))
        norms.append(side_n)
    verts.append(np.stack([c * r, s * r, np.full(slices, z_top, f32)], axis=1))
    norms.append(np.tile(np.array([0, 0, 1], f32), (slices, 1)))
    verts.append(np.array([[0, 0, h]], f32))
    norms.append(np.array([[0, 0, 1]], f32))
    vertices = np.vstack(verts).astype(f32)
    normals = np.vstack(norms).astype(f32)
    assert vertices.shape[0] == n_vert
    parts = []
    if wire:
        i = np.arange(slices)
        lines = np.stack([1 + i + slices, 1 + i + (stacks + 1) * slices], axis=1)
        parts.append((Primitive.LINES, _ushort(lines.reshape(-1))))
        for k in range(stacks + 1):
            parts.append((Primitive.LINE_LOOP, _ushort(1 + (k + 1) * slices + np.arange(slices))))
    else:
        parts.append(_cap_strip(0, 1, slices, center_first=True))
        parts += _side_strips(slices, stacks, 1 + slices)
        parts.append(_cap_strip(n_vert - 1, 1 + (stacks + 2) * slices, slices, center_first=False))
    return Geometry(vertices, normals, None, parts)


# --- torus -----------------------------------------------------------------------

@lru_cache(maxsize=64)
def torus(inner: float, outer: float, sides: int, rings: int, wire: bool) -> Geometry:
    """glutSolidTorus / glutWireTorus (fghGenerateTorus, fghTorus): around the z axis."""
    sides, rings = int(sides), int(rings)
    ir, orad = f32(inner), f32(outer)
    if sides < 2 or rings < 2:
        return _empty()
    spsi, cpsi = circle_table(rings, False)
    sphi, cphi = circle_table(-sides, False)
    cps, sps = cpsi[:rings, None], spsi[:rings, None]
    cph, sph = cphi[None, :sides], sphi[None, :sides]
    rad = orad + cph * ir                                   # (1, sides) float32
    vx = cps * rad
    vy = sps * rad
    vz = np.broadcast_to(sph * ir, vx.shape)
    vertices = np.stack([vx, vy, vz], axis=-1).reshape(-1, 3).astype(f32)
    nx = cps * cph
    ny = sps * cph
    nz = np.broadcast_to(sph, nx.shape)
    normals = np.stack([nx, ny, nz], axis=-1).reshape(-1, 3).astype(f32)
    parts = []
    if wire:
        for j in range(rings):
            parts.append((Primitive.LINE_LOOP, _ushort(j * sides + np.arange(sides))))
        for i in range(sides):
            parts.append((Primitive.LINE_LOOP, _ushort(np.arange(rings) * sides + i)))
    else:
        j = np.arange(rings)
        for i in range(sides):
            ioff = -i if i == sides - 1 else 1
            s = np.empty((rings + 1, 2), np.int64)
            s[:rings, 0] = j * sides + i
            s[:rings, 1] = j * sides + i + ioff
            s[rings] = (i, i + ioff)
            parts.append((Primitive.TRIANGLE_STRIP, _ushort(s.reshape(-1))))
    return Geometry(vertices, normals, None, parts)


# --- polyhedra (static tables of fg_geometry.c) -------------------------------------

_PHI = 1.61803398875
_IPHI = 0.61803398875
_S2 = 0.707106781187
_R = 0.353553390594
_A, _B = 0.525731112119, 0.850650808354

_CUBE_V = [[.5, .5, .5], [-.5, .5, .5], [-.5, -.5, .5], [.5, -.5, .5],
           [.5, -.5, -.5], [.5, .5, -.5], [-.5, .5, -.5], [-.5, -.5, -.5]]
_CUBE_N = [[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]
_CUBE_VI = [[0, 1, 2, 3], [0, 3, 4, 5], [0, 5, 6, 1], [1, 6, 7, 2], [7, 4, 3, 2], [4, 7, 6, 5]]

_DODECA_V = [[0, _PHI, _IPHI], [-1, 1, 1], [-_IPHI, 0, _PHI], [_IPHI, 0, _PHI], [1, 1, 1],
             [0, _PHI, -_IPHI], [1, 1, -1], [_IPHI, 0, -_PHI], [-_IPHI, 0, -_PHI], [-1, 1, -1],
             [0, -_PHI, _IPHI], [1, -1, 1], [-1, -1, 1], [0, -_PHI, -_IPHI], [-1, -1, -1],
             [1, -1, -1], [_PHI, -_IPHI, 0], [_PHI, _IPHI, 0], [-_PHI, _IPHI, 0],
             [-_PHI, -_IPHI, 0]]
_DODECA_N = [[0, _A, _B], [0, _A, -_B], [0, -_A, _B], [0, -_A, -_B],
             [_B, 0, _A], [-_B, 0, _A], [_B, 0, -_A], [-_B, 0, -_A],
             [_A, _B, 0], [_A, -_B, 0], [-_A, _B, 0], [-_A, -_B, 0]]
_DODECA_VI = [[0, 1, 2, 3, 4], [5, 6, 7, 8, 9], [10, 11, 3, 2, 12], [13, 14, 8, 7, 15],
              [3, 11, 16, 17, 4], [2, 1, 18, 19, 12], [7, 6, 17, 16, 15], [8, 14, 19, 18, 9],
              [17, 6, 5, 0, 4], [16, 11, 10, 13, 15], [18, 1, 0, 5, 9], [19, 14, 13, 10, 12]]

_ICOSA_V = [[1.0, 0.0, 0.0],
            [0.447213595500, 0.894427191000, 0.0],
            [0.447213595500, 0.276393202252, 0.850650808354],
            [0.447213595500, -0.723606797748, 0.525731112119],
            [0.447213595500, -0.723606797748, -0.525731112119],
            [0.447213595500, 0.276393202252, -0.850650808354],
            [-0.447213595500, -0.894427191000, 0.0],
            [-0.447213595500, -0.276393202252, 0.850650808354],
            [-0.447213595500, 0.723606797748, 0.525731112119],
            [-0.447213595500, 0.723606797748, -0.525731112119],
            [-0.447213595500, -0.276393202252, -0.850650808354],
            [-1.0, 0.0, 0.0]]
_ICOSA_N = [[0.760845213037948, 0.470228201835026, 0.341640786498800],
            [0.760845213036861, -0.179611190632978, 0.552786404500000],
            [0.760845213033849, -0.581234022404097, 0.0],
            [0.760845213036861, -0.179611190632978, -0.552786404500000],
            [0.760845213037948, 0.470228201835026, -0.341640786498800],
            [0.179611190628666, 0.760845213037948, 0.552786404498399],
            [0.179611190634277, -0.290617011204044, 0.894427191000000],
            [0.179611190633958, -0.940456403667806, 0.0],
            [0.179611190634278, -0.290617011204044, -0.894427191000000],
            [0.179611190628666, 0.760845213037948, -0.552786404498399],
            [-0.179611190633958, 0.940456403667806, 0.0],
            [-0.179611190634277, 0.290617011204044, 0.894427191000000],
            [-0.179611190628666, -0.760845213037948, 0.552786404498399],
            [-0.179611190628666, -0.760845213037948, -0.552786404498399],
            [-0.179611190634277, 0.290617011204044, -0.894427191000000],
            [-0.760845213036861, 0.179611190632978, -0.552786404500000],
            [-0.760845213033849, 0.581234022404097, 0.0],
            [-0.760845213036861, 0.179611190632978, 0.552786404500000],
            [-0.760845213037948, -0.470228201835026, 0.341640786498800],
            [-0.760845213037948, -0.470228201835026, -0.341640786498800]]
_ICOSA_VI = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1], [1, 8, 2], [2, 7, 3],
             [3, 6, 4], [4, 10, 5], [5, 9, 1], [1, 9, 8], [2, 8, 7], [3, 7, 6], [4, 6, 10],
             [5, 10, 9], [11, 9, 10], [11, 8, 9], [11, 7, 8], [11, 6, 7], [11, 10, 6]]

_Q = 0.577350269189
_OCTA_V = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]]
_OCTA_N = [[_Q, _Q, _Q], [_Q, _Q, -_Q], [_Q, -_Q, _Q], [_Q, -_Q, -_Q],
           [-_Q, _Q, _Q], [-_Q, _Q, -_Q], [-_Q, -_Q, _Q], [-_Q, -_Q, -_Q]]
_OCTA_VI = [[0, 1, 2], [0, 5, 1], [0, 2, 4], [0, 4, 5], [3, 2, 1], [3, 1, 5], [3, 4, 2], [3, 5, 4]]

_RHOMBIC_V = [[0, 0, 1], [_S2, 0, .5], [0, _S2, .5], [-_S2, 0, .5], [0, -_S2, .5],
              [_S2, _S2, 0], [-_S2, _S2, 0], [-_S2, -_S2, 0], [_S2, -_S2, 0],
              [_S2, 0, -.5], [0, _S2, -.5], [-_S2, 0, -.5], [0, -_S2, -.5], [0, 0, -1]]
_RHOMBIC_N = [[_R, _R, .5], [-_R, _R, .5], [-_R, -_R, .5], [_R, -_R, .5],
              [0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, 0, 0],
              [_R, _R, -.5], [-_R, _R, -.5], [-_R, -_R, -.5], [_R, -_R, -.5]]
_RHOMBIC_VI = [[0, 1, 5, 2], [0, 2, 6, 3], [0, 3, 7, 4], [0, 4, 8, 1], [5, 10, 6, 2],
               [6, 11, 7, 3], [7, 12, 8, 4], [8, 9, 5, 1], [5, 9, 13, 10], [6, 10, 13, 11],
               [7, 11, 13, 12], [8, 12, 13, 9]]

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
_TETRA_V = [[1, 0, 0], [-_T1, _T2, 0], [-_T1, -_T3, _T4], [-_T1, -_T3, -_T4]]
_TETRA_N = [[-1, 0, 0], [_T1, -_T2, 0], [_T1, _T3, -_T4], [_T1, _T3, _T4]]
_TETRA_VI = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]]

#: name -> (vertex table, face normals, face vertex indices), as in fg_geometry.c.
POLYHEDRA = {
    "cube": (_CUBE_V, _CUBE_N, _CUBE_VI),
    "dodecahedron": (_DODECA_V, _DODECA_N, _DODECA_VI),
    "icosahedron": (_ICOSA_V, _ICOSA_N, _ICOSA_VI),
    "octahedron": (_OCTA_V, _OCTA_N, _OCTA_VI),
    "rhombic_dodecahedron": (_RHOMBIC_V, _RHOMBIC_N, _RHOMBIC_VI),
    "tetrahedron": (_TETRA_V, _TETRA_N, _TETRA_VI),
}

# Triangulation of a face's corners (fghGenerateGeometryWithIndexArray).
_DECOMPOSE = {3: [0, 1, 2], 4: [0, 1, 2, 0, 2, 3], 5: [0, 1, 2, 0, 2, 4, 4, 2, 3]}


def _face_arrays(name):
    v, n, vi = POLYHEDRA[name]
    v, n, vi = np.asarray(v, f32), np.asarray(n, f32), np.asarray(vi, np.int64)
    faces, per = vi.shape
    vertices = v[vi.reshape(-1)]
    normals = np.repeat(n, per, axis=0)
    return vertices, normals, faces, per


@lru_cache(maxsize=32)
def polyhedron(name: str, wire: bool) -> Geometry:
    """A platonic solid or the rhombic dodecahedron, freeglut's fixed size.

    Triangle-faced solids are one glDrawArrays(GL_TRIANGLES); quad and
    pentagon faces go through freeglut's triangle decomposition
    (glDrawElements(GL_TRIANGLES)); wires are one GL_LINE_LOOP per face.
    """
    vertices, normals, faces, per = _face_arrays(name)
    if wire:
        parts = [(Primitive.LINE_LOOP, np.arange(f * per, (f + 1) * per)) for f in range(faces)]
    else:
        decomp = np.asarray(_DECOMPOSE[per], np.int64)
        idx = (np.arange(faces)[:, None] * per + decomp[None, :]).reshape(-1)
        parts = [(Primitive.TRIANGLES, idx)]
    return Geometry(vertices, normals, None, parts)


def sierpinski_sponge(levels: int, offset: tuple, scale: float, wire: bool) -> Geometry:
    """glutSolidSierpinskiSponge / glutWireSierpinskiSponge (fghSierpinskiSpongeGenerate).

    Level 0 is freeglut's tetrahedron scaled by ``scale`` at ``offset``; each
    level puts four half-size sponges at the offsets + scale/2 x the
    tetrahedron's vertices.  The offsets are double and the scale and the
    vertices float, as freeglut keeps them (its per-level offsets avoid
    accumulating roundoff).  ``levels`` < 0 draws nothing.
    """
    v = np.asarray(_TETRA_V, f32)
    n = np.asarray(_TETRA_N, f32)
    vi = np.asarray(_TETRA_VI, np.int64)
    offsets = np.asarray(offset, np.float64).reshape(1, 3)
    s = f32(scale)
    for _ in range(max(levels, 0)):
        s = f32(s / 2.0)
        # Sub-sponge i of each sponge: offset + scale * vertex i (in double).
        offsets = (offsets[:, None, :] + np.float64(s) * v[None, :, :].astype(np.float64)
                   ).reshape(-1, 3)
    if levels < 0:
        offsets = offsets[:0]
    corners = v[vi.reshape(-1)]                                    # (12, 3) per tetrahedron
    vertices = (offsets.astype(f32)[:, None, :] + s * corners[None, :, :]).reshape(-1, 3)
    normals = np.tile(np.repeat(n, 3, axis=0), (offsets.shape[0], 1))
    faces = offsets.shape[0] * 4
    if wire:
        parts = [(Primitive.LINE_LOOP, np.arange(3 * f, 3 * f + 3)) for f in range(faces)]
    else:
        parts = [(Primitive.TRIANGLES, np.arange(3 * faces))]
    return Geometry(vertices.astype(f32), normals.astype(f32), None, parts)


@lru_cache(maxsize=32)
def cube(size: float, wire: bool) -> Geometry:
    """glutSolidCube / glutWireCube: the unit cube table scaled by (float)size."""
    g = polyhedron("cube", wire)
    s = f32(size)
    if s == f32(1.0):
        return g
    return Geometry((g.vertices * s).astype(f32), g.normals, None, list(g.parts))
