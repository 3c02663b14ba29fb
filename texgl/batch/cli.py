"""``texgl batch sweep``, ``texgl batch programs`` and ``texgl gallery --scheduler``.

Usage errors (a bad grid, size, file, or an unreachable scheduler) print one
line and exit with status 2; failed points or programs are listed after the
summary and give status 1.
"""

from __future__ import annotations

import json
import sys

__all__ = ["cmd_sweep", "cmd_programs", "cmd_gallery", "USAGE_ERRORS"]

USAGE_ERRORS = (ValueError, TypeError, FileNotFoundError, ConnectionError, NotImplementedError,
                TimeoutError, OSError)


def _usage(cmd: str, e: Exception) -> int:
    msg = str(e).splitlines()[0] if str(e) else type(e).__name__
    for prefix in ("render_sweep: ", "run_programs: ", "texgl.batch: ", "build_gallery: "):
        if msg.startswith(prefix):
            msg = msg[len(prefix):]
    print(f"texgl {cmd}: {msg}", file=sys.stderr)
    return 2


def _client(args):
    if args.scheduler and args.workers is not None:
        raise ValueError("--workers starts a local cluster; it cannot be combined with --scheduler")
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be at least 1, got {args.workers}")
    return args.scheduler or None


def _grid(spec: str):
    from .grid import GridError, parse_grid
    if spec.startswith("@"):
        try:
            with open(spec[1:]) as f:
                grid = json.load(f)
        except OSError as e:
            raise GridError(f"bad --grid {spec!r}: cannot read {spec[1:]} ({e.strerror})") from None
        except ValueError as e:
            raise GridError(f"bad --grid {spec!r}: {spec[1:]} is not JSON ({e})") from None
        if not isinstance(grid, (dict, list)):
            raise GridError(f"bad --grid {spec!r}: the JSON must be an object of value lists "
                            "or a list of objects")
        return grid
    return parse_grid(spec)


def _list_failures(lines, limit=10):
    for line in lines[:limit]:
        print(f"  {line}", file=sys.stderr)
    if len(lines) > limit:
        print(f"  ... and {len(lines) - limit} more", file=sys.stderr)


def cmd_sweep(args) -> int:
    """``texgl batch sweep FILE.py:FUNC --grid ... --size WxH --out DIR``."""
    from . import load_function, render_sweep
    from .grid import parse_size
    try:
        func = load_function(args.function)
        grid = _grid(args.grid)
        size = parse_size(args.size)
        client = _client(args)
        report = render_sweep(func, grid, size=size, client=client, output=args.out,
                              format=args.format, workers=args.workers,
                              progress=not args.quiet)
    except USAGE_ERRORS as e:
        return _usage("batch sweep", e)
    print(f"texgl batch sweep: {report.summary()}; {report.output}")
    if report.failed:
        print(f"texgl batch sweep: {len(report.failed)} point(s) failed:", file=sys.stderr)
        _list_failures([f"point {f['index']} {json.dumps(f['params'], default=repr)}: {f['error']}"
                        for f in report.failed])
        return 1
    return 0


def cmd_programs(args) -> int:
    """``texgl batch programs PROG.py... --frames N --out DIR``."""
    from . import run_programs
    try:
        client = _client(args)
        report = run_programs(args.programs, frames=args.frames, keys=args.keys, client=client,
                              every_frame=args.every_frame,
                              output=args.out, timeout=args.timeout, workers=args.workers,
                              progress=not args.quiet)
    except USAGE_ERRORS as e:
        return _usage("batch programs", e)
    print(f"texgl batch programs: {report.summary()}; {report.output}")
    if report.failed:
        print(f"texgl batch programs: {len(report.failed)} program(s) failed:", file=sys.stderr)
        lines = []
        for r in report.failed:
            last = next((ln for ln in reversed(r.stderr.strip().splitlines()) if ln.strip()), "")
            what = (f"timed out after {r.seconds:.0f} s" if r.status == "timeout"
                    else f"exit status {r.exit_code}")
            lines.append(f"{r.path}: {what}{': ' + last if last else ''}")
        _list_failures(lines)
        return 1
    return 0


def cmd_gallery(args) -> int:
    """``texgl gallery --catalogue OUT/ --scheduler ADDR`` (or ``--workers N``)."""
    import time

    from texgl.gallery import build_gallery
    t0 = time.perf_counter()
    try:
        client = _client(args)
        index, failed = build_gallery(args.out_dir, names=args.names or None, client=client,
                                      workers=args.workers, progress=True)
    except USAGE_ERRORS as e:
        return _usage("gallery", e)
    n = len(args.names) if args.names else None
    seconds = time.perf_counter() - t0
    if n is None:
        from texgl.scenes import REGISTRY
        n = sum(1 for s in REGISTRY.values() if s.gallery)
    print(f"texgl gallery: {n - failed} done, {failed} failed of {n} in {seconds:.1f} s, "
          f"wall time with the cluster set-up ({(n - failed) / seconds if seconds > 0 else 0:.1f} "
          "frames/s)", file=sys.stderr)
    print(index)
    if failed:
        print(f"texgl gallery: {failed} scene(s) failed to render (see {index})", file=sys.stderr)
        return 1
    return 0
