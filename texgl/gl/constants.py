"""GL enum constants with PyOpenGL's values; each one's repr is its name."""

from __future__ import annotations

from ._enum_values import VALUES


class GLenum(int):
    """An ``int`` that remembers its GL name (like PyOpenGL's IntConstant)."""

    def __new__(cls, name: str, value: int):
        obj = super().__new__(cls, value)
        obj.name = name
        return obj

    def __repr__(self):
        return self.name

    __str__ = __repr__

    def __reduce__(self):
        return (GLenum, (self.name, int(self)))


#: texgl's own extensions, GL_TEXGL_procedural_texture (texgl/gl/procedural.py) and
#: GL_TEXGL_per_fragment_lighting (docs/procedural_and_bump.md), in a range no
#: registered GL enum uses.
TEXGL_VALUES = {
    "GL_TEXTURE_PROCEDURAL_TEXGL": 0x7FF00,
    "GL_PROCEDURAL_NOISE_TEXGL": 0x7FF01,
    "GL_PROCEDURAL_FBM_TEXGL": 0x7FF02,
    "GL_PROCEDURAL_TURBULENCE_TEXGL": 0x7FF03,
    "GL_PROCEDURAL_WOOD_TEXGL": 0x7FF04,
    "GL_PROCEDURAL_BLOCK_TEXGL": 0x7FF05,
    "GL_PROCEDURAL_MARBLE_TEXGL": 0x7FF06,
    "GL_PROCEDURAL_CHECKER_TEXGL": 0x7FF07,
    "GL_PROCEDURAL_FREQUENCY_TEXGL": 0x7FF10,
    "GL_PROCEDURAL_NOISE_AMOUNT_TEXGL": 0x7FF11,
    "GL_PROCEDURAL_SCALE_TEXGL": 0x7FF12,
    "GL_PROCEDURAL_OCTAVES_TEXGL": 0x7FF13,
    "GL_PROCEDURAL_LACUNARITY_TEXGL": 0x7FF14,
    "GL_PROCEDURAL_GAIN_TEXGL": 0x7FF15,
    "GL_PROCEDURAL_SEED_TEXGL": 0x7FF16,
    "GL_PROCEDURAL_COLORMAP_STOPS_TEXGL": 0x7FF17,
    # GL_TEXGL_per_fragment_lighting (kernels/perpixel.py)
    "GL_PER_FRAGMENT_LIGHTING_TEXGL": 0x7FF20,
    "GL_NORMAL_MAP_TEXGL": 0x7FF21,
}

#: ARB_point_sprite / GL 2.0 point sprite names texgl implements (PyOpenGL's values).
POINT_SPRITE_VALUES = {"GL_POINT_SPRITE": 0x8861, "GL_COORD_REPLACE": 0x8862,
                       "GL_POINT_SPRITE_COORD_ORIGIN": 0x8CA0, "GL_LOWER_LEFT": 0x8CA1,
                       "GL_UPPER_LEFT": 0x8CA2}

#: EXT_texture_compression_s3tc's formats (PyOpenGL's values; texgl/gl/compressed.py).
S3TC_VALUES = {"GL_COMPRESSED_RGB_S3TC_DXT1_EXT": 0x83F0,
               "GL_COMPRESSED_RGBA_S3TC_DXT1_EXT": 0x83F1,
               "GL_COMPRESSED_RGBA_S3TC_DXT3_EXT": 0x83F2,
               "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT": 0x83F3}

CONSTANTS = {name: GLenum(name, value)
             for name, value in {**VALUES, **POINT_SPRITE_VALUES, **S3TC_VALUES,
                                 **TEXGL_VALUES}.items()}
globals().update(CONSTANTS)
__all__ = sorted(CONSTANTS)
