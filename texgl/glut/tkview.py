"""``texgl view``: a GLUT program in real Tk windows (tkinter, from the standard library).

Each GLUT window is a Tk toplevel holding a canvas the size of the window
(its GL area) and, below it, a bar with the frame rate.  The main loop is
:mod:`texgl.glut.window`'s, run from Tk's event loop on the wall clock:
each tick is one glutMainLoopEvent pass (timers, reshapes, redisplays) and
the idle callback; Tk events in between are input, delivered by
:mod:`texgl.glut.input` as freeglut 3.4 on X11 delivers them:

================================  ===============================================
Tk event                          GLUT callback
================================  ===============================================
KeyPress / KeyRelease             keyboard / keyboard up (the key's character,
                                  as X's XLookupString gives it), else special /
                                  special up (arrows, F1-F12, Page Up/Down, Home,
                                  End, Insert, and freeglut's modifier keys)
ButtonPress / ButtonRelease 1-3   mouse (a button with a menu attached opens
                                  the menu as a Tk popup instead)
Button 4 / 5                      mouse wheel (or mouse buttons 3 / 4)
Motion                            motion with a button held, else passive motion
Enter / Leave                     entry (GLUT_ENTERED / GLUT_LEFT)
Configure (the user resizes)      reshape, then display
Map / Unmap / Visibility          window status or visibility
Expose                            display
WM_DELETE_WINDOW                  close; then exit (GLUT_ACTION_EXIT, the default)
================================  ===============================================

glutSetWindowTitle sets the toplevel's title, glutReshapeWindow and
glutPositionWindow its geometry, glutFullScreen makes it fill the screen
(the frame-rate bar hides), glutHideWindow / glutShowWindow withdraw and show it.
Key repeat is not filtered (glutIgnoreKeyRepeat is kept but has no effect here).
"""

from __future__ import annotations

import contextlib
import os
import time

from . import input as glut_input
from . import window as W

__all__ = ["TkDriver", "NoDisplayError", "driving", "SPECIAL_KEYSYMS"]

#: Tk keysym -> GLUT special key (freeglut fg_main_x11.c's keysym table).
SPECIAL_KEYSYMS = {f"F{i}": i for i in range(1, 13)}
SPECIAL_KEYSYMS.update({
    "Left": 100, "KP_Left": 100, "Up": 101, "KP_Up": 101, "Right": 102, "KP_Right": 102,
    "Down": 103, "KP_Down": 103, "Prior": 104, "KP_Prior": 104, "Next": 105, "KP_Next": 105,
    "Home": 106, "KP_Home": 106, "End": 107, "KP_End": 107, "Insert": 108, "KP_Insert": 108,
    "Num_Lock": 0x6D, "KP_Begin": 0x6E, "KP_Delete": 0x6F,
    "Shift_L": 0x70, "Shift_R": 0x71, "Control_L": 0x72, "Control_R": 0x73,
    "Alt_L": 0x74, "Alt_R": 0x75, "Meta_L": 0x76, "Super_L": 0x76, "Meta_R": 0x77,
    "Super_R": 0x77,
})
# X event state bits (X.h) and freeglut's fgPlatformGetModifiers.
_SHIFT, _LOCK, _CONTROL, _MOD1, _MOD2 = 0x1, 0x2, 0x4, 0x8, 0x10
_GLUT_ACTIVE_SUPER = 8
#: Seconds between frame-rate updates.
FPS_INTERVAL = 0.5


class NoDisplayError(RuntimeError):
    """There is no display to open a window on."""


def modifiers(state: int) -> int:
    """GLUT_ACTIVE_* bits of an X event state, as freeglut 3.4 computes them."""
    m = 0
    if state & (_SHIFT | _LOCK):
        m |= glut_input.GLUT_ACTIVE_SHIFT
    if state & _CONTROL:
        m |= glut_input.GLUT_ACTIVE_CTRL
    if state & _MOD1:
        m |= glut_input.GLUT_ACTIVE_ALT
    if state & _MOD2:
        m |= _GLUT_ACTIVE_SUPER
    return m


class _View:
    """The Tk side of one GLUT window."""

    def __init__(self, driver: "TkDriver", win):
        tk = driver.tk
        self.driver, self.win = driver, win
        self.top = tk.Toplevel(driver.root)
        self.top.title(win.title)
        self.canvas = tk.Canvas(self.top, width=win.width, height=win.height, bd=0,
                                highlightthickness=0, background="black", takefocus=1)
        self.canvas.pack(side="top", fill="both", expand=True)
        # width=1: the bar never widens the window; its text is clipped to the GL area.
        self.bar = tk.Label(self.top, text="", anchor="w", width=1, font=("TkFixedFont", 9))
        if driver.show_fps:
            self.bar.pack(side="bottom", fill="x")
        x, y = win.x, win.y
        self.top.geometry(f"+{max(x, 0)}+{max(y, 0)}")
        self.photo = None
        self.item = None
        self.pending = None            # the newest frame not yet shown
        self.shown, self.t_fps, self.fps = 0, time.monotonic(), 0.0
        self.menu_widgets = []
        self.status = W.GLUT_FULLY_RETAINED    # what the loop's start reports
        self.chars: dict = {}                   # keycode -> character of a held key
        self._bind()

    def _bind(self):
        c, top = self.canvas, self.top
        top.bind("<KeyPress>", self.key_press)
        top.bind("<KeyRelease>", self.key_release)
        c.bind("<ButtonPress>", self.button_press)
        c.bind("<ButtonRelease>", self.button_release)
        c.bind("<Motion>", self.motion)
        c.bind("<Enter>", lambda e: self._run(glut_input.entry, self.win, True))
        c.bind("<Leave>", lambda e: self._run(glut_input.entry, self.win, False))
        c.bind("<Configure>", self.configure)
        c.bind("<Expose>", self.expose)
        top.bind("<Unmap>", self.unmap)
        c.bind("<Visibility>", self.visibility)
        top.protocol("WM_DELETE_WINDOW", self.close)
        c.focus_set()

    # -- input -----------------------------------------------------------------------
    def _run(self, fn, *args):
        if self.win.id in W.state().windows:
            fn(*args)
            self.driver.wake()

    def key_press(self, e):
        self._key(e, up=False)

    def key_release(self, e):
        self._key(e, up=True)

    def _key(self, e, up):
        mods = modifiers(e.state)
        x, y = e.x, e.y
        if e.widget is not self.canvas:
            x, y = e.x_root - self.canvas.winfo_rootx(), e.y_root - self.canvas.winfo_rooty()
        char = e.char
        if up and not char:
            # Tk leaves %A empty on KeyRelease; X's XLookupString (freeglut's) gives the
            # press's character: remember it by keycode.
            char = self.chars.pop(e.keycode, "")
        elif not up and char:
            self.chars[e.keycode] = char
        if char:
            try:
                ch = char.encode("latin-1")[:1]
            except UnicodeEncodeError:
                return                  # not a Latin-1 character: X would give no char code
            self._run(glut_input.key, self.win, ch, mods, up, x, y)
            return
        code = SPECIAL_KEYSYMS.get(e.keysym)
        if code is not None:
            self._run(glut_input.special, self.win, code, mods, up, x, y)

    def button_press(self, e):
        self._button(e, True)

    def button_release(self, e):
        self._button(e, False)

    def _button(self, e, pressed):
        mods = modifiers(e.state)
        if e.num in (4, 5):
            if pressed:
                self._run(glut_input.wheel, self.win, 1 if e.num == 4 else -1, e.x, e.y, mods)
            return
        self._run(glut_input.button, self.win, e.num - 1, pressed, e.x, e.y, mods, self.popup)

    def motion(self, e):
        self._run(glut_input.motion, self.win, e.x, e.y, modifiers(e.state))

    # -- window events ---------------------------------------------------------------
    def configure(self, e):
        size = (max(1, e.width), max(1, e.height))
        if size == (self.win.width, self.win.height):
            return
        self._run(W._user_resize, self.win, *size)

    def expose(self, e):
        if self.win.id in W.state().windows and self.win.started:
            self.win.needs_display = True
            self.driver.wake()

    def unmap(self, e):
        if e.widget is self.top and self.win.id in W.state().windows:
            self._status(W.GLUT_HIDDEN)

    def visibility(self, e):
        status = {"VisibilityUnobscured": W.GLUT_FULLY_RETAINED,
                  "VisibilityPartiallyObscured": W.GLUT_PARTIALLY_RETAINED,
                  "VisibilityFullyObscured": W.GLUT_FULLY_COVERED}.get(str(e.state))
        if status is not None and self.win.started:
            self._status(status)

    def _status(self, status):
        """X sends VisibilityNotify when the visibility changes; the first one (the window
        appearing) was already reported by the loop's start (as freeglut's MapNotify)."""
        if status != self.status:
            self.status = status
            self._run(W._window_status, self.win, status)

    def close(self):
        """The user closed the window: freeglut's close handling."""
        G = W.state()
        if self.win.id in G.windows:
            W.glutDestroyWindow(self.win.id)
        if G.action_on_close == W.GLUT_ACTION_EXIT or not G.windows:
            G.leave = True
            if not G.running:            # a program running its own glutMainLoopEvent loop
                raise SystemExit(0)
        self.driver.wake()

    # -- menus -----------------------------------------------------------------------
    def _build_menu(self, menu_id: int, seen=()):
        tk = self.driver.tk
        m = W.state().menus.get(menu_id)
        widget = tk.Menu(self.top, tearoff=0)
        self.menu_widgets.append(widget)
        if m is None:
            return widget
        for kind, label, value in m.entries:
            if kind == "submenu" and value not in seen:
                widget.add_cascade(label=label, menu=self._build_menu(value, seen + (menu_id,)))
            elif kind == "entry":
                widget.add_command(label=label, command=lambda mid=menu_id, v=value:
                                   self._run(glut_input.choose, self.win, mid, v))
        return widget

    def popup(self, menu_id: int, x: int, y: int):
        """Open the GLUT menu ``menu_id`` at (x, y) of the window (freeglut fghActivateMenu)."""
        for w in self.menu_widgets:
            w.destroy()
        self.menu_widgets = []
        widget = self._build_menu(menu_id)
        glut_input.menu_status(self.win, menu_id, True, x, y)

        def closed(e, done=[]):
            if e.widget is widget and not done:
                done.append(1)
                p = self.win.pointer or (x, y)
                self._run(glut_input.menu_status, self.win, menu_id, False, *p)
        widget.bind("<Unmap>", closed)
        widget.tk_popup(self.canvas.winfo_rootx() + x, self.canvas.winfo_rooty() + y)

    # -- output ----------------------------------------------------------------------
    def present(self):
        img = self.pending
        if img is None:
            return
        self.pending = None
        from PIL import Image, ImageTk
        pic = Image.fromarray(img[..., :3], "RGB")
        if self.photo is not None and (self.photo.width(), self.photo.height()) == pic.size:
            self.photo.paste(pic)
        else:
            self.photo = ImageTk.PhotoImage(pic, master=self.top)
            if self.item is None:
                self.item = self.canvas.create_image(0, 0, anchor="nw", image=self.photo)
            else:
                self.canvas.itemconfigure(self.item, image=self.photo)
        self.shown += 1
        now = time.monotonic()
        if now - self.t_fps >= FPS_INTERVAL:
            self.fps = self.shown / (now - self.t_fps)
            self.shown, self.t_fps = 0, now
            self.bar.configure(text=f" {self.fps:5.1f} fps   {self.win.width}x{self.win.height}"
                                    "   texgl")

    def destroy(self):
        try:
            self.top.destroy()
        except Exception:
            pass


class TkDriver:
    """Runs :mod:`texgl.glut.window`'s loop in Tk windows (see the module docstring).

    Parameters
    ----------
    show_fps : bool
        Show the frame-rate bar under each window.

    Raises
    ------
    NoDisplayError
        No display: DISPLAY is unset or the X server cannot be reached, or
        Python has no tkinter.
    """

    def __init__(self, show_fps: bool = True):
        try:
            import tkinter as tk
        except ImportError:
            raise NoDisplayError("this Python has no tkinter (Debian: apt-get install "
                                 "python3-tk)") from None
        if os.name == "posix" and not os.environ.get("DISPLAY") and \
                not os.environ.get("WAYLAND_DISPLAY"):
            raise NoDisplayError("no display: DISPLAY is not set")
        try:
            self.root = tk.Tk(className="texgl")
        except tk.TclError as e:
            raise NoDisplayError(f"no display: {e}") from None
        self.root.withdraw()
        self.tk = tk
        self.show_fps = show_fps
        self.views: dict = {}
        self.awake = False
        self.after_id = None

    # -- notifications from texgl.glut.window -------------------------------------------
    def window_created(self, win):
        self.views[win.id] = _View(self, win)

    def window_destroyed(self, win):
        v = self.views.pop(win.id, None)
        if v is not None:
            v.destroy()

    def title_changed(self, win):
        v = self.views.get(win.id)
        if v is not None:
            v.top.title(win.title)

    def window_resized(self, win):
        v = self.views.get(win.id)
        if v is not None:
            v.canvas.configure(width=win.width, height=win.height)
            v.top.geometry("")              # let the toplevel follow the canvas

    def window_moved(self, win):
        v = self.views.get(win.id)
        if v is not None:
            v.top.geometry(f"+{win.x}+{win.y}")

    def window_shown(self, win, shown: bool):
        v = self.views.get(win.id)
        if v is not None:
            (v.top.deiconify if shown else v.top.withdraw)()

    def window_fullscreen(self, win, on: bool):
        v = self.views.get(win.id)
        if v is None:
            return
        if on:
            v.saved_geometry = v.top.geometry()
            v.bar.pack_forget()
            sw, sh = v.top.winfo_screenwidth(), v.top.winfo_screenheight()
            try:
                v.top.attributes("-fullscreen", True)   # a window manager honours this
            except self.tk.TclError:
                pass
            v.top.geometry(f"{sw}x{sh}+0+0")           # without one, the geometry does it
        else:
            try:
                v.top.attributes("-fullscreen", False)
            except self.tk.TclError:
                pass
            if self.show_fps:
                v.bar.pack(side="bottom", fill="x")
            v.top.geometry(getattr(v, "saved_geometry", ""))

    def frame(self, win, img):
        v = self.views.get(win.id)
        if v is not None:
            v.pending = img

    # -- the loop ------------------------------------------------------------------------------
    def wake(self):
        """Input arrived: run a pass soon."""
        self.awake = True

    def _present(self):
        for v in list(self.views.values()):
            v.present()

    def pump(self):
        """For programs with their own glutMainLoopEvent loop: show frames, handle Tk events."""
        self._present()
        self.root.update()

    def _tick(self):
        self.after_id = None
        G = W.state()
        if W._done():
            self.root.quit()
            return
        self.awake = False
        W._pass()
        if G.idle is not None and not W._done():
            W._idle()
        self._present()
        if W._done():
            self.root.quit()
            return
        if G.idle is not None or W._work_pending() or self.awake:
            delay = 1
        elif G.timers:
            delay = int(min(50, max(1, G.timers[0][0] - W._now())))
        else:
            delay = 20
        self.after_id = self.root.after(delay, self._tick)

    def main_loop(self):
        """glutMainLoop under ``texgl view``: until glutLeaveMainLoop or the last window closes."""
        self.after_id = self.root.after(0, self._tick)
        self.root.mainloop()

    def destroy(self):
        for v in list(self.views.values()):
            v.destroy()
        self.views.clear()
        try:
            self.root.destroy()
        except Exception:
            pass


@contextlib.contextmanager
def driving(driver: TkDriver):
    """Run GLUT programs through ``driver`` inside the ``with`` block."""
    W.set_driver(driver)
    try:
        yield driver
    finally:
        W.set_driver(None)
