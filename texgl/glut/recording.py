"""Where the frames of a headless GLUT run go (``texgl run --output PATH``).

=======================  ========================================================
``PATH``                 what is written
=======================  ========================================================
``out.png``              each window's last frame
``frame%04d.png``        every frame, numbered from 1 (any ``%d`` form: ``%d``,
                         ``%03d``; ``%%`` is a literal ``%``)
``anim.gif``             the animation, one GIF frame per frame, at ``--fps``
``anim.mp4``             the animation as H.264 video, through imageio-ffmpeg
                         (the optional extra ``pip install "texgl[video]"``)
=======================  ========================================================

A second window adds ``-<window id>`` before the suffix (``out-2.png``,
``frame%04d-2.png``).  Frames are opaque, as a window on screen is, unless
``--keep-alpha``.  GIF and MP4 frames all have the first frame's size: a
window resized during the run is cropped or padded with black at the
bottom and right.  MP4 frames are padded to even sizes (H.264's 4:2:0
needs them).
"""

from __future__ import annotations

import os
import re

import numpy as np

__all__ = ["check_output", "Recorder", "OUTPUT_FORMS"]

OUTPUT_FORMS = "a .png file, a frame%04d.png pattern, a .gif or a .mp4 file"
_PATTERN = re.compile(r"%0?\d*d")


def _kind(path: str) -> str:
    low = path.lower()
    stripped = path.replace("%%", "")
    if _PATTERN.search(stripped):
        return "pattern"
    for ext in ("png", "gif", "mp4"):
        if low.endswith("." + ext):
            return ext
    return ""


def check_output(path) -> str:
    """Check an ``--output`` path before the program runs; returns it.

    Raises
    ------
    ValueError
        Not one of the forms of the module docstring, a pattern with more
        than one ``%d`` or not ending in .png, a missing directory, or an
        .mp4 without imageio-ffmpeg installed.

    Examples
    --------
    >>> check_output("frame%04d.png")
    'frame%04d.png'
    """
    path = os.fspath(path)
    kind = _kind(path)
    if not kind:
        raise ValueError(f"{path!r} is not an output texgl can write (expected {OUTPUT_FORMS})")
    if kind == "pattern":
        stripped = path.replace("%%", "")
        if len(_PATTERN.findall(stripped)) != 1 or "%" in _PATTERN.sub("", stripped):
            raise ValueError(f"{path!r}: a frame pattern has exactly one %d (e.g. frame%04d.png)")
        if not path.lower().endswith(".png"):
            raise ValueError(f"{path!r}: a frame pattern names .png files (e.g. frame%04d.png)")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ValueError(f"{path!r}: the directory {folder} does not exist")
    if kind == "mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise ValueError(f"{path!r}: writing MP4 needs imageio-ffmpeg: "
                             "pip install \"texgl[video]\" (or write .gif or frame%04d.png)") from None
    return path


def _window_path(path: str, k: int, wid: int) -> str:
    if k == 0:
        return path
    root, ext = os.path.splitext(path)
    return f"{root}-{wid}{ext}"


def _fit(img: np.ndarray, shape: tuple) -> np.ndarray:
    """``img`` cropped or padded with black (bottom, right) to ``shape`` (h, w)."""
    h, w = shape
    if img.shape[:2] == (h, w):
        return img
    out = np.zeros((h, w, img.shape[2]), img.dtype)
    if out.shape[2] == 4:
        out[..., 3] = 255
    hh, ww = min(h, img.shape[0]), min(w, img.shape[1])
    out[:hh, :ww] = img[:hh, :ww]
    return out


class Recorder:
    """Receives every finished frame of every window and writes ``path`` (see module).

    Parameters
    ----------
    path : str or None
        The output (:func:`check_output`); None keeps only the last frames.
    frame_ms : float
        Milliseconds per frame, for GIF and MP4 timing.
    """

    def __init__(self, path: str | None, frame_ms: float):
        self.path = path
        self.kind = _kind(path) if path else ""
        self.frame_ms = frame_ms
        self.order: dict = {}         # window id -> 0, 1, ... (first window: no suffix)
        self.counts: dict = {}        # window id -> frames written
        self.frames: dict = {}        # window id -> [images] (gif)
        self.writers: dict = {}       # window id -> imageio-ffmpeg generator (mp4)
        self.shapes: dict = {}
        self.written: list = []

    def _index(self, wid: int) -> int:
        return self.order.setdefault(wid, len(self.order))

    def frame(self, wid: int, img: np.ndarray) -> None:
        """One frame of window ``wid`` ((h, w, 4) uint8, top row first) is complete."""
        k = self._index(wid)
        n = self.counts.get(wid, 0) + 1
        self.counts[wid] = n
        if self.kind == "pattern":
            from PIL import Image
            out = _window_path(self.path.replace("%%", "\0") % n, k, wid).replace("\0", "%")
            Image.fromarray(img, "RGBA").save(out)
            self.written.append(out)
        elif self.kind == "gif":
            shape = self.shapes.setdefault(wid, img.shape[:2])
            self.frames.setdefault(wid, []).append(_fit(img, shape))
        elif self.kind == "mp4":
            self._mp4(wid, k, img)

    def _mp4(self, wid: int, k: int, img: np.ndarray) -> None:
        import imageio_ffmpeg
        h, w = self.shapes.setdefault(wid, (img.shape[0] + img.shape[0] % 2,
                                            img.shape[1] + img.shape[1] % 2))
        gen = self.writers.get(wid)
        if gen is None:
            out = _window_path(self.path, k, wid)
            gen = imageio_ffmpeg.write_frames(out, (w, h), fps=1000.0 / max(self.frame_ms, 1e-3),
                                              macro_block_size=1, ffmpeg_log_level="error")
            gen.send(None)
            self.writers[wid] = gen
            self.written.append(out)
        rgb = np.ascontiguousarray(_fit(img, (h, w))[..., :3])
        gen.send(rgb)

    def close(self, last_images: dict) -> list:
        """Write what is written at the end; ``last_images``: window id -> last image.

        Returns the paths written.
        """
        if self.kind == "png":
            from PIL import Image
            for wid, img in last_images.items():
                out = _window_path(self.path, self._index(wid), wid)
                Image.fromarray(img, "RGBA").save(out)
                self.written.append(out)
        elif self.kind == "gif":
            from PIL import Image
            for wid, frames in self.frames.items():
                out = _window_path(self.path, self._index(wid), wid)
                pics = [Image.fromarray(f[..., :3], "RGB") for f in frames]
                # GIF delays are in 1/100 s: the nearest to one frame's duration.
                duration = max(10, int(round(self.frame_ms / 10.0)) * 10)
                pics[0].save(out, save_all=True, append_images=pics[1:], duration=duration,
                             loop=0, optimize=False, disposal=1)
                self.written.append(out)
            for wid, img in last_images.items():
                if wid not in self.frames:     # never finished a frame: what its buffer holds
                    out = _window_path(self.path, self._index(wid), wid)
                    Image.fromarray(img[..., :3], "RGB").save(out)
                    self.written.append(out)
        elif self.kind == "mp4":
            for gen in self.writers.values():
                gen.close()
            self.writers.clear()
        return self.written
