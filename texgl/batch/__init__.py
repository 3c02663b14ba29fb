"""Batch rendering on Dask: parameter sweeps, many GLUT programs and the gallery.

Needs the ``batch`` extra (``pip install 'texgl[batch]'``: dask[distributed],
zarr, tqdm); ``import texgl`` never imports it.

* :func:`render_sweep` renders ``func(**point)`` for every point of a grid,
  one task per point, each on a fresh current :class:`texgl.Context`; it
  returns the images in grid order or streams them to a folder of PNGs
  with a ``manifest.json``, or to a Zarr array.
* :func:`run_programs` runs unchanged PyOpenGL/GLUT programs headless, as
  ``texgl run`` does, one task each, with a timeout.
* :func:`render_gallery` renders the gallery's scenes as tasks.

Each takes ``client``: None starts a local cluster (one single-threaded
worker process per core, closed at the end), a string is a scheduler
address, a :class:`distributed.Client` is used as it is
(:func:`local_cluster` makes one to reuse across calls).

Guarantees: the images equal :func:`render_point` called in one process,
bit for bit; a lost worker's tasks run again elsewhere, and every result is
written once, by the client, through a temporary file and a rename; the
manifest is written last, so it is complete or absent; a re-run skips the
points already there; at most ``max_in_flight`` images are in flight, and
each task's allocations are capped at its share of the worker's memory
(``texgl.config.MAX_ALLOCATION``).

Examples
--------
A script (worker processes of the local cluster re-import ``__main__``,
hence the guard)::

    from texgl.GL import *
    from texgl import batch

    def spin(angle):
        glRotatef(angle, 0, 0, 1)
        glRectf(-0.5, -0.5, 0.5, 0.5)

    if __name__ == "__main__":
        images = batch.render_sweep(spin, {"angle": range(0, 90, 10)}, size=(64, 64))
        report = batch.render_sweep(spin, {"angle": range(360)}, size=(64, 64),
                                    output="spin/")          # spin/manifest.json
"""

import importlib

# Names -> submodule.  Loaded on first use (PEP 562), so ``import texgl.batch``
# and its Dask-free parts (grid, tasks, output) work without the extra; the
# first Dask-backed name imports Dask.
_EXPORTS = {
    "render_sweep": "sweep", "SweepReport": "sweep", "BatchError": "sweep",
    "run_programs": "programs", "ProgramResult": "programs", "ProgramsReport": "programs",
    "render_gallery": "gallery",
    "connect": "cluster", "local_cluster": "cluster",
    "render_point": "tasks", "load_function": "tasks", "FileFunction": "tasks",
    "image_checksum": "tasks", "warm_up": "tasks",
    "expand_grid": "grid", "parse_grid": "grid", "parse_size": "grid", "GridError": "grid",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'texgl.batch' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_EXPORTS))
