"""Fixed-function lighting, per vertex (spec 2.14.1), as Mesa computes it.

Conformance target: Mesa's fixed-function vertex program
(``src/mesa/main/ffvertex_prog.c``, ``build_lighting``) with the light and
material constants of ``src/mesa/main/light.c`` / ``prog_statevars.c``:

* **Normal** (spec 2.11.3): n_eye = n M^-1 (upper 3x3 of the inverse of the
  4x4 modelview), then GL_NORMALIZE (n / |n|) or, if only
  GL_RESCALE_NORMAL is on, n * f with f = 1 / |third row of M^-1|.
* **Direction to the light** VP: for a directional light (w = 0) the
  normalised eye position of the light; for a positional one P/w - V
  normalised, V being the eye-space vertex with its w ignored (Mesa).
* **Attenuation** (positional lights only) 1 / (k0 + k1 d + k2 d^2); the
  **spotlight** factor, for cutoff != 180 (also for directional lights), is
  (-VP . s)^e when -VP . s > cos(cutoff) (cos clamped at 0, strict compare),
  else 0.  Both scale the ambient, diffuse and specular terms.
* **Half vector**: local viewer normalize(VP - V/|V|); infinite viewer
  normalize(VP + (0, 0, 1)) (for a directional light the constant
  normalize(normalize(P) + (0, 0, 1))).
* **Colour**: e_cm + a_cm a_cs + sum(att spot (a_cm a_cl + max(n.VP, 0) d_cm
  d_cl + f (max(n.h, 0))^s s_cm s_cl)) with f = 1 only when n.VP > 0;
  alpha = the diffuse material alpha.  SEPARATE_SPECULAR_COLOR moves the
  specular sum into the secondary colour; with SINGLE_COLOR the secondary
  colour is 0.  Results are clamped to [0, 1] per vertex (Mesa's vertex colour
  clamp), before interpolation.
* **Two-sided lighting**: the back colours use the negated normal and the back
  material (Mesa negates n.VP and n.h, which is the same thing).
* **Colour material** (spec 2.14.3): a tracked material property is the
  per-vertex colour (unclamped, as Mesa reads the colour attribute).

Deliberate deviations, all edge cases: pow(0, 0) is 1 (the spec's value;
gallivm's exp2(log2) form may give NaN there), and a zero normal under
GL_NORMALIZE gives NaN terms, which the final clamp turns into 0.
Arithmetic is float32 throughout, like Mesa's vertex shader, so values at a
spot cone edge or at n.VP = 0 fall on the same side as Mesa's.  The front
end computes this per vertex in kernels/vertex.py; :func:`light_vertices`
runs that kernel on its own.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .linalg import safe_inverse

_F = np.float32

#: Indices of the colour-material flags: (emission, ambient, diffuse, specular).
EMISSION, AMBIENT, DIFFUSE, SPECULAR = 0, 1, 2, 3


@dataclass(frozen=True)
class LightSource:
    """One enabled light, in eye coordinates (spec 2.14.2, table 2.11).

    Attributes
    ----------
    ambient, diffuse, specular : tuple of 4 float
        a_cl, d_cl, s_cl.
    position : tuple of 4 float
        P_pl in eye coordinates (transformed when glLight was called).
    spot_direction : tuple of 3 float
        s_dl in eye coordinates (not normalised).
    spot_exponent, spot_cutoff : float
        s_rl and c_rl in degrees (180 = no spotlight).
    attenuation : tuple of 3 float
        k0, k1, k2.
    """

    ambient: tuple = (0.0, 0.0, 0.0, 1.0)
    diffuse: tuple = (1.0, 1.0, 1.0, 1.0)
    specular: tuple = (1.0, 1.0, 1.0, 1.0)
    position: tuple = (0.0, 0.0, 1.0, 0.0)
    spot_direction: tuple = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: tuple = (1.0, 0.0, 0.0)


@dataclass(frozen=True)
class Material:
    """One face's material (spec 2.14.2, table 2.11)."""

    ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8, 1.0)
    specular: tuple = (0.0, 0.0, 0.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0, 1.0)
    shininess: float = 0.0


@dataclass(frozen=True)
class LightingParams:
    """Everything the lighting stage needs for one draw.

    Attributes
    ----------
    lights : tuple of LightSource
        The enabled lights, in light-number order.
    front, back : Material
        Front and back materials.
    model_ambient : tuple of 4 float
        a_cs, GL_LIGHT_MODEL_AMBIENT.
    local_viewer, two_side, separate_specular : bool
        GL_LIGHT_MODEL_LOCAL_VIEWER, _TWO_SIDE, and COLOR_CONTROL ==
        SEPARATE_SPECULAR_COLOR.
    normalize, rescale_normal : bool
        GL_NORMALIZE and GL_RESCALE_NORMAL (spec 2.11.3).
    color_material : tuple of two 4-tuples of bool
        For (front, back): which of (emission, ambient, diffuse, specular)
        follow the vertex colour; all False when GL_COLOR_MATERIAL is off.
    per_fragment : bool
        GL_PER_FRAGMENT_LIGHTING_TEXGL: evaluate the equation per fragment
        with the interpolated, normalised normal (kernels/perpixel.py).
    """

    lights: tuple = ()
    front: Material = field(default_factory=Material)
    back: Material = field(default_factory=Material)
    model_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    separate_specular: bool = False
    normalize: bool = False
    rescale_normal: bool = False
    color_material: tuple = ((False,) * 4, (False,) * 4)
    per_fragment: bool = False


@dataclass
class LitColors:
    """Per-vertex lighting results, float32 (n, 4) in [0, 1].

    ``back_primary``/``back_secondary`` are None unless two-sided lighting is on.
    """

    primary: np.ndarray
    secondary: np.ndarray
    back_primary: np.ndarray | None = None
    back_secondary: np.ndarray | None = None


def _normalize3(v):
    v = np.asarray(v, _F)
    with np.errstate(all="ignore"):
        return (v / np.sqrt(np.dot(v, v))).astype(_F)


def _records(n, normals=None, colors=None):
    """The VertexRecord columns the lighting kernel reads (colour, normal)."""
    from .kernels import vertex as V

    rec = np.zeros((n, V.R_TEX0), _F)
    if colors is not None:
        rec[:, V.R_COLOR:V.R_COLOR + 4] = colors
    if normals is not None:
        rec[:, V.R_NORMAL:V.R_NORMAL + 3] = normals
    return rec


def _normal_matrix(modelview, inv=None):
    """The lighting's normal matrix (upper 3x3 of M^-1, float32) and GL_RESCALE_NORMAL's
    factor; ``inv``: ``safe_inverse(modelview)`` when the caller has it."""
    if inv is None:
        inv = safe_inverse(modelview)
    # f = 1 / sqrt(m31^2 + m32^2 + m33^2) of M^-1 (spec 2.11.3; Mesa
    # update_modelview_scale, which also treats a tiny row as 1).
    f = float(inv[2, 0] ** 2 + inv[2, 1] ** 2 + inv[2, 2] ** 2)
    rescale = _F(1.0 / np.sqrt(f if f >= 1e-12 else 1.0))
    return np.ascontiguousarray(inv[:3, :3].astype(_F)), rescale


def eye_normals(modelview: np.ndarray, normals: np.ndarray, normalize: bool = False,
                rescale: bool = False) -> np.ndarray:
    """Eye-space normals (spec 2.11.3), float32 (n, 3).

    Parameters
    ----------
    modelview : ndarray (4, 4)
        The modelview matrix of the draw.
    normals : ndarray (n, 3)
        Object-space normals.
    normalize, rescale : bool
        GL_NORMALIZE (takes precedence) and GL_RESCALE_NORMAL.

    Returns
    -------
    ndarray (n, 3) float32
        n M^-1 (row vector times the inverse; Mesa: inverse-transpose times
        n), normalised or rescaled as asked.
    """
    from .kernels import vertex as V

    normals = np.asarray(normals, _F).reshape(-1, 3)
    nm, f = _normal_matrix(np.asarray(modelview, np.float64))
    flags = np.zeros(V.LFLAGS, np.int64)
    flags[V.LG_NORMALIZE] = bool(normalize)
    flags[V.LG_RESCALE] = bool(rescale)
    with np.errstate(all="ignore"):
        return V.normal_stream(_records(normals.shape[0], normals), nm, flags, f)


def light_vertices(params: LightingParams, eye: np.ndarray, normals: np.ndarray,
                   colors: np.ndarray, modelview: np.ndarray) -> LitColors:
    """Lit primary and secondary colours of a batch of vertices (spec 2.14.1).

    The front end's kernel (kernels/vertex.py ``light_vertex``), run on its own.

    Parameters
    ----------
    params : LightingParams
        Lights, materials and light model of the draw.
    eye : ndarray (n, 4)
        Eye-space vertex positions.
    normals : ndarray (n, 3)
        Object-space normals (the current normal per vertex).
    colors : ndarray (n, 4)
        Vertex colours, used by colour material.
    modelview : ndarray (4, 4)
        Transforms the normals (spec 2.11.3).

    Returns
    -------
    LitColors
        Front (and, with two-sided lighting, back) primary and secondary
        colours, float32 (n, 4), clamped to [0, 1].
    """
    from .kernels import vertex as V

    eye = np.ascontiguousarray(eye, np.float64).reshape(-1, 4)
    n = eye.shape[0]
    rec = _records(n, np.asarray(normals, _F).reshape(n, 3), np.asarray(colors, _F).reshape(n, 4))
    nm, f = _normal_matrix(np.asarray(modelview, np.float64))
    lights_f, lights_i, mats, ambient, flags = pack_lighting(params)
    flags[V.LG_NORMALIZE] = params.normalize
    flags[V.LG_RESCALE] = params.rescale_normal and not params.normalize
    with np.errstate(all="ignore"):
        front, back = V.light_stream(rec, eye, nm, f, lights_f, lights_i, mats, ambient, flags)
    if not params.two_side:
        return LitColors(front[:, :4].copy(), front[:, 4:].copy())
    return LitColors(front[:, :4].copy(), front[:, 4:].copy(), back[:, :4].copy(),
                     back[:, 4:].copy())


def pack_lighting(params: LightingParams | None):
    """The lighting constants of the front-end kernel (kernels/vertex.py LF_* / LI_* / MF_* / LG_*).

    What a light contributes independently of the vertex -- the direction and
    half vector of a directional light, the normalised spot direction, the
    cutoff's cosine -- is computed here with the same expressions
    :func:`light_vertices` uses.

    Returns
    -------
    (lights_f, lights_i, mats, model_ambient, flags)
        float32 (nl, LIGHT_F), int64 (nl, LIGHT_I), float32 (2, MAT_F),
        float32 (4,), int64 (LFLAGS,).  With ``params`` None (lighting off)
        the flags say so and the rest is empty.
    """
    from .kernels import vertex as V

    flags = np.zeros(V.LFLAGS, np.int64)
    mats = np.zeros((2, V.MAT_F), _F)
    if params is None:
        return (np.zeros((0, V.LIGHT_F), _F), np.zeros((0, V.LIGHT_I), np.int64), mats,
                np.zeros(4, _F), flags)
    nl = len(params.lights)
    lf = np.zeros((nl, V.LIGHT_F), _F)
    li = np.zeros((nl, V.LIGHT_I), np.int64)
    for i, light in enumerate(params.lights):
        pos = np.asarray(light.position, _F)
        lf[i, V.LF_AMBIENT:V.LF_AMBIENT + 4] = light.ambient
        lf[i, V.LF_DIFFUSE:V.LF_DIFFUSE + 4] = light.diffuse
        lf[i, V.LF_SPECULAR:V.LF_SPECULAR + 4] = light.specular
        lf[i, V.LF_POSITION:V.LF_POSITION + 4] = pos
        if pos[3] == 0.0:
            li[i, V.LI_DIRECTIONAL] = 1
            vp = _normalize3(pos[:3])
            lf[i, V.LF_VP:V.LF_VP + 3] = vp
            lf[i, V.LF_HALF:V.LF_HALF + 3] = _normalize3(vp + np.array([0.0, 0.0, 1.0], _F))
        if light.spot_cutoff != 180.0:
            li[i, V.LI_SPOT] = 1
            lf[i, V.LF_SPOT_DIR:V.LF_SPOT_DIR + 3] = _normalize3(light.spot_direction)
            lf[i, V.LF_SPOT_EXP] = _F(light.spot_exponent)
            lf[i, V.LF_COS_CUT] = _F(max(np.cos(_F(light.spot_cutoff) * np.pi / 180.0), 0.0))
        k = tuple(float(v) for v in light.attenuation)
        if pos[3] != 0.0 and k != (1.0, 0.0, 0.0):
            li[i, V.LI_ATTEN] = 1
            lf[i, V.LF_ATTEN:V.LF_ATTEN + 3] = [_F(v) for v in k]
    for side, mat in enumerate((params.front, params.back)):
        mats[side, V.MF_AMBIENT:V.MF_AMBIENT + 4] = mat.ambient
        mats[side, V.MF_DIFFUSE:V.MF_DIFFUSE + 4] = mat.diffuse
        mats[side, V.MF_SPECULAR:V.MF_SPECULAR + 4] = mat.specular
        mats[side, V.MF_EMISSION:V.MF_EMISSION + 4] = mat.emission
        mats[side, V.MF_SHININESS] = _F(min(max(mat.shininess, -128.0), 128.0))   # Mesa's LIT clamp
    flags[V.LG_ON] = 1
    flags[V.LG_LOCAL_VIEWER] = params.local_viewer
    flags[V.LG_TWO_SIDE] = params.two_side
    flags[V.LG_SEPARATE_SPECULAR] = params.separate_specular
    flags[V.LG_NLIGHTS] = nl
    flags[V.LG_PER_FRAGMENT] = params.per_fragment
    flags[V.LG_TRACK:V.LG_TRACK + 8] = [bool(t) for face in params.color_material for t in face]
    return lf, li, mats, np.asarray(params.model_ambient, _F), flags
