"""Texturing state: texture units and texture objects (spec 3.8).

Fields used by other modules (keep them): TextureState.units,
TextureState.active_unit, TextureUnit.enabled (dict TextureTarget -> bool),
TextureUnit.matrix (MatrixStack, the unit's texture matrix),
TextureUnit.stored_enables, the texgen fields TextureUnit.texgen_enabled,
texgen_mode, object_plane, eye_plane and TextureUnit.texgen_params().

Derived state, as in Mesa (texobj.c ``_mesa_test_texobj_completeness``,
texstate.c ``calculate_derived_texenv``), is computed at draw time and
cached behind version counters: a :class:`TextureObject` bumps
``version`` whenever an image or parameter changes, and keeps its
completeness, packed :class:`~texgl.pipeline.texture_sample.MipmapImages`
and :class:`~texgl.pipeline.texture_sample.SamplerParams` until then.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import config
from ..pipeline.modes import (
    BaseFormat, CombineFunc, CombineOperand, CombineSource, CompareFunc, EnvMode, Filter,
    TexGenMode, TextureTarget, Wrap,
)
from ..pipeline.texgen import TexGenParams
from ..pipeline.texture_env import CombineParams, lower_legacy_env
from ..pipeline.texture_format import TexFormat
from ..pipeline.procedural_texture import pack_procedural
from ..pipeline.texture_sample import MIPMAP_FILTERS, SamplerParams, pack_levels
from . import limits
from .matrix_stack import MatrixStack
from .versioned import Versioned, count_change

__all__ = ["TextureImage", "TextureObject", "TextureUnit", "TextureState", "UnitSetup",
           "CUBE_FACES", "MIPMAP_FILTERS"]

#: Number of faces per target.
CUBE_FACES = 6


class TextureImage:
    """One level of one face of a texture (spec 3.8.1, table 6.19).

    Attributes
    ----------
    width, height, depth : int
        Size without border (Mesa drops border texels, so ``border`` is 0).
    border : int
    internal_format : int
        The internal format as the application gave it (returned by
        GL_TEXTURE_INTERNAL_FORMAT; an opaque int for this layer).
    fmt : TexFormat
        The stored format.
    texels : ndarray of float32, shape (depth, height, width, 4)
        Expanded, quantised RGBA (see texgl.pipeline.texture_format).
    compressed : ndarray of uint8 or None
        The blocks of a compressed image (texgl.pipeline.texture_compression).
    """

    __slots__ = ("width", "height", "depth", "border", "internal_format", "fmt", "texels",
                 "compressed")

    def __init__(self, texels: np.ndarray, fmt: TexFormat, internal_format: int, border: int = 0,
                 compressed: np.ndarray | None = None):
        d, h, w = texels.shape[:3]
        self.width, self.height, self.depth = int(w), int(h), int(d)
        self.border = int(border)
        self.internal_format = int(internal_format)
        self.fmt = fmt
        self.texels = texels
        # The S3TC blocks of an image given compressed (glCompressedTexImage*),
        # for glGetCompressedTexImage; the texels are their decoding.
        self.compressed = compressed

    @property
    def base(self) -> BaseFormat:
        return self.fmt.base

    @property
    def size(self) -> tuple:
        return (self.width, self.height, self.depth)

    @property
    def nbytes(self) -> int:
        """Bytes this image takes in the stored format (bits per texel rounded up to bytes)."""
        f = self.fmt
        bits = f.red + f.green + f.blue + f.alpha + f.luminance + f.intensity + f.depth
        return self.width * self.height * self.depth * ((bits + 7) // 8)

    def __repr__(self):
        return f"<TextureImage {self.width}x{self.height}x{self.depth} {self.fmt.name}>"


class TextureObject:
    """A texture object (spec 3.8.12): images plus sampling parameters.

    Parameters
    ----------
    name : int
        The object's name (0 for a default texture).
    target : TextureTarget or None
        Fixed by the first glBindTexture.
    """

    def __init__(self, name: int, target: TextureTarget | None = None):
        self.name = int(name)
        self.target = None if target is None else TextureTarget(target)
        # faces[f][level] -> TextureImage; 6 faces for cube maps, else 1.
        self.faces: list[dict] = [{}]
        if self.target == TextureTarget.TEXTURE_CUBE_MAP:
            self.faces = [{} for _ in range(CUBE_FACES)]
        # Parameters (spec table 6.18 defaults).
        self.min_filter = Filter.NEAREST_MIPMAP_LINEAR
        self.mag_filter = Filter.LINEAR
        self.wrap_s = Wrap.REPEAT
        self.wrap_t = Wrap.REPEAT
        self.wrap_r = Wrap.REPEAT
        self.border_color = (0.0, 0.0, 0.0, 0.0)
        self.min_lod = -1000.0
        self.max_lod = 1000.0
        self.base_level = 0
        self.max_level = 1000
        self.lod_bias = 0.0
        self.max_anisotropy = 1.0
        self.priority = 1.0
        self.generate_mipmap = False
        self.depth_texture_mode = BaseFormat.LUMINANCE
        self.compare_mode = False                 # False: NONE, True: COMPARE_R_TO_TEXTURE
        self.compare_func = CompareFunc.LEQUAL
        # GL_TEXGL_procedural_texture: a pattern name of texgl.procedural (None: the
        # images), the options set for it, and its colour map as validated stops.
        self.procedural = None
        self.procedural_options: dict = {}
        self.procedural_colormap = None
        self.version = 0
        self._cache_version = -1
        self._cache = None

    # --- changes --------------------------------------------------------------------

    def touch(self) -> None:
        """Record a change: cached derived state is rebuilt at the next draw."""
        self.version += 1
        count_change()

    def set_param(self, name: str, value) -> None:
        """Set a parameter attribute; a no-op when the value is unchanged."""
        if getattr(self, name) != value:
            setattr(self, name, value)
            self.touch()

    def set_image(self, face: int, level: int, image: TextureImage | None) -> None:
        """Define (or with None, undefine) an image."""
        if image is None:
            self.faces[face].pop(level, None)
        else:
            self.faces[face][level] = image
        self.touch()

    def image(self, face: int, level: int) -> TextureImage | None:
        if face >= len(self.faces):
            return None
        return self.faces[face].get(level)

    # --- completeness (spec 3.8.10) ---------------------------------------------------

    @property
    def uses_mipmaps(self) -> bool:
        return self.min_filter in MIPMAP_FILTERS

    def _levels(self, face: int):
        """Levels base..q of a face if they are mipmap complete, else None."""
        base = self.faces[face].get(self.base_level)
        if base is None or base.width <= 0 or base.height <= 0 or base.depth <= 0:
            return None
        if self.base_level > self.max_level:
            return None
        if not self.uses_mipmaps:
            return [base]
        w, h, d = base.size
        if self.target == TextureTarget.TEXTURE_1D:
            h = d = 1
        elif self.target != TextureTarget.TEXTURE_3D:
            d = 1
        p = int(np.floor(np.log2(max(w, h, d))))          # levels above the base
        q = min(self.base_level + p, self.max_level)
        levels = [base]
        for lev in range(self.base_level + 1, q + 1):
            k = lev - self.base_level
            want = (max(1, w >> k), max(1, h >> k), max(1, d >> k))
            img = self.faces[face].get(lev)
            if (img is None or img.size != want or img.fmt != base.fmt
                    or img.internal_format != base.internal_format or img.border != base.border):
                return None
            levels.append(img)
        return levels

    def complete_levels(self):
        """Per face, the levels sampling uses, or None if the texture is incomplete.

        Spec 3.8.10: the base level must exist; with a mipmap min filter levels
        base..q (q = min(base + log2(max size), MAX_LEVEL)) must all exist
        with halving sizes and the base level's format; a cube map also needs
        six square faces of one size and format (cube completeness).
        """
        if self.target is None:
            return None
        faces = [self._levels(f) for f in range(len(self.faces))]
        if any(f is None for f in faces):
            return None
        if self.target == TextureTarget.TEXTURE_CUBE_MAP:
            b0 = faces[0][0]
            for lv in faces:
                b = lv[0]
                if (b.width != b.height or b.size != b0.size or b.fmt != b0.fmt
                        or b.internal_format != b0.internal_format):
                    return None
        return faces

    @property
    def is_complete(self) -> bool:
        return self._derived()[0]

    # --- derived draw-time state ------------------------------------------------------

    def sampler_params(self) -> SamplerParams:
        """The frozen sampler description of this object's parameters."""
        switch = 0.0
        if config.GL1_LAMBDA_SWITCH:
            switch = SamplerParams.gl1x_switch(self.min_filter, self.mag_filter)
        return SamplerParams(
            target=self.target, min_filter=self.min_filter, mag_filter=self.mag_filter,
            wrap_s=self.wrap_s, wrap_t=self.wrap_t, wrap_r=self.wrap_r,
            border_color=tuple(self.border_color), min_lod=float(self.min_lod),
            max_lod=float(self.max_lod), lod_bias=float(self.lod_bias),
            max_anisotropy=float(self.max_anisotropy), mag_min_switch=switch)

    def _derived(self):
        """(complete, images, sampler, base format), rebuilt only after a change."""
        key = (self.version, bool(config.GL1_LAMBDA_SWITCH))
        if self._cache_version != key:
            faces = None if self.procedural is not None else self.complete_levels()
            if self.procedural is not None:
                images = self._procedural_images()
                self._cache = (True, images, self.sampler_params(), images.base)
            elif faces is None:
                self._cache = (False, None, None, None)
            else:
                images = pack_levels(self.target, [[img.texels for img in lv] for lv in faces])
                self._cache = (True, images, self.sampler_params(), faces[0][0].base)
            self._cache_version = key
        return self._cache

    def _procedural_images(self):
        """The procedural function packed for the fragment kernel (complete without images)."""
        from ..procedural import pattern_spec
        kind, params, seed, signed = pattern_spec(self.procedural, strict=False,
                                                  **self.procedural_options)
        stops = self.procedural_colormap
        return pack_procedural(self.target, kind, params, seed, signed,
                               None if stops is None else (np.asarray(stops[0]),
                                                           np.asarray(stops[1])))

    def __repr__(self):
        t = self.target.name.lower() if self.target is not None else "unbound"
        return f"<TextureObject {self.name} {t}>"


@dataclass(frozen=True)
class UnitSetup:
    """What an enabled unit with a complete texture gives the draw (see draw_units)."""

    target: TextureTarget
    images: object              # texture_sample.MipmapImages
    sampler: SamplerParams
    combine: CombineParams
    env_color: tuple
    matrix: np.ndarray
    lod_bias: float
    texture: TextureObject
    depth: tuple | None = None    # pipeline.draw.UnitParams.depth


_S, _O, _F = CombineSource, CombineOperand, CombineFunc
_BY_PRECEDENCE = tuple(sorted(TextureTarget, reverse=True))
# Default OBJECT_PLANE / EYE_PLANE rows for s, t, r, q (spec table 6.16).
_DEFAULT_PLANES = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0),
                   (0.0, 0.0, 0.0, 0.0))


class TextureUnit(Versioned):
    """One texture unit's state (spec 3.8.13-3.8.15 and the texture matrix).

    Attributes
    ----------
    enabled : dict TextureTarget -> bool
    bindings : dict TextureTarget -> TextureObject
    env_mode : EnvMode
    env_color : tuple of 4 floats, clamped to [0, 1]
    combine_rgb, combine_alpha : CombineFunc
    source_rgb, source_alpha : list of 3 (CombineSource or TEXTURE0 + n ints)
    operand_rgb, operand_alpha : list of 3 CombineOperand
    rgb_scale, alpha_scale : float (1, 2 or 4)
    lod_bias : float
        GL_TEXTURE_LOD_BIAS of GL_TEXTURE_FILTER_CONTROL.
    matrix : MatrixStack
    texgen_enabled : list of 4 bool
        GL_TEXTURE_GEN_S/T/R/Q (spec 2.11.4).
    texgen_mode : list of 4 TexGenMode
        GL_TEXTURE_GEN_MODE of s, t, r, q (default EYE_LINEAR, table 6.16).
    object_plane, eye_plane : ndarray of float64, shape (4, 4)
        Rows s, t, r, q.  ``eye_plane`` is stored as given times the inverse
        of the modelview current at glTexGen (what GL_EYE_PLANE returns).
    """

    def __init__(self, defaults: dict | None = None):
        self.enabled = {t: False for t in TextureTarget}
        self.matrix = MatrixStack(limits.MAX_TEXTURE_STACK_DEPTH)
        self.stored_enables: dict[int, bool] = {}    # kept for callers; texgen flags live below
        # Texture coordinate generation (spec 2.11.4, table 6.16 defaults).
        self.texgen_enabled = [False] * 4
        self.texgen_mode = [TexGenMode.EYE_LINEAR] * 4
        self.object_plane = np.array(_DEFAULT_PLANES)
        self.eye_plane = np.array(_DEFAULT_PLANES)
        self.bindings: dict = dict(defaults or {})
        # Texture environment (spec table 6.20 defaults).
        self.env_mode = EnvMode.MODULATE
        self.coord_replace = False            # GL_POINT_SPRITE / GL_COORD_REPLACE
        self.env_color = (0.0, 0.0, 0.0, 0.0)
        self.combine_rgb = _F.MODULATE
        self.combine_alpha = _F.MODULATE
        self.source_rgb = [_S.TEXTURE, _S.PREVIOUS, _S.CONSTANT]
        self.source_alpha = [_S.TEXTURE, _S.PREVIOUS, _S.CONSTANT]
        self.operand_rgb = [_O.SRC_COLOR, _O.SRC_COLOR, _O.SRC_ALPHA]
        self.operand_alpha = [_O.SRC_ALPHA, _O.SRC_ALPHA, _O.SRC_ALPHA]
        self.rgb_scale = 1.0
        self.alpha_scale = 1.0
        self.lod_bias = 0.0
        self.env_version = 0
        self._combine_cache = (None, None)

    def touch_env(self) -> None:
        self.env_version += 1

    def texgen_params(self, normalize: bool = False, rescale_normal: bool = False):
        """The unit's :class:`~texgl.pipeline.texgen.TexGenParams`, or None when
        no coordinate is generated.  ``normalize``/``rescale_normal`` are
        GL_NORMALIZE and GL_RESCALE_NORMAL of the draw."""
        if not any(self.texgen_enabled):
            return None
        modes = tuple(m if on else None for m, on in zip(self.texgen_mode, self.texgen_enabled))
        return TexGenParams(modes, self.object_plane.copy(), self.eye_plane.copy(),
                            bool(normalize), bool(rescale_normal))

    def current_target(self):
        """The enabled target of highest precedence (cube > 3D > 2D > 1D), or None."""
        enabled = self.enabled
        for t in _BY_PRECEDENCE:
            if enabled[t]:
                return t
        return None

    def combine_params(self, base: BaseFormat) -> CombineParams:
        """The unit's combiner state; legacy modes lowered for the texture's base format."""
        key = (self.env_version, base)
        if self._combine_cache[0] != key:
            if self.env_mode == EnvMode.COMBINE:
                cp = CombineParams(self.combine_rgb, self.combine_alpha,
                                   tuple(self.source_rgb), tuple(self.operand_rgb),
                                   tuple(self.source_alpha), tuple(self.operand_alpha),
                                   self.rgb_scale, self.alpha_scale)
            else:
                cp = lower_legacy_env(self.env_mode, base)
            self._combine_cache = (key, cp)
        return self._combine_cache[1]


class TextureState:
    """All texture units and texture objects of one context.

    Attributes
    ----------
    units : list of TextureUnit
    active_unit : int
    objects : dict int -> TextureObject
        Named objects created by glBindTexture.
    reserved : set of int
        Names bound with glBindTexture and not deleted (glGenTextures keeps
        only the largest name it handed out, so any count costs O(1)).
    defaults : dict TextureTarget -> TextureObject
        The default textures (name 0) of each target.
    proxies : dict TextureTarget -> TextureObject
        Proxy textures (spec 3.8.11); their images hold no texels.
    """

    def __init__(self):
        self.defaults = {t: TextureObject(0, t) for t in TextureTarget}
        self.proxies = {t: TextureObject(0, t) for t in TextureTarget}
        self.units = [TextureUnit(self.defaults) for _ in range(limits.MAX_TEXTURE_UNITS)]
        self.active_unit = 0
        self.objects: dict[int, TextureObject] = {}
        self.reserved: set[int] = set()
        self._high = 0            # largest name glGenTextures has handed out

    @property
    def unit(self) -> TextureUnit:
        return self.units[self.active_unit]

    def bound(self, target: TextureTarget) -> TextureObject:
        """The texture bound to ``target`` on the active unit."""
        return self.unit.bindings[TextureTarget(target)]

    def gen_names(self, n: int):
        """n unused names (like Mesa's _mesa_HashFindFreeKeyBlock: after the largest used).

        Returns a ``range`` (O(1) whatever ``n``: generated names are not stored
        one by one, only the largest name handed out), or None when fewer than
        ``n`` names are left below 2**32.
        """
        start = max(self._high, max(self.reserved, default=0), max(self.objects, default=0)) + 1
        if start + n - 1 > 0xFFFFFFFF:
            return None
        if n > 0:
            self._high = start + n - 1
        return range(start, start + n)

    def delete(self, name: int) -> None:
        """Delete texture ``name``: unbind it from every unit (to the default), forget it."""
        obj = self.objects.pop(name, None)
        self.reserved.discard(name)
        if obj is None:
            return
        for u in self.units:
            for t, o in u.bindings.items():
                if o is obj:
                    u.bindings[t] = self.defaults[t]

    def draw_units(self) -> list:
        """Per unit: a :class:`UnitSetup`, or None when texturing is off on it.

        A unit textures with the enabled target of highest precedence
        (spec 3.8.15); if that target's texture is incomplete, texturing is
        disabled on the unit (spec 3.8.10, Mesa's behaviour).
        """
        out = []
        for u in self.units:
            t = u.current_target()
            if t is None:
                out.append(None)
                continue
            obj = u.bindings[t]
            complete, images, sampler, base = obj._derived()
            if not complete:
                out.append(None)
                continue
            depth = None
            if base == BaseFormat.DEPTH_COMPONENT:
                # DEPTH_TEXTURE_MODE says how the depth (or the comparison's result)
                # is seen: as a LUMINANCE, INTENSITY or ALPHA texel (ARB_depth_texture).
                base = obj.depth_texture_mode
                depth = (base, obj.compare_func if obj.compare_mode else None)
            out.append(UnitSetup(
                target=t, images=images, sampler=sampler, combine=u.combine_params(base),
                env_color=tuple(u.env_color), matrix=u.matrix.top, lod_bias=float(u.lod_bias),
                texture=obj, depth=depth))
        return out
