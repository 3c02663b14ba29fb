"""How a headless GLUT run is driven: frames, clock rate, window size, input, output.

``texgl run`` builds a :class:`RunSettings` from its options and installs it
with :func:`install`; a program that calls ``texgl.GLUT`` directly (tests,
scripts) gets :func:`from_environment` instead.  Each option has an
environment variable as an alias (the command line wins):

==================  ===========================  ==================================
option              variable                     value
==================  ===========================  ==================================
``--frames N``      ``TEXGL_GLUT_FRAMES``        frames to run, an integer >= 1
``--fps F``         ``TEXGL_GLUT_FPS``           virtual frames per second, > 0
(none)              ``TEXGL_GLUT_FRAME_MS``      milliseconds per frame, >= 0 (older
                                                 spelling of ``--fps``: 1000 / F)
``--size WxH``      ``TEXGL_GLUT_SIZE``          window size, overriding the program's
``--keys SPEC``     ``TEXGL_GLUT_KEYS``          scripted input (:mod:`texgl.glut.input`)
``--output PATH``   ``TEXGL_GLUT_OUTPUT``        where frames go (:mod:`texgl.glut.recording`)
``--keep-alpha``    ``TEXGL_GLUT_KEEP_ALPHA=1``  keep the framebuffer's alpha in images
==================  ===========================  ==================================

A bad value is a :class:`RunSettingsError` (a ValueError) naming the option
or variable, the value and what is accepted; it is never replaced by a
default.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field

from ..errors import Error

__all__ = ["RunSettings", "RunSettingsError", "from_environment", "install", "installed",
           "parse_size", "parse_frames", "parse_fps", "ENVIRONMENT", "DEFAULT_FPS"]

#: 16 ms per frame, as texgl's loop always had (62.5 frames per second).
DEFAULT_FPS = 62.5

#: option -> its environment variable alias.
ENVIRONMENT = {
    "--frames": "TEXGL_GLUT_FRAMES", "--fps": "TEXGL_GLUT_FPS", "--size": "TEXGL_GLUT_SIZE",
    "--keys": "TEXGL_GLUT_KEYS", "--output": "TEXGL_GLUT_OUTPUT",
    "--keep-alpha": "TEXGL_GLUT_KEEP_ALPHA",
}
#: The ms-per-frame spelling of --fps, kept as an alias.
FRAME_MS_VARIABLE = "TEXGL_GLUT_FRAME_MS"


class RunSettingsError(Error, ValueError):
    """A bad run option or environment variable; the message is one line."""


@dataclass
class RunSettings:
    """What drives a headless GLUT run.

    Attributes
    ----------
    frames : int or None
        Frames to run; None: one more than the scripted input entries (1 without input).
    frame_ms : float
        Virtual milliseconds per frame (1000 / fps).
    size : tuple of int or None
        (width, height) for every window the program creates, or None.
    keys : list
        Parsed scripted input entries (:func:`texgl.glut.input.parse_keys`).
    output : str or None
        Output path (:func:`texgl.glut.recording.check_output`).
    keep_alpha : bool
        Keep the framebuffer's alpha in saved images (default: opaque, as on screen).
    """

    frames: int | None = None
    frame_ms: float = 1000.0 / DEFAULT_FPS
    size: tuple | None = None
    keys: list = field(default_factory=list)
    output: str | None = None
    keep_alpha: bool = False

    @property
    def fps(self) -> float:
        return 1000.0 / self.frame_ms if self.frame_ms > 0 else math.inf

    @property
    def frames_wanted(self) -> int:
        return self.frames if self.frames is not None else len(self.keys) + 1


def parse_frames(text, where: str) -> int:
    """An integer >= 1, else a RunSettingsError naming ``where``."""
    try:
        n = int(str(text).strip())
    except ValueError:
        raise RunSettingsError(f"{where}: {text!r} is not a number of frames "
                               "(expected an integer >= 1, e.g. 10)") from None
    if n < 1:
        raise RunSettingsError(f"{where}: {n} frames: expected an integer >= 1")
    return n


def parse_fps(text, where: str) -> float:
    """A finite rate > 0 (frames per second); returns milliseconds per frame."""
    try:
        fps = float(str(text).strip())
    except ValueError:
        fps = math.nan
    if not math.isfinite(fps) or fps <= 0:
        raise RunSettingsError(f"{where}: {text!r} is not a frame rate "
                               "(expected frames per second > 0, e.g. 30 or 12.5)")
    return 1000.0 / fps


def _parse_frame_ms(text, where: str) -> float:
    try:
        ms = float(str(text).strip())
    except ValueError:
        ms = math.nan
    if not math.isfinite(ms) or ms < 0:
        raise RunSettingsError(f"{where}: {text!r} is not a frame time "
                               "(expected milliseconds per frame >= 0, e.g. 16)")
    return ms


_SIZE = re.compile(r"\s*(\d+)\s*[xX]\s*(\d+)\s*")
MAX_WINDOW = 16384


def parse_size(text, where: str) -> tuple:
    """``WxH`` with 1 <= W, H <= 16384, else a RunSettingsError naming ``where``."""
    m = _SIZE.fullmatch(str(text))
    if not m:
        raise RunSettingsError(f"{where}: {text!r} is not a size (expected WIDTHxHEIGHT, "
                               "e.g. 640x480)")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= MAX_WINDOW and 1 <= h <= MAX_WINDOW):
        raise RunSettingsError(f"{where}: {w}x{h}: width and height must be 1..{MAX_WINDOW}")
    return w, h


def _flag(text, where: str) -> bool:
    v = str(text).strip().lower()
    if v in ("1", "true", "yes", "on"):
        return True
    if v in ("", "0", "false", "no", "off"):
        return False
    raise RunSettingsError(f"{where}: {text!r} is not a switch (expected 1 or 0)")


def from_environment(environ=None, **given) -> RunSettings:
    """Settings from the environment variables, with ``given`` (command-line values) first.

    Parameters
    ----------
    environ : mapping, optional
        Default ``os.environ``.
    **given
        ``frames``, ``fps``, ``size``, ``keys``, ``output``, ``keep_alpha`` as
        strings (or None when the option was not given).

    Raises
    ------
    RunSettingsError
        A value is not valid; the message names the option or variable.

    Examples
    --------
    >>> from_environment({"TEXGL_GLUT_FRAMES": "3"}).frames
    3
    >>> from_environment({}, fps="25").frame_ms
    40.0
    """
    from . import input as glut_input
    from . import recording
    env = os.environ if environ is None else environ

    def pick(opt, key):
        if given.get(key) is not None:
            return given[key], opt
        var = ENVIRONMENT[opt]
        if env.get(var) not in (None, ""):
            return env[var], var
        return None, None

    s = RunSettings()
    v, where = pick("--frames", "frames")
    if v is not None:
        s.frames = parse_frames(v, where)
    v, where = pick("--fps", "fps")
    if v is not None:
        s.frame_ms = parse_fps(v, where)
    elif env.get(FRAME_MS_VARIABLE) not in (None, ""):
        s.frame_ms = _parse_frame_ms(env[FRAME_MS_VARIABLE], FRAME_MS_VARIABLE)
    v, where = pick("--size", "size")
    if v is not None:
        s.size = parse_size(v, where)
    v, where = pick("--keys", "keys")
    if v is not None:
        try:
            s.keys = glut_input.parse_keys(v)
        except glut_input.KeySpecError as e:
            raise RunSettingsError(f"{where}: {e}") from None
    v, where = pick("--output", "output")
    if v is not None:
        try:
            s.output = recording.check_output(v)
        except ValueError as e:
            raise RunSettingsError(f"{where}: {e}") from None
    if given.get("keep_alpha"):
        s.keep_alpha = True
    elif env.get(ENVIRONMENT["--keep-alpha"]) is not None:
        s.keep_alpha = _flag(env[ENVIRONMENT["--keep-alpha"]], ENVIRONMENT["--keep-alpha"])
    if s.frames is not None and s.keys:
        try:
            glut_input.check_frames(s.keys, s.frames, "--frames" if given.get("frames") else
                                    ENVIRONMENT["--frames"])
        except glut_input.KeySpecError as e:
            raise RunSettingsError(str(e)) from None
    return s


_INSTALLED: RunSettings | None = None


def install(settings: RunSettings | None) -> None:
    """Use ``settings`` for the next GLUT runs (None: read the environment again)."""
    global _INSTALLED
    _INSTALLED = settings


def installed() -> RunSettings | None:
    """The settings installed by :func:`install`, or None."""
    return _INSTALLED
