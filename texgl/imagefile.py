"""Texture image files: PPM/PGM (Netpbm), SGI .rgb/.rgba/.bw/.sgi, and PNG.

The classic course programs load their textures from these formats.
:func:`read_image` returns an (h, w, c) uint8 array, top row first (as the
file stores it); :func:`gl_rows` turns that into glTexImage2D's bottom-row-
first order.  Bad files are rejected with a ValueError that names the file
and what is wrong, never a half-read image.

Examples
--------
>>> from texgl.imagefile import read_image, gl_rows
>>> img = read_image("brick.ppm")                          # doctest: +SKIP
>>> glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, img.shape[1], img.shape[0], 0,
...              GL_RGB, GL_UNSIGNED_BYTE, gl_rows(img))   # doctest: +SKIP
"""

from __future__ import annotations

import os

import numpy as np

#: Extension -> (format name, Pillow format) of the files texgl reads.
FORMATS = {
    ".ppm": ("PPM", "PPM"), ".pgm": ("PGM", "PPM"), ".pnm": ("PNM", "PPM"), ".pbm": ("PBM", "PPM"),
    ".rgb": ("SGI", "SGI"), ".rgba": ("SGI", "SGI"), ".bw": ("SGI", "SGI"), ".sgi": ("SGI", "SGI"),
    ".png": ("PNG", "PNG"),
}

class _TooLarge(Exception):
    """An image over the size limit (turned into the documented ValueError)."""


# Pillow modes -> how many channels we return.
_MODES = {"1": "L", "L": "L", "LA": "LA", "P": "RGBA", "RGB": "RGB", "RGBA": "RGBA",
          "I;16": "L", "I;16B": "L", "I": "L", "PA": "RGBA"}


def read_image(path, max_pixels: int | None = None) -> np.ndarray:
    """Read a PPM/PGM, SGI or PNG file.

    Parameters
    ----------
    path : str or os.PathLike
        The file; its extension selects the format (``.ppm .pgm .pnm .pbm
        .rgb .rgba .bw .sgi .png``), and the file's contents must match it.
    max_pixels : int, optional
        The largest width x height decoded; default
        :data:`texgl.config.MAX_IMAGE_PIXELS`.  The size comes from the
        file's header and is checked before any pixel is decoded, so a
        decompression bomb (a small file declaring a huge image) costs
        nothing.  The decoded image must also fit
        :data:`texgl.config.MAX_ALLOCATION`.

    Returns
    -------
    ndarray of uint8, shape (h, w, c)
        c = 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA); top row first.
        16-bit samples are scaled to 8 bits.

    Raises
    ------
    ValueError
        Unknown extension (the message lists the supported ones), a file that
        is not of the format its extension names, a truncated/corrupt file,
        or an image larger than ``max_pixels`` (or the memory budget).
        Every problem with the file's contents is a ValueError -- whatever
        Pillow raised is chained as its cause.
    FileNotFoundError
        If the file does not exist.
    """
    import warnings

    from PIL import Image, UnidentifiedImageError

    from . import config

    limit = config.MAX_IMAGE_PIXELS if max_pixels is None else int(max_pixels)
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise ValueError(f"{path}: unsupported image file extension {ext!r}; "
                         f"texgl reads {', '.join(sorted(FORMATS))}")
    name, pil_format = FORMATS[ext]
    if not os.path.exists(path):
        raise FileNotFoundError(path)
    if os.path.isdir(path):
        raise ValueError(f"{path}: is a directory, not a {name} file")
    try:
        with warnings.catch_warnings():
            # Pillow warns of (and past twice its own limit refuses) large images;
            # texgl's own limit, checked below before decoding, decides instead.
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im = Image.open(path, formats=[pil_format])
        with im:
            w, h = im.size
            bands = max(len(im.getbands()), 1)
            if w * h > limit:
                raise _TooLarge(f"{path}: the {name} file declares a {w}x{h} image, more "
                                f"than the {limit} pixels allowed (texgl.config.MAX_IMAGE_PIXELS "
                                f"or max_pixels)")
            if w * h * (bands + 4) * 2 > config.MAX_ALLOCATION:
                raise _TooLarge(f"{path}: decoding the {w}x{h} {name} image needs more memory "
                                "than texgl.config.MAX_ALLOCATION")
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", Image.DecompressionBombWarning)
                im.load()                       # decode now: truncation shows here
            mode = _MODES.get(im.mode)
            if mode is None:
                im = im.convert("RGBA")
                mode = "RGBA"
            if im.mode in ("I;16", "I;16B", "I"):
                arr = np.asarray(im, np.float64)
                peak = 65535.0 if arr.max(initial=0) > 255 else 255.0
                arr = np.clip(np.rint(arr * (255.0 / peak)), 0, 255).astype(np.uint8)
            else:
                arr = np.asarray(im.convert(mode), np.uint8)
    except _TooLarge as e:
        raise ValueError(str(e)) from None
    except UnidentifiedImageError:
        raise ValueError(f"{path}: not a valid {name} file") from None
    except Image.DecompressionBombError as e:
        raise ValueError(f"{path}: the {name} file declares an image too large to decode "
                         f"({e})") from e
    except PermissionError:
        raise
    except MemoryError as e:
        raise ValueError(f"{path}: the {name} image is too large to decode in memory") from e
    except Exception as e:                      # noqa: BLE001 - any decoder failure is a bad file
        # Pillow's decoders raise OSError, SyntaxError and ValueError for bad
        # files, but corrupt headers also reach struct.error, IndexError,
        # ZeroDivisionError, EOFError, ...: all of them mean "bad file".
        raise ValueError(f"{path}: corrupt or truncated {name} file "
                         f"({type(e).__name__}: {e})") from e
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"{path}: {name} file has no pixels")
    return np.ascontiguousarray(arr)


def gl_rows(image: np.ndarray) -> np.ndarray:
    """The image with its bottom row first, as glTexImage2D expects (spec 3.6.4)."""
    return np.ascontiguousarray(np.asarray(image)[::-1])


def gl_format(image: np.ndarray):
    """The GL client format matching the image's channel count (GL_LUMINANCE ... GL_RGBA)."""
    from . import GL

    return {1: GL.GL_LUMINANCE, 2: GL.GL_LUMINANCE_ALPHA, 3: GL.GL_RGB,
            4: GL.GL_RGBA}[np.asarray(image).shape[2]]
