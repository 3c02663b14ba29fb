"""PyOpenGL-compatible ``GL`` module: ``from texgl.GL import *``.

Every name PyOpenGL's ``OpenGL.GL`` has for GL 1.0-1.5 and the extensions
folded into it (:mod:`texgl._surface`): the constants with PyOpenGL's values
(each constant's repr is its name), the ctypes type names (``GLfloat``,
``GLuint``, ...), the entry points texgl implements with PyOpenGL's
names, signatures, argument forms and return types, and for the rest a
function that raises NotImplementedError naming itself
(docs/pyopengl_surface.md lists them).
"""

from .errors import GLError, GLUError, GLUTError, Error, NullFunctionError  # noqa: F401
from . import _surface
from ._surface import as_8_bit  # noqa: F401  (PyOpenGL's star-imports export it)
from .gl import CONSTANTS as _CONSTANTS, entry_points as _entry_points

globals().update(_surface.build("GL", _entry_points(), _CONSTANTS))
GLvoid = None
GLerror, GLUerror, GLUTerror = GLError, GLUError, GLUTError

import ctypes  # noqa: E402,F401  (PyOpenGL's GL star-import hands it out too)

__all__ = ["as_8_bit", "ctypes", "Error", "NullFunctionError"] + sorted(
    n for n in globals() if n.startswith(("gl", "GL")))
