"""gluErrorString and gluGetString."""

from __future__ import annotations

from ..errors import _DESCRIPTIONS

GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902
GLU_INCOMPATIBLE_GL_VERSION = 100903
GLU_INVALID_OPERATION = 100904
GLU_VERSION = 100800
GLU_EXTENSIONS = 100801

_GLU_STRINGS = {
    0: "no error",
    GLU_INVALID_ENUM: "invalid enumerant",
    GLU_INVALID_VALUE: "invalid value",
    GLU_OUT_OF_MEMORY: "out of memory",
    GLU_INCOMPATIBLE_GL_VERSION: "incompatible gl version",
    GLU_INVALID_OPERATION: "invalid operation",
    # The tessellator's errors (GLU_TESS_ERROR1 .. 6), worded as libGLU's error.c.
    100151: "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    100152: "gluTessBeginContour() must precede a gluTessEndContour()",
    100153: "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    100154: "gluTessEndContour() must follow a gluTessBeginContour()",
    100155: "a coordinate is too large",
    100156: "need combine callback",
}


GLU_NURBS_ERROR1 = 100251


def gluErrorString(errCode):
    """The text of a GL or GLU error code, as bytes (PyOpenGL returns bytes).

    GLU_NURBS_ERROR1..37 give libGLU's NURBS messages (libutil/glue.c).
    """
    code = int(errCode)
    if GLU_NURBS_ERROR1 <= code <= GLU_NURBS_ERROR1 + 36:
        from .nurbs.api import NURBS_ERRORS
        return NURBS_ERRORS[code - GLU_NURBS_ERROR1 + 1].encode("ascii")
    text = _GLU_STRINGS.get(code) or _DESCRIPTIONS.get(code)
    return None if text is None else text.encode("ascii")


def gluGetString(name):
    if int(name) == GLU_VERSION:
        return b"1.3"
    if int(name) == GLU_EXTENSIONS:
        return b""
    return None
