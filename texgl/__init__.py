"""texgl: the OpenGL 1.x fixed-function pipeline, headless, on the CPU.

Use it as PyOpenGL (``from texgl.GL import *``), through the Pythonic API, or
from the command line (``texgl gallery OUT/``).
"""

__version__ = "0.1.0"

# Before any kernel module is imported: Numba's on-disk cache of texgl's
# kernels goes to the per-user cache directory, never into the package.
from . import _cache                      # noqa: E402
_cache.install_numba_locator()
from . import _compile_notice             # noqa: E402
_compile_notice.install()

from . import config                      # noqa: E402
from .errors import GLError, GLUError, NoContextError   # noqa: E402
from .context import Context              # noqa: E402

__all__ = ["Context", "GLError", "GLUError", "NoContextError", "config", "__version__"]
