"""GLU NURBS (gluNewNurbsRenderer and friends) after SGI's libnurbs, as Mesa's libGLU ships it.

Modules: :mod:`.api` (entry points, renderer object, errors), :mod:`.bspline`
(knot checks, Bezier conversion), :mod:`.sampling` (libGLU's step sizes),
:mod:`.render` (the subdivider: curves, cells, sampling splits),
:mod:`.slicer` (a cell's triangulation), :mod:`.trim` (trimmed regions) and
:mod:`.output` (GL evaluator calls or the tessellator callbacks).
"""

from .api import *  # noqa: F401,F403
from .api import __all__  # noqa: F401
