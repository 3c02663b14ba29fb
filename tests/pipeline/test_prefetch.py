"""Compiling the back end in a helper process on an empty kernel cache (pipeline/prefetch.py)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from texgl.pipeline import prefetch

ROOT = Path(__file__).resolve().parents[2]

_MAKE_CONTEXT = textwrap.dedent(f"""
    import sys
    sys.path.insert(0, {str(ROOT)!r})
    import texgl
    from texgl.pipeline import prefetch
    texgl.Context(4, 4)
    proc = prefetch._state["proc"]
    print("helper", proc is not None)
    if proc is not None:
        print("status", proc.wait(timeout=600))
""")


def _run(cache: Path, **env) -> str:
    e = dict(os.environ, TEXGL_CACHE_DIR=str(cache), TEXGL_PROGRESS="0")
    e.pop("TEXGL_PREFETCH", None)
    e.update(env)
    p = subprocess.run([sys.executable, "-c", _MAKE_CONTEXT], capture_output=True, text=True,
                       timeout=900, env=e)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_an_empty_cache_compiles_the_back_end_in_a_helper_once(tmp_path):
    out = _run(tmp_path)
    if (os.cpu_count() or 1) < 2:               # one CPU: nothing to gain, no helper
        assert "helper False" in out
        return
    assert "helper True" in out and "status 0" in out
    assert list(tmp_path.rglob(prefetch._MARKER)), "the helper wrote no marker"
    assert not list(tmp_path.rglob(prefetch._LOCK)), "the helper left its lock"
    assert not list(tmp_path.rglob(".unit-*.lock")), "the helper left a unit's lock"
    done = {p.name for p in tmp_path.rglob(".unit-*.done")}
    assert done == {f".unit-{u.replace(' ', '-')}.done" for u in prefetch.UNITS}
    # Compiled: the next process starts no helper.
    assert "helper False" in _run(tmp_path)


def test_prefetch_can_be_turned_off(tmp_path):
    assert "helper False" in _run(tmp_path, TEXGL_PREFETCH="0")
    assert not list(tmp_path.rglob(prefetch._MARKER))


def test_a_dead_helpers_lock_is_not_waited_for(tmp_path, monkeypatch):
    monkeypatch.setenv("TEXGL_CACHE_DIR", str(tmp_path))
    monkeypatch.setitem(prefetch._state, "waited", False)
    monkeypatch.setitem(prefetch._state, "proc", None)
    from texgl import _cache
    monkeypatch.setitem(_cache._state, "dir", None)
    marker, lock = prefetch._paths()
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    lock.write_text(prefetch._lock_text(p.pid))  # a process id that no longer runs
    prefetch.wait()
    assert not lock.exists()


def test_an_old_or_dead_lock_is_taken_over(tmp_path):
    lock = tmp_path / prefetch._LOCK
    assert prefetch._take(lock) and lock.read_text() == prefetch._lock_text(os.getpid())
    assert not prefetch._take(lock)             # held by a live process (this one)
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    lock.write_text(prefetch._lock_text(p.pid))
    assert prefetch._take(lock)                 # its process is gone
    lock.write_text("elsewhere 1")              # another host's lock, fresh: respected
    assert not prefetch._take(lock)
    old = lock.stat().st_mtime - prefetch.WAIT_LIMIT - 10
    os.utime(lock, (old, old))                  # ... until it is older than the wait limit
    assert prefetch._take(lock)
    assert not list(tmp_path.glob("*.tmp"))


def _sharing_cache(tmp_path, monkeypatch):
    """A cold cache with a live helper (pretended), and no unit compiled yet."""
    monkeypatch.setenv("TEXGL_CACHE_DIR", str(tmp_path))
    from texgl import _cache
    monkeypatch.setitem(_cache._state, "dir", None)
    monkeypatch.setattr(prefetch, "_helper_running", lambda lock: True)
    monkeypatch.setattr(prefetch, "_enabled", lambda: True)
    compiled = []
    monkeypatch.setattr(prefetch, "_compile_unit", compiled.append)
    return compiled


def _finish_later(done, lock, seconds=0.3):
    """What the pretended helper does when its unit is compiled."""
    import threading

    def finish():
        done.touch()
        lock.unlink()
    t = threading.Timer(seconds, finish)
    t.start()
    return t


def test_the_first_flush_compiles_the_units_nobody_has_claimed(tmp_path, monkeypatch):
    compiled = _sharing_cache(tmp_path, monkeypatch)
    shader_done, shader_lock = prefetch._unit_paths("shader")
    shader_lock.write_text(prefetch._lock_text(os.getpid()))     # the helper is on it
    timer = _finish_later(shader_done, shader_lock)
    prefetch._share_back_end(prefetch._BACK_UNITS, lambda: compiled.append("frame's tiles"))
    timer.join()
    # The largest free unit first, as the helper; the shader was waited for;
    # "tiles" through the frame's own compile.
    assert compiled == ["frame's tiles", "texture filtering", "texture sampling"]
    assert shader_done.exists()
    assert all(prefetch._unit_paths(u)[0].exists() for u in prefetch._BACK_UNITS)
    assert not list(tmp_path.rglob(".unit-*.lock"))


def test_the_first_frame_compiles_its_tile_kernels_without_running_them(tmp_path):
    # Scene._compile_tiles gives binning and the tile kernel exactly the types
    # of the frame's own call: the frame compiles nothing more.
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        import texgl
        from texgl import GL
        from texgl.pipeline.kernels.binning import bin_primitives
        from texgl.pipeline.kernels.tile import execute_lane
        ctx = texgl.Context(16, 16)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex2f(-1, -1); GL.glVertex2f(1, -1); GL.glVertex2f(0, 1)
        GL.glEnd()
        ctx.framebuffer.scene._compile_tiles()
        before = (len(bin_primitives.overloads), len(execute_lane.overloads))
        GL.glFinish()
        print("overloads", before, (len(bin_primitives.overloads), len(execute_lane.overloads)))
    """)
    e = dict(os.environ, TEXGL_CACHE_DIR=str(tmp_path), TEXGL_PROGRESS="0", TEXGL_PREFETCH="0")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=900, env=e)
    assert p.returncode == 0, p.stderr
    assert "overloads (1, 1) (1, 1)" in p.stdout


def test_a_front_end_unit_the_helper_compiles_is_waited_for(tmp_path, monkeypatch):
    _sharing_cache(tmp_path, monkeypatch)
    done, lock = prefetch._unit_paths("triangle clipping")
    lock.write_text(prefetch._lock_text(os.getpid()))
    timer = _finish_later(done, lock)
    calls = []
    prefetch._guard("triangle clipping", lambda: calls.append(done.exists()))
    timer.join()
    assert calls == [True]                      # compiled (loaded) after the helper's
    # Unclaimed: compiled here, and marked for the helper.
    done.unlink()
    calls.clear()
    prefetch._guard("triangle clipping", lambda: calls.append(lock.exists()))
    assert calls[0] is True and done.exists() and not lock.exists()
    # Not a shared unit: just compiled.
    calls.clear()
    prefetch._guard("line stage", lambda: calls.append("line"))
    assert calls == ["line"] and not prefetch._unit_paths("line stage")[0].exists()


def test_an_untextured_first_flush_leaves_sampling_to_the_helper(tmp_path, monkeypatch):
    compiled = _sharing_cache(tmp_path, monkeypatch)
    for name in ("shader",):
        prefetch._unit_paths(name)[0].touch()
    monkeypatch.setitem(prefetch._state, "waited", False)
    prefetch.wait(texturing=False, compile_tiles=lambda: compiled.append("frame's tiles"))
    assert compiled == ["frame's tiles"]        # the shader is done; no sampling
    assert prefetch._unit_paths("tiles")[0].exists()
    # A later textured frame claims sampling at its first compile (kernels/link.py).
    calls = []
    prefetch._guard("texture sampling", lambda: calls.append(
        prefetch._unit_paths("texture sampling")[1].exists()))
    assert calls[0] is True and prefetch._unit_paths("texture sampling")[0].exists()
