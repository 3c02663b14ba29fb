"""texgl.GLUT's main loop and window buffers follow freeglut 3.x (fg_main.c, fg_state.c).

freeglut facts checked here, with the source they come from:
- fghCheckTimers reads the time once, then fires the timers whose trigger time
  is not later: a timer armed by a timer callback waits for the next pass;
- glutMainLoop: glutMainLoopEvent, then the idle callback when there is one;
- fgProcessWork clears the display work *before* calling display, so a
  display callback that posts a redisplay gets one more pass;
- a new window gets reshape and visibility (X MapNotify) before its first display;
- glutInitDisplayMode decides the buffers as freeglut on Mesa gives them
  (measured under Xvfb: see texgl.glut.window.buffers_for_mode);
- PyOpenGL on Linux calls callbacks through ctypes: an exception is printed
  and the loop goes on.
"""

from __future__ import annotations

import numpy as np
import pytest

import texgl
import texgl.GLUT as G
from texgl import GL
from texgl.glut import window


@pytest.fixture(autouse=True)
def _fresh_glut(monkeypatch):
    for var in ("TEXGL_GLUT_OUTPUT", "TEXGL_GLUT_FRAMES", "TEXGL_GLUT_FRAME_MS",
                "TEXGL_GLUT_KEEP_ALPHA"):
        monkeypatch.delenv(var, raising=False)
    window.reset()
    yield
    window.reset()


def _window(mode=G.GLUT_RGBA | G.GLUT_DOUBLE | G.GLUT_DEPTH, w=8, h=6):
    G.glutInit()
    G.glutInitDisplayMode(mode)
    G.glutInitWindowSize(w, h)
    wid = G.glutCreateWindow(b"t")
    G.glutSetOption(G.GLUT_ACTION_ON_WINDOW_CLOSE, G.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    return wid


def test_start_order_is_reshape_visibility_display():
    calls = []
    _window()
    G.glutReshapeFunc(lambda w, h: calls.append(("reshape", w, h)))
    G.glutVisibilityFunc(lambda v: calls.append(("visibility", v)))
    G.glutDisplayFunc(lambda: calls.append(("display",)))
    G.glutMainLoop()
    assert calls == [("reshape", 8, 6), ("visibility", G.GLUT_VISIBLE), ("display",)]


def test_window_status_wins_over_visibility():
    calls = []
    _window()
    G.glutWindowStatusFunc(lambda s: calls.append(("status", s)))
    G.glutDisplayFunc(lambda: calls.append(("display",)))
    G.glutMainLoop()
    assert calls == [("status", G.GLUT_FULLY_RETAINED), ("display",)]


def test_a_zero_ms_self_rearming_timer_cannot_starve_the_loop(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "3")
    _window()
    ticks, frames = [], []

    def timer(v):
        ticks.append(G.glutGet(G.GLUT_ELAPSED_TIME))
        G.glutTimerFunc(0, timer, v)        # re-armed: due now, but fires next pass
        G.glutPostRedisplay()

    G.glutDisplayFunc(lambda: (frames.append(len(ticks)), G.glutSwapBuffers()))
    G.glutTimerFunc(0, timer, 1)
    G.glutMainLoop()
    # One tick per pass, one frame per pass; the clock moves 16 ms per frame.
    assert frames == [1, 2, 3] and ticks == [0, 16, 32]


def test_timers_fire_in_due_order_and_the_clock_jumps_when_only_timers_are_left(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "3")
    _window()
    fired = []
    G.glutDisplayFunc(lambda: fired.append(("display", G.glutGet(G.GLUT_ELAPSED_TIME))))

    def timer(v):
        fired.append((v, G.glutGet(G.GLUT_ELAPSED_TIME)))
        G.glutPostRedisplay()

    for ms, v in ((300, 3), (100, 1), (200, 2)):
        G.glutTimerFunc(ms, timer, v)
    G.glutMainLoop()
    # A display without a swap still ends a frame (single buffering): +16 ms each.
    assert fired == [("display", 0), (1, 100), ("display", 100), (2, 200), ("display", 200)]


def test_frames_end_at_swap_so_idle_drawn_animation_counts(monkeypatch):
    """NeHe's pattern: glutIdleFunc(DrawGLScene), which swaps itself."""
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "5")
    _window()
    drawn = []

    def draw():
        drawn.append(G.glutGet(G.GLUT_ELAPSED_TIME))
        G.glutSwapBuffers()

    G.glutDisplayFunc(draw)
    G.glutIdleFunc(draw)
    G.glutMainLoop()
    assert drawn == [0, 16, 32, 48, 64]


def test_display_posting_redisplay_runs_again_next_pass(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "4")
    _window()
    n = []
    G.glutDisplayFunc(lambda: (n.append(1), G.glutPostRedisplay()))
    G.glutMainLoop()
    assert len(n) == 4


def test_callback_exceptions_are_printed_and_the_loop_goes_on(monkeypatch, capsys):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "3")
    _window()
    calls = []

    def display():
        calls.append(1)
        G.glutPostRedisplay()
        raise ZeroDivisionError("boom in display")

    G.glutDisplayFunc(display)
    G.glutIdleFunc(lambda: 1 / 0)
    G.glutMainLoop()
    err = capsys.readouterr().err
    assert len(calls) == 3
    assert "Exception ignored on calling GLUT callback function" in err
    assert "ZeroDivisionError: boom in display" in err and "ZeroDivisionError: division by zero" in err


def test_system_exit_in_a_callback_still_ends_the_program():
    _window()
    G.glutDisplayFunc(lambda: (_ for _ in ()).throw(SystemExit(3)))
    with pytest.raises(SystemExit) as e:
        G.glutMainLoop()
    assert e.value.code == 3


def test_leave_main_loop_returns_with_glutmainloop_returns():
    _window()
    n = []
    G.glutDisplayFunc(lambda: (n.append(1), G.glutLeaveMainLoop(), G.glutPostRedisplay()))
    G.glutMainLoop()
    assert n == [1]


def test_action_on_window_close_exit_is_the_default():
    G.glutInit()
    G.glutCreateWindow("x")
    assert G.glutGet(G.GLUT_ACTION_ON_WINDOW_CLOSE) == G.GLUT_ACTION_EXIT
    G.glutDisplayFunc(lambda: None)
    with pytest.raises(SystemExit) as e:
        G.glutMainLoop()
    assert e.value.code == 0


def test_own_loop_with_glutmainloopevent_ends_after_the_frames(monkeypatch, tmp_path):
    out = tmp_path / "w.png"
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "2")
    monkeypatch.setenv("TEXGL_GLUT_OUTPUT", str(out))
    _window()
    n = []
    G.glutDisplayFunc(lambda: (n.append(1), GL.glClearColor(1, 0, 0, 0),
                               GL.glClear(GL.GL_COLOR_BUFFER_BIT), G.glutSwapBuffers(),
                               G.glutPostRedisplay()))
    with pytest.raises(SystemExit) as e:
        for _ in range(100):                  # the program's own "while running:" loop
            G.glutMainLoopEvent()
    assert e.value.code == 0 and len(n) == 2 and out.exists()


def test_saved_images_are_opaque_unless_asked(monkeypatch, tmp_path):
    from PIL import Image
    for keep, alpha in (("", 255), ("1", 0)):
        window.reset()
        out = tmp_path / f"w{keep}.png"
        monkeypatch.setenv("TEXGL_GLUT_OUTPUT", str(out))
        monkeypatch.setenv("TEXGL_GLUT_KEEP_ALPHA", keep)
        _window(G.GLUT_RGBA | G.GLUT_ALPHA | G.GLUT_SINGLE)
        G.glutDisplayFunc(lambda: (GL.glClearColor(0, 0, 1, 0), GL.glClear(GL.GL_COLOR_BUFFER_BIT),
                                   GL.glFlush()))
        G.glutMainLoop()
        img = np.asarray(Image.open(out))
        assert img[0, 0].tolist() == [0, 0, 255, alpha]


@pytest.mark.parametrize("mode,bits", [
    (G.GLUT_RGB, dict(alpha=0, depth=0, stencil=0, accum=0)),
    (G.GLUT_RGB | G.GLUT_DEPTH, dict(alpha=0, depth=32, stencil=0, accum=0)),
    (G.GLUT_RGBA | G.GLUT_ALPHA, dict(alpha=8, depth=0, stencil=0, accum=0)),
    (G.GLUT_RGB | G.GLUT_STENCIL, dict(alpha=0, depth=24, stencil=8, accum=0)),
    (G.GLUT_RGB | G.GLUT_DEPTH | G.GLUT_STENCIL, dict(alpha=0, depth=24, stencil=8, accum=0)),
    (G.GLUT_RGB | G.GLUT_ACCUM, dict(alpha=0, depth=0, stencil=0, accum=16)),
    (G.GLUT_RGBA | G.GLUT_ALPHA | G.GLUT_DEPTH | G.GLUT_STENCIL | G.GLUT_ACCUM | G.GLUT_DOUBLE,
     dict(alpha=8, depth=24, stencil=8, accum=16)),
])
def test_display_mode_decides_the_buffers_as_freeglut_on_mesa(mode, bits):
    """Measured with freeglut 3.4 + Mesa 22 (GLX on Xvfb): glGetIntegerv of each *_BITS."""
    _window(mode)
    got = dict(alpha=GL.glGetIntegerv(GL.GL_ALPHA_BITS), depth=GL.glGetIntegerv(GL.GL_DEPTH_BITS),
               stencil=GL.glGetIntegerv(GL.GL_STENCIL_BITS),
               accum=GL.glGetIntegerv(GL.GL_ACCUM_RED_BITS))
    assert got == bits
    assert GL.glGetIntegerv(GL.GL_ACCUM_ALPHA_BITS) == bits["accum"]
    assert G.glutGet(G.GLUT_WINDOW_ALPHA_SIZE) == bits["alpha"]
    assert G.glutGet(G.GLUT_WINDOW_DEPTH_SIZE) == bits["depth"]
    assert G.glutGet(G.GLUT_WINDOW_STENCIL_SIZE) == bits["stencil"]
    assert G.glutGet(G.GLUT_WINDOW_ACCUM_RED_SIZE) == bits["accum"]
    assert G.glutGet(G.GLUT_WINDOW_BUFFER_SIZE) == 24 + bits["alpha"]
    assert bool(GL.glGetIntegerv(GL.GL_DOUBLEBUFFER)) == bool(mode & G.GLUT_DOUBLE)
    ctx = window.state().windows[G.glutGetWindow()].context
    assert (ctx.alpha_bits, ctx.depth_bits, ctx.stencil_bits, ctx.accum_bits) == tuple(bits.values())


def test_colour_index_windows_are_fatal_as_on_mesa(capsys):
    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_INDEX)
    with pytest.raises(SystemExit) as e:
        G.glutCreateWindow("x")
    assert e.value.code == 1 and "FBConfig" in capsys.readouterr().err


def test_glut_get_and_device_get_values(capsys):
    _window(G.GLUT_RGB | G.GLUT_DOUBLE | G.GLUT_DEPTH, 200, 100)
    assert G.glutGet(G.GLUT_WINDOW_CURSOR) == G.GLUT_CURSOR_INHERIT
    assert G.glutGet(G.GLUT_WINDOW_X) == -1 and G.glutGet(G.GLUT_INIT_WINDOW_X) == -1
    assert G.glutGet(G.GLUT_INIT_DISPLAY_MODE) == G.GLUT_RGB | G.GLUT_DOUBLE | G.GLUT_DEPTH
    assert G.glutGet(G.GLUT_RENDERING_CONTEXT) == G.GLUT_CREATE_NEW_CONTEXT
    assert G.glutGet(G.GLUT_DISPLAY_MODE_POSSIBLE) == 1
    assert G.glutDeviceGet(G.GLUT_HAS_KEYBOARD) == 1 and G.glutDeviceGet(G.GLUT_HAS_MOUSE) == 1
    assert G.glutDeviceGet(G.GLUT_HAS_JOYSTICK) == 0 and G.glutDeviceGet(G.GLUT_HAS_SPACEBALL) == 0
    assert G.glutDeviceGet(G.GLUT_DEVICE_KEY_REPEAT) == G.GLUT_KEY_REPEAT_ON
    G.glutIgnoreKeyRepeat(1)
    assert G.glutDeviceGet(G.GLUT_DEVICE_IGNORE_KEY_REPEAT) == 1
    assert G.glutLayerGet(G.GLUT_OVERLAY_POSSIBLE) == 0
    assert G.glutLayerGet(G.GLUT_LAYER_IN_USE) == G.GLUT_NORMAL
    assert G.glutGet(G.GLUT_HAS_OVERLAY) == -1          # a layer query: freeglut warns
    assert "missing enum handle 802" in capsys.readouterr().err
    assert G.glutDeviceGet(9999) == -1
    assert G.glutGetModifiers() == 0
    assert "outside an input callback" in capsys.readouterr().err


def test_reshape_window_keeps_the_buffers():
    _window(G.GLUT_RGB | G.GLUT_STENCIL)
    G.glutReshapeWindow(20, 10)
    ctx = window.state().windows[G.glutGetWindow()].context
    assert (ctx.width, ctx.height, ctx.stencil_bits, ctx.alpha_bits) == (20, 10, 8, 0)
    assert ctx.image().shape == (10, 20, 4)


def test_context_buffer_keywords_are_validated():
    ctx = texgl.Context(4, 4)
    assert (ctx.alpha_bits, ctx.depth_bits, ctx.stencil_bits, ctx.accum_bits) == (8, 24, 8, 0)
    assert GL.glGetIntegerv(GL.GL_ALPHA_BITS) == 8 and not GL.glGetIntegerv(GL.GL_DOUBLEBUFFER)
    ctx = texgl.Context(4, 4, alpha=False, depth=16, stencil=0, accum=True)
    assert (ctx.alpha_bits, ctx.depth_bits, ctx.stencil_bits, ctx.accum_bits) == (0, 16, 0, 16)
    assert GL.glGetIntegerv(GL.GL_DEPTH_BITS) == 16
    with pytest.raises(ValueError, match="depth must be True, False or one of 0, 16, 24, 32"):
        texgl.Context(4, 4, depth=12)
    with pytest.raises(ValueError, match="alpha"):
        texgl.Context(4, 4, alpha="yes")
    with pytest.raises(TypeError):
        texgl.Context(4, 4, True)               # keyword-only
