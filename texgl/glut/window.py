"""Headless GLUT windows and main loop, with freeglut 3.x's semantics where they apply.

A window is a :class:`texgl.Context` of the window's size; no display, X
server or GPU is involved.  Its buffers follow glutInitDisplayMode as
freeglut on Mesa (GLX, Xvfb) gives them: alpha only with GLUT_ALPHA, a
stencil buffer only with GLUT_STENCIL, a depth buffer with GLUT_DEPTH or
GLUT_STENCIL (24 bits next to a stencil buffer, 32 bits without one), an
accumulation buffer (16 bits per channel) only with GLUT_ACCUM.

The run is configured by ``texgl run``'s options or their environment
variables (:mod:`texgl.glut.runconfig`: ``--frames``/``TEXGL_GLUT_FRAMES``,
``--fps``, ``--size``, ``--keys``, ``--output``); a bad value is an error.

:func:`glutMainLoop` runs freeglut's loop (fg_main.c) in *virtual time*:

1. Each pass (:func:`glutMainLoopEvent`) first delivers the scripted input
   that is due (``--keys``: entry k once k frames are done; freeglut reads
   the X events first, :mod:`texgl.glut.input`; with an idle callback, due
   input is also delivered before it, so that entry k precedes frame k+1
   when the idle callback draws), then fires the timers
   that are due when the pass starts, in order of due time -- not the ones
   they arm, so a timer re-arming itself with 0 ms cannot starve the loop
   (freeglut's fghCheckTimers compares against the time taken once, at the
   start) -- then does each window's pending work: a new window gets its
   reshape callback (the default one sets glViewport(0, 0, w, h), as
   freeglut's), its visibility / window-status callback (visible, as at X's
   MapNotify), then its display callback; later a pending reshape
   (glutReshapeWindow), then a posted redisplay (glutPostRedisplay).
2. After each pass the idle callback runs if there is one; otherwise, when
   only timers are left, the clock jumps to the next due time.  While
   scripted input is pending and nothing would draw within one frame
   interval, that interval passes with the picture unchanged: the window's
   last image counts again as a frame (*held* frame), so frame k+1 always
   shows what entry k did.
3. A *frame* ends at glutSwapBuffers, or at the end of a display callback
   that did not swap.  Each frame advances GLUT_ELAPSED_TIME by one frame
   interval (1000 / ``--fps`` ms; default 16 ms); the window's image is kept.
4. The loop stops after ``--frames`` frames (default: one more than the
   scripted entries, so 1 without input), when glutLeaveMainLoop is called,
   when nothing can happen any more, or after 100 idle calls in a row
   without a frame.  A program that drives its own loop with
   glutMainLoopEvent is stopped the same way: after the last frame the
   images are saved and the process exits with status 0.
5. Frames go to ``--output`` (:mod:`texgl.glut.recording`: the last frame,
   every frame, a GIF or an MP4; windows after the first add ``-<window
   id>`` before the suffix).  Saved images are opaque, as a window on
   screen is (alpha 255); ``--keep-alpha`` keeps the framebuffer's alpha.
6. The windows are then closed as if by the user: close callbacks run, and
   with freeglut's default GLUT_ACTION_ON_WINDOW_CLOSE = GLUT_ACTION_EXIT the
   process exits with status 0 (``SystemExit(0)``, as freeglut calls
   exit(0)); with GLUT_ACTION_GLUTMAINLOOP_RETURNS or
   GLUT_ACTION_CONTINUE_EXECUTION glutMainLoop returns.

An exception raised by a callback is printed with its traceback and the
loop goes on, as with PyOpenGL on Linux (callbacks are called through
ctypes, which prints and ignores the exception).  SystemExit and
KeyboardInterrupt still end the program.

Time is virtual so runs are reproducible: GLUT_ELAPSED_TIME starts at 0 at
glutInit and moves only as said above.  Under ``texgl view``
(:mod:`texgl.glut.tkview`) the same loop runs in a Tk window on the wall
clock, with real input.

Input callbacks (keyboard, special, mouse, motion, wheel, entry) are called
by scripted input or by ``texgl view``, as freeglut 3.4 on X11 calls them;
menus open on their attached button (a Tk popup, or a ``menu:`` entry).
Not provided: stroke fonts, subwindows, overlays, game mode, joysticks
(bitmap fonts are in fonts.py).

Deliberate deviations from freeglut: the shapes draw on any current texgl
context, glutInit or not; glutInit may be called again after glutMainLoop
returned (freeglut deinitialises there; PyOpenGL would then refuse a
second glutInit).
"""

from __future__ import annotations

import heapq
import sys
import time
import traceback
from dataclasses import dataclass, field

from ..gl import _context as C
from .geometry import freeglut_error

# --- GLUT constants (PyOpenGL's values) ---------------------------------------------

CONSTANTS = {
    "GLUT_API_VERSION": 4, "GLUT_XLIB_IMPLEMENTATION": 13,
    "GLUT_RGB": 0, "GLUT_RGBA": 0, "GLUT_INDEX": 1, "GLUT_SINGLE": 0, "GLUT_DOUBLE": 2,
    "GLUT_ACCUM": 4, "GLUT_ALPHA": 8, "GLUT_DEPTH": 16, "GLUT_STENCIL": 32,
    "GLUT_MULTISAMPLE": 128, "GLUT_STEREO": 256, "GLUT_LUMINANCE": 512,
    "GLUT_AUX": 4096, "GLUT_AUX1": 4096, "GLUT_AUX2": 8192, "GLUT_AUX3": 16384,
    "GLUT_AUX4": 32768, "GLUT_SRGB": 4096, "GLUT_CAPTIONLESS": 1024, "GLUT_BORDERLESS": 2048,
    "GLUT_LEFT_BUTTON": 0, "GLUT_MIDDLE_BUTTON": 1, "GLUT_RIGHT_BUTTON": 2,
    "GLUT_DOWN": 0, "GLUT_UP": 1, "GLUT_LEFT": 0, "GLUT_ENTERED": 1,
    "GLUT_KEY_F1": 1, "GLUT_KEY_F2": 2, "GLUT_KEY_F3": 3, "GLUT_KEY_F4": 4, "GLUT_KEY_F5": 5,
    "GLUT_KEY_F6": 6, "GLUT_KEY_F7": 7, "GLUT_KEY_F8": 8, "GLUT_KEY_F9": 9, "GLUT_KEY_F10": 10,
    "GLUT_KEY_F11": 11, "GLUT_KEY_F12": 12, "GLUT_KEY_LEFT": 100, "GLUT_KEY_UP": 101,
    "GLUT_KEY_RIGHT": 102, "GLUT_KEY_DOWN": 103, "GLUT_KEY_PAGE_UP": 104,
    "GLUT_KEY_PAGE_DOWN": 105, "GLUT_KEY_HOME": 106, "GLUT_KEY_END": 107,
    "GLUT_KEY_INSERT": 108,
    # PyOpenGL 3.1 defines these three as 6 (freeglut's headers: 0x6D..0x6F); kept for compatibility.
    "GLUT_KEY_NUM_LOCK": 6, "GLUT_KEY_BEGIN": 6, "GLUT_KEY_DELETE": 6,
    "GLUT_KEY_REPEAT_OFF": 0, "GLUT_KEY_REPEAT_ON": 1, "GLUT_KEY_REPEAT_DEFAULT": 2,
    "GLUT_ACTIVE_SHIFT": 1, "GLUT_ACTIVE_CTRL": 2, "GLUT_ACTIVE_ALT": 4,
    "GLUT_NOT_VISIBLE": 0, "GLUT_VISIBLE": 1, "GLUT_HIDDEN": 0, "GLUT_FULLY_RETAINED": 1,
    "GLUT_PARTIALLY_RETAINED": 2, "GLUT_FULLY_COVERED": 3,
    "GLUT_MENU_NOT_IN_USE": 0, "GLUT_MENU_IN_USE": 1,
    "GLUT_NORMAL": 0, "GLUT_OVERLAY": 1, "GLUT_RED": 0, "GLUT_GREEN": 1, "GLUT_BLUE": 2,
    "GLUT_WINDOW_X": 100, "GLUT_WINDOW_Y": 101, "GLUT_WINDOW_WIDTH": 102,
    "GLUT_WINDOW_HEIGHT": 103, "GLUT_WINDOW_BUFFER_SIZE": 104, "GLUT_WINDOW_STENCIL_SIZE": 105,
    "GLUT_WINDOW_DEPTH_SIZE": 106, "GLUT_WINDOW_RED_SIZE": 107, "GLUT_WINDOW_GREEN_SIZE": 108,
    "GLUT_WINDOW_BLUE_SIZE": 109, "GLUT_WINDOW_ALPHA_SIZE": 110,
    "GLUT_WINDOW_ACCUM_RED_SIZE": 111, "GLUT_WINDOW_ACCUM_GREEN_SIZE": 112,
    "GLUT_WINDOW_ACCUM_BLUE_SIZE": 113, "GLUT_WINDOW_ACCUM_ALPHA_SIZE": 114,
    "GLUT_WINDOW_DOUBLEBUFFER": 115, "GLUT_WINDOW_RGBA": 116, "GLUT_WINDOW_PARENT": 117,
    "GLUT_WINDOW_NUM_CHILDREN": 118, "GLUT_WINDOW_COLORMAP_SIZE": 119,
    "GLUT_WINDOW_NUM_SAMPLES": 120, "GLUT_WINDOW_STEREO": 121, "GLUT_WINDOW_CURSOR": 122,
    "GLUT_WINDOW_FORMAT_ID": 123, "GLUT_INIT_STATE": 124,
    "GLUT_SCREEN_WIDTH": 200, "GLUT_SCREEN_HEIGHT": 201, "GLUT_SCREEN_WIDTH_MM": 202,
    "GLUT_SCREEN_HEIGHT_MM": 203, "GLUT_MENU_NUM_ITEMS": 300, "GLUT_DISPLAY_MODE_POSSIBLE": 400,
    "GLUT_INIT_WINDOW_X": 500, "GLUT_INIT_WINDOW_Y": 501, "GLUT_INIT_WINDOW_WIDTH": 502,
    "GLUT_INIT_WINDOW_HEIGHT": 503, "GLUT_INIT_DISPLAY_MODE": 504,
    "GLUT_ACTION_ON_WINDOW_CLOSE": 505, "GLUT_WINDOW_BORDER_WIDTH": 506,
    "GLUT_WINDOW_HEADER_HEIGHT": 507, "GLUT_RENDERING_CONTEXT": 509,
    "GLUT_INIT_MAJOR_VERSION": 512, "GLUT_INIT_MINOR_VERSION": 513, "GLUT_INIT_FLAGS": 514,
    "GLUT_INIT_PROFILE": 515,
    "GLUT_ELAPSED_TIME": 700,
    "GLUT_HAS_KEYBOARD": 600, "GLUT_HAS_MOUSE": 601, "GLUT_HAS_SPACEBALL": 602,
    "GLUT_HAS_DIAL_AND_BUTTON_BOX": 603, "GLUT_HAS_TABLET": 604, "GLUT_NUM_MOUSE_BUTTONS": 605,
    "GLUT_NUM_SPACEBALL_BUTTONS": 606, "GLUT_NUM_BUTTON_BOX_BUTTONS": 607, "GLUT_NUM_DIALS": 608,
    "GLUT_NUM_TABLET_BUTTONS": 609, "GLUT_DEVICE_IGNORE_KEY_REPEAT": 610,
    "GLUT_DEVICE_KEY_REPEAT": 611, "GLUT_HAS_JOYSTICK": 612, "GLUT_OWNS_JOYSTICK": 613,
    "GLUT_JOYSTICK_BUTTONS": 614, "GLUT_JOYSTICK_AXES": 615, "GLUT_JOYSTICK_POLL_RATE": 616,
    "GLUT_OVERLAY_POSSIBLE": 800, "GLUT_LAYER_IN_USE": 801, "GLUT_HAS_OVERLAY": 802,
    "GLUT_TRANSPARENT_INDEX": 803, "GLUT_NORMAL_DAMAGED": 804, "GLUT_OVERLAY_DAMAGED": 805,
    "GLUT_ACTION_EXIT": 0, "GLUT_ACTION_GLUTMAINLOOP_RETURNS": 1,
    "GLUT_ACTION_CONTINUE_EXECUTION": 2,
    "GLUT_CREATE_NEW_CONTEXT": 0, "GLUT_USE_CURRENT_CONTEXT": 1,
    "GLUT_FORCE_INDIRECT_CONTEXT": 0, "GLUT_ALLOW_DIRECT_CONTEXT": 1,
    "GLUT_TRY_DIRECT_CONTEXT": 2, "GLUT_FORCE_DIRECT_CONTEXT": 3,
    "GLUT_DIRECT_RENDERING": 1, "GLUT_FULL_SCREEN": 1,
    "GLUT_CORE_PROFILE": 1, "GLUT_COMPATIBILITY_PROFILE": 2, "GLUT_DEBUG": 1,
    "GLUT_FORWARD_COMPATIBLE": 2, "GLUT_3_2_CORE_PROFILE": 2048,
    "GLUT_CURSOR_RIGHT_ARROW": 0, "GLUT_CURSOR_LEFT_ARROW": 1, "GLUT_CURSOR_INFO": 2,
    "GLUT_CURSOR_DESTROY": 3, "GLUT_CURSOR_HELP": 4, "GLUT_CURSOR_CYCLE": 5,
    "GLUT_CURSOR_SPRAY": 6, "GLUT_CURSOR_WAIT": 7, "GLUT_CURSOR_TEXT": 8,
    "GLUT_CURSOR_CROSSHAIR": 9, "GLUT_CURSOR_UP_DOWN": 10, "GLUT_CURSOR_LEFT_RIGHT": 11,
    "GLUT_CURSOR_TOP_SIDE": 12, "GLUT_CURSOR_BOTTOM_SIDE": 13, "GLUT_CURSOR_LEFT_SIDE": 14,
    "GLUT_CURSOR_RIGHT_SIDE": 15, "GLUT_CURSOR_TOP_LEFT_CORNER": 16,
    "GLUT_CURSOR_TOP_RIGHT_CORNER": 17, "GLUT_CURSOR_BOTTOM_RIGHT_CORNER": 18,
    "GLUT_CURSOR_BOTTOM_LEFT_CORNER": 19, "GLUT_CURSOR_INHERIT": 100, "GLUT_CURSOR_NONE": 101,
    "GLUT_CURSOR_FULL_CROSSHAIR": 102,
    "GLUT_GAME_MODE_ACTIVE": 0, "GLUT_GAME_MODE_POSSIBLE": 1, "GLUT_GAME_MODE_WIDTH": 2,
    "GLUT_GAME_MODE_HEIGHT": 3, "GLUT_GAME_MODE_PIXEL_DEPTH": 4,
    "GLUT_GAME_MODE_REFRESH_RATE": 5, "GLUT_GAME_MODE_DISPLAY_CHANGED": 6,
}
globals().update(CONSTANTS)

#: Reported for GLUT_SCREEN_WIDTH / HEIGHT (there is no screen).
SCREEN_SIZE = (1920, 1080)
SCREEN_SIZE_MM = (508, 286)
_FREEGLUT_VERSION = 30400          # glutGet(GLUT_VERSION) of freeglut 3.4.0
GLUT_VERSION = 0x01FC
CONSTANTS["GLUT_VERSION"] = GLUT_VERSION
_MAX_IDLE_WITHOUT_DISPLAY = 100
_MAX_ITERATIONS = 100_000

_CALLBACKS = ("display", "reshape", "keyboard", "keyboard_up", "special", "special_up",
              "mouse", "motion", "passive_motion", "entry", "visibility", "window_status",
              "close", "mouse_wheel", "overlay_display")


@dataclass
class Window:
    """One headless window: its texgl context and its callbacks."""

    id: int
    title: str
    context: object
    x: int
    y: int
    display_mode: int
    callbacks: dict = field(default_factory=dict)
    needs_reshape: bool = True
    needs_display: bool = True
    visible: bool = True
    cursor: int = 100        # GLUT_CURSOR_INHERIT, freeglut's default
    frames: int = 0          # frames ended (swaps, or display callbacks that did not swap)
    swaps: int = 0           # glutSwapBuffers calls
    started: bool = False    # had its first reshape / visibility / display
    in_display: bool = False
    swapped: bool = False    # glutSwapBuffers called during the current display callback
    image: object = None     # the last frame, (h, w, 4) uint8 top row first
    menus: dict = field(default_factory=dict)    # mouse button -> attached menu id
    pointer: tuple = None    # last pointer position (window coordinates, y down)
    buttons: set = field(default_factory=set)    # mouse buttons held
    fullscreen: bool = False

    @property
    def width(self) -> int:
        return self.context.width

    @property
    def height(self) -> int:
        return self.context.height


@dataclass
class Menu:
    id: int
    callback: object
    entries: list = field(default_factory=list)


class _Glut:
    """All of GLUT's process-wide state (freeglut's fgState and fgStructure)."""

    def __init__(self):
        self.initialised = False
        self.display_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH
        self.init_size = (300, 300)
        self.init_pos = (-1, -1)
        self.windows: dict[int, Window] = {}
        self.current = 0
        self.next_window = 1
        self.menus: dict[int, Menu] = {}
        self.current_menu = 0
        self.next_menu = 1
        self.idle = None
        self.timers: list = []          # heap of (due ms, sequence, func, value)
        self.timer_seq = 0
        self.clock = 0                  # virtual milliseconds since glutInit
        self.action_on_close = GLUT_ACTION_EXIT
        self.options = {}
        self.running = False
        self.leave = False
        self.frames = 0                 # frames ended, all windows
        self.own_loop = False           # the program calls glutMainLoopEvent itself
        self.frames_wanted = 1          # --frames / TEXGL_GLUT_FRAMES
        self.frame_ms = 16.0            # 1000 / --fps, or TEXGL_GLUT_FRAME_MS
        self.settings = None            # runconfig.RunSettings of the current run
        self.script: list = []          # scripted input entries not yet delivered
        self.delivered = 0              # scripted input entries delivered
        self.recorder = None            # recording.Recorder of the current run
        self.modifiers = None           # glutGetModifiers during an input callback
        self.driver = _DRIVER           # an interactive front end (texgl view) or None
        self.realtime = _DRIVER is not None   # the clock is the wall clock (texgl view)
        self.t0 = 0.0                   # time.monotonic() at glutInit, in realtime mode
        self.context_version = (1, 0)
        self.context_flags = 0
        self.context_profile = 0


#: The interactive front end installed by :func:`set_driver` (kept across resets).
_DRIVER = None
_G = _Glut()


def set_driver(driver) -> None:
    """Run the main loop through ``driver`` (``texgl view``'s Tk windows), or headless (None).

    The driver gets notified of window changes (``window_created``,
    ``title_changed``, ``window_resized``, ``frame``, ...) and runs the loop
    with ``main_loop()``; the clock is then the wall clock.
    """
    global _DRIVER
    _DRIVER = driver
    _G.driver, _G.realtime = driver, driver is not None
    if driver is not None:
        _G.t0 = time.monotonic()


def reset() -> None:
    """Forget every window, callback and option (freeglut's fgDeinitialize)."""
    global _G
    for w in list(_G.windows.values()):
        if C.peek() is w.context:
            C.set_current(None)
    _G = _Glut()


def state() -> _Glut:
    """The live GLUT state (for tests and tools)."""
    return _G


def _require_init(op: str) -> None:
    if not _G.initialised:
        freeglut_error(f" ERROR:  Function <{op}> called without first calling 'glutInit'.")


def _window(op: str) -> Window:
    _require_init(op)
    w = _G.windows.get(_G.current)
    if w is None:
        freeglut_error(f" ERROR:  Function <{op}> called with no current window defined.")
    return w


def _str(s) -> str:
    return s.decode("latin-1") if isinstance(s, (bytes, bytearray)) else str(s)


# --- initialisation ------------------------------------------------------------------

def _parse_geometry(spec: str) -> None:
    """X geometry WxH+X+Y (any part optional), as freeglut's -geometry option."""
    import re
    m = re.fullmatch(r"(?:(\d+)x(\d+))?(?:([+-]\d+)([+-]\d+))?", spec.strip())
    if not m:
        return
    if m.group(1):
        _G.init_size = (int(m.group(1)), int(m.group(2)))
    if m.group(3):
        _G.init_pos = (int(m.group(3)), int(m.group(4)))


def glutInit(*args):
    """Initialise GLUT; no display is needed.  Returns the remaining arguments.

    Takes PyOpenGL's forms: ``glutInit()``, ``glutInit(sys.argv)``,
    ``glutInit("prog", "-geometry", ...)`` or ``glutInit(argc, argv...)``.
    freeglut's X options (-display, -geometry, -direct, -indirect, -iconic,
    -gldebug, -sync) are removed from the list; -geometry sets the initial
    window size and position.  Returns a list of bytes, as PyOpenGL does.
    """
    if args:
        first = args[0]
        if isinstance(first, int):
            argv = list(args[1:])
        elif isinstance(first, (str, bytes)):
            argv = list(args)
        else:
            argv = list(first)
    else:
        argv = []
    argv = [a if isinstance(a, bytes) else str(a).encode() for a in argv] or [b"foo"]
    if not _G.initialised:
        _G.initialised = True
        _G.clock = 0
        _G.t0 = time.monotonic()
        from . import geometry
        geometry.PROGRAM_NAME = argv[0].decode("latin-1", "replace")
    out, i = [argv[0]], 1
    while i < len(argv):
        a = argv[i].decode("latin-1", "replace")
        if a in ("-display", "-geometry") and i + 1 < len(argv):
            if a == "-geometry":
                _parse_geometry(argv[i + 1].decode("latin-1", "replace"))
            i += 2
            continue
        if a in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
            i += 1
            continue
        out.append(argv[i])
        i += 1
    return out


def glutInitDisplayMode(mode):
    _G.display_mode = int(mode)


def glutInitDisplayString(string):
    """Kept, not parsed: glutInitDisplayMode alone decides texgl windows' buffers.

    Warns, since a program that relies on the string gets other buffers than
    it asked for.
    """
    import warnings
    _G.options["display_string"] = _str(string)
    warnings.warn("texgl does not implement glutInitDisplayString: the window's buffers "
                  "follow glutInitDisplayMode", RuntimeWarning, stacklevel=2)


def glutInitWindowSize(width, height):
    _G.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    _G.init_pos = (int(x), int(y))


def glutInitContextVersion(major, minor):
    _G.context_version = (int(major), int(minor))


def glutInitContextFlags(flags):
    _G.context_flags = int(flags)


def glutInitContextProfile(profile):
    _G.context_profile = int(profile)


def glutSetOption(what, value):
    what, value = int(what), int(value)
    if what == GLUT_ACTION_ON_WINDOW_CLOSE:
        _G.action_on_close = value
    else:
        _G.options[what] = value


# --- windows ------------------------------------------------------------------------

def glutCreateWindow(title):
    """Create a window: a fresh :class:`texgl.Context` of the initial window size.

    The new window is current (and so is its context).  It gets a reshape
    and a display callback when the main loop starts.  Returns its id (1, 2, ...).
    """
    _require_init("glutCreateWindow")
    from ..context import Context
    w, h = _G.init_size
    if w <= 0 or h <= 0:
        w, h = 300, 300
    settings = _settings()
    if settings.size is not None:      # texgl run --size WxH wins over glutInitWindowSize
        w, h = settings.size
    ctx = Context(w, h, **buffers_for_mode(_G.display_mode))
    ctx.doublebuffer = bool(_G.display_mode & GLUT_DOUBLE)
    win = Window(_G.next_window, _str(title), ctx, _G.init_pos[0], _G.init_pos[1],
                 _G.display_mode)
    _G.windows[win.id] = win
    _G.next_window += 1
    _G.current = win.id
    _notify("window_created", win)
    return win.id


def buffers_for_mode(mode: int) -> dict:
    """texgl.Context keywords for a glutInitDisplayMode, as freeglut on Mesa chooses.

    freeglut asks GLX for alpha, depth, stencil and accumulation bits only
    when GLUT_ALPHA, GLUT_DEPTH, GLUT_STENCIL, GLUT_ACCUM are set; Mesa's
    software visuals (Xvfb) then give: alpha 8 or 0; depth 24 next to a
    stencil buffer (also when only GLUT_STENCIL is set), 32 alone, 0 without
    either; stencil 8 or 0; accumulation 16 bits per channel or none.
    Colour-index windows do not exist there (freeglut exits).
    """
    mode = int(mode)
    if mode & GLUT_INDEX:
        freeglut_error(" ERROR:  Internal error <FBConfig with necessary capabilities not found> "
                       "in function fgOpenWindow")
    stencil = 8 if mode & GLUT_STENCIL else 0
    depth = 24 if stencil else 32 if mode & GLUT_DEPTH else 0
    return dict(alpha=8 if mode & GLUT_ALPHA else 0, depth=depth, stencil=stencil,
                accum=16 if mode & GLUT_ACCUM else 0)


def glutDestroyWindow(window):
    _require_init("glutDestroyWindow")
    win = _G.windows.pop(int(window), None)
    if win is None:
        return
    cb = win.callbacks.get("close")
    if cb is not None:
        prev = _G.current
        _G.current = win.id
        win.context.make_current()
        _call(cb)
        _G.current = prev
    if C.peek() is win.context:
        C.set_current(None)
    if _G.current == win.id:
        _G.current = 0
    _notify("window_destroyed", win)


def glutSetWindow(window):
    _require_init("glutSetWindow")
    win = _G.windows.get(int(window))
    if win is None:
        freeglut_error(f" ERROR:  Function <glutSetWindow> called with invalid window {int(window)}")
    _G.current = win.id
    win.context.make_current()


def glutGetWindow():
    _require_init("glutGetWindow")
    return _G.current if _G.current in _G.windows else 0


def glutSetWindowData(data):
    """freeglut: user data of the current window (any Python object here)."""
    _window("glutSetWindowData").data = data


def glutGetWindowData():
    return getattr(_window("glutGetWindowData"), "data", None)


def glutReportErrors():
    """freeglut: print each pending GL error ("GL error: <gluErrorString>") to stderr."""
    from ..gl.query import glGetError
    from ..glu.errors import gluErrorString
    _window("glutReportErrors")
    while True:
        err = glGetError()
        if not err:
            return
        msg = gluErrorString(err)
        msg = msg.decode() if isinstance(msg, bytes) else str(msg)
        print(f"freeglut ({_program()}):  GL error: {msg}", file=sys.stderr)


def glutSetWindowTitle(title):
    win = _window("glutSetWindowTitle")
    win.title = _str(title)
    _notify("title_changed", win)


def glutSetIconTitle(title):
    _window("glutSetIconTitle")


def glutPositionWindow(x, y):
    win = _window("glutPositionWindow")
    win.x, win.y = int(x), int(y)
    _notify("window_moved", win)


def glutReshapeWindow(width, height):
    """Resize the current window's framebuffer (contents undefined) and post a reshape."""
    win = _window("glutReshapeWindow")
    from ..gl import _check as V
    w = V.integer("glutReshapeWindow", "width", width)
    h = V.integer("glutReshapeWindow", "height", height)
    if (w, h) == (win.width, win.height) or w <= 0 or h <= 0:
        return
    win.fullscreen = False
    _user_resize(win, w, h)
    _notify("window_resized", win)


def _user_resize(win: Window, w: int, h: int) -> None:
    """The window became ``w`` x ``h`` (the program, the user or --keys resize:WxH): new
    buffers (contents undefined), then a reshape and a redisplay (X's ConfigureNotify)."""
    if (w, h) == (win.width, win.height):
        return
    win.context.resize(int(w), int(h))
    win.needs_reshape = True
    win.needs_display = True


def glutShowWindow():
    win = _window("glutShowWindow")
    win.visible = True
    _notify("window_shown", win, True)


def glutHideWindow():
    win = _window("glutHideWindow")
    win.visible = False
    _notify("window_shown", win, False)


def glutIconifyWindow():
    win = _window("glutIconifyWindow")
    win.visible = False
    _notify("window_shown", win, False)


def glutPopWindow():
    _window("glutPopWindow")


def glutPushWindow():
    _window("glutPushWindow")


def glutFullScreen():
    """Fill the screen: in ``texgl view`` the Tk window goes full screen (and the
    program gets a reshape); headless there is no screen, so the window keeps its
    size (freeglut under a window manager that refuses it does the same)."""
    win = _window("glutFullScreen")
    win.fullscreen = True
    _notify("window_fullscreen", win, True)


def glutLeaveFullScreen():
    win = _window("glutLeaveFullScreen")
    win.fullscreen = False
    _notify("window_fullscreen", win, False)


def glutFullScreenToggle():
    win = _window("glutFullScreenToggle")
    win.fullscreen = not win.fullscreen
    _notify("window_fullscreen", win, win.fullscreen)


def glutSetCursor(cursor):
    _window("glutSetCursor").cursor = int(cursor)


def glutWarpPointer(x, y):
    _window("glutWarpPointer")


def glutPostRedisplay():
    _window("glutPostRedisplay").needs_display = True


def glutPostWindowRedisplay(window):
    _require_init("glutPostWindowRedisplay")
    win = _G.windows.get(int(window))
    if win is not None:
        win.needs_display = True


def glutSwapBuffers():
    """End of a frame: the window's image is kept (texgl has one colour buffer)."""
    win = _window("glutSwapBuffers")
    win.swaps += 1
    if win.in_display:
        win.swapped = True
    _end_frame(win)


def glutIgnoreKeyRepeat(ignore):
    _G.options["ignore_key_repeat"] = int(ignore)


def glutSetKeyRepeat(mode):
    _G.options["key_repeat"] = int(mode)


def glutGetModifiers():
    """GLUT_ACTIVE_SHIFT | CTRL | ALT held during the current keyboard, special, mouse or
    motion callback; outside one freeglut warns and returns 0 (fg_state.c)."""
    _require_init("glutGetModifiers")
    if _G.modifiers is None:
        print(f"freeglut ({_program()}): glutGetModifiers() called outside an input callback",
              file=sys.stderr)
        return 0
    return _G.modifiers


def _program() -> str:
    from . import geometry
    return geometry.PROGRAM_NAME


# --- callbacks ------------------------------------------------------------------------

def _window_callback(name):
    op = "glut" + "".join(p.capitalize() for p in name.split("_")) + "Func"

    def register(function):
        win = _window(op)
        win.callbacks[name] = function if function else None
    register.__name__ = register.__qualname__ = op
    register.__doc__ = f"Set the current window's {name.replace('_', ' ')} callback (None clears it)."
    return op, register


for _name in _CALLBACKS:
    _op, _fn = _window_callback(_name)
    globals()[_op] = _fn
glutCloseFunc = globals()["glutCloseFunc"]
glutWMCloseFunc = glutCloseFunc


def glutIdleFunc(function):
    """Set the idle callback (global, as in GLUT); None clears it."""
    _require_init("glutIdleFunc")
    _G.idle = function if function else None


def glutTimerFunc(milliseconds, function, value):
    """Call ``function(value)`` once, ``milliseconds`` of (virtual) time from now."""
    _require_init("glutTimerFunc")
    _G.timer_seq += 1
    heapq.heappush(_G.timers, (_now() + max(0, int(milliseconds)), _G.timer_seq, function,
                               int(value)))


# --- menus ---------------------------------------------------------------------------------

def glutCreateMenu(callback):
    _require_init("glutCreateMenu")
    m = Menu(_G.next_menu, callback)
    _G.menus[m.id] = m
    _G.next_menu += 1
    _G.current_menu = m.id
    return m.id


def glutDestroyMenu(menu):
    _G.menus.pop(int(menu), None)
    if _G.current_menu == int(menu):
        _G.current_menu = 0


def glutGetMenu():
    return _G.current_menu


def glutSetMenu(menu):
    if int(menu) in _G.menus:
        _G.current_menu = int(menu)


def _menu():
    return _G.menus.get(_G.current_menu)


def glutAddMenuEntry(label, value):
    m = _menu()
    if m is not None:
        m.entries.append(("entry", _str(label), int(value)))


def glutAddSubMenu(label, submenu):
    m = _menu()
    if m is not None:
        m.entries.append(("submenu", _str(label), int(submenu)))


def glutChangeToMenuEntry(item, label, value):
    m = _menu()
    if m is not None and 1 <= int(item) <= len(m.entries):
        m.entries[int(item) - 1] = ("entry", _str(label), int(value))


def glutChangeToSubMenu(item, label, submenu):
    m = _menu()
    if m is not None and 1 <= int(item) <= len(m.entries):
        m.entries[int(item) - 1] = ("submenu", _str(label), int(submenu))


def glutRemoveMenuItem(item):
    m = _menu()
    if m is not None and 1 <= int(item) <= len(m.entries):
        del m.entries[int(item) - 1]


def glutAttachMenu(button):
    """Attach the current menu to a mouse button of the current window: pressing the
    button opens the menu (a Tk popup in ``texgl view``, a ``menu:`` entry of
    ``--keys``), and the mouse callback no longer sees that button."""
    win = _window("glutAttachMenu")
    if _G.current_menu in _G.menus:
        win.menus[int(button)] = _G.current_menu


def glutDetachMenu(button):
    _window("glutDetachMenu").menus.pop(int(button), None)


def glutSetMenuData(data):
    """freeglut: user data of the current menu (any Python object here)."""
    m = _menu()
    if m is not None:
        m.data = data


def glutGetMenuData():
    m = _menu()
    return getattr(m, "data", None) if m is not None else None


def glutMenuDestroyFunc(function):
    """freeglut: called when the current menu is destroyed (kept, not called)."""
    m = _menu()
    if m is not None:
        m.destroy = function


def glutMenuStatusFunc(function):
    """``function(status, x, y)`` when a menu opens (GLUT_MENU_IN_USE) or closes."""
    _G.options["menu_status"] = function if function else None


def glutMenuStateFunc(function):
    """The older form: ``function(status)`` when a menu opens or closes."""
    _G.options["menu_state"] = function if function else None


# --- queries -------------------------------------------------------------------------------

def glutGet(what):
    """freeglut's glutGet (fg_state.c) for a headless window; -1 for unknown states.

    Window sizes and positions; the visual of the window's context (8-bit
    RGB, its alpha, depth, stencil and accumulation bits, double buffering);
    the init values; GLUT_ELAPSED_TIME (virtual ms); GLUT_SCREEN_*
    (:data:`SCREEN_SIZE`); GLUT_INIT_STATE; GLUT_WINDOW_NUM_CHILDREN/PARENT (0);
    GLUT_WINDOW_CURSOR (GLUT_CURSOR_INHERIT until glutSetCursor); GLUT_VERSION.
    The layer states (800-805) are glutLayerGet's: freeglut warns and returns -1.
    """
    what = int(what)
    if what == GLUT_INIT_STATE:
        return int(_G.initialised)
    if what == GLUT_ELAPSED_TIME:
        return int(_now())
    if what == GLUT_VERSION:
        return _FREEGLUT_VERSION
    init = {GLUT_INIT_WINDOW_X: _G.init_pos[0], GLUT_INIT_WINDOW_Y: _G.init_pos[1],
            GLUT_INIT_WINDOW_WIDTH: _G.init_size[0], GLUT_INIT_WINDOW_HEIGHT: _G.init_size[1],
            GLUT_INIT_DISPLAY_MODE: _G.display_mode,
            GLUT_ACTION_ON_WINDOW_CLOSE: _G.action_on_close,
            GLUT_INIT_MAJOR_VERSION: _G.context_version[0],
            GLUT_INIT_MINOR_VERSION: _G.context_version[1],
            GLUT_INIT_FLAGS: _G.context_flags, GLUT_INIT_PROFILE: _G.context_profile,
            GLUT_SCREEN_WIDTH: SCREEN_SIZE[0], GLUT_SCREEN_HEIGHT: SCREEN_SIZE[1],
            GLUT_SCREEN_WIDTH_MM: SCREEN_SIZE_MM[0], GLUT_SCREEN_HEIGHT_MM: SCREEN_SIZE_MM[1],
            GLUT_DISPLAY_MODE_POSSIBLE: int(not _G.display_mode & GLUT_INDEX),
            GLUT_RENDERING_CONTEXT: _G.options.get(GLUT_RENDERING_CONTEXT,
                                                   GLUT_CREATE_NEW_CONTEXT),
            GLUT_MENU_NUM_ITEMS: len(_menu().entries) if _menu() else 0}
    if what in init:
        return init[what]
    win = _G.windows.get(_G.current)
    if win is None:
        return 0 if what in _WINDOW_STATES else _unknown_get(what)
    mode = win.display_mode
    ctx = win.context
    values = {
        GLUT_WINDOW_X: win.x, GLUT_WINDOW_Y: win.y,
        GLUT_WINDOW_WIDTH: win.width, GLUT_WINDOW_HEIGHT: win.height,
        GLUT_WINDOW_BUFFER_SIZE: 24 + ctx.alpha_bits, GLUT_WINDOW_STENCIL_SIZE: ctx.stencil_bits,
        GLUT_WINDOW_DEPTH_SIZE: ctx.depth_bits,
        GLUT_WINDOW_RED_SIZE: 8, GLUT_WINDOW_GREEN_SIZE: 8, GLUT_WINDOW_BLUE_SIZE: 8,
        GLUT_WINDOW_ALPHA_SIZE: ctx.alpha_bits, GLUT_WINDOW_ACCUM_RED_SIZE: ctx.accum_bits,
        GLUT_WINDOW_ACCUM_GREEN_SIZE: ctx.accum_bits, GLUT_WINDOW_ACCUM_BLUE_SIZE: ctx.accum_bits,
        GLUT_WINDOW_ACCUM_ALPHA_SIZE: ctx.accum_bits,
        GLUT_WINDOW_DOUBLEBUFFER: int(bool(mode & GLUT_DOUBLE)),
        GLUT_WINDOW_RGBA: int(not mode & GLUT_INDEX), GLUT_WINDOW_PARENT: 0,
        GLUT_WINDOW_NUM_CHILDREN: 0, GLUT_WINDOW_COLORMAP_SIZE: 0,
        GLUT_WINDOW_NUM_SAMPLES: 0, GLUT_WINDOW_STEREO: 0, GLUT_WINDOW_CURSOR: win.cursor,
        GLUT_WINDOW_FORMAT_ID: 0, GLUT_WINDOW_BORDER_WIDTH: 0, GLUT_WINDOW_HEADER_HEIGHT: 0,
    }
    return values[what] if what in values else _unknown_get(what)


def _unknown_get(what: int) -> int:
    print(f"freeglut ({_program()}): glutGet(): missing enum handle {what}", file=sys.stderr)
    return -1


_WINDOW_STATES = set(range(GLUT_WINDOW_X, GLUT_WINDOW_FORMAT_ID + 1))

#: glutDeviceGet values: a keyboard and a 3-button mouse, as a headless
#: stand-in for a desktop (freeglut 3.4 under Xvfb reports the server's
#: pointer-map size, 10, for GLUT_NUM_MOUSE_BUTTONS); key repeat on (X's
#: default); no spaceball, dial box, tablet or joystick.
DEVICES = {
    GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_NUM_MOUSE_BUTTONS: 3,
    GLUT_HAS_SPACEBALL: 0, GLUT_NUM_SPACEBALL_BUTTONS: 0,
    GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, GLUT_NUM_DIALS: 0, GLUT_NUM_BUTTON_BOX_BUTTONS: 0,
    GLUT_HAS_TABLET: 0, GLUT_NUM_TABLET_BUTTONS: 0,
    GLUT_HAS_JOYSTICK: 0, GLUT_OWNS_JOYSTICK: 0, GLUT_JOYSTICK_BUTTONS: 0,
    GLUT_JOYSTICK_AXES: 0, GLUT_JOYSTICK_POLL_RATE: 0,
}


def glutDeviceGet(what):
    """Input-device queries (freeglut fg_state.c); see :data:`DEVICES`.

    GLUT_DEVICE_IGNORE_KEY_REPEAT and GLUT_DEVICE_KEY_REPEAT report what
    glutIgnoreKeyRepeat / glutSetKeyRepeat set (defaults 0 and
    GLUT_KEY_REPEAT_ON).  Unknown queries warn and return -1, as freeglut.
    """
    what = int(what)
    if what == GLUT_DEVICE_IGNORE_KEY_REPEAT:
        return int(bool(_G.options.get("ignore_key_repeat", 0)))
    if what == GLUT_DEVICE_KEY_REPEAT:
        return _G.options.get("key_repeat", GLUT_KEY_REPEAT_ON)
    if what in DEVICES:
        return DEVICES[what]
    print(f"freeglut ({_program()}): glutDeviceGet(): missing enum handle {what}",
          file=sys.stderr)
    return -1


def glutLayerGet(what):
    """No overlays (freeglut): GLUT_NORMAL in use, nothing damaged; -1 for unknown queries."""
    what = int(what)
    values = {GLUT_OVERLAY_POSSIBLE: 0, GLUT_LAYER_IN_USE: GLUT_NORMAL, GLUT_HAS_OVERLAY: 0,
              GLUT_TRANSPARENT_INDEX: 0, GLUT_NORMAL_DAMAGED: 0, GLUT_OVERLAY_DAMAGED: -1}
    if what in values:
        return values[what]
    print(f"freeglut ({_program()}): glutLayerGet(): missing enum handle {what}", file=sys.stderr)
    return -1


def glutExtensionSupported(name):
    """1 if the current context's GL_EXTENSIONS lists ``name``."""
    from ..gl.query import glGetString
    from ..gl.constants import GL_EXTENSIONS
    name = _str(name)
    if " " in name or not name:
        return 0
    ext = glGetString(GL_EXTENSIONS)
    ext = ext.decode() if isinstance(ext, bytes) else str(ext or "")
    return int(name in ext.split())


def glutGetProcAddress(name):
    """The texgl GL entry point called ``name`` (a Python callable), or None."""
    from .. import GL
    return getattr(GL, _str(name), None)


# --- the main loop ----------------------------------------------------------------------------

def _settings():
    """The run settings: installed by ``texgl run`` (runconfig.install), else the environment."""
    from . import runconfig
    if _G.settings is not None:
        return _G.settings
    return runconfig.installed() or runconfig.from_environment()


def _notify(name: str, *args) -> None:
    """Tell the interactive front end (``texgl view``), if any, what the program did."""
    if _G.driver is not None:
        fn = getattr(_G.driver, name, None)
        if fn is not None:
            fn(*args)


def _now() -> float:
    """GLUT_ELAPSED_TIME in milliseconds: virtual, or the wall clock under ``texgl view``."""
    if _G.realtime:
        return (time.monotonic() - _G.t0) * 1000.0
    return _G.clock


def _call(cb, *args) -> None:
    """Run a callback; an exception is printed and swallowed, as ctypes does for
    PyOpenGL's GLUT callbacks on Linux ("Exception ignored on calling ctypes
    callback function"), so the loop goes on."""
    try:
        cb(*args)
    except Exception:
        print(f"Exception ignored on calling GLUT callback function: {cb!r}", file=sys.stderr)
        traceback.print_exc()


def _opaque(img):
    if _G.settings is None or not _G.settings.keep_alpha:
        img[..., 3] = 255             # a window on screen is opaque
    return img


def _end_frame(win: Window) -> None:
    """A frame of ``win`` is complete: keep its image, record it, advance the virtual clock."""
    img = _opaque(win.context.image())
    win.image = img
    win.frames += 1
    _G.frames += 1
    if _G.recorder is not None:
        _G.recorder.frame(win.id, img)
    _notify("frame", win, img)
    if not _G.realtime:
        _G.clock += _G.frame_ms
    if _G.own_loop and _G.frames >= _G.frames_wanted and _G.driver is None:
        # A program driving its own loop with glutMainLoopEvent: the run is over.
        _G.leave = True


def _hold_frame() -> None:
    """A frame interval passes with nothing drawn: the screen shows the same picture, so
    the window's last image counts again as a frame (scripted runs waiting for input)."""
    win = _input_window()
    if win is None:
        return
    img = win.image if win.image is not None else _opaque(win.context.image())
    win.image = img
    win.frames += 1
    _G.frames += 1
    if _G.recorder is not None:
        _G.recorder.frame(win.id, img)
    _G.clock += _G.frame_ms


def _run_reshape(win: Window) -> None:
    win.needs_reshape = False
    cb = win.callbacks.get("reshape")
    if cb is not None:
        _call(cb, win.width, win.height)
    else:
        from ..gl.matrix import glViewport
        glViewport(0, 0, win.width, win.height)


def _window_status(win: Window, status: int) -> None:
    """freeglut's window status (X MapNotify / VisibilityNotify / UnmapNotify): the window
    status callback, or the visibility callback with freeglut's translation
    (fghVisibility: hidden or fully covered -> GLUT_NOT_VISIBLE, else GLUT_VISIBLE)."""
    cb = win.callbacks.get("window_status")
    if cb is not None:
        _select(win)
        _call(cb, status)
        return
    vis = win.callbacks.get("visibility")
    if vis is not None:
        _select(win)
        _call(vis, GLUT_NOT_VISIBLE if status in (GLUT_HIDDEN, GLUT_FULLY_COVERED)
              else GLUT_VISIBLE)


def _run_visibility(win: Window) -> None:
    """freeglut's X11 MapNotify: window status (fully retained) or visibility (visible)."""
    _window_status(win, GLUT_FULLY_RETAINED)


def _run_display(win: Window) -> None:
    win.needs_display = False         # cleared first: the callback may post another
    cb = win.callbacks.get("display")
    if cb is None:
        freeglut_error(f" ERROR:  No display callback registered for window {win.id}")
    win.in_display, win.swapped = True, False
    try:
        _call(cb)
    finally:
        win.in_display = False
    if not win.swapped:
        _end_frame(win)


def _select(win: Window) -> None:
    _G.current = win.id
    win.context.make_current()


def _done() -> bool:
    if _G.driver is not None:
        return _G.leave or not _G.windows
    return _G.leave or not _G.windows or _G.frames >= _G.frames_wanted


def _check_timers() -> None:
    """freeglut's fghCheckTimers: fire the timers due when the check starts, in due order.

    freeglut compares each due time with the time read once before the loop;
    with a virtual clock that does not move during the pass, a timer armed by
    a callback of this pass is left for the next pass (its sequence number is
    past the last one at the start), so 0 ms re-arming timers cannot starve
    the loop.
    """
    now, last = _now(), _G.timer_seq
    while _G.timers and _G.timers[0][0] <= now and _G.timers[0][1] <= last:
        _, _, func, value = heapq.heappop(_G.timers)
        _call(func, value)
        if _done():
            return


def _input_window():
    """The window scripted input goes to: the first open window."""
    return next(iter(_G.windows.values()), None)


def _deliver_input() -> bool:
    """Scripted input due now: entry k once k frames are done (freeglut reads X events
    first in each glutMainLoopEvent).  Returns whether any entry was delivered."""
    from . import input as glut_input
    delivered = False
    while _G.script and _G.frames >= _G.delivered + 1 and not _done():
        win = _input_window()
        if win is None:
            return delivered
        ev = _G.script.pop(0)
        _G.delivered += 1
        glut_input.deliver(win, ev)
        delivered = True
    return delivered


def _pass() -> None:
    """One iteration of freeglut's glutMainLoopEvent (fg_main.c): input, timers, window work."""
    if _G.script:
        _deliver_input()
    if _G.timers:
        _check_timers()
    for win in list(_G.windows.values()):
        if _done():
            return
        if win.id not in _G.windows:
            continue
        if win.needs_reshape:
            _select(win)
            _run_reshape(win)
        if not win.started:
            win.started = True
            _select(win)
            _run_visibility(win)
        if win.needs_display and win.visible and win.id in _G.windows:
            _select(win)
            _run_display(win)


def _work_pending() -> bool:
    return any((w.needs_display and w.visible) or w.needs_reshape for w in _G.windows.values())


def _waiting_for_input() -> bool:
    """Scripted input is pending (or the last entry has not been shown yet: entry k shows
    in frame k + 1) and nothing will draw within one frame interval."""
    unshown = _G.delivered > 0 and _G.frames < _G.delivered + 1
    if not (_G.script or unshown) or _G.idle is not None or _work_pending():
        return False
    return not _G.timers or _G.timers[0][0] > _G.clock + _G.frame_ms


def _configure_run() -> None:
    from . import recording
    settings = _settings()
    _G.settings = settings
    _G.frames_wanted = settings.frames_wanted
    _G.frame_ms = settings.frame_ms
    _G.script = list(settings.keys)
    _G.delivered = 0
    _G.recorder = recording.Recorder(settings.output, settings.frame_ms)


def glutMainLoopEvent():
    """One pass of the loop: scripted input, due timers, pending reshapes and redisplays.

    Outside glutMainLoop (a program running its own loop), the run ends once
    the frames (``--frames``) are done: the images are saved and the
    process exits with status 0, since a headless loop never gets the
    window-close event such a program waits for.
    """
    _require_init("glutMainLoopEvent")
    if not _G.running and not _G.own_loop:
        _configure_run()
        _G.own_loop, _G.frames = True, 0
    if _G.driver is not None:
        _G.driver.pump()
    before = _G.frames
    _pass()
    if _G.driver is None and _G.frames == before and not _G.leave and _waiting_for_input():
        _hold_frame()
        if _G.frames >= _G.frames_wanted:
            _G.leave = True
    if _G.own_loop and _G.leave and _G.driver is None:
        _save_outputs()
        raise SystemExit(0)


def _save_outputs() -> list:
    """Finish the recording: each window's last frame (or its buffer if it never drew)."""
    rec = _G.recorder
    if rec is None:
        return []
    last = {}
    for win in _G.windows.values():
        last[win.id] = win.image if win.image is not None else _opaque(win.context.image())
    _G.recorder = None
    written = rec.close(last)
    LAST_RUN.clear()
    LAST_RUN.update(frames=_G.frames, written=list(written), output=rec.path,
                    undelivered=[e.text for e in _G.script])
    return written


#: What the last run did: ``frames`` (frames shown, all windows), ``written``
#: (paths saved), ``output`` (the --output path or None), ``undelivered`` (scripted
#: entries the run ended before); read by ``texgl run``.
LAST_RUN: dict = {}


def _idle() -> None:
    if _G.current not in _G.windows:
        _select(next(iter(_G.windows.values())))
    _call(_G.idle)


def glutMainLoop():
    """Run the bounded headless main loop (module docstring); then close or exit.

    Under ``texgl view`` the interactive front end runs the loop instead, in
    real time, until the last window is closed or glutLeaveMainLoop.
    """
    _require_init("glutMainLoop")
    if not _G.windows:
        freeglut_error(" ERROR:  glutMainLoop called with no windows created.")
    _configure_run()
    _G.running, _G.leave, _G.own_loop, _G.frames = True, False, False, 0
    try:
        if _G.driver is not None:
            _G.driver.main_loop()
        else:
            _headless_loop()
    finally:
        _save_outputs()
        _G.running = False
    action = _G.action_on_close
    # Nothing more to show (or glutLeaveMainLoop): close every window, running
    # close callbacks, as freeglut's window-close handling / fgDeinitialize do.
    for wid in list(_G.windows):
        glutDestroyWindow(wid)
    reset()
    if action == GLUT_ACTION_EXIT:
        sys.exit(0)


def _headless_loop() -> None:
    idle_streak = 0
    for _ in range(_MAX_ITERATIONS):
        if _done():
            break
        before = _G.frames
        _pass()
        if _done():
            break
        if _G.idle is not None:
            if _G.script:
                # A program drawing from its idle callback ends a frame there: entry k
                # must still come before frame k+1 (a deviation in timing only: freeglut
                # reads input at the start of the next glutMainLoopEvent).
                _deliver_input()
            _idle()
            idle_streak = 0 if _G.frames > before else idle_streak + 1
            if idle_streak > _MAX_IDLE_WITHOUT_DISPLAY:
                break
            continue
        if _G.frames > before:
            continue
        if _work_pending():
            continue
        if _waiting_for_input():
            _hold_frame()
            continue
        if _G.timers:
            _G.clock = max(_G.clock, _G.timers[0][0])
            continue
        break


def glutLeaveMainLoop():
    """Stop glutMainLoop after the current callback (freeglut)."""
    _require_init("glutLeaveMainLoop")
    _G.leave = True


def glutCheckLoop():
    """GLUT 3.8-style single iteration; same as glutMainLoopEvent."""
    glutMainLoopEvent()
