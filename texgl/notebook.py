"""Interactive texgl in Jupyter: a GLUT program or a draw function in a notebook widget.

Needs the optional extra ``pip install "texgl[notebook]"`` (jupyter_rfb, a
remote frame buffer widget: the kernel renders frames, the browser shows
them and sends back pointer, key and resize events).

>>> from texgl import notebook                       # doctest: +SKIP
>>> notebook.run("lesson18.py")                      # doctest: +SKIP
>>> notebook.show(draw, 256, 256)                    # doctest: +SKIP

:func:`run` starts a GLUT program as ``texgl run`` does (its OpenGL imports
served by texgl) but returns the widget instead of blocking: glutMainLoop
hands the loop to the widget, which runs one pass of freeglut's loop
(:mod:`texgl.glut.window`: timers, reshapes, redisplays, the idle callback)
per frame the browser asks for, on the wall clock.  Browser events go to
the program's callbacks as freeglut delivers X events (:mod:`texgl.glut.input`):

=========================  ===================================================
browser                    GLUT
=========================  ===================================================
key_down / key_up          keyboard / keyboard up (a character), else special /
                           special up (arrows, F1-F12, Page Up/Down, Home, End,
                           Insert, Shift/Control/Alt as freeglut's 0x70.. keys)
pointer_down / pointer_up  mouse (button 1 left, 3 middle, 2 right); a button
                           with a menu attached is ignored (no popup menus here)
pointer_move               motion with a button held, else passive motion
wheel                      mouse wheel (or mouse buttons 3 / 4)
resize                     reshape, then display
=========================  ===================================================

One GLUT program runs at a time (GLUT's state is per process): a new
:func:`run` closes the previous one.  :func:`show` draws with a function
instead: ``draw()`` (or ``draw(t)``, t in seconds) issues GL calls on a
fresh context of the widget's size for every frame.
"""

from __future__ import annotations

import inspect
import os
import time

__all__ = ["run", "show", "GLUTWidget", "DrawWidget", "browser_key"]


def _rfb():
    try:
        from jupyter_rfb import RemoteFrameBuffer
    except ImportError:
        raise ImportError("texgl.notebook needs jupyter_rfb: pip install \"texgl[notebook]\"") \
            from None
    return RemoteFrameBuffer


_SPECIAL = {f"F{i}": i for i in range(1, 13)}
_SPECIAL.update(ArrowLeft=100, ArrowUp=101, ArrowRight=102, ArrowDown=103, PageUp=104,
                PageDown=105, Home=106, End=107, Insert=108, Shift=0x70, Control=0x72, Alt=0x74,
                Meta=0x76)
_CHARS = {"Escape": b"\x1b", "Enter": b"\r", "Tab": b"\t", "Backspace": b"\x08",
          "Delete": b"\x7f"}
#: jupyter_rfb's buttons (1 left, 2 right, 3 middle) -> GLUT's.
_BUTTONS = {1: 0, 2: 2, 3: 1}


def browser_key(key: str, modifiers=()) -> tuple:
    """A browser key name -> ("key", bytes) or ("special", code) or (None, None), and the
    GLUT_ACTIVE_* bits of ``modifiers`` (e.g. ``("Shift", "Control")``).

    Examples
    --------
    >>> browser_key("a")
    ('key', b'a', 0)
    >>> browser_key("ArrowUp", ("Shift",))
    ('special', 101, 1)
    """
    from .glut import input as glut_input
    mods = 0
    for m in modifiers or ():
        mods |= {"Shift": glut_input.GLUT_ACTIVE_SHIFT, "Control": glut_input.GLUT_ACTIVE_CTRL,
                 "Alt": glut_input.GLUT_ACTIVE_ALT}.get(m, 0)
    if key in _CHARS:
        return "key", _CHARS[key], mods
    if len(key) == 1:
        try:
            b = key.encode("latin-1")
        except UnicodeEncodeError:
            return None, None, mods
        if mods & glut_input.GLUT_ACTIVE_CTRL and key.isascii() and key.isalpha():
            b = bytes([ord(key.upper()) - 64])
        return "key", b, mods
    if key in _SPECIAL:
        return "special", _SPECIAL[key], mods
    return None, None, mods


def _deliver_browser_event(win, event: dict) -> None:
    """One jupyter_rfb event to the GLUT window ``win``'s callbacks."""
    from .glut import input as glut_input
    from .glut import window as W
    kind = event.get("type") or event.get("event_type")
    if kind in ("key_down", "key_up"):
        what, value, mods = browser_key(event.get("key", ""), event.get("modifiers", ()))
        if what == "key":
            glut_input.key(win, value, mods, up=kind == "key_up")
        elif what == "special":
            glut_input.special(win, value, mods, up=kind == "key_up")
        return
    _, _, mods = browser_key("", event.get("modifiers", ()))
    x, y = int(event.get("x", 0)), int(event.get("y", 0))
    if kind in ("pointer_down", "pointer_up"):
        b = _BUTTONS.get(int(event.get("button", 0)))
        if b is not None:
            glut_input.button(win, b, kind == "pointer_down", x, y, mods)
    elif kind == "pointer_move":
        glut_input.motion(win, x, y, mods)
    elif kind == "wheel":
        dy = float(event.get("dy", 0))
        if dy:
            glut_input.wheel(win, 1 if dy < 0 else -1, x, y, mods)
    elif kind == "resize":
        W._user_resize(win, max(1, int(event["width"])), max(1, int(event["height"])))


class _Detach(BaseException):
    """glutMainLoop under the notebook: leave the program's frame, keep GLUT's state."""


class _NotebookDriver:
    """texgl.glut.window's driver interface for one widget."""

    def __init__(self):
        self.widget = None
        self.images: dict = {}

    def frame(self, win, img):
        self.images[win.id] = img

    def title_changed(self, win):
        if self.widget is not None and win.id == self.widget.window_id:
            self.widget.title = win.title

    def main_loop(self):
        raise _Detach()

    def pump(self):
        pass


def _widget_classes():
    RemoteFrameBuffer = _rfb()

    class GLUTWidget(RemoteFrameBuffer):
        """A running GLUT program's first window (see :func:`run`)."""

        def __init__(self, driver, window_id: int, **kw):
            super().__init__(**kw)
            self.driver, self.window_id = driver, window_id
            self.closed = False

        def _win(self):
            from .glut import window as W
            return W.state().windows.get(self.window_id)

        def step(self) -> bool:
            """One pass of the GLUT loop and the idle callback; whether more will happen."""
            from .glut import window as W
            G = W.state()
            if self.closed or self._win() is None or G.leave:
                return False
            W._pass()
            if G.idle is not None and not G.leave:
                W._idle()
            return bool(G.idle is not None or G.timers or W._work_pending())

        def get_frame(self):
            more = self.step()
            img = self.driver.images.get(self.window_id)
            if more:
                self.request_draw()
            return None if img is None else img[..., :3]

        def handle_event(self, event):
            win = self._win()
            if win is None:
                return
            if (event.get("type") or event.get("event_type")) == "close":
                self.closed = True
                return
            _deliver_browser_event(win, event)
            self.request_draw()

    class DrawWidget(RemoteFrameBuffer):
        """A draw function on a texgl context of the widget's size (see :func:`show`)."""

        def __init__(self, draw, width: int, height: int, animate: bool, **kw):
            super().__init__(**kw)
            import texgl
            self.draw, self.animate = draw, animate
            self.context = texgl.Context(int(width), int(height))
            self.t0 = time.monotonic()
            try:
                self.takes_time = len(inspect.signature(draw).parameters) >= 1
            except (TypeError, ValueError):
                self.takes_time = False

        def get_frame(self):
            self.context.make_current()
            if self.takes_time:
                self.draw(time.monotonic() - self.t0)
            else:
                self.draw()
            if self.animate:
                self.request_draw()
            return self.context.image()[..., :3]

        def handle_event(self, event):
            if (event.get("type") or event.get("event_type")) == "resize":
                w, h = max(1, int(event["width"])), max(1, int(event["height"]))
                if (w, h) != (self.context.width, self.context.height):
                    self.context.resize(w, h)
                    self.request_draw()

    return GLUTWidget, DrawWidget


_CURRENT = {"widget": None}


def run(program, *args, size=None):
    """Run a GLUT program in a notebook widget; returns the widget (display it).

    Parameters
    ----------
    program : str or path
        The program's .py file (its OpenGL imports are served by texgl).
    *args : str
        The program's own arguments (``sys.argv[1:]``).
    size : (int, int), optional
        Window size, overriding glutInitWindowSize (as ``texgl run --size``).

    Returns
    -------
    GLUTWidget
        A jupyter_rfb widget showing the program's first window; ``step()``
        runs one pass of its loop by hand.

    Raises
    ------
    RuntimeError
        The program ended without reaching glutMainLoop.
    """
    import types

    from .cli import _compile_program, _exec_program, _program_path
    from .glut import runconfig
    from .glut import window as W
    GLUTWidget, _ = _widget_classes()
    old = _CURRENT["widget"]
    if old is not None:
        old.closed = True
    W.reset()
    prog = _program_path(os.fspath(program))
    code = _compile_program(prog, os.fspath(program))
    driver = _NotebookDriver()
    runconfig.install(runconfig.RunSettings(size=tuple(size) if size else None))
    W.set_driver(driver)
    argv = types.SimpleNamespace(program=os.fspath(program), args=list(args), traceback=True)
    try:
        _exec_program(argv, prog, code)
    except _Detach:
        pass
    else:
        raise RuntimeError(f"{program} ended without reaching glutMainLoop: nothing to show")
    finally:
        runconfig.install(None)
        W.set_driver(None)            # later GLUT runs in this kernel start headless again
    G = W.state()
    G.driver, G.realtime, G.running = driver, True, True
    first = next(iter(G.windows.values()))
    widget = GLUTWidget(driver, first.id, css_width=f"{first.width}px",
                        css_height=f"{first.height}px", title=first.title)
    driver.widget = widget
    _CURRENT["widget"] = widget
    widget.step()
    return widget


def show(draw, width: int = 256, height: int = 256, animate: bool = False):
    """A widget that shows what ``draw()`` (or ``draw(t)``) renders with texgl's GL calls.

    Parameters
    ----------
    draw : callable
        Issues GL calls on the current context, every frame; given the
        seconds since the widget was made if it takes an argument.
    width, height : int
        The initial size (the widget is resizable: the context follows).
    animate : bool
        Draw continuously (else on resize and ``request_draw()``).
    """
    _, DrawWidget = _widget_classes()
    return DrawWidget(draw, width, height, animate, css_width=f"{int(width)}px",
                      css_height=f"{int(height)}px")


def __getattr__(name):
    if name in ("GLUTWidget", "DrawWidget"):
        return dict(zip(("GLUTWidget", "DrawWidget"), _widget_classes()))[name]
    raise AttributeError(name)
