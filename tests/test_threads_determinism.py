"""Threads and determinism (issue 13).

* Each thread has its own current context (GL: a context is current *in a
  thread*); a new thread starts with none.
* Contexts drawing in several threads at once do not disturb each other:
  every thread's image equals the same scene rendered alone.
* Rendering is deterministic: every registry scene is bit-identical with
  Numba's thread pool at 1 and at 2 threads, when rendered twice in a row,
  and with 16-pixel instead of 64-pixel tiles (the deferred frame's bins and
  float shadow are per tile, pipeline/scene.py).
"""

from __future__ import annotations

import threading

import numpy as np
import pytest

import texgl
from texgl import GL, GLU
from texgl.errors import GLError, NoContextError
from texgl.scenes import REGISTRY, render_texgl


def test_each_thread_has_its_own_current_context():
    main = texgl.Context(4, 4)
    seen = {}

    def worker():
        try:
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        except NoContextError:
            seen["none"] = True
        mine = texgl.Context(2, 2)
        seen["current"] = mine.is_current
        GL.glClearColor(1, 0, 0, 1)

    t = threading.Thread(target=worker)
    t.start()
    t.join()
    assert seen == {"none": True, "current": True}
    assert main.is_current                                   # untouched by the worker
    assert GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE).tolist() == [0, 0, 0, 0]


def _scene(seed: int, size: int = 48):
    """A textured, lit, blended little scene whose image depends on ``seed``."""
    rng = np.random.default_rng(seed)
    GL.glClearColor(*rng.random(3), 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(50, 1, 0.5, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GLU.gluLookAt(0, 0, 3, 0, 0, 0, 0, 1, 0)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    img = (rng.random((16, 16, 4)) * 255).astype(np.uint8)
    GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGBA, 16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glRotatef(float(rng.random() * 90), 1, 1, 0)
    q = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(q, True)
    GLU.gluSphere(q, 1.0, 12, 8)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glBegin(GL.GL_TRIANGLES)
    for _ in range(6):
        GL.glColor4f(*rng.random(4))
        GL.glTexCoord2f(*rng.random(2))
        GL.glVertex3f(*(rng.random(3) * 2 - 1))
    GL.glEnd()
    GL.glFinish()


def _render_alone(seed):
    ctx = texgl.Context(48, 48)
    for _ in range(2):                          # what each thread does, without company
        _scene(seed)
    return ctx.image()


def test_contexts_in_several_threads_do_not_disturb_each_other():
    seeds = [1, 2, 3, 4]
    expected = {s: _render_alone(s) for s in seeds}
    results, errors = {}, []
    barrier = threading.Barrier(len(seeds))

    def worker(seed):
        try:
            ctx = texgl.Context(48, 48)
            barrier.wait()
            for _ in range(2):                  # interleave as much as the GIL lets us
                _scene(seed)
            results[seed] = ctx.image()
        except Exception as e:                 # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=worker, args=(s,)) for s in seeds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for s in seeds:
        assert np.array_equal(results[s], expected[s]), f"thread {s} differs from its solo render"


def test_error_checking_of_one_thread_does_not_silence_another():
    # GLU's internal GL calls run with errors recorded, not raised -- per thread.
    from texgl.gl import _context as C
    texgl.Context(4, 4)
    inside, outside = threading.Event(), threading.Event()
    caught = {}

    def quiet_thread():
        texgl.Context(4, 4)
        with C.quiet():
            inside.set()
            outside.wait(5)

    t = threading.Thread(target=quiet_thread)
    t.start()
    inside.wait(5)
    try:
        GL.glEnable(0x1234)
    except GLError as e:
        caught["err"] = e.err
    outside.set()
    t.join()
    assert caught == {"err": 0x0500}


# --- determinism ------------------------------------------------------------------------------

def _numba_threads():
    import numba
    return numba.config.NUMBA_NUM_THREADS


@pytest.fixture(scope="module")
def renders():
    """Every registry scene at 1 thread, at 2 threads, and at 2 threads again."""
    import numba
    saved = numba.get_num_threads()
    out = {}
    try:
        for threads in (1, min(2, _numba_threads()), min(2, _numba_threads())):
            numba.set_num_threads(threads)
            key = len(out)
            out[key] = {name: render_texgl(sc) for name, sc in REGISTRY.items()}
    finally:
        numba.set_num_threads(saved)
    return out


def test_every_scene_is_bit_identical_with_1_and_2_threads(renders):
    differ = [n for n in REGISTRY if not np.array_equal(renders[0][n], renders[1][n])]
    assert not differ, f"differ between 1 and 2 Numba threads: {differ}"


def test_every_scene_is_bit_identical_when_rendered_twice(renders):
    differ = [n for n in REGISTRY if not np.array_equal(renders[1][n], renders[2][n])]
    assert not differ, f"differ between two runs: {differ}"


def test_every_scene_is_bit_identical_with_another_tile_size(renders, monkeypatch):
    import functools

    import texgl.context
    from texgl.pipeline.framebuffer import Framebuffer
    monkeypatch.setattr(texgl.context, "Framebuffer", functools.partial(Framebuffer, tile=16))
    small = {name: render_texgl(sc) for name, sc in REGISTRY.items()}
    differ = [n for n in REGISTRY if not np.array_equal(renders[1][n], small[n])]
    assert not differ, f"differ between 64- and 16-pixel tiles: {differ}"


def test_a_forked_child_draws_with_threads(tmp_path):
    """The lanes' thread pool survives fork(): a child made after a parallel frame
    renders its own (multiprocessing's default start method on Linux is fork)."""
    import multiprocessing as mp
    name = next(iter(REGISTRY))
    expected = render_texgl(REGISTRY[name], size=(256, 256))   # uses (starts) the pool
    ctx = mp.get_context("fork")
    with ctx.Pool(1) as pool:
        got = pool.apply_async(_render_in_child, (name,)).get(timeout=300)
    assert np.array_equal(got, expected)


def _render_in_child(name):
    return render_texgl(REGISTRY[name], size=(256, 256))


def _two_unrelated_draws(order):
    """A textured, blended quad on the left and a lit sphere on the right, in ``order``."""
    ctx = texgl.Context(96, 64)
    GL.glClearColor(0.2, 0.3, 0.4, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    img = (np.indices((8, 8)).sum(0) % 2 * 255).astype(np.uint8)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 8, 8, 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)

    def quad():
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glColor4f(1.0, 0.8, 0.6, 0.7)
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, -0.95, -0.8), (1, 0, -0.1, -0.8), (1, 1, -0.1, 0.8),
                           (0, 1, -0.95, 0.8)):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_TEXTURE_2D)

    def sphere():
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glPushMatrix()
        GL.glTranslatef(0.5, 0.0, 0.0)
        GLU.gluSphere(GLU.gluNewQuadric(), 0.35, 16, 12)
        GL.glPopMatrix()
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_LIGHTING)

    for draw in ((quad, sphere) if order == 0 else (sphere, quad)):
        draw()
    return np.asarray(ctx.image())


def test_the_order_of_unrelated_draws_does_not_change_the_image():
    a, b = _two_unrelated_draws(0), _two_unrelated_draws(1)
    assert (a != a[0, 0]).any(axis=2).sum() > 500          # both drawn
    assert np.array_equal(a, b)
