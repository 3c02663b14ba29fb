"""Benchmark texgl against Mesa softpipe and llvmpipe (a script, not a test).

    python benchmarks/run.py [--frames 5] [--only NAME ...] [--skip-softpipe] [--save DIR]

For each benchmark in benchmarks/bench_scenes.py it measures ms/frame over
``--frames`` frames after one warm-up frame, and reports the median and the
best (the shared 2-core VM adds delays of up to 2x at random; they only ever
add, so the best is the repeatable figure, for texgl and Mesa alike); each
frame's time
includes glFinish and the read-back of the whole colour buffer
(``glReadPixels`` on Mesa, ``Context.image()`` on texgl).  Mesa runs in
subprocesses with PYOPENGL_PLATFORM=osmesa and the right GALLIUM_DRIVER;
texgl runs in this process.  It also measures texgl's first frame in a fresh
process (import, Numba cache load or compile, setup and one frame), and how
far each texgl frame is from softpipe's.  Then, unless skipped: the cost of
one draw call (texgl and llvmpipe through PyOpenGL), texgl's cold start (a
new process with an empty Numba cache drawing a mipmapped, textured scene),
and gluBuild2DMipmaps.  Prints Markdown tables, with the threads each
renderer used.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

_T_START = time.perf_counter()
HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT))


# --- workers -----------------------------------------------------------------------

def _mesa_worker(driver: str, name: str, frames: int, out_npy: str | None) -> dict:
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ["GALLIUM_DRIVER"] = driver
    import numpy as np
    from OpenGL import GL, GLU, arrays, osmesa

    from bench_scenes import BENCHES

    b = BENCHES[name]
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((b.height, b.width, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, b.width, b.height)
    renderer = GL.glGetString(GL.GL_RENDERER).decode()
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)

    def one():
        b.frame(GL, GLU, state)
        GL.glFinish()
        return GL.glReadPixels(0, 0, b.width, b.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)

    t0 = time.perf_counter()
    state = b.setup(GL, GLU)
    setup_s = time.perf_counter() - t0
    data = one()  # warm-up
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        data = one()
        times.append(time.perf_counter() - t0)
    if out_npy:
        img = np.frombuffer(bytes(data), np.uint8).reshape(b.height, b.width, 4)[::-1]
        np.save(out_npy, img)
    osmesa.OSMesaDestroyContext(ctx)
    # llvmpipe rasterizes on LP_NUM_THREADS threads (default: one per CPU); softpipe on one.
    threads = (int(os.environ.get("LP_NUM_THREADS", os.cpu_count() or 1))
               if driver == "llvmpipe" else 1)
    return {"renderer": renderer, "times": times, "setup_s": setup_s, "threads": threads}


def _draw_cost(renderer: str, n: int = 2000) -> dict:
    """Microseconds of one draw call, per form, on a 64x64 context (tiny primitives).

    ``renderer`` is 'texgl' or a Mesa driver (through PyOpenGL).  Each form
    is timed over ``n`` calls between two glFinish calls (median of 3 runs):
    a textured glBegin/glEnd quad (4 glTexCoord2f + glVertex3f), a 4-vertex
    glDrawArrays(GL_QUADS) from client arrays, and a matrix change
    (glPushMatrix, glTranslatef, glRotatef, glPopMatrix: 4 calls).
    """
    import numpy as np
    if renderer == "texgl":
        import texgl
        from texgl import GL
        ctx = texgl.Context(64, 64)  # noqa: F841
    else:
        os.environ["PYOPENGL_PLATFORM"] = "osmesa"
        os.environ["GALLIUM_DRIVER"] = renderer
        from OpenGL import GL, arrays, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((64, 64, 4))
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 64, 64)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    img = np.full((8, 8, 4), 200, np.uint8)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    verts = np.array([[0, 0, 0], [0.02, 0, 0], [0.02, 0.02, 0], [0, 0.02, 0]], np.float32)
    tcs = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)

    def quad():
        GL.glBegin(GL.GL_QUADS)
        GL.glTexCoord2f(0, 0); GL.glVertex3f(0, 0, 0)            # noqa: E702
        GL.glTexCoord2f(1, 0); GL.glVertex3f(0.02, 0, 0)         # noqa: E702
        GL.glTexCoord2f(1, 1); GL.glVertex3f(0.02, 0.02, 0)      # noqa: E702
        GL.glTexCoord2f(0, 1); GL.glVertex3f(0, 0.02, 0)         # noqa: E702
        GL.glEnd()

    def arrays_():
        GL.glDrawArrays(GL.GL_QUADS, 0, 4)

    def matrix():
        GL.glPushMatrix()
        GL.glTranslatef(0.1, 0.2, 0.0)
        GL.glRotatef(10.0, 0.0, 0.0, 1.0)
        GL.glPopMatrix()

    out = {}
    for key, fn in (("begin_end_quad", quad), ("draw_arrays_quad", arrays_), ("matrix", matrix)):
        if key == "draw_arrays_quad":
            GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
            GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tcs)
        runs = []
        for _ in range(3):
            GL.glFinish()
            t0 = time.perf_counter()
            for _ in range(n):
                fn()
            GL.glFinish()
            runs.append((time.perf_counter() - t0) / n)
        out[key] = 1e6 * statistics.median(runs)
        if key == "draw_arrays_quad":
            GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
            GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    return out


def _texgl_run(name: str, frames: int, out_npy: str | None) -> dict:
    t0 = time.perf_counter()
    import numpy as np
    import texgl
    from texgl import GL, GLU

    from bench_scenes import BENCHES

    import_s = time.perf_counter() - t0
    b = BENCHES[name]
    t0 = time.perf_counter()
    ctx = texgl.Context(b.width, b.height)
    state = b.setup(GL, GLU)
    setup_s = time.perf_counter() - t0

    def one():
        b.frame(GL, GLU, state)
        GL.glFinish()
        return np.asarray(ctx.image())

    t0 = time.perf_counter()
    img = one()
    first_s = time.perf_counter() - t0
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        img = one()
        times.append(time.perf_counter() - t0)
    if out_npy:
        np.save(out_npy, img)
    import numba
    return {"times": times, "setup_s": setup_s, "import_s": import_s, "first_frame_s": first_s,
            "since_process_start_s": time.perf_counter() - _T_START,
            "threads": numba.get_num_threads()}


def _glu_build_cost(renderer: str, size: int = 1024, repeats: int = 3) -> dict:
    """Seconds for gluBuild2DMipmaps of a size x size RGBA8 image (median of ``repeats``).

    ``renderer`` is 'texgl' or a Mesa driver name (Mesa's libGLU through PyOpenGL).
    The image is not a power of two plus one texel (size - 1 x size + 1), so the
    cost includes GLU's area-weighted rescale as well as the halvings, and the
    power-of-two case (size x size, halvings only) is timed too.
    """
    import numpy as np
    if renderer == "texgl":
        import texgl
        from texgl import GL, GLU
        ctx = texgl.Context(8, 8)
    else:
        os.environ["PYOPENGL_PLATFORM"] = "osmesa"
        os.environ["GALLIUM_DRIVER"] = renderer
        from OpenGL import GL, GLU, arrays, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((8, 8, 4))
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 8, 8)
    rng = np.random.default_rng(7)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    out = {}
    for key, (w, h) in (("pot", (size, size)), ("npot", (size - 1, size + 1))):
        data = rng.integers(0, 256, (h, w, 4), dtype=np.uint8).tobytes()
        times = []
        for _ in range(repeats):
            tex = GL.glGenTextures(1)
            GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
            t0 = time.perf_counter()
            rc = GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, w, h, GL.GL_RGBA,
                                       GL.GL_UNSIGNED_BYTE, data)
            GL.glFinish()
            times.append(time.perf_counter() - t0)
            assert rc == 0, rc
            GL.glDeleteTextures([tex])
        out[key] = statistics.median(times)
    return out


def _worker_main(args) -> int:
    if args.worker == "glu":
        res = _glu_build_cost(args.bench)
    elif args.worker == "drawcost":
        res = _draw_cost(args.bench)
    elif args.worker == "texgl":
        res = _texgl_run(args.bench, args.frames, args.out_npy)
    else:
        res = _mesa_worker(args.worker, args.bench, args.frames, args.out_npy)
    print("RESULT " + json.dumps(res))
    return 0


# --- driver ------------------------------------------------------------------------------

def _spawn(worker: str, name: str, frames: int, out_npy: str | None, timeout: float,
           extra_env: dict | None = None) -> dict:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", worker, "--bench", name,
           "--frames", str(frames)]
    if out_npy:
        cmd += ["--out-npy", out_npy]
    env = dict(os.environ)
    env.update(extra_env or {})
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, cwd=ROOT)
    except subprocess.TimeoutExpired:
        return {"error": f"timed out after {timeout:.0f} s"}
    wall = time.perf_counter() - t0
    for line in p.stdout.splitlines()[::-1]:
        if line.startswith("RESULT "):
            res = json.loads(line[7:])
            res["process_wall_s"] = wall
            return res
    return {"error": (p.stderr or p.stdout).strip().splitlines()[-1:] or ["no output"]}


def _threads_used(results: list) -> str:
    seen = {}
    for res in results:
        for k in ("texgl", "llvmpipe", "softpipe"):
            r = res.get(k)
            if r and "threads" in r:
                seen.setdefault(k, set()).add(r["threads"])
    return ", ".join(f"{k} {'/'.join(str(t) for t in sorted(v))}" for k, v in seen.items()) or "-"


def _fmt_ms(res: dict | None) -> str:
    if not res:
        return "-"
    if "error" in res:
        return "error"
    t = res["times"]
    return f"{1000 * statistics.median(t):.1f} / {1000 * min(t):.1f}"


def _ratio(a: dict | None, b: dict | None) -> str:
    """Ratio of the medians, and of the best frames in parentheses."""
    if not a or not b or "error" in a or "error" in b:
        return "-"
    med = statistics.median(a["times"]) / statistics.median(b["times"])
    return f"{med:.2f} ({min(a['times']) / min(b['times']):.2f})"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="texgl vs Mesa benchmarks")
    ap.add_argument("--frames", type=int, default=5, help="timed frames per benchmark (the best is reported)")
    ap.add_argument("--only", nargs="*", help="benchmark names")
    ap.add_argument("--skip-softpipe", action="store_true")
    ap.add_argument("--skip-texgl", action="store_true", help="Mesa only (to check the harness)")
    ap.add_argument("--save", help="directory for the last frame of each renderer (PNG)")
    ap.add_argument("--timeout", type=float, default=900.0, help="per-subprocess timeout, s")
    ap.add_argument("--skip-glu", action="store_true",
                    help="do not time gluBuild2DMipmaps on a 1024x1024 image")
    ap.add_argument("--skip-draw-cost", action="store_true", help="do not time single draw calls")
    ap.add_argument("--skip-cold", action="store_true",
                    help="do not time texgl's cold start (an empty Numba cache, minutes)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--bench", help=argparse.SUPPRESS)
    ap.add_argument("--out-npy", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        return _worker_main(args)

    import numpy as np

    from bench_scenes import BENCHES
    sys.path.insert(0, str(ROOT / "tests" / "differential"))
    from compare import mean_abs_error, off_share  # noqa: E402

    names = args.only or list(BENCHES)
    tmp = Path(tempfile.mkdtemp(prefix="texgl-bench-"))
    rows = []
    all_res = []
    for name in names:
        b = BENCHES[name]
        print(f"# {name}: {b.doc}", file=sys.stderr)
        res = {}
        drivers = ["llvmpipe"] + ([] if args.skip_softpipe else ["softpipe"])
        for d in drivers:
            res[d] = _spawn(d, name, args.frames, str(tmp / f"{name}-{d}.npy"), args.timeout)
            print(f"  {d}: {_fmt_ms(res[d])} ms/frame", file=sys.stderr)
        if not args.skip_texgl:
            res["first"] = _spawn("texgl", name, 0, None, args.timeout)
            try:
                res["texgl"] = _texgl_run(name, args.frames, str(tmp / f"{name}-texgl.npy"))
            except Exception as e:  # texgl not ready: report, keep the Mesa numbers
                res["texgl"] = {"error": f"{type(e).__name__}: {e}"}
            print(f"  texgl: {_fmt_ms(res['texgl'])} ms/frame", file=sys.stderr)
        ref = "softpipe" if "softpipe" in res and "error" not in res["softpipe"] else "llvmpipe"
        imgs = {k: np.load(tmp / f"{name}-{k}.npy") for k in ("texgl", "softpipe", "llvmpipe")
                if (tmp / f"{name}-{k}.npy").exists()}
        if args.save:
            from PIL import Image
            Path(args.save).mkdir(parents=True, exist_ok=True)
            for k, img in imgs.items():
                Image.fromarray(img, "RGBA").save(Path(args.save) / f"{name}-{k}.png")
        agree = "-"
        if "texgl" in imgs and ref in imgs:
            agree = (f"{100 * off_share(imgs['texgl'], imgs[ref]):.2f}% / "
                     f"{mean_abs_error(imgs['texgl'], imgs[ref]):.2f}")
        lp_vs_sp = "-"
        if "softpipe" in imgs and "llvmpipe" in imgs:
            lp_vs_sp = (f"{100 * off_share(imgs['llvmpipe'], imgs['softpipe']):.2f}% / "
                        f"{mean_abs_error(imgs['llvmpipe'], imgs['softpipe']):.2f}")
        all_res.append(res)
        first = res.get("first")
        first_txt = "-"
        if first and "error" not in first:
            first_txt = (f"{1000 * first['first_frame_s']:.0f} ms (import {1000 * first['import_s']:.0f} ms, "
                         f"setup {1000 * first['setup_s']:.0f} ms, process {first['process_wall_s']:.1f} s)")
        elif first:
            first_txt = "error"
        rows.append((name, f"{b.width}x{b.height}", _fmt_ms(res.get("texgl")), _fmt_ms(res.get("softpipe")),
                     _fmt_ms(res.get("llvmpipe")), _ratio(res.get("texgl"), res.get("softpipe")),
                     _ratio(res.get("texgl"), res.get("llvmpipe")), first_txt, agree, lp_vs_sp))
        for k, r in res.items():
            if r and "error" in r:
                print(f"  {k} error: {r['error']}", file=sys.stderr)
    head = ("benchmark", "size", "texgl ms/frame (median / best)", "softpipe ms/frame",
            "llvmpipe ms/frame", "texgl/softpipe", "texgl/llvmpipe",
            "texgl first frame (new process, warm cache)",
            "texgl vs softpipe (off px / MAE)", "llvmpipe vs softpipe")
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print(f"\nmedian / best of {args.frames} frames after one warm-up frame; ratios of the "
          f"medians (of the best frames); glFinish and full read-back included; "
          f"{os.cpu_count()} CPU(s); threads: {_threads_used(all_res)}.")
    if not args.skip_draw_cost:
        cost = {r: _spawn("drawcost", r, 0, None, args.timeout) for r in ("texgl", "llvmpipe")}
        print("\nOne draw call, µs (median of 3 runs of 2,000 calls; tiny primitives, "
              "glFinish at both ends):\n")
        print("| renderer | glBegin/glEnd textured quad | glDrawArrays quad | "
              "push, translate, rotate, pop |")
        print("|---|---|---|---|")
        for r, c in cost.items():
            label = "texgl" if r == "texgl" else f"PyOpenGL + Mesa {r}"
            if "error" in c:
                print(f"| {label} | error | {c['error']} | |")
            else:
                print(f"| {label} | {c['begin_end_quad']:.1f} | {c['draw_arrays_quad']:.1f} | "
                      f"{c['matrix']:.1f} |")
    if not args.skip_texgl and not args.skip_cold:
        cold_dir = tempfile.mkdtemp(prefix="texgl-cold-")
        cold_name = "trilinear_floor_1024" if "trilinear_floor_1024" in BENCHES else names[0]
        cold = _spawn("texgl", cold_name, 0, None, args.timeout, {"TEXGL_CACHE_DIR": cold_dir})
        warm = _spawn("texgl", cold_name, 0, None, args.timeout, {"TEXGL_CACHE_DIR": cold_dir})
        print(f"\ntexgl cold start ({cold_name}, a mipmapped textured floor, in a new process):\n")
        print("| Numba cache | process start to first frame, s | of which the first frame, s |")
        print("|---|---|---|")
        for label, r in (("empty (compiles the kernels)", cold), ("warm (loads them)", warm)):
            if "error" in r:
                print(f"| {label} | error | {r['error']} |")
            else:
                print(f"| {label} | {r['since_process_start_s']:.1f} | {r['first_frame_s']:.1f} |")
    if not args.skip_glu:
        cost = {r: _spawn("glu", r, 0, None, args.timeout)
                for r in (["texgl", "llvmpipe"] + ([] if args.skip_softpipe else ["softpipe"]))}
        print("\ngluBuild2DMipmaps, 1024x1024 RGBA8 (median of 3, incl. upload of every level):\n")
        print("| renderer | 1024x1024 (halvings) ms | 1023x1025 (rescale + halvings) ms |")
        print("|---|---|---|")
        for r, res in cost.items():
            if "error" in res:
                print(f"| {r} | error | {res['error']} |")
            else:
                print(f"| {'texgl' if r == 'texgl' else 'Mesa libGLU on ' + r} | "
                      f"{1000 * res['pot']:.1f} | {1000 * res['npot']:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
