"""PyOpenGL-compatible ``GLUT`` module: ``from texgl.GLUT import *``.

freeglut 3.x's shapes (solids, wires, the teapot; see :mod:`texgl.glut.shapes`
and :mod:`texgl.glut.teapot`), the classic evaluator teapot
(``glutSolidTeapot(size, classic=True)`` or
:func:`texgl.glut.set_classic_teapot`), and a headless window system and
bounded main loop (:mod:`texgl.glut.window`: windows are texgl contexts;
``texgl run``'s options or their ``TEXGL_GLUT_*`` aliases, :mod:`texgl.glut.runconfig`,
control glutMainLoop), with input callbacks called as freeglut calls them
(:mod:`texgl.glut.input`: scripted with ``texgl run --keys``, or real in
``texgl view``).  ``texgl run prog.py`` serves ``import OpenGL.GLUT`` from here.

freeglut's seven bitmap fonts (glutBitmapCharacter, glutBitmapString,
glutBitmapWidth, glutBitmapLength, glutBitmapHeight; :mod:`texgl.glut.fonts`)
and its two stroke fonts (glutStrokeCharacter, glutStrokeString,
glutStrokeWidth, glutStrokeLength, glutStrokeHeight; :mod:`texgl.glut.strokes`).

Not provided: subwindows,
overlays, game mode, joysticks: those names exist (as in PyOpenGL) and raise
NotImplementedError when called (docs/pyopengl_surface.md).
"""

from .glut import CONSTANTS as _CONSTANTS, entry_points as _entry_points
from .glut import set_classic_teapot  # noqa: F401

from . import _surface
from ._surface import as_8_bit  # noqa: F401  (PyOpenGL's star-imports export it)

globals().update(_surface.build("GLUT", _entry_points(), _CONSTANTS))

# PyOpenGL's GLUT module has no __all__, so its star-import also hands out the
# standard modules it imports; legacy programs rely on them (sys.argv, os.path).
import ctypes, logging, os, sys, traceback  # noqa: E401,E402,F401

__all__ = ["as_8_bit", "ctypes", "logging", "os", "sys", "traceback"] + sorted(n for n in globals() if n.startswith(("glut", "GLUT_", "GL")))
