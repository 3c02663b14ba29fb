"""The per-vertex stage of the front end (spec 2.11-2.14), one kernel per batch.

For every vertex: eye and clip coordinates (2.11), the lit or clamped
colours (2.14), the fog coordinate (3.10), and each texture unit's
coordinates after texgen and the texture matrix (2.11.4).  The arithmetic
is that of texgl's stage functions (pipeline/lighting.py, texgen.py,
vertex.py), operation for operation: lighting in float32 like Mesa's
fixed-function vertex program, transforms and texgen in float64.

Per-draw constants arrive packed by the state layer (pipeline/draw.py
``front_end_constants``): what a light or texgen plane contributes that
does not depend on the vertex is computed there once per state change.

Record columns (pipeline/vertex.py VertexRecord): colour 0:4, secondary
4:8, normal 8:11, fog coordinate 11, texture unit u at 12 + 4u.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL, KernelSignature

# VertexRecord columns
R_COLOR = 0
R_SECONDARY = 4
R_NORMAL = 8
R_FOG = 11
R_TEX0 = 12

# Varying columns (fragments.VaryingLayout)
V_COLOR = 0
V_SECONDARY = 4
V_FOG = 8
V_TEX0 = 9

# Light rows (float32 (nl, LIGHT_F)) -- see draw.front_end_constants
LF_AMBIENT = 0       # 4
LF_DIFFUSE = 4       # 4
LF_SPECULAR = 8      # 4
LF_POSITION = 12     # 4
LF_VP = 16           # 3: normalised direction of a directional light
LF_HALF = 19         # 3: its half vector for an infinite viewer
LF_SPOT_DIR = 22     # 3: normalised spot direction
LF_SPOT_EXP = 25
LF_COS_CUT = 26
LF_ATTEN = 27        # 3: k0, k1, k2
LIGHT_F = 30
# Light flags (int64 (nl, LIGHT_I))
LI_DIRECTIONAL = 0
LI_SPOT = 1
LI_ATTEN = 2         # positional with attenuation other than (1, 0, 0)
LIGHT_I = 3

# Material rows (float32 (2, MAT_F)): front, back
MF_AMBIENT = 0
MF_DIFFUSE = 4
MF_SPECULAR = 8
MF_EMISSION = 12
MF_SHININESS = 16
MAT_F = 17

# Lighting flags (int64 (LFLAGS,))
LG_ON = 0
LG_LOCAL_VIEWER = 1
LG_TWO_SIDE = 2
LG_SEPARATE_SPECULAR = 3
LG_NORMALIZE = 4
LG_RESCALE = 5
LG_NLIGHTS = 6
LG_TRACK = 7          # 8 entries: colour material of (front, back) x (emission, ambient, diffuse, specular)
LG_FOG_COORD = 15     # the fog coordinate comes from the vertex (FOG_COORDINATE source)
LG_PER_FRAGMENT = 16  # light per fragment too: write the lighting varyings (kernels/perpixel.py)
LG_POINT_DISTANCE = 17  # write |z_eye| as the last varying (point size attenuation, spec 3.3)
LFLAGS = 18
LIGHTING_WIDTH = 11   # lighting varyings (fragments.VaryingLayout.LIGHTING_WIDTH)

# Texgen modes (texgl.pipeline.modes.TexGenMode); -1 = not generated
TG_OBJECT_LINEAR = 0
TG_EYE_LINEAR = 1
TG_SPHERE_MAP = 2
TG_NORMAL_MAP = 3
TG_REFLECTION_MAP = 4

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)


@njit(cache=True, inline="always")
def _clamp01_np(v):
    """np.clip(v, 0, 1) of a float32 (NaN stays NaN, as NumPy's clip)."""
    if v < _F0:
        return _F0
    if v > _F1:
        return _F1
    return v


@njit(cache=True, inline="always")
def _maximum(a, b):
    """np.maximum of two float32 scalars: NaN propagates, ties keep ``a``."""
    return a if (a >= b or a != a) else b


@njit(cache=True, inline="always")
def _lit_clamp(v):
    """np.clip(np.nan_to_num(v, nan=0), 0, 1) of a float32."""
    if v != v:
        return _F0
    return _clamp01_np(v)


@njit(cache=True, inline="always")
def _mv(m, p0, p1, p2, p3, j):
    """Row j of m (4x4) times (p0, p1, p2, p3), summed left to right (linalg.rows_times)."""
    return p0 * m[j, 0] + p1 * m[j, 1] + p2 * m[j, 2] + p3 * m[j, 3]


@njit(cache=True, inline="always")
def _mv3(m, u, p0, p1, p2, p3, j):
    """:func:`_mv` of matrix ``m[u]`` (4x4), without a view of it."""
    return p0 * m[u, j, 0] + p1 * m[u, j, 1] + p2 * m[u, j, 2] + p3 * m[u, j, 3]


@njit(cache=True, error_model="numpy")
def transform(pos, mv, proj, eye, clip):
    """Eye and clip coordinates of every vertex (spec 2.11): float64 (n, 4)."""
    for i in range(pos.shape[0]):
        p0, p1, p2, p3 = pos[i, 0], pos[i, 1], pos[i, 2], pos[i, 3]
        for j in range(4):
            eye[i, j] = _mv(mv, p0, p1, p2, p3, j)
        e0, e1, e2, e3 = eye[i, 0], eye[i, 1], eye[i, 2], eye[i, 3]
        for j in range(4):
            clip[i, j] = _mv(proj, e0, e1, e2, e3, j)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _normal32(rec, i, nm, flags, rescale):
    """Eye normal as the lighting sees it (lighting.eye_normals), float32."""
    n0 = rec[i, R_NORMAL]
    n1 = rec[i, R_NORMAL + 1]
    n2 = rec[i, R_NORMAL + 2]
    o0 = n0 * nm[0, 0] + n1 * nm[1, 0] + n2 * nm[2, 0]
    o1 = n0 * nm[0, 1] + n1 * nm[1, 1] + n2 * nm[2, 1]
    o2 = n0 * nm[0, 2] + n1 * nm[1, 2] + n2 * nm[2, 2]
    if flags[LG_NORMALIZE]:
        r = _F1 / np.sqrt(o0 * o0 + o1 * o1 + o2 * o2)
        o0 = o0 * r
        o1 = o1 * r
        o2 = o2 * r
    elif flags[LG_RESCALE]:
        o0 = o0 * rescale
        o1 = o1 * rescale
        o2 = o2 * rescale
    return o0, o1, o2


@njit(cache=True, error_model="numpy")
def light_vertex(rec, i, eye, nm, rescale, lights_f, lights_i, mats, model_ambient, flags,
                 out, back):
    """Primary and secondary colours of vertex i (spec 2.14.1, pipeline/lighting.py).

    Writes ``out[i, 0:8]`` (front) and, with two-sided lighting, ``back[i, 0:8]``.
    """
    nx, ny, nz = _normal32(rec, i, nm, flags, rescale)
    vx = np.float32(eye[i, 0])
    vy = np.float32(eye[i, 1])
    vz = np.float32(eye[i, 2])
    nfaces = 2 if flags[LG_TWO_SIDE] else 1
    for side in range(nfaces):
        dst = out if side == 0 else back
        p0, p1, p2, alpha, s0, s1, s2 = light_point(
            nx, ny, nz, vx, vy, vz, rec[i, R_COLOR], rec[i, R_COLOR + 1], rec[i, R_COLOR + 2],
            rec[i, R_COLOR + 3], side, lights_f, lights_i, mats, model_ambient, flags)
        dst[i, 0] = p0
        dst[i, 1] = p1
        dst[i, 2] = p2
        dst[i, 3] = alpha
        dst[i, 4] = s0
        dst[i, 5] = s1
        dst[i, 6] = s2
        dst[i, 7] = _F1


@njit(cache=True, inline="always")
def light_point(nx, ny, nz, vx, vy, vz, c0, c1, c2, c3, side, lights_f, lights_i, mats,
                model_ambient, flags):
    """The lighting equation (spec 2.14.1) at one point, float32, as Mesa's
    fixed-function vertex program computes it.

    (nx, ny, nz) is the eye normal, (vx, vy, vz) the eye position, (c0..c3)
    the current colour (the material where colour material tracks it),
    ``side`` 0 for the front material, 1 for the back one (the normal is
    then negated).  Returns the clamped primary colour (r, g, b, a) and
    secondary (r, g, b): the specular term with SEPARATE_SPECULAR_COLOR, else 0.
    The per-vertex stage and per-fragment lighting (kernels/perpixel.py)
    share it.
    """
    ex = _F0
    ey = _F0
    ez = _F0
    if flags[LG_LOCAL_VIEWER]:
        r = _F1 / np.sqrt(vx * vx + vy * vy + vz * vz)
        ex = vx * r
        ey = vy * r
        ez = vz * r
    separate = flags[LG_SEPARATE_SPECULAR] != 0
    # Per-face material: the vertex colour where colour material tracks it.
    tb = LG_TRACK + 4 * side
    p0 = _F0
    p1 = _F0
    p2 = _F0
    s0 = _F0
    s1 = _F0
    s2 = _F0
    for c in range(3):
        cc = c0 if c == 0 else (c1 if c == 1 else c2)
        em = cc if flags[tb] else mats[side, MF_EMISSION + c]
        am = cc if flags[tb + 1] else mats[side, MF_AMBIENT + c]
        v = em + am * model_ambient[c]
        if c == 0:
            p0 = v
        elif c == 1:
            p1 = v
        else:
            p2 = v
    alpha = c3 if flags[tb + 2] else mats[side, MF_DIFFUSE + 3]
    shin = mats[side, MF_SHININESS]
    sign = _F1 if side == 0 else np.float32(-1.0)
    for li in range(flags[LG_NLIGHTS]):
        lf = lights_f[li]
        # VP, its half vector and the attenuation x spot factor (_light_geometry).
        if lights_i[li, LI_DIRECTIONAL]:
            px = lf[LF_VP]
            py = lf[LF_VP + 1]
            pz = lf[LF_VP + 2]
            dist = _F0
        else:
            w = lf[LF_POSITION + 3]
            px = lf[LF_POSITION] / w - vx
            py = lf[LF_POSITION + 1] / w - vy
            pz = lf[LF_POSITION + 2] / w - vz
            dist = _F1 / np.sqrt(px * px + py * py + pz * pz)
            px = px * dist
            py = py * dist
            pz = pz * dist
        has_scale = False
        scale = _F1
        if lights_i[li, LI_SPOT]:
            sd = -(px * lf[LF_SPOT_DIR] + py * lf[LF_SPOT_DIR + 1] + pz * lf[LF_SPOT_DIR + 2])
            if sd > lf[LF_COS_CUT]:
                scale = np.power(sd, lf[LF_SPOT_EXP])
            else:
                scale = _F0
            has_scale = True
        if lights_i[li, LI_ATTEN]:
            d = _F1 / dist
            att = _F1 / (lf[LF_ATTEN] + lf[LF_ATTEN + 1] * d + lf[LF_ATTEN + 2] * d * d)
            scale = att if not has_scale else att * scale
            has_scale = True
        if flags[LG_LOCAL_VIEWER]:
            hx = px - ex
            hy = py - ey
            hz = pz - ez
            r = _F1 / np.sqrt(hx * hx + hy * hy + hz * hz)
            hx = hx * r
            hy = hy * r
            hz = hz * r
        elif lights_i[li, LI_DIRECTIONAL]:
            hx = lf[LF_HALF]
            hy = lf[LF_HALF + 1]
            hz = lf[LF_HALF + 2]
        else:
            hx = px + _F0
            hy = py + _F0
            hz = pz + _F1
            r = _F1 / np.sqrt(hx * hx + hy * hy + hz * hz)
            hx = hx * r
            hy = hy * r
            hz = hz * r
        ndl = sign * (nx * px + ny * py + nz * pz)
        ndh = sign * (nx * hx + ny * hy + nz * hz)
        diff = _maximum(ndl, _F0)
        spec = np.power(_maximum(ndh, _F0), shin) if ndl > _F0 else _F0
        for c in range(3):
            cc = c0 if c == 0 else (c1 if c == 1 else c2)
            am = cc if flags[tb + 1] else mats[side, MF_AMBIENT + c]
            dm = cc if flags[tb + 2] else mats[side, MF_DIFFUSE + c]
            sm = cc if flags[tb + 3] else mats[side, MF_SPECULAR + c]
            amb = am * lf[LF_AMBIENT + c]
            dif = diff * (dm * lf[LF_DIFFUSE + c])
            spt = spec * (sm * lf[LF_SPECULAR + c])
            if has_scale:
                amb = amb * scale
                dif = dif * scale
                spt = spt * scale
            if c == 0:
                p0 = p0 + (amb + dif)
                if separate:
                    s0 = s0 + spt
                else:
                    p0 = p0 + spt
            elif c == 1:
                p1 = p1 + (amb + dif)
                if separate:
                    s1 = s1 + spt
                else:
                    p1 = p1 + spt
            else:
                p2 = p2 + (amb + dif)
                if separate:
                    s2 = s2 + spt
                else:
                    p2 = p2 + spt
    if not separate:
        return (_lit_clamp(p0), _lit_clamp(p1), _lit_clamp(p2), _lit_clamp(alpha),
                _F0, _F0, _F0)             # SINGLE_COLOR: the secondary colour is 0
    return (_lit_clamp(p0), _lit_clamp(p1), _lit_clamp(p2), _lit_clamp(alpha),
            _lit_clamp(s0), _lit_clamp(s1), _lit_clamp(s2))


@njit(cache=True, error_model="numpy")
def texgen_normal(n0, n1, n2, nm3, flags, rescale64):
    """Eye normal as texgen sees it (Mesa get_transformed_normal), float64:
    n M3^-1, normalised with GL_NORMALIZE, else rescaled with GL_RESCALE_NORMAL."""
    o0 = n0 * nm3[0, 0] + n1 * nm3[1, 0] + n2 * nm3[2, 0]
    o1 = n0 * nm3[0, 1] + n1 * nm3[1, 1] + n2 * nm3[2, 1]
    o2 = n0 * nm3[0, 2] + n1 * nm3[1, 2] + n2 * nm3[2, 2]
    if flags[LG_NORMALIZE]:
        # NumPy's float64 einsum sums three products as (p0 + p2) + p1.
        s = np.sqrt((o0 * o0 + o2 * o2) + o1 * o1)
        o0 = o0 / s
        o1 = o1 / s
        o2 = o2 / s
    elif flags[LG_RESCALE]:
        o0 = o0 * rescale64
        o1 = o1 * rescale64
        o2 = o2 * rescale64
    return o0, o1, o2


@njit(cache=True, error_model="numpy")
def reflect(e0, e1, e2, nx, ny, nz):
    """r = u - 2 (n . u) n with u = normalize(eye xyz) (spec 2.11.4, eq. 2.7)."""
    ln = np.sqrt((e0 * e0 + e2 * e2) + e1 * e1)
    u0 = e0 / ln
    u1 = e1 / ln
    u2 = e2 / ln
    nu = (nx * u0 + nz * u2) + ny * u1
    return u0 - 2.0 * nu * nx, u1 - 2.0 * nu * ny, u2 - 2.0 * nu * nz


@njit(cache=True, error_model="numpy")
def sphere_coords(rx, ry, rz):
    """SPHERE_MAP (s, t) of a reflection vector (spec 2.11.4, eq. 2.8):
    m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx/m + 1/2, t = ry/m + 1/2."""
    mm = 2.0 * np.sqrt(rx * rx + ry * ry + (rz + 1.0) * (rz + 1.0))
    inv_m = 1.0 / mm
    return rx * inv_m + 0.5, ry * inv_m + 0.5


@njit(cache=True, error_model="numpy", **INTERNAL)
def _needs(modes):
    """(normals needed, reflection needed) for the texgen modes of every unit."""
    need_n = False
    need_r = False
    for u in range(modes.shape[0]):
        for j in range(4):
            m = modes[u, j]
            if m == TG_SPHERE_MAP or m == TG_REFLECTION_MAP or m == TG_NORMAL_MAP:
                need_n = True
            if m == TG_SPHERE_MAP or m == TG_REFLECTION_MAP:
                need_r = True
    return need_n, need_r


@njit(cache=True, inline="always")
def texgen_unit(t, modes, obj_planes, eye_planes, u, pos, eye, i, nrm, refl, sph):
    """Unit u's (s, t, r, q) with generation applied (spec 2.11.4), in place in ``t``
    (float64 (4,)): OBJECT_LINEAR p_o . object position, EYE_LINEAR p_e' . eye
    position, SPHERE_MAP, REFLECTION_MAP r, NORMAL_MAP n (zero past their coordinates).
    Indexes the units' arrays rather than taking views of them: a view per vertex
    costs reference counting."""
    for j in range(4):
        m = modes[u, j]
        if m < 0:
            continue
        if m == TG_OBJECT_LINEAR:
            t[j] = _mv3(obj_planes, u, pos[i, 0], pos[i, 1], pos[i, 2], pos[i, 3], j)
        elif m == TG_EYE_LINEAR:
            t[j] = _mv3(eye_planes, u, eye[i, 0], eye[i, 1], eye[i, 2], eye[i, 3], j)
        elif m == TG_SPHERE_MAP:
            t[j] = sph[j] if j < 2 else 0.0
        elif m == TG_REFLECTION_MAP:
            t[j] = refl[j] if j < 3 else 0.0
        else:
            t[j] = nrm[j] if j < 3 else 0.0


@njit(cache=True, error_model="numpy")
def texgen_pass(rec, pos, eye, unit_cols, modes, obj_planes, eye_planes, tex_mats, nm3,
                flags, rescale64, out):
    """Texture coordinates of every vertex for every used unit (spec 2.11.4): texgen
    where enabled, then the unit's texture matrix; written to ``out[:, V_TEX0 + 4u:]``.
    One loop over the batch: called per vertex it cost eight times as much.
    Only batches with texgen on call it (through :data:`TEXGEN_PASS`)."""
    need_n, need_r = _needs(modes)
    nrm = np.zeros(3, np.float64)
    refl = np.zeros(3, np.float64)
    sph = np.zeros(2, np.float64)
    t = np.empty(4, np.float64)
    for i in range(rec.shape[0]):
        if need_n:
            nrm[0], nrm[1], nrm[2] = texgen_normal(np.float64(rec[i, R_NORMAL]),
                                                   np.float64(rec[i, R_NORMAL + 1]),
                                                   np.float64(rec[i, R_NORMAL + 2]), nm3, flags,
                                                   rescale64)
        if need_r:
            refl[0], refl[1], refl[2] = reflect(eye[i, 0], eye[i, 1], eye[i, 2], nrm[0], nrm[1],
                                                nrm[2])
            sph[0], sph[1] = sphere_coords(refl[0], refl[1], refl[2])
        for u in range(unit_cols.shape[0]):
            col = unit_cols[u]
            for j in range(4):
                t[j] = np.float64(rec[i, col + j])
            texgen_unit(t, modes, obj_planes, eye_planes, u, pos, eye, i, nrm, refl, sph)
            base = V_TEX0 + 4 * u
            for j in range(4):
                out[i, base + j] = np.float32(_mv3(tex_mats, u, t[0], t[1], t[2], t[3], j))


#: :func:`texgen_pass` is called through its address, so a program that never
#: generates texture coordinates never compiles texgen (kernels/link.py).
TEXGEN_PASS = KernelSignature.parse("texgen", (
    "none(float32[:, ::1], float64[:, ::1], float64[:, ::1], int64[::1], int64[:, ::1], "
    "float64[:, :, ::1], float64[:, :, ::1], float64[:, :, ::1], float64[:, ::1], int64[::1], "
    "float64, float32[:, ::1])"))
_texgen_pass = TEXGEN_PASS.call


@njit(cache=True, error_model="numpy", **INTERNAL)
def _texture_matrix_pass(rec, unit_cols, tex_mats, out):
    """Texture coordinates without texgen: each unit's current coordinates through
    its texture matrix (spec 2.11.4), as :func:`texgen_pass` computes them."""
    for i in range(rec.shape[0]):
        for u in range(unit_cols.shape[0]):
            col = unit_cols[u]
            t0 = np.float64(rec[i, col])
            t1 = np.float64(rec[i, col + 1])
            t2 = np.float64(rec[i, col + 2])
            t3 = np.float64(rec[i, col + 3])
            base = V_TEX0 + 4 * u
            for j in range(4):
                out[i, base + j] = np.float32(_mv3(tex_mats, u, t0, t1, t2, t3, j))


@njit(cache=True, error_model="numpy")
def light_pass(rec, eye, nm, rescale, lights_f, lights_i, mats, model_ambient, flags, attrs,
               back, c0):
    """Light every vertex (spec 2.14): colours into ``attrs`` (and ``back``, two-sided);
    with per-fragment lighting, also its varyings from column ``c0``
    (:func:`lighting_varyings`)."""
    for i in range(rec.shape[0]):
        light_vertex(rec, i, eye, nm, rescale, lights_f, lights_i, mats, model_ambient, flags,
                     attrs, back)
    if flags[LG_PER_FRAGMENT] != 0:
        lighting_varyings(rec, eye, nm, rescale, flags, c0, attrs, back)


#: :func:`light_pass` is called through its address, so a program that never
#: lights never compiles lighting (kernels/link.py).
LIGHT_PASS = KernelSignature.parse("lighting", (
    "none(float32[:, ::1], float64[:, ::1], float32[:, ::1], float32, float32[:, ::1], "
    "int64[:, ::1], float32[:, ::1], float32[::1], int64[::1], float32[:, ::1], "
    "float32[:, ::1], int64)"))
_light_pass = LIGHT_PASS.call


@njit(cache=True, error_model="numpy")
def vertex_stage(pos, rec, mv, proj, nm, rescale, nm3, rescale64, lights_f, lights_i, mats,
                 model_ambient, flags, unit_cols, modes, obj_planes, eye_planes, tex_mats,
                 lighter, texgener):
    """Clip coordinates and varyings of every vertex of a batch.

    Returns ``(clip, attrs, back)``: clip float64 (n, 4); attrs float32
    (n, 9 + 4 U) in VaryingLayout; back float32 (n, 8) (the back-face
    colours, rows only filled with two-sided lighting).  ``lighter`` is the
    entry point of :func:`light_pass` (:data:`LIGHT_PASS`; only called, and
    only needed, when lighting is on), ``texgener`` that of :func:`texgen_pass`
    (:data:`TEXGEN_PASS`; when a unit generates coordinates).
    """
    n = pos.shape[0]
    eye = np.empty((n, 4), np.float64)
    clip = np.empty((n, 4), np.float64)
    transform(pos, mv, proj, eye, clip)
    nu = unit_cols.shape[0]
    per_fragment = flags[LG_ON] != 0 and flags[LG_PER_FRAGMENT] != 0
    k = V_TEX0 + 4 * nu + (LIGHTING_WIDTH if per_fragment else 0)
    distance = flags[LG_POINT_DISTANCE] != 0
    attrs = np.empty((n, k + (1 if distance else 0)), np.float32)
    if distance:
        # The eye distance point parameters attenuate by: |z_eye|, as Mesa's
        # fixed-function vertex program takes it (ffvertex_prog build_atten_pointsize).
        for i in range(n):
            attrs[i, k] = np.float32(abs(eye[i, 2]))
    two = flags[LG_ON] != 0 and flags[LG_TWO_SIDE] != 0
    back = np.empty((n if two else 0, 8), np.float32)
    if flags[LG_ON]:
        # Lit per vertex even when lit per fragment too: points' raster colours
        # and pixel rectangles take the vertex colour (spec 2.13).
        _light_pass(lighter)(rec, eye, nm, rescale, lights_f, lights_i, mats, model_ambient,
                             flags, attrs, back, np.int64(V_TEX0 + 4 * nu))
    for i in range(n):
        if not flags[LG_ON]:
            # Lighting off: the current colours, clamped (spec 2.14.6).
            for c in range(8):
                attrs[i, c] = _clamp01_np(rec[i, c])
        # Fog coordinate (spec 3.10): Mesa uses the eye-space |z| per vertex, not
        # divided by w (ffvertex_prog's FDM_EYE_PLANE_ABS: |z_eye| of the DP4).
        if flags[LG_FOG_COORD]:
            attrs[i, V_FOG] = rec[i, R_FOG]
        else:
            attrs[i, V_FOG] = np.float32(abs(eye[i, 2]))
    if nu:
        texgen = False
        for u in range(nu):
            for j in range(4):
                texgen = texgen or modes[u, j] >= 0
        if texgen:
            _texgen_pass(texgener)(rec, pos, eye, unit_cols, modes, obj_planes, eye_planes,
                                   tex_mats, nm3, flags, rescale64, attrs)
        else:
            _texture_matrix_pass(rec, unit_cols, tex_mats, attrs)
    return clip, attrs, back


@njit(cache=True, error_model="numpy", **INTERNAL)
def lighting_varyings(rec, eye, nm, rescale, flags, c0, attrs, back):
    """The varyings per-fragment lighting interpolates (kernels/perpixel.py), from
    column ``c0``: eye position (x, y, z, 1), eye normal (as per-vertex lighting
    sees it), the current colour.  Under two-sided lighting the back rows'
    secondary alpha is -1: the triangle stage swaps them in for back faces,
    which tells the fragment its facing."""
    two = back.shape[0] == rec.shape[0]
    for i in range(rec.shape[0]):
        nx, ny, nz = _normal32(rec, i, nm, flags, rescale)
        attrs[i, c0] = np.float32(eye[i, 0])
        attrs[i, c0 + 1] = np.float32(eye[i, 1])
        attrs[i, c0 + 2] = np.float32(eye[i, 2])
        attrs[i, c0 + 3] = _F1
        attrs[i, c0 + 4] = nx
        attrs[i, c0 + 5] = ny
        attrs[i, c0 + 6] = nz
        for c in range(4):
            attrs[i, c0 + 7 + c] = rec[i, R_COLOR + c]
        if two:
            back[i, 7] = np.float32(-1.0)


@njit(cache=True, error_model="numpy")
def light_stream(rec, eye, nm, rescale, lights_f, lights_i, mats, model_ambient, flags):
    """light_vertex over every vertex: front and back colours, float32 (n, 8) each
    (pipeline/lighting.light_vertices)."""
    n = rec.shape[0]
    front = np.empty((n, 8), np.float32)
    back = np.empty((n, 8), np.float32)
    for i in range(n):
        light_vertex(rec, i, eye, nm, rescale, lights_f, lights_i, mats, model_ambient, flags,
                     front, back)
    return front, back


@njit(cache=True, error_model="numpy")
def normal_stream(rec, nm, flags, rescale):
    """Eye normals as the lighting sees them, float32 (n, 3) (pipeline/lighting.eye_normals)."""
    out = np.empty((rec.shape[0], 3), np.float32)
    for i in range(rec.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _normal32(rec, i, nm, flags, rescale)
    return out


@njit(cache=True, error_model="numpy")
def texgen_stream(tc, pos, eye, normals, modes_u, obj_u, eye_u, nm3, flags, rescale64):
    """texgen_unit over every vertex, float64 (n, 4) before the texture matrix
    (pipeline/texgen.generate_texcoords)."""
    n = tc.shape[0]
    out = np.empty((n, 4), np.float64)
    one = modes_u.reshape(1, 4)
    obj_one = obj_u.reshape(1, 4, 4)
    eye_one = eye_u.reshape(1, 4, 4)
    need_n, need_r = _needs(one)
    nrm = np.zeros(3, np.float64)
    refl = np.zeros(3, np.float64)
    sph = np.zeros(2, np.float64)
    t = np.empty(4, np.float64)
    for i in range(n):
        if need_n:
            nrm[0], nrm[1], nrm[2] = texgen_normal(normals[i, 0], normals[i, 1], normals[i, 2],
                                                   nm3, flags, rescale64)
        if need_r:
            refl[0], refl[1], refl[2] = reflect(eye[i, 0], eye[i, 1], eye[i, 2], nrm[0], nrm[1],
                                                nrm[2])
            sph[0], sph[1] = sphere_coords(refl[0], refl[1], refl[2])
        for j in range(4):
            t[j] = tc[i, j]
        texgen_unit(t, one, obj_one, eye_one, 0, pos, eye, i, nrm, refl, sph)
        for j in range(4):
            out[i, j] = t[j]
    return out


@njit(cache=True, error_model="numpy")
def texgen_normal_stream(normals, nm3, flags, rescale64):
    """texgen_normal over every vertex, float64 (n, 3)."""
    out = np.empty((normals.shape[0], 3), np.float64)
    for i in range(normals.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = texgen_normal(normals[i, 0], normals[i, 1],
                                                        normals[i, 2], nm3, flags, rescale64)
    return out


@njit(cache=True, error_model="numpy")
def reflect_stream(eye, normals):
    """reflect over every vertex, float64 (n, 3)."""
    out = np.empty((eye.shape[0], 3), np.float64)
    for i in range(eye.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = reflect(eye[i, 0], eye[i, 1], eye[i, 2], normals[i, 0],
                                                  normals[i, 1], normals[i, 2])
    return out


@njit(cache=True, error_model="numpy")
def sphere_stream(r):
    """sphere_coords over every reflection vector, float64 (n, 2)."""
    out = np.empty((r.shape[0], 2), np.float64)
    for i in range(r.shape[0]):
        out[i, 0], out[i, 1] = sphere_coords(r[i, 0], r[i, 1], r[i, 2])
    return out
