"""Texture environments and combiners (spec 3.8.13).

One general mechanism, as in Mesa: the legacy modes (REPLACE, MODULATE,
DECAL, BLEND, ADD) are lowered to COMBINE state by :func:`lower_legacy_env`
exactly as Mesa's texstate.c ``calculate_derived_texenv`` does, and
:func:`texture_environment` runs the combiners of all units in one Numba
kernel (``texgl/pipeline/kernels/combine.py``), the one the tile kernel runs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from texgl.pipeline.kernels import combine as K
from texgl.pipeline.modes import (
    BaseFormat,
    CombineFunc,
    CombineOperand,
    CombineSource,
    EnvMode,
)

_S = CombineSource
_O = CombineOperand
_F = CombineFunc

_ALPHA_FUNCS = (_F.REPLACE, _F.MODULATE, _F.ADD, _F.ADD_SIGNED, _F.INTERPOLATE, _F.SUBTRACT)


def _source_code(src) -> int:
    """Kernel code of a source: the enum value, TEXTURE0 + n for unit n."""
    v = int(src)
    if v < 0:
        raise ValueError(f"invalid combiner source {src!r}")
    return v


@dataclass(frozen=True)
class CombineParams:
    """GL_COMBINE state of one texture unit (spec 3.8.13, tables 3.20-3.22).

    Attributes
    ----------
    rgb_func, alpha_func : CombineFunc
        COMBINE_RGB / COMBINE_ALPHA.  ``alpha_func`` cannot be a DOT3 token.
    rgb_sources : tuple of 3
        SOURCEn_RGB: a CombineSource, or ``CombineSource.TEXTURE0 + n`` (an
        int) for texture unit n.
    rgb_operands : tuple of 3 CombineOperand
    alpha_sources : tuple of 3
    alpha_operands : tuple of 3 CombineOperand
        SRC_ALPHA or ONE_MINUS_SRC_ALPHA only.
    rgb_scale, alpha_scale : float
        1, 2 or 4.
    normal_map : bool
        GL_NORMAL_MAP_TEXGL (texgl extension): the unit's texel is a
        tangent-space normal for per-fragment lighting, encoded as
        (n + 1) / 2; the unit passes the previous colour on.
    """

    rgb_func: CombineFunc
    alpha_func: CombineFunc
    rgb_sources: tuple
    rgb_operands: tuple
    alpha_sources: tuple
    alpha_operands: tuple
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0
    normal_map: bool = False

    def __post_init__(self):
        object.__setattr__(self, "rgb_func", CombineFunc(self.rgb_func))
        object.__setattr__(self, "alpha_func", CombineFunc(self.alpha_func))
        if self.alpha_func not in _ALPHA_FUNCS:
            raise ValueError(
                f"alpha_func cannot be {self.alpha_func.name.lower()!r}; valid choices are "
                + ", ".join(repr(f.name.lower()) for f in _ALPHA_FUNCS)
            )
        for name in ("rgb_sources", "rgb_operands", "alpha_sources", "alpha_operands"):
            v = tuple(getattr(self, name))
            if len(v) != 3:
                raise ValueError(f"{name} needs 3 entries, got {len(v)}")
            object.__setattr__(self, name, v)
        object.__setattr__(self, "rgb_operands", tuple(_O(o) for o in self.rgb_operands))
        ops = tuple(_O(o) for o in self.alpha_operands)
        if any(o not in (_O.SRC_ALPHA, _O.ONE_MINUS_SRC_ALPHA) for o in ops):
            raise ValueError("alpha operands must be 'src_alpha' or 'one_minus_src_alpha'")
        object.__setattr__(self, "alpha_operands", ops)
        for src in self.rgb_sources + self.alpha_sources:
            _source_code(src)
        for name in ("rgb_scale", "alpha_scale"):
            if float(getattr(self, name)) not in (1.0, 2.0, 4.0):
                raise ValueError(f"{name} must be 1, 2 or 4")


# Mesa's default_combine_state (texstate.c), the starting point of lowering.
_DEFAULT_RGB_SOURCES = (_S.TEXTURE, _S.PREVIOUS, _S.CONSTANT)
_DEFAULT_RGB_OPERANDS = (_O.SRC_COLOR, _O.SRC_COLOR, _O.SRC_ALPHA)
_DEFAULT_ALPHA_SOURCES = (_S.TEXTURE, _S.PREVIOUS, _S.CONSTANT)
_DEFAULT_ALPHA_OPERANDS = (_O.SRC_ALPHA, _O.SRC_ALPHA, _O.SRC_ALPHA)


def lower_legacy_env(mode: EnvMode, base: BaseFormat) -> CombineParams:
    """Rewrite a legacy texture environment as COMBINE state (spec 3.8.13).

    Follows Mesa's ``calculate_derived_texenv`` (src/mesa/main/texstate.c),
    which gives the spec's table 3.18/3.19 results (REFERENCE.md):

    * A base format without alpha (LUMINANCE, RGB) takes alpha from
      PREVIOUS; ALPHA takes its colour from PREVIOUS.
    * DECAL on ALPHA/LUMINANCE/LUMINANCE_ALPHA/INTENSITY is undefined in the
      spec; Mesa passes the incoming colour and alpha through.
    * BLEND interpolates between the env colour (CONSTANT) and the incoming
      colour by the texture colour; INTENSITY blends alpha the same way.
    * ADD adds (clamped by the combiner); INTENSITY also adds alpha.
    * DEPTH_COMPONENT is treated as LUMINANCE (Mesa uses DEPTH_TEXTURE_MODE,
      LUMINANCE by default in GL 1.x).

    Parameters
    ----------
    mode : EnvMode
        REPLACE, MODULATE, DECAL, BLEND or ADD.
    base : BaseFormat
        Base internal format of the unit's texture.

    Returns
    -------
    CombineParams

    Raises
    ------
    ValueError
        For ``EnvMode.COMBINE`` (which has no lowering: use its own state).
    """
    mode = EnvMode(mode)
    base = BaseFormat(base)
    if base == BaseFormat.DEPTH_COMPONENT:
        base = BaseFormat.LUMINANCE
    if mode == EnvMode.COMBINE:
        raise ValueError("EnvMode.COMBINE is already combiner state; nothing to lower")
    if mode == EnvMode.NORMAL_MAP:
        # The texel feeds per-fragment lighting (kernels/perpixel.py); the colour
        # passes through as REPLACE of PREVIOUS.
        return CombineParams(_F.REPLACE, _F.REPLACE, (_S.PREVIOUS,) + _DEFAULT_RGB_SOURCES[1:],
                             _DEFAULT_RGB_OPERANDS, (_S.PREVIOUS,) + _DEFAULT_ALPHA_SOURCES[1:],
                             _DEFAULT_ALPHA_OPERANDS, normal_map=True)
    rgb_src = list(_DEFAULT_RGB_SOURCES)
    rgb_op = list(_DEFAULT_RGB_OPERANDS)
    a_src = list(_DEFAULT_ALPHA_SOURCES)
    a_op = list(_DEFAULT_ALPHA_OPERANDS)

    if base == BaseFormat.ALPHA:
        rgb_src[0] = _S.PREVIOUS
    elif base in (BaseFormat.LUMINANCE, BaseFormat.RGB):
        a_src[0] = _S.PREVIOUS

    if mode in (EnvMode.REPLACE, EnvMode.MODULATE):
        f = _F.REPLACE if mode == EnvMode.REPLACE else _F.MODULATE
        mode_rgb = _F.REPLACE if base == BaseFormat.ALPHA else f
        mode_a = f
    elif mode == EnvMode.DECAL:
        mode_rgb = _F.INTERPOLATE
        mode_a = _F.REPLACE
        a_src[0] = _S.PREVIOUS
        if base in (BaseFormat.ALPHA, BaseFormat.LUMINANCE, BaseFormat.LUMINANCE_ALPHA,
                    BaseFormat.INTENSITY):
            rgb_src[0] = _S.PREVIOUS
        elif base == BaseFormat.RGB:
            mode_rgb = _F.REPLACE
        else:  # RGBA: Ct At + Cf (1 - At)
            rgb_src[2] = _S.TEXTURE
    elif mode == EnvMode.BLEND:
        mode_rgb = _F.INTERPOLATE
        mode_a = _F.MODULATE
        if base == BaseFormat.ALPHA:
            mode_rgb = _F.REPLACE
        else:
            if base == BaseFormat.INTENSITY:
                mode_a = _F.INTERPOLATE
                a_src[0] = _S.CONSTANT
                a_op[2] = _O.SRC_ALPHA
            rgb_src[2] = _S.TEXTURE
            a_src[2] = _S.TEXTURE
            rgb_src[0] = _S.CONSTANT
            rgb_op[2] = _O.SRC_COLOR
    else:  # ADD
        mode_rgb = _F.REPLACE if base == BaseFormat.ALPHA else _F.ADD
        mode_a = _F.ADD if base == BaseFormat.INTENSITY else _F.MODULATE

    # An argument 0 of PREVIOUS means "pass through": Mesa turns it into REPLACE.
    if rgb_src[0] == _S.PREVIOUS:
        mode_rgb = _F.REPLACE
    if a_src[0] == _S.PREVIOUS:
        mode_a = _F.REPLACE
    return CombineParams(mode_rgb, mode_a, tuple(rgb_src), tuple(rgb_op),
                         tuple(a_src), tuple(a_op))


def texture_environment(primary, units) -> np.ndarray:
    """Apply the texture environments of all units in order (spec 3.8.13).

    The renderer's combiner kernel (``kernels.combine.combine_unit``, the one
    the tile kernel runs) over a stream.

    Parameters
    ----------
    primary : array_like of float32, shape (n, 4)
        The incoming fragment colour: Cf of unit 0 and the PRIMARY_COLOR
        source of every unit.
    units : list
        One entry per texture unit, in unit order.  ``None`` is a disabled
        unit (PREVIOUS passes through); otherwise a tuple ``(combine,
        env_color, texel)`` of :class:`CombineParams`, the 4 floats of
        TEXTURE_ENV_COLOR (CONSTANT) and the unit's float32 (n, 4) texels.
        A TEXTUREn source naming a unit without texels reads (0, 0, 0, 0),
        as Mesa's generated fragment program does.

    Returns
    -------
    ndarray of float32, shape (n, 4)
        The colour after the last unit, each unit's result clamped to [0, 1].
    """
    primary = np.asarray(primary, dtype=np.float32)
    n = primary.shape[0]
    if len(units) > K.ROW_ZERO - K.ROW_TEXTURE0:
        raise ValueError(f"at most {K.ROW_ZERO - K.ROW_TEXTURE0} texture units")
    src = np.zeros((K.SRC_ROWS, 4, n), np.float32)
    src[K.ROW_PRIMARY] = primary.T
    src[K.ROW_PREVIOUS] = primary.T
    for k, unit in enumerate(units):
        if unit is not None:
            tex = np.asarray(unit[2], dtype=np.float32)
            if tex.shape != (n, 4):
                raise ValueError(f"unit {k} texels must be ({n}, 4), got {tex.shape}")
            src[K.ROW_TEXTURE0 + k] = tex.T
    for k, unit in enumerate(units):
        if unit is None:
            continue                      # disabled unit: PREVIOUS passes through
        comb, env, _ = unit
        env = np.asarray(env, np.float32).reshape(-1)
        if env.shape != (4,):
            raise ValueError("env_color needs 4 components")
        src[K.ROW_CONSTANT] = env[:, None]

        def row(code, k=k):
            code = _source_code(code)
            if code == K.SRC_PREVIOUS:
                return K.ROW_PREVIOUS
            if code == K.SRC_PRIMARY:
                return K.ROW_PRIMARY
            if code == K.SRC_CONSTANT:
                return K.ROW_CONSTANT
            u = k if code == K.SRC_TEXTURE else code - K.SRC_TEXTURE0
            # A TEXTUREn naming a unit without texels reads (0, 0, 0, 0), as Mesa.
            has = 0 <= u < len(units) and units[u] is not None
            return K.ROW_TEXTURE0 + u if has else K.ROW_ZERO

        rrow = [row(x) for x in comb.rgb_sources]
        arow = [row(x) for x in comb.alpha_sources]
        if n:
            K.combine_unit(n, int(comb.rgb_func), int(comb.alpha_func),
                           *[int(o) for o in comb.rgb_operands],
                           *[int(o) for o in comb.alpha_operands], *rrow, *arow,
                           np.float32(comb.rgb_scale), np.float32(comb.alpha_scale), src,
                           np.empty((3, 4, n), np.float32))
    return np.ascontiguousarray(src[K.ROW_PREVIOUS].T)
