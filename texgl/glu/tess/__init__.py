"""The GLU polygon tessellator (SGI libtess, as in Mesa's libGLU).

Modules, in the order a polygon goes through them:

* :mod:`.tessellator` -- the object, its state machine, callbacks and entry points;
* :mod:`.render` -- the single-contour fan fast path, and the output of the mesh;
* :mod:`.normal` -- the polygon normal and the projection to (s, t);
* :mod:`.sweep` -- the plane sweep: intersections, winding numbers, monotone regions;
* :mod:`.priority_queue` -- the sweep's event queue;
* :mod:`.geometry` -- the predicates the sweep decides with;
* :mod:`.mesh` -- the half-edge mesh;
* :mod:`.monotone` -- triangulation of monotone regions, boundary extraction.
"""

from .tessellator import *  # noqa: F401,F403
from .tessellator import __all__  # noqa: F401
