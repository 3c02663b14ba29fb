"""Internal mode codes shared by the state and the pipeline.

These are texgl's own small integers, not GL enums: the API layer
(``texgl.gl``) is the only place GL enum values are decoded, and it maps
them onto these.  Kernels receive the plain ``int`` value of a member, so the
numbering here is part of the kernel interface; do not reorder.

The Pythonic API (texgl.api) accepts the lower-case member names as keyword strings.
"""

from __future__ import annotations

from enum import IntEnum


class Primitive(IntEnum):
    """glBegin modes (spec 2.6.1); numbered as GL numbers them."""

    POINTS = 0
    LINES = 1
    LINE_LOOP = 2
    LINE_STRIP = 3
    TRIANGLES = 4
    TRIANGLE_STRIP = 5
    TRIANGLE_FAN = 6
    QUADS = 7
    QUAD_STRIP = 8
    POLYGON = 9


class Wrap(IntEnum):
    """Texture wrap modes (spec 3.8.7)."""

    REPEAT = 0
    CLAMP = 1
    CLAMP_TO_EDGE = 2
    CLAMP_TO_BORDER = 3
    MIRRORED_REPEAT = 4


class Filter(IntEnum):
    """Texture minification / magnification filters (spec 3.8.8-3.8.9)."""

    NEAREST = 0
    LINEAR = 1
    NEAREST_MIPMAP_NEAREST = 2
    LINEAR_MIPMAP_NEAREST = 3
    NEAREST_MIPMAP_LINEAR = 4
    LINEAR_MIPMAP_LINEAR = 5


class CompareFunc(IntEnum):
    """Depth / alpha / stencil comparison functions, in GL's order."""

    NEVER = 0
    LESS = 1
    EQUAL = 2
    LEQUAL = 3
    GREATER = 4
    NOTEQUAL = 5
    GEQUAL = 6
    ALWAYS = 7


class BlendFactor(IntEnum):
    """glBlendFunc factors (spec 4.1.8, table 4.2)."""

    ZERO = 0
    ONE = 1
    SRC_COLOR = 2
    ONE_MINUS_SRC_COLOR = 3
    DST_COLOR = 4
    ONE_MINUS_DST_COLOR = 5
    SRC_ALPHA = 6
    ONE_MINUS_SRC_ALPHA = 7
    DST_ALPHA = 8
    ONE_MINUS_DST_ALPHA = 9
    CONSTANT_COLOR = 10
    ONE_MINUS_CONSTANT_COLOR = 11
    CONSTANT_ALPHA = 12
    ONE_MINUS_CONSTANT_ALPHA = 13
    SRC_ALPHA_SATURATE = 14


class BlendEquation(IntEnum):
    """glBlendEquation modes (spec 4.1.8)."""

    ADD = 0
    SUBTRACT = 1
    REVERSE_SUBTRACT = 2
    MIN = 3
    MAX = 4


class AccumOp(IntEnum):
    """glAccum operations (spec 4.2.4)."""

    ACCUM = 0
    LOAD = 1
    RETURN = 2
    MULT = 3
    ADD = 4


class LogicOp(IntEnum):
    """glLogicOp operations (spec 4.1.10, table 4.3): the GL enum minus GL_CLEAR."""

    CLEAR = 0
    AND = 1
    AND_REVERSE = 2
    COPY = 3
    AND_INVERTED = 4
    NOOP = 5
    XOR = 6
    OR = 7
    NOR = 8
    EQUIV = 9
    INVERT = 10
    OR_REVERSE = 11
    COPY_INVERTED = 12
    OR_INVERTED = 13
    NAND = 14
    SET = 15


class FogMode(IntEnum):
    """glFog GL_FOG_MODE values (spec 3.10)."""

    LINEAR = 0
    EXP = 1
    EXP2 = 2


class BaseFormat(IntEnum):
    """Base internal formats of a texture image (spec 3.8.1, table 3.15)."""

    ALPHA = 0
    LUMINANCE = 1
    LUMINANCE_ALPHA = 2
    INTENSITY = 3
    RGB = 4
    RGBA = 5
    DEPTH_COMPONENT = 6


class EnvMode(IntEnum):
    """GL_TEXTURE_ENV_MODE values (spec 3.8.13)."""

    REPLACE = 0
    MODULATE = 1
    DECAL = 2
    BLEND = 3
    ADD = 4
    COMBINE = 5
    NORMAL_MAP = 6     # texgl extension: the texel is a normal for per-fragment lighting


class CombineFunc(IntEnum):
    """GL_COMBINE_RGB / GL_COMBINE_ALPHA functions (spec 3.8.13, table 3.20)."""

    REPLACE = 0
    MODULATE = 1
    ADD = 2
    ADD_SIGNED = 3
    INTERPOLATE = 4
    SUBTRACT = 5
    DOT3_RGB = 6
    DOT3_RGBA = 7
    # EXT_texture_env_dot3 tokens: like the ARB ones but the scale is ignored.
    DOT3_RGB_EXT = 8
    DOT3_RGBA_EXT = 9


class CombineSource(IntEnum):
    """Combiner argument sources.  TEXTURE0 + n is texture unit n (crossbar)."""

    PREVIOUS = 0
    PRIMARY_COLOR = 1
    CONSTANT = 2
    TEXTURE = 3
    TEXTURE0 = 4


class CombineOperand(IntEnum):
    """Combiner operands (spec 3.8.13, tables 3.21-3.22)."""

    SRC_COLOR = 0
    ONE_MINUS_SRC_COLOR = 1
    SRC_ALPHA = 2
    ONE_MINUS_SRC_ALPHA = 3


class PolygonMode(IntEnum):
    """glPolygonMode values (spec 3.5.4)."""

    POINT = 0
    LINE = 1
    FILL = 2


class Face(IntEnum):
    """Face selectors for culling, polygon mode and materials."""

    FRONT = 0
    BACK = 1
    FRONT_AND_BACK = 2


class Winding(IntEnum):
    """glFrontFace orientations."""

    CCW = 0
    CW = 1


class ShadeModel(IntEnum):
    """glShadeModel values (spec 2.14.7)."""

    FLAT = 0
    SMOOTH = 1


class TextureTarget(IntEnum):
    """Texture targets, in increasing precedence (spec 3.8.15)."""

    TEXTURE_1D = 0
    TEXTURE_2D = 1
    TEXTURE_3D = 2
    TEXTURE_CUBE_MAP = 3


class TexGenMode(IntEnum):
    """glTexGen GL_TEXTURE_GEN_MODE values (spec 2.11.4)."""

    OBJECT_LINEAR = 0
    EYE_LINEAR = 1
    SPHERE_MAP = 2
    NORMAL_MAP = 3
    REFLECTION_MAP = 4


class PixelFormat(IntEnum):
    """Client pixel formats (spec 3.6.4, table 3.6)."""

    COLOR_INDEX = 0
    STENCIL_INDEX = 1
    DEPTH_COMPONENT = 2
    RED = 3
    GREEN = 4
    BLUE = 5
    ALPHA = 6
    RGB = 7
    RGBA = 8
    BGR = 9
    BGRA = 10
    LUMINANCE = 11
    LUMINANCE_ALPHA = 12


class PixelType(IntEnum):
    """Client pixel data types (spec 3.6.4, tables 3.5 and 3.8)."""

    UNSIGNED_BYTE = 0
    BYTE = 1
    UNSIGNED_SHORT = 2
    SHORT = 3
    UNSIGNED_INT = 4
    INT = 5
    FLOAT = 6
    BITMAP = 7
    UNSIGNED_BYTE_3_3_2 = 8
    UNSIGNED_BYTE_2_3_3_REV = 9
    UNSIGNED_SHORT_5_6_5 = 10
    UNSIGNED_SHORT_5_6_5_REV = 11
    UNSIGNED_SHORT_4_4_4_4 = 12
    UNSIGNED_SHORT_4_4_4_4_REV = 13
    UNSIGNED_SHORT_5_5_5_1 = 14
    UNSIGNED_SHORT_1_5_5_5_REV = 15
    UNSIGNED_INT_8_8_8_8 = 16
    UNSIGNED_INT_8_8_8_8_REV = 17
    UNSIGNED_INT_10_10_10_2 = 18
    UNSIGNED_INT_2_10_10_10_REV = 19
    DOUBLE = 20  # PyOpenGL accepts GL_DOUBLE arrays for some calls
