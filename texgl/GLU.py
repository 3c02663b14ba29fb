"""PyOpenGL-compatible ``GLU`` module: ``from texgl.GLU import *``.

Every name of PyOpenGL's ``OpenGL.GLU`` (:mod:`texgl._surface`): matrices
and projection, quadrics, mipmaps, the polygon tessellator
(:mod:`texgl.glu.tess`, callback for callback as libGLU) and NURBS
(:mod:`texgl.glu.nurbs`, after SGI libnurbs as Mesa's libGLU ships it); the
GLU entry points texgl does not implement raise NotImplementedError naming
themselves (docs/pyopengl_surface.md lists them).
"""

from .errors import GLUError, GLError  # noqa: F401
from . import _surface
from . import glu as _glu
from .glu import errors as _errors

_IMPLEMENTED = {n: getattr(_glu, n) for n in _glu.__all__ if n.startswith("glu")}
_OWN_CONSTANTS = {n: getattr(_errors, n) for n in (
    "GLU_INVALID_ENUM", "GLU_INVALID_VALUE", "GLU_OUT_OF_MEMORY", "GLU_INCOMPATIBLE_GL_VERSION",
    "GLU_INVALID_OPERATION", "GLU_VERSION", "GLU_EXTENSIONS")}
_OWN_CONSTANTS.update({n: v for n, v in vars(_glu).items() if n.startswith("GLU_")})
globals().update(_surface.build("GLU", _IMPLEMENTED, _OWN_CONSTANTS))
globals().update({n: getattr(_glu, n) for n in _glu.__all__ if n.startswith("GLU") and n[3] != "_"})
GLvoid = None
GLUerror = GLUError

__all__ = sorted(n for n in globals() if n.startswith(("glu", "GLU_", "GL")))
