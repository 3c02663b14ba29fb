"""The Dask side: which cluster, warming workers up, and a bounded stream of tasks.

``client=None`` starts a :class:`distributed.LocalCluster` on 127.0.0.1 with
one single-threaded worker process per core (Numba's own threads set to 1
too, so the cores are not oversubscribed), sharing texgl's Numba cache
directory (:func:`texgl._cache.cache_dir`).  A scheduler address (a string)
connects a :class:`distributed.Client`; a Client is used as it is.

Every worker warms up once (:func:`texgl.batch.tasks.warm_up`, through a
worker plugin that also covers workers that join or are restarted later).
The first worker warms up alone before the others, so on a cold cache one
process compiles the kernels and the others load them from disk.

:func:`stream` keeps at most ``window`` tasks in flight and hands each
result to a callback as it arrives, then releases it: the client and the
scheduler hold a bounded number of images whatever the sweep's length.
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import logging
import os
import sys
import uuid

try:
    import dask
    from distributed import Client, WorkerPlugin, as_completed
except ImportError as e:                     # pragma: no cover - exercised without the extra
    raise ImportError("texgl.batch needs Dask: pip install 'texgl[batch]' "
                      f"(dask[distributed], zarr, tqdm) ({e})") from None

from . import tasks

__all__ = ["connect", "local_cluster", "stream", "Progress", "WarmUp", "default_workers"]


def default_workers() -> int:
    """One worker per core this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):        # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _worker_env() -> dict:
    from texgl import _cache
    # One core per worker process: texgl's parallel kernels use one Numba
    # thread in each task (tasks.limit_threads).  Not NUMBA_NUM_THREADS: Numba
    # refuses a change of it once its thread pool is up.
    return {"TEXGL_CACHE_DIR": str(_cache.cache_dir(create=True)),
            tasks.THREADS_ENV: "1"}


#: Dask settings for texgl's local workers (measured on a 256x256 textured,
#: lit teapot frame: 17-20 ms in a plain process).
#:
#: * The nanny exports MALLOC_TRIM_THRESHOLD_=65536 before it spawns a worker
#:   (so freed memory goes back to the OS at once).  Setting it at all also
#:   turns off glibc's dynamic mmap threshold: every large temporary array of
#:   a frame is then a fresh mmap with its page faults, and frames took 28-35
#:   ms.  None unsets it (a value the user exported is kept).
#: * The worker's statistical profiler samples every thread's stack every
#:   10 ms; off, since texgl's time is in its kernels.
#:
#: For ``dask worker`` on a cluster the same two settings go in a Dask YAML
#: file (README: running on a cluster).
WORKER_CONFIG = {"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
                 "distributed.worker.profile.enabled": False}


def local_cluster(workers: int | None = None, memory_limit="auto") -> Client:
    """Start a LocalCluster on 127.0.0.1 and return a Client to it.

    Parameters
    ----------
    workers : int, optional
        Worker processes (one thread each); default one per core.
    memory_limit : str or int
        Per worker, as Dask's ``memory_limit`` ('auto': the machine's memory
        shared between the workers).

    Returns
    -------
    distributed.Client
        ``client.close()`` also closes the cluster.
    """
    n = default_workers() if workers is None else workers
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"texgl.batch: workers must be a positive integer, got {workers!r}")
    # A Client given cluster keywords starts the LocalCluster itself and
    # closes it with client.close().  Everything listens on 127.0.0.1 only; the
    # scheduler's HTTP endpoint (there even without a dashboard) on a free port.
    with dask.config.set(WORKER_CONFIG):
        return Client(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address="127.0.0.1:0", silence_logs=logging.ERROR,
                      memory_limit=memory_limit, env=_worker_env(), set_as_default=False)


@contextlib.contextmanager
def connect(client=None, workers: int | None = None):
    """The Client to use, as a context manager (closing only what it opened).

    Parameters
    ----------
    client : None, str or distributed.Client
        None starts a local cluster (:func:`local_cluster`); a string is a
        scheduler address ('tcp://host:8786'); a Client is used as it is.
    workers : int, optional
        Worker count of a local cluster (only with ``client=None``).
    """
    if client is None:
        c = local_cluster(workers)
        try:
            prepare(c)
            yield c
        finally:
            c.close()
    elif isinstance(client, str):
        if workers is not None:
            raise ValueError("texgl.batch: workers applies to the local cluster only, "
                             "not with a scheduler address")
        try:
            c = Client(client, timeout="10s", set_as_default=False)
        except (OSError, TimeoutError) as e:
            raise ConnectionError(f"texgl.batch: cannot reach the Dask scheduler at {client} "
                                  f"({type(e).__name__}: {e})") from None
        try:
            prepare(c)
            yield c
        finally:
            c.close()
    elif isinstance(client, Client):
        if workers is not None:
            raise ValueError("texgl.batch: workers applies to the local cluster only, "
                             "not with a Client")
        prepare(client)
        yield client
    else:
        raise TypeError("texgl.batch: client must be None, a scheduler address string or a "
                        f"dask.distributed.Client, got {type(client).__name__}")


class WarmUp(WorkerPlugin):
    """Worker plugin: :func:`texgl.batch.tasks.warm_up` once per worker process.

    It runs in a thread of the worker, not on its event loop, so a long
    first compile does not stall the worker's heartbeats.
    """

    name = "texgl-warm-up"

    async def setup(self, worker):
        loop = asyncio.get_running_loop()
        await loop.run_in_executor(None, tasks.warm_up)


def prepare(client: Client, timeout: float = 600) -> None:
    """Warm every worker up: the first alone, then the rest (and any later one) by plugin."""
    if getattr(client, "_texgl_prepared", False):
        return
    try:
        client.wait_for_workers(1, timeout=timeout)
    except TimeoutError:
        raise TimeoutError(f"texgl.batch: no Dask worker joined within {timeout:.0f} s") from None
    first = sorted(client.scheduler_info(n_workers=-1)["workers"])[:1]
    if first:
        client.submit(tasks.warm_up, workers=first, pure=False,
                      key=f"texgl-warm-up-{uuid.uuid4().hex}").result()
    client.register_plugin(WarmUp(), name=WarmUp.name)
    client._texgl_prepared = True


class Progress:
    """A progress bar (tqdm on stderr) or a callback ``progress(done, total)``.

    Parameters
    ----------
    progress : None, bool or callable
    total : int
    desc, unit : str
        Bar label and what is counted.
    """

    def __init__(self, progress, total: int, desc: str, unit: str = "frame"):
        self.total, self.done, self.failed = total, 0, 0
        self.callback = progress if callable(progress) else None
        self.bar = None
        if progress is True:
            from tqdm import tqdm
            self.bar = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr,
                            dynamic_ncols=True, smoothing=0.1)

    def advance(self, failed: bool = False, n: int = 1) -> None:
        self.done += n
        self.failed += n if failed else 0
        if self.bar is not None:
            self.bar.update(n)
            if self.failed:
                self.bar.set_postfix(failed=self.failed, refresh=False)
        if self.callback is not None:
            self.callback(self.done, self.total)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def stream(client: Client, func, jobs, on_result, on_error, window: int, label: str) -> int:
    """Run ``func(*args)`` for each (index, args) of ``jobs``, ``window`` at a time.

    ``on_result(index, result)`` and ``on_error(index, exception)`` are
    called in the client as tasks finish (exceptions are Dask's: a task
    whose workers kept dying raises KilledWorker).  Each finished future is
    released before the next task is submitted.  If the client is
    interrupted, the tasks in flight are cancelled.  Returns the peak
    number of tasks in flight.
    """
    token = uuid.uuid4().hex[:12]
    it = iter(jobs)
    inflight: dict = {}                       # key -> (index, future)
    # with_results: the client's event loop gathers each result as it finishes,
    # instead of one blocking round trip per future from this thread.
    ac = as_completed(loop=client.loop, with_results=True, raise_errors=False)
    peak = 0

    def top_up():
        # Refill in batches, once half the window has drained: one client.map
        # is one message to the scheduler, where one submit per task cost the
        # client process (which hosts a local scheduler) about 3 ms more CPU
        # per task.
        nonlocal peak
        if len(inflight) > window // 2:
            return
        batch = list(itertools.islice(it, window - len(inflight)))
        if not batch:
            return
        indices = [index for index, _ in batch]
        columns = list(zip(*(args for _, args in batch)))
        futures = client.map(func, *columns, key=[f"texgl-{label}-{token}-{i}" for i in indices],
                             pure=False)
        for index, fut in zip(indices, futures):
            inflight[fut.key] = (index, fut)
        ac.update(futures)
        peak = max(peak, len(inflight))

    try:
        top_up()
        for fut, res in ac:
            index, _ = inflight.pop(fut.key)
            if fut.status == "finished":
                on_result(index, res)
            else:                             # KilledWorker, CancelledError, ...
                on_error(index, res if isinstance(res, BaseException)
                         else RuntimeError(f"task {fut.key} {fut.status}"))
            res = None
            fut.release()
            top_up()
    except BaseException:
        client.cancel([f for _, f in inflight.values()])
        raise
    return peak


def total_threads(client: Client) -> int:
    """Worker threads in the cluster now (at least 1)."""
    info = client.scheduler_info(n_workers=-1)["workers"]
    return max(1, sum(int(w.get("nthreads", 1)) for w in info.values()))


__all__ += ["prepare", "total_threads"]
