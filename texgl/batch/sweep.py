"""render_sweep: one frame per grid point, on a Dask cluster."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from . import cluster, tasks
from .grid import GridError, check_size, expand_grid, jsonable_params

__all__ = ["render_sweep", "SweepReport", "BatchError"]


class BatchError(RuntimeError):
    """Some points or programs failed; ``.report`` has the details."""

    def __init__(self, message: str, report):
        super().__init__(message)
        self.report = report


@dataclass
class SweepReport:
    """What a sweep did.

    Attributes
    ----------
    total : int
        Points in the grid.
    rendered : int
        Points rendered in this run.
    skipped : int
        Points already in the output with matching checksums.
    failed : list of dict
        ``{'index', 'params', 'error', 'traceback'}`` per failed point.
    seconds : float
        Wall time of the run (cluster start-up excluded).
    peak_in_flight : int
        Most tasks submitted and not yet collected at any time.
    output : Path or None
        The manifest (PNG folder) or the Zarr array.
    """

    total: int
    rendered: int = 0
    skipped: int = 0
    failed: list = field(default_factory=list)
    seconds: float = 0.0
    peak_in_flight: int = 0
    output: Path | None = None

    @property
    def frames_per_second(self) -> float:
        """Frames rendered per second of wall time."""
        return self.rendered / self.seconds if self.seconds > 0 else 0.0

    def summary(self) -> str:
        """One line: done, skipped, failed, time, frames per second."""
        return (f"{self.rendered} done, {self.skipped} skipped, {len(self.failed)} failed "
                f"of {self.total} in {self.seconds:.1f} s ({self.frames_per_second:.1f} frames/s)")


def _check_func(func, points):
    if not callable(func):
        raise TypeError(f"render_sweep: func must be callable, got {type(func).__name__} {func!r}")
    names, var_kw = tasks.call_spec(func)
    if var_kw:
        return
    for i, p in enumerate(points):
        unknown = sorted(set(p) - names)
        if unknown:
            fname = getattr(func, "__name__", None) or getattr(func, "name", repr(func))
            raise GridError(f"render_sweep: {fname}() has no parameter {unknown[0]!r} "
                            f"(point {i}; its parameters: {', '.join(sorted(names)) or 'none'})")


def _budget_check(size):
    from texgl import config
    from texgl.context import BYTES_PER_PIXEL
    w, h = size
    need = w * h * BYTES_PER_PIXEL
    if need > config.MAX_ALLOCATION:
        raise ValueError(f"render_sweep: a {w}x{h} frame needs about {need >> 20} MiB, more than "
                         f"texgl.config.MAX_ALLOCATION ({config.MAX_ALLOCATION >> 20} MiB)")


def _meta(keys, report) -> dict:
    import texgl
    return {"texgl": texgl.__version__, "keys": keys, "failed": len(report.failed)}


def _output(output, fmt, points_json, size, keys):
    from .output import PngFolder, ZarrOutput
    if output is None:
        return None
    path = Path(output)
    if fmt is None:
        fmt = "zarr" if path.suffix.lower() == ".zarr" else "png"
    if fmt == "png":
        return PngFolder(path, points_json, size)
    if fmt == "zarr":
        return ZarrOutput(path, points_json, size, keys)
    raise ValueError(f"render_sweep: format must be 'png' or 'zarr', got {fmt!r}")


def render_sweep(func, grid, size=(256, 256), client=None, output=None, *, format=None,
                 workers=None, progress=None, max_in_flight=None):
    """Render ``func`` at every point of ``grid`` on a Dask cluster.

    Each point is one task: a fresh current :class:`texgl.Context` of
    ``size`` (or an :class:`texgl.api.Renderer`, see
    :func:`texgl.batch.render_point`), ``func(**point)``, and the image.
    The images are bit-identical to calling :func:`texgl.batch.render_point`
    for each point in one process.

    Parameters
    ----------
    func : callable
        Draws with texgl.GL/GLU/GLUT calls.  It is pickled to the workers
        (cloudpickle): a function of an importable module by reference, one
        defined in ``__main__`` by value; :func:`texgl.batch.load_function`
        ships a function of a file with its source.
    grid : dict of lists or list of dicts
        See :func:`texgl.batch.expand_grid`.
    size : (int, int)
        Width and height of every frame.
    client : None, str or distributed.Client
        None: a local cluster (one single-threaded worker per core, closed
        at the end); a scheduler address; or a Client.
    output : None, str or Path
        None returns the images.  A folder receives ``NNNNN.png`` and
        ``manifest.json``; a path ending in ``.zarr`` (or ``format='zarr'``)
        becomes a Zarr array (n, h, w, 4) with the points as attributes.
        Results stream to the output as they arrive; a re-run skips the
        points already there (same parameters, matching checksum).
    format : {'png', 'zarr'}, optional
        Output kind when the suffix should not decide.
    workers : int, optional
        Worker processes of the local cluster (``client=None`` only).
    progress : bool or callable, optional
        True draws a progress bar on stderr; a callable gets ``(done, total)``
        after each point.
    max_in_flight : int, optional
        Tasks submitted ahead of collection (default eight per worker thread, at
        least 16); they are submitted in batches once half have come back;
        bounds the memory the client and the scheduler hold.

    Returns
    -------
    list of numpy.ndarray or SweepReport
        With ``output=None`` the (h, w, 4) uint8 images in grid order;
        otherwise the report (it is also ``.report`` of a BatchError).

    Raises
    ------
    BatchError
        With ``output=None``, when a point failed (the message names the
        first; ``.report.failed`` lists them all).
    GridError, TypeError, ValueError
        Bad grid, size, function or output, before anything is submitted.
    """
    size = check_size(size)
    if max_in_flight is not None and (isinstance(max_in_flight, bool) or
                                      not isinstance(max_in_flight, int) or max_in_flight < 1):
        raise ValueError(f"render_sweep: max_in_flight must be a positive integer, "
                         f"got {max_in_flight!r}")
    points = expand_grid(grid)
    _check_func(func, points)
    _budget_check(size)
    keys = list(dict.fromkeys(k for p in points for k in p))
    points_json = jsonable_params(points) if output is not None else None
    out = _output(output, format, points_json, size, keys)
    encode = "png" if out is not None and out.kind == "png" else "array"
    report = SweepReport(total=len(points))
    images = [None] * len(points) if out is None else None

    todo = []
    for i in range(len(points)):
        checksum = out.existing(i) if out is not None else None
        if checksum is not None:
            out.skip(i, checksum)
            report.skipped += 1
        else:
            todo.append(i)

    if not todo:                     # everything is there already: no cluster needed
        report.output = out.finish(_meta(keys, report))
        return report

    with cluster.connect(client, workers) as c:
        window = max_in_flight or max(16, 8 * cluster.total_threads(c))
        bar = cluster.Progress(progress, len(todo), "texgl sweep")
        pj = [tasks.dumps(p) for p in points_json] if points_json is not None else None

        def on_result(i, res):
            if res["ok"]:
                if out is None:
                    images[i] = res["data"]
                else:
                    out.write(i, res)
                report.rendered += 1
            else:
                on_fail(i, res["error"], res.get("traceback", ""))
            bar.advance(failed=not res["ok"])

        def on_fail(i, error, tb=""):
            report.failed.append({"index": i, "params": points[i], "error": error, "traceback": tb})
            if out is not None:
                out.fail(i, error)

        def on_error(i, exc):
            on_fail(i, f"{type(exc).__name__}: {exc}")
            bar.advance(failed=True)

        jobs = ((i, (func, points[i], size, i, encode, pj[i] if pj is not None else None))
                for i in todo)
        t0 = time.perf_counter()
        try:
            report.peak_in_flight = cluster.stream(
                c, tasks.sweep_task, jobs, on_result, on_error, window, "sweep")
        except BaseException:
            # Interrupted: what was written stays (a re-run resumes from it),
            # but no manifest claims the run finished.
            if out is not None:
                out.abort()
            raise
        finally:
            bar.close()
            report.seconds = time.perf_counter() - t0
    report.failed.sort(key=lambda f: f["index"])
    if out is not None:
        report.output = out.finish(_meta(keys, report))
        return report
    if report.failed:
        f = report.failed[0]
        raise BatchError(f"render_sweep: {len(report.failed)} of {report.total} points failed; "
                         f"point {f['index']} {f['params']}: {f['error']}", report)
    return images
