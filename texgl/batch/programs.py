"""run_programs: unchanged GLUT programs, headless, one task each."""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import cluster, tasks
from .output import atomic_write

__all__ = ["run_programs", "ProgramResult", "ProgramsReport", "PROGRAMS_MANIFEST"]

PROGRAMS_MANIFEST = "programs.json"


@dataclass
class ProgramResult:
    """One program's run.

    Attributes
    ----------
    path : str
    name : str
        Unique name of the program in this run (its file stem, or more of
        its path when stems repeat); the output files start with it.
    status : {'ok', 'failed', 'timeout'}
        'failed': a non-zero exit status, or no window saved.
    exit_code : int or None
        The child's exit status (negative: killed by that signal).
    stderr, stdout : str
    images : list of numpy.ndarray
        The windows after the last frame (first window first).
    files : list of str
        Their PNG files (with an output folder).
    checksums : list of str
    seconds : float
    """

    path: str
    name: str
    status: str
    exit_code: int | None
    stderr: str
    stdout: str = ""
    images: list = field(default_factory=list)
    files: list = field(default_factory=list)
    checksums: list = field(default_factory=list)
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == "ok"


@dataclass
class ProgramsReport:
    """What run_programs did: ``results`` in the order of ``paths``."""

    results: list
    seconds: float = 0.0
    frames: int = 1
    output: Path | None = None

    @property
    def failed(self) -> list:
        return [r for r in self.results if not r.ok]

    @property
    def frames_per_second(self) -> float:
        done = sum(1 for r in self.results if r.ok)
        return done * self.frames / self.seconds if self.seconds > 0 else 0.0

    def summary(self) -> str:
        done = sum(1 for r in self.results if r.ok)
        timeouts = sum(1 for r in self.results if r.status == "timeout")
        return (f"{done} done, {len(self.failed)} failed ({timeouts} timed out) of "
                f"{len(self.results)} programs in {self.seconds:.1f} s "
                f"({self.frames_per_second:.1f} frames/s)")


def _unique_names(paths: list[Path]) -> list[str]:
    """File stems, lengthened by parent folders (joined with '_') while any repeats."""
    depth = [1] * len(paths)
    for _ in range(64):
        names = ["_".join(list(p.parent.parts[-(d - 1):] if d > 1 else []) + [p.stem])
                 for p, d in zip(paths, depth)]
        seen: dict[str, list[int]] = {}
        for i, n in enumerate(names):
            seen.setdefault(n, []).append(i)
        clashes = [ix for ix in seen.values() if len(ix) > 1]
        if not clashes:
            return names
        for ix in clashes:
            for i in ix:
                depth[i] += 1
    return [f"{n}-{i}" for i, n in enumerate(names)]


def _keys_env(keys, frames: int) -> dict:
    """TEXGL_GLUT_KEYS (and enough TEXGL_GLUT_FRAMES) for ``keys``: a ``--keys``
    specification or a list of its entries, checked here so a bad entry fails
    before any task runs."""
    if keys is None or keys == "" or keys == [] or keys == ():
        return {}
    from ..glut.input import KeySpecError, parse_keys
    spec = keys if isinstance(keys, str) else ",".join(str(k) for k in keys)
    try:
        events = parse_keys(spec)
    except KeySpecError as exc:
        raise ValueError(f"run_programs: keys: {exc}") from None
    # Entry k is delivered before frame k + 1 (texgl run --keys).
    return {"TEXGL_GLUT_KEYS": spec, "TEXGL_GLUT_FRAMES": str(max(frames, len(events) + 1))}


def _file_name(name: str, f: dict) -> str:
    """Where one saved window image goes: NAME[-id].png, or NAME-frames/NNNN[-id].png."""
    suffix = "" if f["window"] is None else f"-{f['window']}"
    if f.get("frame") is None:
        return f"{name}{suffix}.png"
    return f"{name}-frames/{f['frame']:04d}{suffix}.png"


def run_programs(paths, frames: int = 1, keys=None, client=None, output=None, *,
                 timeout: float = 60.0, workers=None, progress=None,
                 every_frame: bool = False) -> ProgramsReport:
    """Run unchanged PyOpenGL/GLUT programs headless on a Dask cluster, one task each.

    Each program runs as ``texgl run PROG`` does (texgl serves its
    ``OpenGL.*`` imports, glutMainLoop runs ``frames`` frames headless and
    each window is saved), in a child process of the worker, in the
    program's folder, with a timeout.  A program that crashes, exits with a
    non-zero status or hangs is recorded, and the others go on.

    Parameters
    ----------
    paths : iterable of str or Path
        The programs.  Their source travels with the task, so a worker that
        cannot see the file runs a copy (without the files beside it).
    frames : int
        TEXGL_GLUT_FRAMES: display iterations before the windows are saved.
    keys : None, str or list of str
        Scripted input, as ``texgl run --keys`` takes it (``"l,up,click:left@10,20"``
        or the list of its entries): entry k is delivered before frame k + 1,
        and at least entries + 1 frames run.
    client : None, str or distributed.Client
        As for :func:`render_sweep`.
    output : None, str or Path
        A folder: ``NAME.png`` (window 1's last frame), ``NAME-<id>.png``
        (other windows), with ``every_frame`` also ``NAME-frames/0001.png``,
        ``0002.png``, ... (``0001-<id>.png`` for other windows),
        ``NAME.stderr.txt`` (when it wrote to stderr) and ``programs.json``
        (every program's status, exit code, files and checksums; written
        atomically at the end).  None: the images stay in the results.
    timeout : float
        Seconds a program may run before it is killed (status 'timeout').
    workers : int, optional
        Worker processes of the local cluster.
    progress : bool or callable, optional
        As for :func:`render_sweep`.
    every_frame : bool
        Save every frame of every window, not only the last (``texgl run
        --output frame%04d.png``).

    Returns
    -------
    ProgramsReport
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [Path(p) for p in paths]
    if not paths:
        raise ValueError("run_programs: no programs given")
    for p in paths:
        if not p.is_file():
            raise FileNotFoundError(f"run_programs: no such program: {p}")
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 0:
        raise ValueError(f"run_programs: frames must be an integer >= 0, got {frames!r}")
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout > 0:
        raise ValueError(f"run_programs: timeout must be a positive number of seconds, got {timeout!r}")
    keys_env = _keys_env(keys, frames)
    names = _unique_names([p.resolve() for p in paths])
    out = Path(output) if output is not None else None
    if out is not None:
        if out.exists() and not out.is_dir():
            raise ValueError(f"run_programs: output {str(out)!r} exists and is not a folder")
        out.mkdir(parents=True, exist_ok=True)
        try:
            (out / PROGRAMS_MANIFEST).unlink()      # complete or absent
        except FileNotFoundError:
            pass
    results: list[ProgramResult | None] = [None] * len(paths)
    report = ProgramsReport(results=results, frames=frames, output=None)

    def on_result(i, res):
        r = ProgramResult(path=str(paths[i]), name=names[i], status=res["status"],
                          exit_code=res["exit_code"], stderr=res["stderr"], stdout=res["stdout"],
                          seconds=res["seconds"])
        for f in res["files"]:
            r.checksums.append(f["checksum"])
            if out is not None:
                fname = _file_name(names[i], f)
                if f.get("frame") is not None:
                    (out / f"{names[i]}-frames").mkdir(exist_ok=True)
                atomic_write(out / fname, f["data"])
                r.files.append(fname)
            else:
                r.images.append(tasks.decode_png(f["data"])[0])
        if out is not None and r.stderr:
            atomic_write(out / f"{names[i]}.stderr.txt", r.stderr.encode())
        results[i] = r
        bar.advance(failed=not r.ok)

    def on_error(i, exc):
        results[i] = ProgramResult(path=str(paths[i]), name=names[i], status="failed",
                                   exit_code=None, stderr=f"{type(exc).__name__}: {exc}")
        bar.advance(failed=True)

    with cluster.connect(client, workers) as c:
        window = max(8, 4 * cluster.total_threads(c))
        bar = cluster.Progress(progress, len(paths), "texgl programs", unit="program")
        jobs = ((i, (str(p.resolve()), p.read_bytes(), frames, float(timeout), i, keys_env,
                     bool(every_frame)))
                for i, p in enumerate(paths))
        t0 = time.perf_counter()
        try:
            cluster.stream(c, tasks.program_task, jobs, on_result, on_error, window, "program")
        finally:
            bar.close()
            report.seconds = time.perf_counter() - t0
    if out is not None:
        import texgl
        body = {"texgl": texgl.__version__, "frames": frames, "timeout": timeout,
                "checksum": "sha256 of the RGBA pixel bytes, top row first",
                "programs": [{"program": r.path, "name": r.name, "status": r.status,
                              "exit_code": r.exit_code, "seconds": round(r.seconds, 3),
                              "files": r.files, "checksums": r.checksums,
                              "stderr": f"{r.name}.stderr.txt" if r.stderr else None,
                              "stderr_tail": r.stderr[-2000:]} for r in results]}
        report.output = out / PROGRAMS_MANIFEST
        atomic_write(report.output, json.dumps(body, indent=1).encode(), fsync=True)
    return report

