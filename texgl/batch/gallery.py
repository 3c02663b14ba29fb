"""The gallery (texgl/gallery.py) rendered on a Dask cluster, one task per scene."""

from __future__ import annotations

from pathlib import Path

from . import cluster, tasks
from .output import atomic_write

__all__ = ["render_gallery", "render_scenes"]


def render_scenes(out_dir, names, client=None, workers=None, progress=None) -> dict:
    """Render registry scenes on a cluster and write ``<name>.png`` (atomically) to ``out_dir``.

    Returns
    -------
    dict
        name -> ``{'ok', 'ms', 'error' (a traceback, when not ok), 'checksum'}``.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = list(names)
    records: dict[str, dict] = {}

    def on_result(i, res):
        if res["ok"]:
            atomic_write(out / f"{res['name']}.png", res.pop("data"))
        records[names[i]] = res
        bar.advance(failed=not res["ok"])

    def on_error(i, exc):
        records[names[i]] = {"name": names[i], "ok": False, "ms": 0.0,
                             "error": f"the task failed on the cluster: {type(exc).__name__}: {exc}"}
        bar.advance(failed=True)

    with cluster.connect(client, workers) as c:
        bar = cluster.Progress(progress, len(names), "texgl gallery", unit="scene")
        try:
            cluster.stream(c, tasks.gallery_task, ((i, (n,)) for i, n in enumerate(names)),
                           on_result, on_error, max(8, 4 * cluster.total_threads(c)), "gallery")
        finally:
            bar.close()
    return records


def render_gallery(out_dir, names=None, client=None, workers=None, progress=None):
    """:func:`texgl.gallery.build_gallery` with the scenes rendered on a Dask cluster.

    Parameters
    ----------
    out_dir : str or Path
    names : iterable of str, optional
        Default: every gallery scene.
    client : None, str or distributed.Client
        None starts a local cluster (``workers`` processes, default one per core).
    workers : int, optional
    progress : bool or callable, optional

    Returns
    -------
    (Path, int)
        index.html and the number of scenes that failed.
    """
    from texgl.gallery import build_gallery
    if client is None and workers is None:
        workers = cluster.default_workers()
    return build_gallery(out_dir, names=names, client=client, workers=workers, progress=progress)
