"""Run one unchanged PyOpenGL/GLUT program under ``texgl run``, as the corpus tests do.

::

    python tests/corpus/texgl_glut_run.py --frames N --out DIR prog.py [args]

The texgl side of tests/corpus/test_pyopengl_demo.py: seeds Python's and
NumPy's random generators (as tests/corpus/mesa_glut_run.py does on the Mesa
side, so programs that draw random particles draw the same ones), makes
time.time() follow GLUT's virtual clock (:func:`virtual_wall_clock`), sets
``TEXGL_GLUT_FRAMES=N`` and ``TEXGL_GLUT_OUTPUT=DIR/window.png`` and calls
``texgl.cli.main(["run", prog.py, args...])``.  The exit status is texgl
run's.
"""

from __future__ import annotations

import argparse
import os
import random
import sys

SEED = 1234
#: time.time() at virtual time 0 (both sides): 2001-09-09 01:46:40 UTC.
EPOCH = 1_000_000_000.0


def seed_random() -> None:
    """The same start for the program's random numbers on both sides."""
    random.seed(SEED)
    try:
        import numpy as np
        np.random.seed(SEED)
    except ImportError:
        pass


def virtual_wall_clock(elapsed_ms) -> None:
    """Make time.time() follow the GLUT virtual clock: ``EPOCH + elapsed_ms() / 1000``
    (time.perf_counter() and time.monotonic(): ``elapsed_ms() / 1000``).

    Programs that animate with time.time() (rather than GLUT_ELAPSED_TIME)
    then draw the same frames on both sides; time.sleep returns at once.
    """
    import time
    time.time = lambda: EPOCH + elapsed_ms() / 1000.0
    time.perf_counter = time.monotonic = lambda: elapsed_ms() / 1000.0
    time.sleep = lambda seconds: None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=1)
    ap.add_argument("--out", required=True)
    ap.add_argument("program")
    ap.add_argument("args", nargs=argparse.REMAINDER)
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    os.environ["TEXGL_GLUT_FRAMES"] = str(a.frames)
    os.environ["TEXGL_GLUT_OUTPUT"] = os.path.join(a.out, "window.png")
    from texgl.cli import main as texgl_main
    from texgl.glut import window
    virtual_wall_clock(lambda: window.state().clock)
    seed_random()
    return texgl_main(["run", a.program] + list(a.args))


if __name__ == "__main__":
    sys.exit(main())
