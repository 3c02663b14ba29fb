"""Run one unchanged PyOpenGL/GLUT program on real Mesa + freeglut, deterministically.

::

    python tests/corpus/mesa_glut_run.py --driver softpipe --frames N --out DIR prog.py [args]

The reference side of the corpus tests (tests/corpus/test_pyopengl_demo.py).
It selects PyOpenGL's GLX platform and the Mesa gallium driver *before*
importing OpenGL, then runs ``prog.py`` as ``__main__`` (cwd is left to the
caller) with real freeglut windows on ``$DISPLAY`` (Xvfb).

freeglut's own main loop runs on wall-clock time, so a program's animation
would depend on the machine's speed.  This script therefore keeps
freeglut for windows, contexts, buffer swaps, shapes and fonts, but takes over
the callback bookkeeping (display, reshape, visibility, idle, timers,
glutPostRedisplay, GLUT_ELAPSED_TIME) and runs the same virtual-time loop as
texgl's headless glutMainLoop (texgl/glut/window.py), written independently
here from freeglut's fg_main.c:

- at start, per window: reshape(w, h) (or the default glViewport), the
  visibility / window-status callback (visible), then display;
- each pass: the timers due when the pass starts fire (not the ones armed by
  them), then pending reshapes and redisplays; then the idle callback;
- a frame ends at glutSwapBuffers, or at the end of a display callback that
  did not swap (single buffering); each frame advances the clock by
  FRAME_MS; with nothing but timers left the clock jumps to the next one;
- time.time() follows the virtual clock and Python's and NumPy's random
  generators are seeded, as on the texgl side (tests/corpus/texgl_glut_run.py);
- an exception in a callback is printed and the loop goes on (PyOpenGL on
  Linux calls callbacks through ctypes, which does that);
- after ``--frames`` frames (or when nothing can happen any more, or after
  100 idle calls without a frame) every window's last frame is written to
  ``DIR/window-<id>.png`` (opaque, as on screen), with ``DIR/result.json``.

The frame is read back before the swap (from GL_BACK) or after the display
callback (glFinish, GL_FRONT).
"""

from __future__ import annotations

import argparse
import heapq
import json
import os
import runpy
import sys
import time
import traceback

_REAL_SLEEP = time.sleep           # the program's time.sleep is made a no-op
FRAME_MS = 16
MAX_IDLE_WITHOUT_FRAME = 100
MAX_PASSES = 20_000


class _Stop(Exception):
    """Raised out of the program once the loop is over."""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--driver", choices=("softpipe", "llvmpipe"), required=True)
    ap.add_argument("--frames", type=int, default=1)
    ap.add_argument("--out", required=True)
    ap.add_argument("program")
    ap.add_argument("args", nargs=argparse.REMAINDER)
    a = ap.parse_args(argv)
    os.environ["PYOPENGL_PLATFORM"] = "glx"
    os.environ["GALLIUM_DRIVER"] = a.driver
    os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
    os.makedirs(a.out, exist_ok=True)
    result = {"frames": 0, "windows": {}, "error": None, "renderer": None}
    harness = _Harness(a.frames, a.out, result)
    harness.install()
    prog = os.path.abspath(a.program)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from texgl_glut_run import seed_random, virtual_wall_clock
    seed_random()                     # the same random numbers as on the texgl side
    virtual_wall_clock(lambda: harness.clock)
    sys.argv = [a.program] + list(a.args)
    sys.path.insert(0, os.path.dirname(prog))
    try:
        runpy.run_path(prog, run_name="__main__")
    except _Stop:
        pass
    except SystemExit as e:
        if e.code not in (None, 0):
            result["error"] = f"SystemExit({e.code!r})"
    except BaseException:
        result["error"] = traceback.format_exc()
    harness.finish()
    with open(os.path.join(a.out, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    sys.stdout.flush()
    sys.stderr.flush()
    # freeglut's atexit handlers and open windows are not worth tearing down.
    os._exit(0)


class _Window:
    def __init__(self, wid, mode, w, h):
        self.id, self.mode, self.w, self.h = wid, mode, w, h
        self.display = self.reshape = self.visibility = self.status = None
        self.need_display = True
        self.need_reshape = True
        self.started = False
        self.image = None
        self.swapped = False


class _Harness:
    def __init__(self, frames, out, result):
        self.frames_wanted = max(1, frames)
        self.out, self.result = out, result
        self.windows = {}
        self.idle = None
        self.timers = []
        self.seq = 0
        self.clock = 0
        self.frames = 0
        self.leave = False
        self.mode = None

    # -- patching ------------------------------------------------------------------
    def install(self):
        import numpy as np
        from OpenGL import GL, GLUT
        self.np, self.GL, self.GLUT = np, GL, GLUT
        self.real = {n: getattr(GLUT, n) for n in dir(GLUT) if n.startswith("glut")}
        self.mode = int(GLUT.GLUT_RGBA | GLUT.GLUT_SINGLE | GLUT.GLUT_DEPTH)
        h = self

        def glutInit(*args):
            out = h.real["glutInit"](*args)
            # With no window manager, freeglut's "anywhere" (-1, -1) puts the window
            # partly off screen and Mesa's front-buffer reads fail: place it at (0, 0).
            h.real["glutInitWindowPosition"](0, 0)
            return out

        def glutInitDisplayMode(mode):
            h.mode = int(mode)
            return h.real["glutInitDisplayMode"](mode)

        def glutCreateWindow(title):
            wid = h.real["glutCreateWindow"](title)
            # freeglut must have a display callback before its first expose.
            h.real["glutDisplayFunc"](h._noop)
            h._wait_mapped(int(wid))
            win = _Window(int(wid), h.mode, h.real["glutGet"](GLUT.GLUT_WINDOW_WIDTH),
                          h.real["glutGet"](GLUT.GLUT_WINDOW_HEIGHT))
            h.windows[win.id] = win
            if h.result["renderer"] is None:
                h.result["renderer"] = GL.glGetString(GL.GL_RENDERER).decode()
            return wid

        def glutDestroyWindow(wid):
            h.windows.pop(int(wid), None)
            return h.real["glutDestroyWindow"](wid)

        def setter(attr):
            def register(func):
                win = h.windows.get(int(h.real["glutGetWindow"]()))
                if win is not None:
                    setattr(win, attr, func or None)
            return register

        def glutIdleFunc(func):
            h.idle = func or None

        def glutTimerFunc(ms, func, value):
            h.seq += 1
            heapq.heappush(h.timers, (h.clock + max(0, int(ms)), h.seq, func, value))

        def glutPostRedisplay():
            win = h.windows.get(int(h.real["glutGetWindow"]()))
            if win is not None:
                win.need_display = True

        def glutPostWindowRedisplay(wid):
            win = h.windows.get(int(wid))
            if win is not None:
                win.need_display = True

        def glutGet(what):
            if int(what) == int(GLUT.GLUT_ELAPSED_TIME):
                return h.clock
            return h.real["glutGet"](what)

        def glutSwapBuffers():
            win = h.windows.get(int(h.real["glutGetWindow"]()))
            if win is not None:
                h._capture(win, GL.GL_BACK)
                win.swapped = True
                h._frame_done()
            return h.real["glutSwapBuffers"]()

        def glutLeaveMainLoop():
            h.leave = True

        def glutMainLoop():
            h.loop()
            raise _Stop()

        def glutMainLoopEvent():
            h.one_pass()

        patches = dict(glutInit=glutInit, glutInitDisplayMode=glutInitDisplayMode, glutCreateWindow=glutCreateWindow,
                       glutDestroyWindow=glutDestroyWindow, glutDisplayFunc=setter("display"),
                       glutReshapeFunc=setter("reshape"), glutVisibilityFunc=setter("visibility"),
                       glutWindowStatusFunc=setter("status"), glutIdleFunc=glutIdleFunc,
                       glutTimerFunc=glutTimerFunc, glutPostRedisplay=glutPostRedisplay,
                       glutPostWindowRedisplay=glutPostWindowRedisplay, glutGet=glutGet,
                       glutSwapBuffers=glutSwapBuffers, glutLeaveMainLoop=glutLeaveMainLoop,
                       glutMainLoop=glutMainLoop, glutMainLoopEvent=glutMainLoopEvent,
                       glutCheckLoop=glutMainLoopEvent)
        for mod in [GLUT] + [sys.modules[m] for m in list(sys.modules)
                             if m.startswith("OpenGL.GLUT.")]:
            for n, f in patches.items():
                if hasattr(mod, n):
                    setattr(mod, n, f)

    @staticmethod
    def _noop(*args):
        return None

    def _wait_mapped(self, wid):
        """Let freeglut map the new window: the front buffer of an unmapped one is unreadable."""
        mapped = []
        self.real["glutWindowStatusFunc"](lambda state: mapped.append(state))
        for _ in range(2000):
            self.real["glutMainLoopEvent"]()
            if mapped:
                break
            _REAL_SLEEP(0.005)
        self.real["glutWindowStatusFunc"](self._noop)

    # -- the loop ------------------------------------------------------------------------
    def _call(self, func, *args):
        try:
            func(*args)
        except (_Stop, SystemExit):
            raise
        except Exception:
            traceback.print_exc()
            self.result.setdefault("callback_errors", []).append(traceback.format_exc())

    def _select(self, win):
        self.real["glutSetWindow"](win.id)

    def _frame_done(self):
        self.frames += 1
        self.clock += FRAME_MS

    def _capture(self, win, buffer):
        GL, np = self.GL, self.np
        GL.glFinish()
        GL.glReadBuffer(buffer)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        w, h = self.real["glutGet"](self.GLUT.GLUT_WINDOW_WIDTH), self.real["glutGet"](self.GLUT.GLUT_WINDOW_HEIGHT)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        img = np.frombuffer(bytes(data), np.uint8).reshape(h, w, 4)[::-1].copy()
        img[..., 3] = 255
        win.image = img

    def _display(self, win):
        win.need_display = False
        self._select(win)
        win.swapped = False
        if win.display is None:
            raise RuntimeError(f"no display callback registered for window {win.id}")
        self._call(win.display)
        if not win.swapped:
            self._capture(win, self.GL.GL_FRONT if not win.mode & self.GLUT.GLUT_DOUBLE
                          else self.GL.GL_BACK)
            self._frame_done()

    def _reshape(self, win):
        win.need_reshape = False
        self._select(win)
        if win.reshape is not None:
            self._call(win.reshape, win.w, win.h)
        else:
            self.GL.glViewport(0, 0, win.w, win.h)

    def done(self):
        return self.leave or self.frames >= self.frames_wanted or not self.windows

    def one_pass(self):
        self.real["glutMainLoopEvent"]()          # X events only: every callback freeglut has is a no-op
        if self.timers:
            limit = self.seq
            due = []
            while self.timers and self.timers[0][0] <= self.clock and self.timers[0][1] <= limit:
                due.append(heapq.heappop(self.timers))
            # Keep later-armed ones (seq > limit) that were popped? none are popped: see condition.
            for _, _, func, value in due:
                self._call(func, value)
                if self.done():
                    return
        shown = False
        for win in list(self.windows.values()):
            if win.id not in self.windows:
                continue
            if win.need_reshape:
                self._reshape(win)
            if not win.started:
                win.started = True
                cb = win.status or win.visibility
                if cb is not None:
                    self._select(win)
                    self._call(cb, self.GLUT.GLUT_FULLY_RETAINED if win.status else self.GLUT.GLUT_VISIBLE)
            if win.need_display:
                before = self.frames
                self._display(win)
                shown = shown or self.frames > before
            if self.done():
                return
        return shown

    def loop(self):
        idle_streak = 0
        for _ in range(MAX_PASSES):
            if self.done():
                break
            before = self.frames
            self.one_pass()
            if self.done():
                break
            if self.idle is not None:
                if self.windows and int(self.real["glutGetWindow"]()) not in self.windows:
                    self._select(next(iter(self.windows.values())))
                self._call(self.idle)
                idle_streak = 0 if self.frames > before else idle_streak + 1
                if idle_streak > MAX_IDLE_WITHOUT_FRAME:
                    break
                continue
            if self.frames > before:
                continue
            if any(w.need_display or w.need_reshape for w in self.windows.values()):
                continue
            if self.timers:
                self.clock = max(self.clock, self.timers[0][0])
                continue
            break

    def finish(self):
        from PIL import Image
        self.result["frames"] = self.frames
        self.result["clock"] = self.clock
        for win in self.windows.values():
            if win.image is not None:
                path = os.path.join(self.out, f"window-{win.id}.png")
                Image.fromarray(win.image, "RGBA").save(path)
                self.result["windows"][str(win.id)] = {"mode": win.mode, "size": [win.w, win.h]}


if __name__ == "__main__":
    sys.exit(main())
