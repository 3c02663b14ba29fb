"""Scaling of texgl.batch: a 256-point sweep at 256x256, serial and on 1 and 2 local workers.

    python benchmarks/batch_scaling.py [--points 256] [--size 256] [--repeat 3]

One run measures:

* serial: :func:`texgl.batch.render_point` in a loop in this process (what
  the batch results are compared with), with one Numba thread (as each
  worker task has) and with Numba's default (all cores for the tile kernel);
* local Dask clusters of 1 and of 2 single-threaded worker processes (both
  started first): ``render_sweep(..., output=None)`` (images gathered in
  grid order), and with 2 workers also streamed to a folder of PNGs with a
  manifest.

The four runs take turns, ``--repeat`` times, and each timing is the best
of its repeats (the VM and the other tenants of the machine add delays
that only ever add).  Cluster start-up and the workers' warm-up are timed
separately and are not in the frames per second.  The overhead per task is
(time on 1 worker - serial time with one thread) / points: scheduling, pickling the
function, sending the image back.  It prints a Markdown table.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from texgl.GL import (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST,  # noqa: E402
                      GL_LIGHT0, GL_LIGHTING, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_MODELVIEW,
                      GL_NEAREST, GL_PROJECTION, GL_QUADS, GL_RGB, GL_TEXTURE_2D,
                      GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER, GL_UNSIGNED_BYTE, glBegin,
                      glBindTexture, glClear, glClearColor, glColor3f, glDisable, glEnable, glEnd,
                      glGenTextures, glLoadIdentity, glMatrixMode, glNormal3f, glRotatef,
                      glTexCoord2f, glTexParameteri, glTranslatef, glVertex3f)
from texgl.GLU import gluBuild2DMipmaps, gluPerspective  # noqa: E402
from texgl.GLUT import glutSolidTeapot  # noqa: E402

_TEX = np.zeros((64, 64, 3), np.uint8)
_TEX[..., 0] = (np.indices((64, 64)).sum(0) // 8 % 2) * 200 + 40
_TEX[..., 1] = np.linspace(0, 255, 64, dtype=np.uint8)[None, :]
_TEX[..., 2] = 120


def frame(angle, filter):
    """A mipmapped textured floor seen in perspective, and a lit teapot turned by ``angle``."""
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(55, 1, 0.3, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, -0.6, -3)
    glRotatef(angle, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, _TEX)
    minf, magf = ((GL_NEAREST, GL_NEAREST) if filter == "nearest"
                  else (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minf)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magf)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1, 1, 1)
    glNormal3f(0, 1, 0)
    glBegin(GL_QUADS)
    for s, t, x, z in ((0, 0, -6, -6), (8, 0, 6, -6), (8, 8, 6, 6), (0, 8, -6, 6)):
        glTexCoord2f(s, t)
        glVertex3f(x, -0.4, z)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glTranslatef(0, 0.2, 0)
    glutSolidTeapot(0.6)


def grid(points: int) -> dict:
    return {"angle": [360 * k / (points // 2) for k in range(points // 2)],
            "filter": ["nearest", "linear"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=256)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)

    from texgl import batch
    from texgl.batch import cluster

    size = (args.size, args.size)
    g = grid(args.points)
    points = batch.expand_grid(g)
    n = len(points)

    batch.render_point(frame, points[0], size)                        # warm this process
    reference = [batch.render_point(frame, p, size) for p in points[:4]]
    clients, startup = {}, {}
    tmp = Path(tempfile.mkdtemp(prefix="texgl-bench-"))
    try:
        for workers in (1, 2):
            t0 = time.perf_counter()
            c = batch.local_cluster(workers)
            cluster.prepare(c)
            # this scene's kernels on every worker, outside the timings
            batch.render_sweep(frame, points[:2 * workers], size=size, client=c)
            startup[workers] = time.perf_counter() - t0
            clients[workers] = c

        import numba
        default_threads = numba.get_num_threads()

        def serial(threads):
            def run():
                numba.set_num_threads(threads)
                try:
                    for p in points:
                        batch.render_point(frame, p, size)
                finally:
                    numba.set_num_threads(default_threads)
            return run

        def gathered(workers):
            def run():
                images = batch.render_sweep(frame, g, size=size, client=clients[workers])
                assert all(np.array_equal(a, b) for a, b in zip(images[:4], reference)), \
                    "batch images differ from the serial ones"
            return run

        def to_png():
            shutil.rmtree(tmp / "out", ignore_errors=True)
            batch.render_sweep(frame, g, size=size, client=clients[2], output=tmp / "out")

        runs = [("serial loop, 1 Numba thread", None, serial(1)),
                (f"serial loop, {default_threads} Numba threads", None, serial(default_threads)),
                ("render_sweep, images returned", 1, gathered(1)),
                ("render_sweep, images returned", 2, gathered(2)),
                ("render_sweep, PNG folder + manifest", 2, to_png)]
        times = [[] for _ in runs]
        cpu = [[] for _ in runs]          # (this process, the workers) CPU seconds
        import psutil
        workers_of = {w: [psutil.Process(pid) for pid in c.run(os.getpid).values()]
                      for w, c in clients.items()}

        def worker_cpu(procs):
            return sum(sum(p.cpu_times()[:2]) for p in procs)

        # Interleaved repeats, so a change in the machine's load hits every run alike.
        for _ in range(args.repeat):
            for k, (_, workers, fn) in enumerate(runs):
                procs = workers_of.get(workers, [])
                c0, w0 = time.process_time(), worker_cpu(procs)
                t0 = time.perf_counter()
                fn()
                times[k].append(time.perf_counter() - t0)
                cpu[k].append((time.process_time() - c0, worker_cpu(procs) - w0))
    finally:
        for c in clients.values():
            c.close()
        shutil.rmtree(tmp, ignore_errors=True)

    best = [min(t) for t in times]
    t_serial, t_one = best[0], best[2]
    overhead_ms = 1000 * (t_one - t_serial) / n
    # CPU time does not depend on what else the machine runs: the serial loop's
    # CPU per frame against the CPU a 1-worker task costs the worker and the
    # client process (which also hosts the local scheduler).
    serial_cpu = min(c for c, _ in cpu[0])
    client_cpu = min(c for c, _ in cpu[2])
    worker_cpu_ = min(w for _, w in cpu[2])
    print(f"\n{n}-point sweep at {size[0]}x{size[1]} ({os.cpu_count()} cores, best of "
          f"{args.repeat}, load average {os.getloadavg()[0]:.1f} at the end).")
    print(f"Overhead per task, 1 worker against the serial loop with one thread: "
          f"{overhead_ms:.1f} ms of wall time; in CPU time the worker spends "
          f"{1000 * (worker_cpu_ - serial_cpu) / n:.1f} ms more per frame than the serial loop "
          f"({1000 * serial_cpu / n:.1f} ms), and the client with the scheduler "
          f"{1000 * client_cpu / n:.1f} ms per task.\n")
    print("| run | workers | cluster start + warm-up s | sweep s | frames/s | speed-up vs serial (1 thread) |")
    print("|---|---|---|---|---|---|")
    for (name, workers, _), t in zip(runs, best):
        st = f"{startup[workers]:.1f}" if workers else "-"
        print(f"| {name} | {workers or '-'} | {st} | {t:.2f} | {n / t:.1f} | {t_serial / t:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
