"""Input events for GLUT windows, delivered as freeglut 3.4 on X11 delivers them.

Two sources use this module: ``texgl run --keys SPEC`` (scripted input,
:func:`parse_keys`, delivered by the main loop of :mod:`texgl.glut.window`)
and ``texgl view`` (real Tk events, :mod:`texgl.glut.tkview`).  Both end in
the same functions -- :func:`key`, :func:`special`, :func:`button`,
:func:`motion`, :func:`wheel`, :func:`entry` -- so a program sees the same
calls either way.

freeglut's conventions (src/x11/fg_main_x11.c, fg_menu.c, fg_state.c):

- A key press whose X lookup gives a character goes to glutKeyboardFunc as
  ``(key, x, y)``, ``key`` a ``bytes`` of length 1 (PyOpenGL passes the C
  ``char`` as bytes); the release goes to glutKeyboardUpFunc.  Escape is
  ``b"\\x1b"``, Enter ``b"\\r"``, Tab ``b"\\t"``, Backspace ``b"\\x08"``, Delete
  ``b"\\x7f"``; with Ctrl held a letter gives its control character
  (ctrl+a: ``b"\\x01"``).
- Other keys go to glutSpecialFunc / glutSpecialUpFunc with GLUT_KEY_*
  codes; freeglut 3.x also reports the modifier keys themselves there
  (Shift_L 0x70, Control_L 0x72, Alt_L 0x74), so ``shift+up`` is: special
  0x70 down, special UP down, special UP up, special 0x70 up.  X reports the
  modifiers held *before* an event, so the Shift press itself has none.
- ``(x, y)`` is the pointer in window coordinates, y down.
- Mouse buttons go to glutMouseFunc ``(button, GLUT_DOWN/GLUT_UP, x, y)``;
  pointer moves to glutMotionFunc while a button is held, else to
  glutPassiveMotionFunc.  A button with a menu attached (glutAttachMenu)
  opens the menu instead: the mouse callback does not see it.
- The wheel is X buttons 4 (up) and 5 (down): glutMouseWheelFunc
  ``(0, +1/-1, x, y)`` on the press when one is set, else glutMouseFunc with
  buttons 3 and 4, pressed and released.
- glutGetModifiers is valid during keyboard, special, mouse and motion
  callbacks (freeglut 3.4 sets it for MotionNotify too); elsewhere it warns
  and returns 0.
- Choosing a menu entry closes the menu first (glutMenuStatusFunc gets
  GLUT_MENU_NOT_IN_USE), then calls the menu's callback with the entry's
  value, with the window and the menu current.  The closed menu uncovers the
  window, and X sends it an Expose event: it is redisplayed.

Scripted input (``--keys``)
---------------------------
A comma-separated list; surrounding spaces are ignored.  Entry k is
delivered before frame k+1 (frame 1 shows the initial state), all to the
first window.  An entry is one of:

- a printable character: ``l``, ``M``, ``+``, ``1``; an upper-case letter or a
  character typed with Shift on a US keyboard (``!`` ``@`` ``+`` ...) comes
  with Shift held, as xdotool types it;
- a key name: ``space``, ``esc`` (``escape``), ``enter`` (``return``), ``tab``,
  ``backspace``, ``delete``, ``comma`` (a literal comma);
- a special key: ``up``, ``down``, ``left``, ``right``, ``f1`` ... ``f12``,
  ``page_up``, ``page_down``, ``home``, ``end``, ``insert``;
- ``click:left|middle|right@X,Y``: the pointer moves to (X, Y) (a passive
  motion event if it was elsewhere), then the button is pressed and released;
- ``drag:left|middle|right@X0,Y0-X1,Y1``: move to (X0, Y0), press, motion
  events every 16 pixels or less along the line to (X1, Y1), release there;
- ``move@X,Y``: a passive motion event;
- ``wheel:up|down@X,Y``: one wheel step;
- ``menu:left|middle|right:ITEM``: open the menu attached to that button and
  choose its ITEM-th entry (1-based; ``2/3`` is the third entry of the submenu
  that is the second entry);
- ``resize:WxH``: the user resizes the window (reshape and redisplay);
- ``wait``: no input for that frame.

Keys and mouse entries take ``shift+``, ``ctrl+`` and ``alt+`` prefixes
(``ctrl+s``, ``shift+click:left@5,5``).  The pointer starts at the window's
centre and stays where the last mouse entry left it.
"""

from __future__ import annotations

import difflib
import math
import re
import sys
from dataclasses import dataclass

from ..errors import Error

__all__ = ["KeySpecError", "parse_keys", "check_frames", "Event", "deliver", "key", "special",
           "button", "motion", "wheel", "entry", "VALID_FORMS", "SPECIAL_KEYS", "KEY_NAMES"]

# GLUT codes (PyOpenGL's values); freeglut_ext.h's modifier-key specials.
GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON = 0, 1, 2
GLUT_DOWN, GLUT_UP = 0, 1
GLUT_LEFT, GLUT_ENTERED = 0, 1
GLUT_ACTIVE_SHIFT, GLUT_ACTIVE_CTRL, GLUT_ACTIVE_ALT = 1, 2, 4
GLUT_MENU_NOT_IN_USE, GLUT_MENU_IN_USE = 0, 1
KEY_SHIFT_L, KEY_CTRL_L, KEY_ALT_L = 0x70, 0x72, 0x74
_MODIFIER_KEYS = ((GLUT_ACTIVE_SHIFT, KEY_SHIFT_L), (GLUT_ACTIVE_CTRL, KEY_CTRL_L),
                  (GLUT_ACTIVE_ALT, KEY_ALT_L))

SPECIAL_KEYS = {f"f{i}": i for i in range(1, 13)}
SPECIAL_KEYS.update(left=100, up=101, right=102, down=103, page_up=104, page_down=105,
                    home=106, end=107, insert=108)
#: Named keys that X translates to a character (XLookupString).
KEY_NAMES = {"space": b" ", "esc": b"\x1b", "escape": b"\x1b", "enter": b"\r", "return": b"\r",
             "tab": b"\t", "backspace": b"\x08", "delete": b"\x7f", "comma": b","}
BUTTONS = {"left": GLUT_LEFT_BUTTON, "middle": GLUT_MIDDLE_BUTTON, "right": GLUT_RIGHT_BUTTON}
MODIFIERS = {"shift": GLUT_ACTIVE_SHIFT, "ctrl": GLUT_ACTIVE_CTRL, "alt": GLUT_ACTIVE_ALT}
#: Characters a US keyboard types with Shift (Xvfb's default keymap).
US_SHIFTED = set('~!@#$%^&*()_+{}|:"<>?')
#: Longest step of a scripted drag, in pixels.
DRAG_STEP = 16

VALID_FORMS = ("a character (l, +), space, esc, enter, tab, backspace, delete, comma, "
               "up, down, left, right, f1..f12, page_up, page_down, home, end, insert, "
               "click:left|middle|right@X,Y, drag:left@X0,Y0-X1,Y1, move@X,Y, "
               "wheel:up|down@X,Y, menu:right:ITEM, resize:WxH, wait; "
               "optionally after shift+, ctrl+ or alt+")


class KeySpecError(Error, ValueError):
    """A bad ``--keys`` entry; the message names it and lists the valid forms."""


@dataclass(frozen=True)
class Event:
    """One scripted input entry.

    ``kind`` is one of key, special, click, drag, move, wheel, menu, resize,
    wait; ``value`` is the key (bytes), special code, button, wheel direction
    or menu path; ``points`` the pointer positions; ``modifiers`` GLUT_ACTIVE_* bits.
    """

    kind: str
    text: str
    value: object = None
    points: tuple = ()
    modifiers: int = 0


_INT = r"(-?\d+)"
_POINT = _INT + r"\s*,\s*" + _INT
_FORMS = {
    "click": re.compile(r"click:(\w+)@" + _POINT),
    "drag": re.compile(r"drag:(\w+)@" + _POINT + r"\s*-\s*" + _POINT),
    "move": re.compile(r"move@" + _POINT),
    "wheel": re.compile(r"wheel:(\w+)@" + _POINT),
    "menu": re.compile(r"menu:(\w+):(\d+(?:/\d+)*)"),
    "resize": re.compile(r"resize:(\d+)[xX](\d+)"),
}


def _split(spec: str) -> list:
    """Split on commas, keeping the commas inside X,Y coordinates with their entry.

    A piece ending in ``@N`` or ``-N`` (the first half of a coordinate pair) is
    joined with the next piece when that one starts with a number.
    """
    pieces = spec.split(",")
    out: list = []
    for p in pieces:
        p = p.strip()
        if out and re.search(r"[@-]\s*-?\d+$", out[-1]) and re.match(r"-?\d", p) \
                and out[-1].count(",") < (2 if out[-1].lower().startswith("drag") else 1):
            out[-1] = f"{out[-1]},{p}"
        else:
            out.append(p)
    return out


def _error(index: int, text: str, why: str = "") -> KeySpecError:
    names = (list(KEY_NAMES) + list(SPECIAL_KEYS) + ["wait", "click:left@X,Y", "drag:left@X0,Y0-X1,Y1",
                                                     "move@X,Y", "wheel:up@X,Y", "menu:right:1",
                                                     "resize:640x480"])
    close = difflib.get_close_matches(text.lower(), names, n=1, cutoff=0.6)
    m = re.match(r"([a-z_]+)([:@].*)", text.lower())
    if m:                        # a misspelt form: keep the user's own arguments
        kinds = difflib.get_close_matches(m.group(1), list(_FORMS), n=1, cutoff=0.6)
        if kinds and kinds[0] != m.group(1):
            close = [kinds[0] + m.group(2)]
    hint = f"; did you mean {close[0]!r}?" if close else ""
    why = f" ({why})" if why else ""
    return KeySpecError(f"entry {index} {text!r} is not valid{why}{hint} "
                        f"(valid forms: {VALID_FORMS})")


def parse_keys(spec: str) -> list:
    """Parse a ``--keys`` specification into :class:`Event` entries.

    Raises
    ------
    KeySpecError
        An entry is not one of the forms listed in the module docstring; the
        one-line message names the entry (1-based) and the valid forms.

    Examples
    --------
    >>> [e.kind for e in parse_keys("l, up, click:left@10,20, comma, wait")]
    ['key', 'special', 'click', 'key', 'wait']
    >>> parse_keys("L")[0].modifiers      # GLUT_ACTIVE_SHIFT
    1
    """
    spec = str(spec)
    if not spec.strip():
        raise KeySpecError(f"{spec!r} has no entries (valid forms: {VALID_FORMS})")
    return [_parse_entry(i, text) for i, text in enumerate(_split(spec), 1)]


def _parse_entry(index: int, text: str) -> Event:
    if not text:
        raise _error(index, text, "empty: spell a literal comma 'comma'")
    mods, body = 0, text
    while len(body) > 1:
        m = re.match(r"(shift|ctrl|alt)\+(.+)", body, flags=re.I)
        if not m:
            break
        mods |= MODIFIERS[m.group(1).lower()]
        body = m.group(2)
    if len(body) == 1:
        ch = body
        if not ch.isprintable() or ord(ch) > 255:
            raise _error(index, text, "not a printable Latin-1 character")
        if ch.isupper() or ch in US_SHIFTED:
            mods |= GLUT_ACTIVE_SHIFT
        b = ch.encode("latin-1")
        if mods & GLUT_ACTIVE_CTRL and ch.isalpha() and ch.isascii():
            b = bytes([ord(ch.upper()) - 64])      # X's control characters
        return Event("key", text, b, (), mods)
    low = body.lower()
    if low in KEY_NAMES:
        return Event("key", text, KEY_NAMES[low], (), mods)
    if low in SPECIAL_KEYS:
        return Event("special", text, SPECIAL_KEYS[low], (), mods)
    if low == "wait":
        if mods:
            raise _error(index, text, "wait takes no modifiers")
        return Event("wait", text)
    kind = low.split(":", 1)[0].split("@", 1)[0]
    rx = _FORMS.get(kind)
    m = rx.fullmatch(low.replace(" ", "")) if rx else None
    if m is None:
        raise _error(index, text)
    g = m.groups()
    if kind in ("click", "drag"):
        if g[0] not in BUTTONS:
            raise _error(index, text, f"button {g[0]!r}: expected left, middle or right")
        nums = tuple(int(v) for v in g[1:])
        pts = (nums[0:2],) if kind == "click" else (nums[0:2], nums[2:4])
        return Event(kind, text, BUTTONS[g[0]], pts, mods)
    if kind == "move":
        return Event("move", text, None, ((int(g[0]), int(g[1])),), mods)
    if kind == "wheel":
        if g[0] not in ("up", "down"):
            raise _error(index, text, f"wheel direction {g[0]!r}: expected up or down")
        return Event("wheel", text, 1 if g[0] == "up" else -1, ((int(g[1]), int(g[2])),), mods)
    if kind == "menu":
        if g[0] not in BUTTONS:
            raise _error(index, text, f"button {g[0]!r}: expected left, middle or right")
        path = tuple(int(v) for v in g[1].split("/"))
        if min(path) < 1:
            raise _error(index, text, "menu entries count from 1")
        return Event("menu", text, (BUTTONS[g[0]], path), (), mods)
    w, h = int(g[0]), int(g[1])
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise _error(index, text, "width and height must be 1..16384")
    return Event("resize", text, (w, h), (), mods)


def check_frames(events: list, frames: int, where: str) -> None:
    """A run of ``frames`` frames must show every entry (entry k shows in frame k + 1)."""
    if events and frames < len(events) + 1:
        k = frames                  # the first entry whose frame is never drawn
        raise KeySpecError(f"{where} {frames} ends before --keys entry {k} {events[k - 1].text!r} "
                           f"shows (entry k is delivered before frame k+1: {len(events)} "
                           f"entries need {len(events) + 1} frames)")


# --- delivery (freeglut's X11 event handling) ---------------------------------------

def _glut():
    from . import window
    return window


def _with_modifiers(mods: int, cb, *args) -> None:
    W = _glut()
    G = W.state()
    G.modifiers = mods
    try:
        W._call(cb, *args)
    finally:
        G.modifiers = None


def _select(win) -> None:
    _glut()._select(win)


def _pointer(win) -> tuple:
    if win.pointer is None:
        win.pointer = (win.width // 2, win.height // 2)
    return win.pointer


def key(win, char: bytes, mods: int = 0, up: bool = False, x=None, y=None) -> None:
    """A character key pressed (or released): glutKeyboardFunc / glutKeyboardUpFunc."""
    cb = win.callbacks.get("keyboard_up" if up else "keyboard")
    if cb is None:
        return
    px, py = _pointer(win) if x is None else (x, y)
    _select(win)
    _with_modifiers(mods, cb, char, px, py)


def special(win, code: int, mods: int = 0, up: bool = False, x=None, y=None) -> None:
    """A special key pressed (or released): glutSpecialFunc / glutSpecialUpFunc."""
    cb = win.callbacks.get("special_up" if up else "special")
    if cb is None:
        return
    px, py = _pointer(win) if x is None else (x, y)
    _select(win)
    _with_modifiers(mods, cb, int(code), px, py)


def motion(win, x: int, y: int, mods: int = 0) -> None:
    """The pointer moved to (x, y): glutMotionFunc with a button held, else glutPassiveMotionFunc."""
    win.pointer = (int(x), int(y))
    cb = win.callbacks.get("motion" if win.buttons else "passive_motion")
    if cb is None:
        return
    _select(win)
    _with_modifiers(mods, cb, int(x), int(y))


def entry(win, entered: bool) -> None:
    """The pointer entered or left the window: glutEntryFunc (no modifiers, as freeglut)."""
    cb = win.callbacks.get("entry")
    if cb is not None:
        _select(win)
        _glut()._call(cb, GLUT_ENTERED if entered else GLUT_LEFT)


def button(win, btn: int, pressed: bool, x: int, y: int, mods: int = 0,
           popup=None) -> None:
    """A mouse button pressed or released at (x, y) (freeglut's ButtonPress / ButtonRelease).

    A button with a menu attached opens it (``popup(menu, x, y)``; scripted
    runs choose with a ``menu:`` entry) and the mouse callback is not called.
    """
    win.pointer = (int(x), int(y))
    menu = win.menus.get(int(btn))
    if menu is not None and menu in _glut().state().menus:
        if pressed and popup is not None:
            popup(menu, int(x), int(y))
        return
    if pressed:
        win.buttons.add(int(btn))
    else:
        win.buttons.discard(int(btn))
    cb = win.callbacks.get("mouse")
    if cb is None:
        return
    _select(win)
    _with_modifiers(mods, cb, int(btn), GLUT_DOWN if pressed else GLUT_UP, int(x), int(y))


def wheel(win, direction: int, x: int, y: int, mods: int = 0) -> None:
    """One wheel step (X buttons 4 = up, 5 = down)."""
    win.pointer = (int(x), int(y))
    cb = win.callbacks.get("mouse_wheel")
    if cb is not None:
        _select(win)
        _with_modifiers(mods, cb, 0, 1 if direction > 0 else -1, int(x), int(y))
        return
    b = 3 if direction > 0 else 4
    button(win, b, True, x, y, mods)
    button(win, b, False, x, y, mods)


def menu_status(win, menu_id: int, in_use: bool, x: int, y: int) -> None:
    """glutMenuStateFunc(status) and glutMenuStatusFunc(status, x, y), as fghActivateMenu."""
    W = _glut()
    G = W.state()
    status = GLUT_MENU_IN_USE if in_use else GLUT_MENU_NOT_IN_USE
    state_cb, status_cb = G.options.get("menu_state"), G.options.get("menu_status")
    if state_cb is None and status_cb is None:
        return
    _select(win)
    G.current_menu = menu_id
    if state_cb is not None:
        W._call(state_cb, status)
    if status_cb is not None:
        W._call(status_cb, status, int(x), int(y))


def choose(win, menu_id: int, value: int) -> None:
    """A menu entry chosen: the menu's callback with the window and menu current; then
    the uncovered window is redisplayed (X's Expose)."""
    W = _glut()
    G = W.state()
    m = G.menus.get(menu_id)
    if m is None:
        return
    saved_menu = G.current_menu
    _select(win)
    G.current_menu = menu_id
    W._call(m.callback, int(value))
    G.current_menu = saved_menu if saved_menu in G.menus else G.current_menu
    if win.id in G.windows:
        win.needs_display = True


def _press_modifiers(win, mods: int, up: bool) -> None:
    """freeglut 3.x reports modifier keys as special keys 0x70.. (press: the modifiers
    held before it; release: including itself)."""
    held = 0
    order = _MODIFIER_KEYS if not up else tuple(reversed(_MODIFIER_KEYS))
    if up:
        held = mods
    for bit, code in order:
        if mods & bit:
            if up:
                special(win, code, held, up=True)
                held &= ~bit
            else:
                special(win, code, held)
                held |= bit


def _menu_entry(menu_id: int, path: tuple, text: str):
    G = _glut().state()
    m = G.menus.get(menu_id)
    for depth, item in enumerate(path):
        if m is None or item > len(m.entries):
            raise KeySpecError(f"--keys entry {text!r}: the menu has "
                               f"{len(m.entries) if m else 0} entries, not {item}")
        kind, _label, value = m.entries[item - 1]
        if kind == "submenu":
            if depth == len(path) - 1:
                raise KeySpecError(f"--keys entry {text!r}: entry {item} opens a "
                                   "submenu: name one of its entries (e.g. "
                                   f"{'/'.join(map(str, path + (1,)))})")
            m = G.menus.get(value)
            continue
        if depth != len(path) - 1:
            raise KeySpecError(f"--keys entry {text!r}: entry {item} is not a submenu")
        return m.id, value
    return None


def deliver(win, ev: Event) -> None:
    """Deliver one scripted entry to ``win`` with freeglut's callback order."""
    mods = ev.modifiers
    if ev.kind == "wait":
        return
    if ev.kind == "resize":
        w, h = ev.value
        _glut()._user_resize(win, w, h)
        return
    if ev.kind in ("key", "special"):
        _press_modifiers(win, mods, up=False)
        fn = key if ev.kind == "key" else special
        fn(win, ev.value, mods)
        fn(win, ev.value, mods, up=True)
        _press_modifiers(win, mods, up=True)
        return
    if ev.kind == "menu":
        btn, path = ev.value
        menu_id = win.menus.get(btn)
        if menu_id is None or menu_id not in _glut().state().menus:
            print(f"texgl run: --keys entry {ev.text!r}: no menu is attached to that button; "
                  "nothing happens", file=sys.stderr)
            return
        found = _menu_entry(menu_id, path, ev.text)
        x, y = _pointer(win)
        menu_status(win, menu_id, True, x, y)
        menu_status(win, menu_id, False, x, y)
        if found:
            choose(win, *found)
        return
    _press_modifiers(win, mods, up=False)
    x0, y0 = ev.points[0]
    if ev.kind == "move":
        motion(win, x0, y0, mods)
    else:
        if _pointer(win) != (x0, y0):
            motion(win, x0, y0, mods)
        if ev.kind == "wheel":
            wheel(win, ev.value, x0, y0, mods)
        elif ev.kind == "click":
            button(win, ev.value, True, x0, y0, mods)
            button(win, ev.value, False, x0, y0, mods)
        else:                                             # drag
            x1, y1 = ev.points[1]
            button(win, ev.value, True, x0, y0, mods)
            steps = max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / DRAG_STEP))
            for i in range(1, steps + 1):
                motion(win, round(x0 + (x1 - x0) * i / steps), round(y0 + (y1 - y0) * i / steps),
                       mods)
            button(win, ev.value, False, x1, y1, mods)
    _press_modifiers(win, mods, up=True)
