"""Lighting state (spec 2.14, table 6.11-6.12): lights, light model, materials,
colour material, and the GL_COLOR_SUM switch (spec 3.9).

Colour material (spec 2.14.3) is kept lazily: while GL_COLOR_MATERIAL is on,
the tracked material properties *are* the current colour, so the stored values
are brought up to date (:meth:`LightingState.sync_color_material`) only when
somebody can observe them: on enabling/disabling, on glColorMaterial, on
glMaterial, on glGetMaterial and at draw time.  As in Mesa, a glMaterial call
for a tracked property while colour material is on has no lasting effect.
"""

from __future__ import annotations

from ..pipeline import lighting as pl
from ..pipeline.modes import Face
from . import limits
from .versioned import Versioned

#: glColorMaterial modes -> the material attributes they track.
COLOR_MATERIAL_ATTRS = {
    "emission": ("emission",),
    "ambient": ("ambient",),
    "diffuse": ("diffuse",),
    "specular": ("specular",),
    "ambient_and_diffuse": ("ambient", "diffuse"),
}

_PL_INDEX = {"emission": pl.EMISSION, "ambient": pl.AMBIENT, "diffuse": pl.DIFFUSE,
             "specular": pl.SPECULAR}


class Light(Versioned):
    """One light source (spec 2.14.2, table 2.10); position and spot direction in eye space."""

    def __init__(self, index: int):
        self.enabled = False
        self.ambient = (0.0, 0.0, 0.0, 1.0)
        white = (1.0, 1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0, 1.0)
        self.diffuse = white
        self.specular = white
        self.position = (0.0, 0.0, 1.0, 0.0)
        self.spot_direction = (0.0, 0.0, -1.0)
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.constant_attenuation = 1.0
        self.linear_attenuation = 0.0
        self.quadratic_attenuation = 0.0

    def params(self) -> pl.LightSource:
        return pl.LightSource(self.ambient, self.diffuse, self.specular, self.position,
                              self.spot_direction, self.spot_exponent, self.spot_cutoff,
                              (self.constant_attenuation, self.linear_attenuation,
                               self.quadratic_attenuation))


class MaterialState(Versioned):
    """One face's material (spec 2.14.2, table 2.10)."""

    def __init__(self):
        self.ambient = (0.2, 0.2, 0.2, 1.0)
        self.diffuse = (0.8, 0.8, 0.8, 1.0)
        self.specular = (0.0, 0.0, 0.0, 1.0)
        self.emission = (0.0, 0.0, 0.0, 1.0)
        self.shininess = 0.0
        self.color_indexes = (0.0, 1.0, 1.0)

    def params(self) -> pl.Material:
        return pl.Material(self.ambient, self.diffuse, self.specular, self.emission, self.shininess)


class LightingState(Versioned):
    """GL_LIGHTING and everything it uses.

    Parameters
    ----------
    current : CurrentState, optional
        The context's current attributes; colour material reads the current
        colour from it.
    """

    def __init__(self, current=None):
        self._current = current
        self.enabled = False                          # GL_LIGHTING
        self.lights = [Light(i) for i in range(limits.MAX_LIGHTS)]
        self.model_ambient = (0.2, 0.2, 0.2, 1.0)
        self.local_viewer = False
        self.two_side = False
        self.separate_specular = False                # COLOR_CONTROL == SEPARATE_SPECULAR_COLOR
        self.materials = {Face.FRONT: MaterialState(), Face.BACK: MaterialState()}
        self.color_material_face = Face.FRONT_AND_BACK
        self.color_material_mode = "ambient_and_diffuse"
        self._color_material = False                  # GL_COLOR_MATERIAL
        self.color_sum = False                        # GL_COLOR_SUM (spec 3.9)
        self.per_fragment = False                     # GL_PER_FRAGMENT_LIGHTING_TEXGL

    # glEnable(GL_LIGHTi) goes through this list (texgl.gl.enable).
    @property
    def light_enabled(self):
        return _LightFlags(self.lights)

    @property
    def color_material(self) -> bool:
        return self._color_material

    @color_material.setter
    def color_material(self, value: bool) -> None:
        # The tracked properties keep the colour they had while tracking.
        self.sync_color_material()
        if self._color_material != bool(value):
            self._color_material = bool(value)
            self._bump()
        self.sync_color_material()

    def set_color_material(self, face: Face, mode: str) -> None:
        """glColorMaterial: choose the tracked face(s) and property."""
        self.sync_color_material()
        self.color_material_face = face
        self.color_material_mode = mode
        self.sync_color_material()

    def tracked(self) -> dict:
        """{Face.FRONT: attrs, Face.BACK: attrs} that follow the colour now (empty when off)."""
        out = {Face.FRONT: (), Face.BACK: ()}
        if not self._color_material:
            return out
        attrs = COLOR_MATERIAL_ATTRS[self.color_material_mode]
        for face in (Face.FRONT, Face.BACK):
            if self.color_material_face in (face, Face.FRONT_AND_BACK):
                out[face] = attrs
        return out

    def sync_color_material(self) -> None:
        """Write the current colour into the tracked material properties (spec 2.14.3)."""
        if not self._color_material or self._current is None:
            return
        color = tuple(float(c) for c in self._current.color)
        for face, attrs in self.tracked().items():
            for name in attrs:
                setattr(self.materials[face], name, color)

    def params(self, normalize: bool, rescale_normal: bool) -> pl.LightingParams:
        """The pipeline's :class:`~texgl.pipeline.lighting.LightingParams` for a draw."""
        self.sync_color_material()
        tracked = self.tracked()
        flags = []
        for face in (Face.FRONT, Face.BACK):
            f = [False] * 4
            for name in tracked[face]:
                f[_PL_INDEX[name]] = True
            flags.append(tuple(f))
        return pl.LightingParams(
            lights=tuple(l.params() for l in self.lights if l.enabled),
            front=self.materials[Face.FRONT].params(),
            back=self.materials[Face.BACK].params(),
            model_ambient=tuple(self.model_ambient),
            local_viewer=self.local_viewer,
            two_side=self.two_side,
            separate_specular=self.separate_specular,
            normalize=normalize,
            rescale_normal=rescale_normal,
            color_material=tuple(flags),
            per_fragment=self.per_fragment,
        )


class _LightFlags:
    """A list-like view of the lights' enabled flags (for glEnable/glIsEnabled)."""

    def __init__(self, lights):
        self._lights = lights

    def __getitem__(self, i):
        return self._lights[i].enabled

    def __setitem__(self, i, value):
        self._lights[i].enabled = bool(value)

    def __len__(self):
        return len(self._lights)
