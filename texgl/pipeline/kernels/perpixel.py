"""Per-fragment lighting (texgl extension GL_TEXGL_per_fragment_lighting).

With ``glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)`` and lighting on, the
lighting equation of spec 2.14.1 -- every enabled light, spot cone and
exponent, attenuation, the front and back materials, colour material,
local viewer, two-sided lighting and the separate specular colour -- runs
once per fragment instead of once per vertex.  It is the per-vertex code
itself (kernels/vertex.py ``light_point``), given per fragment:

* the eye position and the eye normal interpolated perspective-correctly
  across the primitive (fragments.VaryingLayout.lighting), the normal
  normalised (the per-vertex stage normalises only under GL_NORMALIZE);
* the interpolated current colour, for colour material;
* the facing of the primitive, for two-sided lighting (the back rows of the
  secondary colour carry alpha -1, kernels/vertex.py ``lighting_varyings``).

The lit colour replaces the primary colour before texturing (the secondary
colour gets the specular term under SEPARATE_SPECULAR_COLOR), so the
texture environments, colour sum and fog follow as usual.

Normal maps.  A unit whose environment mode is GL_NORMAL_MAP_TEXGL supplies
a tangent-space normal t = 2 c - 1 from its texel's RGB and passes the
previous colour on.  The tangent frame is built per 2x2 quad from the
screen-space derivatives of the eye position and of the unit's (s, t): the
"cotangent frame" of C. Schüler, "Normal Mapping without Precomputed
Tangents" (ShaderX5, 2006):

    dp1 = dP/dx, dp2 = dP/dy, (s1, t1) = d(s, t)/dx, (s2, t2) = d(s, t)/dy
    T = (dp2 x N) s1 + (N x dp1) s2,   B = (dp2 x N) t1 + (N x dp1) t2
    n = normalize(T tx + B ty + N tz) / sqrt(max(T.T, B.B)) scaling T and B

so no per-vertex tangents are needed and mirrored texture coordinates work.
A flat map (t = (0, 0, 1)) leaves the interpolated normal unchanged.
"""

from __future__ import annotations

import numpy as np
from numba import njit, types

from .layout import (F_LIGHTS, F_MATS, F_MODEL_AMBIENT, MAX_LIGHTS, S_LFLAGS, S_LIGHTS_I)
from .link import KernelSignature
from .vertex import LFLAGS, LG_TWO_SIDE, LIGHT_F, LIGHT_I, MAT_F, light_point

# The state row reserves these sizes (kernels/layout.py).
assert LIGHT_F == 30 and LIGHT_I == 3 and MAT_F == 17 and LFLAGS == 18

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_F2 = np.float32(2.0)


def _a(dtype, ndim):
    return types.Array(dtype, ndim, "C")


#: :func:`light_fragments`'s argument types; shaders call it through its address.
LIGHT_FRAGMENTS = KernelSignature("per-fragment lighting", types.none(
    _a(types.int64, 1), _a(types.float32, 1), types.int64, _a(types.float32, 2),
    _a(types.float32, 2), _a(types.float32, 2), _a(types.float32, 2), _a(types.float32, 2),
    types.boolean, _a(types.float32, 2), _a(types.float32, 2)))


@njit(cache=True, inline="always")
def _perturb(nx, ny, nz, tex, dpos, dst, i):
    """The normal map's normal at fragment i in the cotangent frame (module notes)."""
    tx = tex[0, i] * _F2 - _F1
    ty = tex[1, i] * _F2 - _F1
    tz = tex[2, i] * _F2 - _F1
    # dp1 = dP/dx (rows 0..2), dp2 = dP/dy (rows 3..5)
    ax, ay, az = dpos[0, i], dpos[1, i], dpos[2, i]
    bx, by, bz = dpos[3, i], dpos[4, i], dpos[5, i]
    # dp2 x N and N x dp1
    px = by * nz - bz * ny
    py = bz * nx - bx * nz
    pz = bx * ny - by * nx
    qx = ny * az - nz * ay
    qy = nz * ax - nx * az
    qz = nx * ay - ny * ax
    s1, t1, s2, t2 = dst[0, i], dst[1, i], dst[3, i], dst[4, i]
    ux = px * s1 + qx * s2
    uy = py * s1 + qy * s2
    uz = pz * s1 + qz * s2
    vx = px * t1 + qx * t2
    vy = py * t1 + qy * t2
    vz = pz * t1 + qz * t2
    big = max(ux * ux + uy * uy + uz * uz, vx * vx + vy * vy + vz * vz)
    if not big > _F0:
        return nx, ny, nz          # no texture-coordinate gradient: keep the normal
    k = _F1 / np.sqrt(big)
    ox = (ux * tx + vx * ty) * k + nx * tz
    oy = (uy * tx + vy * ty) * k + ny * tz
    oz = (uz * tx + vz * ty) * k + nz * tz
    r = ox * ox + oy * oy + oz * oz
    if not r > _F0:
        return nx, ny, nz
    r = _F1 / np.sqrt(r)
    return ox * r, oy * r, oz * r


@njit(cache=True, error_model="numpy")
def light_fragments(si, sfl, m, geo, col, dpos, nmap, nmap_dv, has_nmap, primary, secondary):
    """Light fragments 0..m-1 (see the module notes).

    ``si``/``sfl`` are the draw's state row (kernels/layout.py S_LFLAGS,
    S_LIGHTS_I, F_LIGHTS, F_MATS, F_MODEL_AMBIENT); ``geo`` float32 rows eye
    x, y, z, normal x, y, z, facing; ``col`` the current colour (4 rows);
    with ``has_nmap``, ``nmap`` the normal map unit's texels (4, B),
    ``nmap_dv`` its (s, t, r) derivatives (6, B) and ``dpos`` the eye
    position's (6, B).  Writes ``primary`` (4, B) and ``secondary`` rows 0..2.
    """
    flags = si[S_LFLAGS:S_LFLAGS + LFLAGS]
    lights_i = si[S_LIGHTS_I:S_LIGHTS_I + MAX_LIGHTS * LIGHT_I].reshape((MAX_LIGHTS, LIGHT_I))
    lights_f = sfl[F_LIGHTS:F_LIGHTS + MAX_LIGHTS * LIGHT_F].reshape((MAX_LIGHTS, LIGHT_F))
    mats = sfl[F_MATS:F_MATS + 2 * MAT_F].reshape((2, MAT_F))
    ambient = sfl[F_MODEL_AMBIENT:F_MODEL_AMBIENT + 4]
    two = flags[LG_TWO_SIDE] != 0
    for i in range(m):
        nx = geo[3, i]
        ny = geo[4, i]
        nz = geo[5, i]
        r = nx * nx + ny * ny + nz * nz
        if r > _F0:
            r = _F1 / np.sqrt(r)
            nx = nx * r
            ny = ny * r
            nz = nz * r
        if has_nmap:
            nx, ny, nz = _perturb(nx, ny, nz, nmap, dpos, nmap_dv, i)
        side = 1 if (two and geo[6, i] < _F0) else 0
        p0, p1, p2, a, s0, s1, s2 = light_point(
            nx, ny, nz, geo[0, i], geo[1, i], geo[2, i], col[0, i], col[1, i], col[2, i],
            col[3, i], side, lights_f, lights_i, mats, ambient, flags)
        primary[0, i] = p0
        primary[1, i] = p1
        primary[2, i] = p2
        primary[3, i] = a
        secondary[0, i] = s0
        secondary[1, i] = s1
        secondary[2, i] = s2


def lighting_address() -> int:
    """The entry point of :func:`light_fragments` (compiled on first use)."""
    return LIGHT_FRAGMENTS.address(light_fragments)
