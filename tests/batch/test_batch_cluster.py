"""texgl.batch on a real two-worker Dask LocalCluster (127.0.0.1).

One cluster serves the whole module (worker start-up and each worker's
warm-up dominate); the CLI tests reach it through its scheduler address.
The guarantees of issue 14, each tested here: images bit-identical to a
serial run, a worker killed mid-run loses and duplicates nothing, a re-run
resumes, and the output streams with a bounded number of tasks in flight.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("zarr")

import cloudpickle  # noqa: E402  (a dependency of distributed)

import texgl  # noqa: E402
from texgl import api, batch, cli  # noqa: E402
from texgl.batch import output as batch_output  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))
import sweep_scenes  # noqa: E402

SIZE = (40, 32)
WORKER_MEMORY = 2 << 30


@pytest.fixture(scope="module")
def client():
    # The workers need not import this test folder: send its functions by value.
    cloudpickle.register_pickle_by_value(sweep_scenes)
    c = batch.local_cluster(workers=2, memory_limit=WORKER_MEMORY)
    try:
        yield c
    finally:
        c.close()
        cloudpickle.unregister_pickle_by_value(sweep_scenes)


@pytest.fixture(scope="module")
def address(client):
    return client.scheduler.address


def serial(func, points, size=SIZE):
    """The reference: each call on a fresh context in this process, written out by hand."""
    out = []
    for p in points:
        ctx = texgl.Context(*size)
        func(**p)
        out.append(ctx.image().copy())
    return out


GRID = {"angle": [0, 35, 80], "filter": ["nearest", "linear"]}


def png_files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.suffix == ".png")


def read_png(path) -> np.ndarray:
    return batch_output.decode_png(path)[0]


def test_workers_are_warm_and_share_the_kernel_cache(client):
    from texgl import _cache
    batch.render_sweep(sweep_scenes.api_quad, [{"shade": 0.5}], size=(4, 4), client=client)
    states = client.run(sweep_scenes.worker_state)
    assert len(states) == 2
    assert all(v == (True, str(_cache.numba_cache_dir())) for v in states.values()), states


# --- identical to serial ---------------------------------------------------------------------

def test_sweep_images_bit_identical_to_serial(client):
    images = batch.render_sweep(sweep_scenes.textured_quad, GRID, size=SIZE, client=client)
    points = batch.expand_grid(GRID)
    assert [p["angle"] for p in points] == [0, 0, 35, 35, 80, 80]      # last key fastest
    ref = serial(sweep_scenes.textured_quad, points)
    assert len(images) == 6
    for p, got, want in zip(points, images, ref):
        assert got.shape == (32, 40, 4) and got.dtype == np.uint8
        assert np.array_equal(got, want), p
    # the sweep really varies: nearest and linear, and the angles, differ
    assert not np.array_equal(images[0], images[1])
    assert not np.array_equal(images[0], images[2])


def test_sweep_renderer_function_and_list_grid(client):
    points = [{"shade": 0.25}, {"shade": 0.75}]
    images = batch.render_sweep(sweep_scenes.api_quad, points, size=(16, 16), client=client)
    for p, img in zip(points, images):
        r = api.Renderer(16, 16)
        sweep_scenes.api_quad(r, **p)
        assert np.array_equal(img, r.image())
    assert images[0][0, 0].tolist() == [64, 0, 191, 255]            # the clear colour


def test_png_folder_manifest_and_zarr(client, tmp_path):
    points = batch.expand_grid(GRID)
    ref = serial(sweep_scenes.textured_quad, points)
    rep = batch.render_sweep(sweep_scenes.textured_quad, GRID, size=SIZE, client=client,
                             output=tmp_path / "png")
    assert (rep.rendered, rep.skipped, rep.failed) == (6, 0, [])
    manifest = json.loads((tmp_path / "png" / "manifest.json").read_text())
    assert manifest["count"] == 6 and manifest["size"] == [40, 32]
    assert png_files(tmp_path / "png") == [f"{i:05d}.png" for i in range(6)]
    for i, entry in enumerate(manifest["points"]):
        assert entry["params"] == points[i] and entry["status"] == "done"
        img, text = batch_output.decode_png(tmp_path / "png" / entry["file"])
        assert np.array_equal(img, ref[i])
        assert entry["checksum"] == batch.image_checksum(ref[i]) == text["texgl:checksum"]
        assert json.loads(text["texgl:params"]) == points[i]

    import zarr
    rep = batch.render_sweep(sweep_scenes.textured_quad, GRID, size=SIZE, client=client,
                             output=tmp_path / "sweep.zarr")
    assert rep.rendered == 6
    arr = zarr.open_array(store=str(tmp_path / "sweep.zarr"), mode="r")
    assert arr.shape == (6, 32, 40, 4) and arr.dtype == np.uint8
    assert np.array_equal(np.asarray(arr[:]), np.stack(ref))
    assert arr.attrs["params"] == points and arr.attrs["complete"] is True
    assert arr.attrs["checksums"] == [batch.image_checksum(r) for r in ref]
    rep = batch.render_sweep(sweep_scenes.textured_quad, GRID, size=SIZE, client=client,
                             output=tmp_path / "sweep.zarr")
    assert (rep.rendered, rep.skipped) == (0, 6)                      # Zarr resumes too
    with pytest.raises(ValueError, match="other points"):
        batch.render_sweep(sweep_scenes.textured_quad, {"angle": [1, 2, 3, 4, 5, 6]},
                           size=SIZE, client=client, output=tmp_path / "sweep.zarr")


def test_failed_point_is_reported_and_others_go_on(client, tmp_path):
    grid = {"angle": [0, 10, 20], "bad": [10]}
    rep = batch.render_sweep(sweep_scenes.fails_at, grid, size=SIZE, client=client,
                             output=tmp_path / "out")
    assert rep.rendered == 2 and [f["index"] for f in rep.failed] == [1]
    assert "RuntimeError: no picture at angle 10" in rep.failed[0]["error"]
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert [e["status"] for e in manifest["points"]] == ["done", "failed", "done"]
    assert manifest["points"][1]["file"] is None
    with pytest.raises(batch.BatchError, match="point 1"):
        batch.render_sweep(sweep_scenes.fails_at, grid, size=SIZE, client=client)


# --- nothing lost, nothing twice -------------------------------------------------------------

def test_worker_killed_mid_run_loses_and_duplicates_nothing(client, tmp_path):
    grid = {"angle": list(range(0, 120, 10)), "delay": [0.15]}
    points = batch.expand_grid(grid)
    before = client.run(os.getpid)
    victim_addr, victim = sorted(before.items())[0]
    killed = []

    def kill_one(done, total):
        if done == 2 and not killed:
            os.kill(victim, signal.SIGKILL)                  # mid-run: tasks are on it
            killed.append(victim)

    rep = batch.render_sweep(sweep_scenes.textured_quad, grid, size=SIZE, client=client,
                             output=tmp_path / "out", progress=kill_one)
    assert killed
    assert (rep.rendered, rep.skipped, rep.failed) == (12, 0, [])
    client.wait_for_workers(2, timeout=120)
    assert victim not in client.run(os.getpid).values()           # it really died
    folder = tmp_path / "out"
    assert sorted(p.name for p in folder.iterdir()) == \
        sorted([f"{i:05d}.png" for i in range(12)] + ["manifest.json"])   # no temporaries
    manifest = json.loads((folder / "manifest.json").read_text())
    files = [e["file"] for e in manifest["points"]]
    assert len(files) == len(set(files)) == 12
    ref = serial(sweep_scenes.textured_quad, [dict(p, delay=0) for p in points])
    for e in manifest["points"]:
        img = read_png(folder / e["file"])
        assert np.array_equal(img, ref[e["index"]])
        assert e["checksum"] == batch.image_checksum(img)


# --- resumable -------------------------------------------------------------------------------

def test_rerun_skips_points_already_there(client, tmp_path):
    out = tmp_path / "out"
    func = sweep_scenes.textured_quad
    rep = batch.render_sweep(func, GRID, size=SIZE, client=client, output=out)
    assert rep.rendered == 6
    mtimes = {f: (out / f).stat().st_mtime_ns for f in png_files(out)}
    (out / "00002.png").unlink()                                       # lost
    good = read_png(out / "00004.png")
    bad = good.copy()
    bad[0, 0] ^= 0xFF                                                  # corrupted, same metadata
    _, text = batch_output.decode_png(out / "00004.png")
    # Replaced by a self-consistent file (its own checksum matches its pixels):
    # only the manifest's checksum tells.
    (out / "00004.png").write_bytes(batch.tasks.encode_png(
        bad, dict(text, **{"texgl:checksum": batch.image_checksum(bad)})))
    (out / ".texgl-tmp-leftover.part").write_bytes(b"half a file")     # a killed client's
    seen = []

    def check(done, total):
        seen.append((out / "manifest.json").exists())

    rep = batch.render_sweep(func, GRID, size=SIZE, client=client, output=out, progress=check)
    assert (rep.rendered, rep.skipped, rep.failed) == (2, 4, [])
    assert seen == [False, False]            # no manifest while the run is under way
    assert np.array_equal(read_png(out / "00004.png"), good)
    assert (out / "00002.png").exists()
    for f in ("00000.png", "00001.png", "00003.png", "00005.png"):
        assert (out / f).stat().st_mtime_ns == mtimes[f], f"{f} was rendered again"
    assert not list(out.glob(".texgl-tmp-*"))
    manifest = json.loads((out / "manifest.json").read_text())
    assert all(e["status"] == "done" for e in manifest["points"])
    # A client killed mid-run leaves no manifest: the files' own checksums decide
    # (here the pixels changed under the file's checksum).
    (out / "manifest.json").unlink()
    (out / "00004.png").write_bytes(batch.tasks.encode_png(bad, text))
    rep = batch.render_sweep(func, GRID, size=SIZE, client=client, output=out)
    assert (rep.rendered, rep.skipped) == (1, 5)
    assert np.array_equal(read_png(out / "00004.png"), good)
    # A changed grid re-renders exactly the points whose parameters changed.
    grid2 = {"angle": [0, 35, 81], "filter": ["nearest", "linear"]}
    rep = batch.render_sweep(func, grid2, size=SIZE, client=client, output=out)
    assert (rep.rendered, rep.skipped) == (2, 4)


# --- bounded, streaming ----------------------------------------------------------------------

def test_sweep_streams_to_disk_with_bounded_tasks_in_flight(client, tmp_path):
    out = tmp_path / "out"
    grid = {"angle": list(range(24))}
    on_disk = []

    def watch(done, total):
        on_disk.append((done, len(png_files(out)), (out / "manifest.json").exists()))

    rep = batch.render_sweep(sweep_scenes.textured_quad, grid, size=(16, 16), client=client,
                             output=out, progress=watch, max_in_flight=3)
    assert rep.rendered == 24 and rep.peak_in_flight == 3
    # each image is on disk as soon as it is counted: nothing gathers in the client
    assert [(d, n) for d, n, _ in on_disk] == [(k, k) for k in range(1, 25)]
    assert not any(m for _, _, m in on_disk)
    assert rep.output.name == "manifest.json"


def test_task_allocations_bounded_by_worker_memory(client):
    # Each task's texgl.config.MAX_ALLOCATION is half the worker's memory per
    # thread (1 GiB here); a 8192^2 proxy texture (3 GiB at texgl's 48 bytes
    # a texel) does not fit there, a 1024^2 one does.  No memory is touched.
    saved = texgl.config.MAX_ALLOCATION
    images = batch.render_sweep(sweep_scenes.proxy_fits, {"side": [1024, 8192]}, size=(4, 4),
                                client=client)
    assert images[0][0, 0].tolist() == [0, 255, 0, 255]
    assert images[1][0, 0].tolist() == [255, 0, 0, 255]
    assert texgl.config.MAX_ALLOCATION == saved
    big = 1 << 20
    with pytest.raises(ValueError, match="MAX_ALLOCATION"):
        old, texgl.config.MAX_ALLOCATION = texgl.config.MAX_ALLOCATION, big
        try:
            batch.render_sweep(sweep_scenes.proxy_fits, {"side": [1]}, size=(256, 256),
                               client=client)
        finally:
            texgl.config.MAX_ALLOCATION = old


# --- programs --------------------------------------------------------------------------------

TEAPOT_PROGRAM = textwrap.dedent("""
    import sys
    from OpenGL.GL import *
    from OpenGL.GLUT import *

    frames = []
    def display():
        frames.append(1)
        glClearColor(0.2, 0.4, 0.2 * len(frames), 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSolidTeapot(0.6)
        glutSwapBuffers()
    def idle():
        glutPostRedisplay()
    glutInit(sys.argv)
    glutInitWindowSize(48, 40)
    glutCreateWindow(b"teapot")
    glutDisplayFunc(display)
    glutIdleFunc(idle)
    print("starting", file=sys.stderr)
    glutMainLoop()
""")


@pytest.fixture()
def programs(tmp_path):
    d = tmp_path / "progs"
    (d / "alice").mkdir(parents=True)
    (d / "bob").mkdir()
    (d / "alice" / "main.py").write_text(TEAPOT_PROGRAM)
    (d / "bob" / "main.py").write_text("raise RuntimeError('bob forgot glutMainLoop')\n")
    (d / "hang.py").write_text("import time\nwhile True:\n    time.sleep(0.05)\n")
    return d


def _serial_program(path, frames, tmp_path, monkeypatch):
    png = tmp_path / "serial.png"
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", str(frames))
    monkeypatch.setenv("TEXGL_GLUT_OUTPUT", str(png))
    assert cli.main(["run", str(path)]) == 0
    return read_png(png)


def test_run_programs_crash_and_hang_reported_others_go_on(client, programs, tmp_path,
                                                           monkeypatch):
    # The hanging one first, so it holds one worker while the other runs the rest;
    # the timeout leaves a slow machine ample time for a child's start-up (1-3 s).
    paths = [programs / "hang.py", programs / "alice" / "main.py", programs / "bob" / "main.py"]
    out = tmp_path / "out"
    rep = batch.run_programs(paths, frames=3, client=client, output=out, timeout=12)
    hang, alice, bob = rep.results
    assert [r.name for r in rep.results] == ["hang", "alice_main", "bob_main"]
    assert (alice.status, alice.exit_code) == ("ok", 0)
    assert "starting" in alice.stderr
    assert (bob.status, bob.exit_code) == ("failed", 1)
    assert "RuntimeError: bob forgot glutMainLoop" in bob.stderr
    assert hang.status == "timeout" and hang.exit_code != 0
    assert alice.files == ["alice_main.png"]
    want = _serial_program(paths[1], 3, tmp_path, monkeypatch)
    assert np.array_equal(read_png(out / "alice_main.png"), want)          # as `texgl run`
    assert want[0, 0].tolist() == [51, 102, 153, 255]                      # the third frame
    manifest = json.loads((out / "programs.json").read_text())
    assert [p["status"] for p in manifest["programs"]] == ["timeout", "ok", "failed"]
    assert manifest["programs"][1]["checksums"] == [batch.image_checksum(want)]
    assert "bob forgot" in (out / "bob_main.stderr.txt").read_text()


def test_run_programs_every_frame(client, programs, tmp_path, monkeypatch):
    """every_frame saves each frame, numbered, beside the last one as usual."""
    path = programs / "alice" / "main.py"
    out = tmp_path / "out"
    rep = batch.run_programs([path], frames=3, client=client, output=out, timeout=60,
                             every_frame=True)
    (alice,) = rep.results
    n = alice.name
    assert alice.status == "ok"
    assert sorted(alice.files) == [f"{n}-frames/0001.png", f"{n}-frames/0002.png",
                                   f"{n}-frames/0003.png", f"{n}.png"]
    frames = [read_png(out / f"{n}-frames" / f"{k:04d}.png") for k in (1, 2, 3)]
    want = _serial_program(path, 3, tmp_path, monkeypatch)
    assert np.array_equal(frames[2], want) and np.array_equal(read_png(out / f"{n}.png"), want)
    assert not np.array_equal(frames[0], frames[2])            # the program animates
    assert frames[0][0, 0].tolist() != want[0, 0].tolist()


def test_run_programs_bad_keys_fail_before_running(programs, tmp_path, capsys):
    with pytest.raises(ValueError, match="keys"):
        batch.run_programs([programs / "hang.py"], keys="a,nosuchkey", output=None)
    rc = cli.main(["batch", "programs", str(programs / "hang.py"), "--keys", "click:sideways@1,2",
                   "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "keys" in err and "\n" not in err
    rc = cli.main(["batch", "programs", str(tmp_path / "missing.py"), "--out", str(tmp_path / "o")])
    assert rc == 2 and "no such program" in capsys.readouterr().err


def test_keys_reach_the_programs_as_texgl_run_delivers_them():
    from texgl.batch.programs import _keys_env
    assert _keys_env(["l", "up"], 1) == {"TEXGL_GLUT_KEYS": "l,up", "TEXGL_GLUT_FRAMES": "3"}
    assert _keys_env("space", 5)["TEXGL_GLUT_FRAMES"] == "5"
    assert _keys_env(None, 1) == {}


# --- the command line, through the scheduler address -----------------------------------------

SWEEP_FILE = textwrap.dedent("""
    from texgl.GL import *

    def spin(angle, filter="nearest"):
        glClearColor(0, 0, 0.3, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glRotatef(angle, 0, 0, 1)
        glColor3f(1.0 if filter == "nearest" else 0.5, 0.8, 0.1)
        glRectf(-0.5, -0.5, 0.5, 0.5)

    if __name__ == "__main__":
        raise SystemExit("the workers must not run this")
""")


def test_cli_sweep_on_a_scheduler_and_resume(address, tmp_path, capsys):
    f = tmp_path / "figs.py"
    f.write_text(SWEEP_FILE)
    out = tmp_path / "out"
    argv = ["batch", "sweep", f"{f}:spin", "--grid", "angle=0:90:30,filter=nearest,linear",
            "--size", "24x20", "--out", str(out), "--scheduler", address, "-q"]
    assert cli.main(argv) == 0
    line = capsys.readouterr().out
    assert "6 done, 0 skipped, 0 failed of 6" in line and "frames/s" in line
    manifest = json.loads((out / "manifest.json").read_text())
    assert [e["params"] for e in manifest["points"]] == [
        {"angle": a, "filter": flt} for a in (0, 30, 60) for flt in ("nearest", "linear")]
    fn = batch.load_function(f"{f}:spin")
    ref = serial(fn, [e["params"] for e in manifest["points"]], size=(24, 20))
    for e in manifest["points"]:
        assert np.array_equal(read_png(out / e["file"]), ref[e["index"]])
    assert cli.main(argv) == 0
    assert "0 done, 6 skipped" in capsys.readouterr().out


def test_cli_programs_and_gallery_on_a_scheduler(address, programs, tmp_path, capsys):
    out = tmp_path / "p"
    rc = cli.main(["batch", "programs", str(programs / "alice" / "main.py"), "--frames", "2",
                   "--out", str(out), "--scheduler", address, "-q"])
    assert rc == 0 and (out / "main.png").exists()
    assert "1 done, 0 failed" in capsys.readouterr().out

    g = tmp_path / "g"
    assert cli.main(["gallery", "--catalogue", str(g), *GALLERY_SCENES, "--scheduler", address]) == 0
    _check_gallery(g)


@pytest.mark.parametrize("argv, message", [
    (["--grid", "angle=0:360:0"], "step 0"),
    (["--grid", "angle=10:0:5"], "is empty"),
    (["--grid", "nearest,angle=1"], "comes before any name="),
    (["--grid", "angle=1", "--size", "64"], "bad --size '64'"),
    (["--grid", "angle=1", "--size", "0x64"], "1..16384"),
    (["--grid", "angle=1", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"],
     "cannot be combined"),
    (["--grid", "angel=1"], "has no parameter 'angel'"),
])
def test_cli_sweep_usage_errors_are_one_line(tmp_path, capsys, argv, message):
    f = tmp_path / "figs.py"
    f.write_text(SWEEP_FILE)
    rc = cli.main(["batch", "sweep", f"{f}:spin", "--out", str(tmp_path / "o"), *argv])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and message in err and "\n" not in err, err
    assert err.startswith("texgl batch sweep: ")


@pytest.mark.parametrize("spec, message", [
    ("{d}/nope.py:spin", "no such file"),
    ("{d}/figs.py:nope", "defines no 'nope'"),
    ("{d}/figs.py", "expected FILE.py:FUNC"),
    ("{d}/broken.py:spin", "syntax error in"),
])
def test_cli_sweep_bad_function_is_one_line(tmp_path, capsys, spec, message):
    (tmp_path / "figs.py").write_text(SWEEP_FILE)
    (tmp_path / "broken.py").write_text("def spin(:\n")
    rc = cli.main(["batch", "sweep", spec.format(d=tmp_path), "--grid", "angle=1",
                   "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and message in err and "\n" not in err, err


# --- the default local cluster ---------------------------------------------------------------

GALLERY_SCENES = ["scissor_clear_draw", "wrap_repeat_linear"]


def _check_gallery(folder):
    from texgl.scenes import get, render_texgl
    page = (folder / "index.html").read_text()
    for n in GALLERY_SCENES:
        assert f'src="{n}.png"' in page
        assert np.array_equal(read_png(folder / f"{n}.png"), np.asarray(render_texgl(get(n))))


def test_gallery_on_a_client(client, tmp_path):
    index, failed = batch.render_gallery(tmp_path / "g", names=GALLERY_SCENES, client=client)
    assert failed == 0 and index == tmp_path / "g" / "index.html"
    _check_gallery(tmp_path / "g")


def test_default_local_cluster(programs, tmp_path):
    # client=None: texgl.batch starts (and closes) its own cluster, for each path.
    images = batch.render_sweep(sweep_scenes.textured_quad, {"angle": [5, 50]}, size=SIZE,
                                workers=1)
    ref = serial(sweep_scenes.textured_quad, [{"angle": 5}, {"angle": 50}])
    assert all(np.array_equal(a, b) for a, b in zip(images, ref))
    rep = batch.run_programs([programs / "alice" / "main.py"], frames=1, workers=1)
    assert rep.results[0].ok and rep.results[0].images[0].shape == (40, 48, 4)
    index, failed = batch.render_gallery(tmp_path / "g", names=GALLERY_SCENES, workers=1)
    assert failed == 0
    _check_gallery(tmp_path / "g")
