"""GLU (the OpenGL Utility Library) on texgl: matrix helpers, projection, quadrics,
mipmaps, the polygon tessellator and NURBS.

Conventions follow SGI's GLU sources (libutil/project.c), which Mesa's
libGLU uses.
"""

from .matrix import gluLookAt, gluOrtho2D, gluPerspective, gluPickMatrix
from .project import gluProject, gluUnProject
from .errors import gluErrorString, gluGetString
from . import quadric as _quadric
from .quadric import *  # noqa: F401,F403  (gluSphere, ..., GLU_FILL, ...; libutil/quad.c)

__all__ = ["gluLookAt", "gluOrtho2D", "gluPerspective", "gluPickMatrix",
           "gluProject", "gluUnProject", "gluErrorString", "gluGetString"]
__all__ += _quadric.__all__
from .mipmap import (  # noqa: E402  (libutil/mipmap.c)
    gluBuild1DMipmapLevels, gluBuild1DMipmaps, gluBuild2DMipmapLevels, gluBuild2DMipmaps,
    gluScaleImage,
)
__all__ += ["gluBuild1DMipmaps", "gluBuild1DMipmapLevels", "gluBuild2DMipmaps",
            "gluBuild2DMipmapLevels", "gluScaleImage"]
from .mipmap3d import gluBuild3DMipmapLevels, gluBuild3DMipmaps  # noqa: E402
__all__ += ["gluBuild3DMipmaps", "gluBuild3DMipmapLevels"]
from .tess import tessellator as _tessellator  # noqa: E402  (libtess)
from .tess.tessellator import *  # noqa: E402,F401,F403
__all__ += _tessellator.__all__
from . import nurbs as _nurbs  # noqa: E402  (libnurbs)
from .nurbs import *  # noqa: F401,F403,E402
__all__ += [n for n in _nurbs.__all__ if n not in __all__]


def _install_guards() -> None:
    """Every glu* entry point goes through the guard (texgl.gl._guard), in its module
    and here, so no raw Python error escapes a GLU call."""
    import sys

    from ..gl._guard import install
    from . import errors, matrix, mipmap, mipmap3d, project, quadric
    from .tess import tessellator
    from .nurbs import api as nurbs_api
    for mod in (matrix, project, errors, quadric, mipmap, mipmap3d, tessellator, nurbs_api):
        install(mod, prefixes=("glu",))
    this = sys.modules[__name__]
    for name in __all__:
        if name.startswith("glu"):
            for mod in (matrix, project, errors, quadric, mipmap, mipmap3d, tessellator,
                        nurbs_api):
                if name in vars(mod):
                    setattr(this, name, getattr(mod, name))
                    break


_install_guards()
