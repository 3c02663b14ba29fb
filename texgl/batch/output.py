"""Where batch results go: a folder of PNGs with a manifest, or a Zarr array.

Only the client writes (workers send their PNG bytes or arrays back), so one
process owns the output and a lost worker cannot leave half a file behind.

The PNG folder
    ``00000.png``, ``00001.png``, ... in grid order; each file is written to a
    temporary name in the same folder and renamed, so a file that exists is
    complete.  Each PNG carries its point's parameters (tEXt ``texgl:params``)
    and the checksum of its pixels (``texgl:checksum``: SHA-256 of the RGBA
    bytes, top row first).  ``manifest.json`` lists every point (parameters,
    file, checksum; or the error of a failed point); it is removed when a run
    starts and written, again through a temporary file and a rename, when
    the run ends, so it is complete or absent.  A re-run skips each point
    whose file is there with the same parameters and whose pixels still
    match the checksum (the manifest's when there is one, else the file's).

The Zarr array
    Shape (n, h, w, 4) uint8, one chunk per image; attributes ``params``
    (the points), ``keys``, ``size``, ``checksums`` (per point, None until
    written; saved every few seconds and at the end) and ``complete``.
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from .tasks import decode_png, dumps, image_checksum

__all__ = ["atomic_write", "PngFolder", "ZarrOutput", "MANIFEST"]

MANIFEST = "manifest.json"
_TMP_PREFIX = ".texgl-tmp-"


def atomic_write(path, data: bytes, fsync: bool = False) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=_TMP_PREFIX, suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            if fsync:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _clean_temporaries(folder: Path) -> None:
    """Remove temporary files a killed client left behind."""
    for p in folder.glob(_TMP_PREFIX + "*"):
        try:
            p.unlink()
        except OSError:
            pass


class PngFolder:
    """A sweep's PNG folder (see the module docstring).

    Parameters
    ----------
    path : str or Path
        The folder (created).
    points : list of dict
        The points, as JSON values.
    size : (int, int)
    """

    kind = "png"

    def __init__(self, path, points: list[dict], size):
        self.path = Path(path)
        if self.path.exists() and not self.path.is_dir():
            raise ValueError(f"render_sweep: output {str(self.path)!r} exists and is not a folder")
        self.path.mkdir(parents=True, exist_ok=True)
        _clean_temporaries(self.path)
        self.points = points
        self.size = tuple(size)
        self.params_json = [dumps(p) for p in points]
        digits = max(5, len(str(len(points) - 1)))
        self.files = [f"{i:0{digits}d}.png" for i in range(len(points))]
        self.records: list[dict | None] = [None] * len(points)
        self._old = self._read_manifest()
        # The old manifest described the old run; from here on the folder is
        # in between runs, and a manifest must be complete or absent.
        try:
            (self.path / MANIFEST).unlink()
        except FileNotFoundError:
            pass

    def _read_manifest(self) -> dict:
        try:
            data = json.loads((self.path / MANIFEST).read_text())
            return {e["file"]: e for e in data.get("points", []) if e.get("file")}
        except (OSError, ValueError, TypeError, KeyError, AttributeError):
            return {}

    def existing(self, i: int) -> str | None:
        """The checksum of point ``i`` if its file is there, intact and for the same parameters."""
        p = self.path / self.files[i]
        if not p.is_file():
            return None
        try:
            img, text = decode_png(p)
        except Exception:
            return None
        if text.get("texgl:params") != self.params_json[i]:
            return None
        if img.shape != (self.size[1], self.size[0], 4):
            return None
        old = self._old.get(self.files[i])
        expected = old.get("checksum") if old and dumps(old.get("params")) == self.params_json[i] \
            else text.get("texgl:checksum")
        checksum = image_checksum(img)
        return checksum if checksum == expected else None

    def skip(self, i: int, checksum: str) -> None:
        self.records[i] = self._record(i, checksum)

    def _record(self, i, checksum):
        return {"index": i, "params": self.points[i], "file": self.files[i],
                "checksum": checksum, "status": "done"}

    def write(self, i: int, result: dict) -> None:
        """Store a worker's PNG bytes for point ``i`` (atomically)."""
        atomic_write(self.path / self.files[i], result["data"])
        self.records[i] = self._record(i, result["checksum"])

    def fail(self, i: int, error: str) -> None:
        self.records[i] = {"index": i, "params": self.points[i], "file": None,
                           "checksum": None, "status": "failed", "error": error}

    def abort(self) -> None:
        """An interrupted run: the files written stay, no manifest is written."""

    def finish(self, meta: dict) -> Path:
        """Write manifest.json (every point accounted for) atomically; returns its path."""
        missing = [i for i, r in enumerate(self.records) if r is None]
        for i in missing:
            self.fail(i, "not rendered (the run was interrupted)")
        body = dict(meta)
        body.update({"size": list(self.size), "count": len(self.points),
                     "checksum": "sha256 of the RGBA pixel bytes, top row first",
                     "points": self.records})
        path = self.path / MANIFEST
        atomic_write(path, json.dumps(body, indent=1).encode(), fsync=True)
        return path


class ZarrOutput:
    """A sweep's Zarr array (see the module docstring).

    Raises
    ------
    ValueError
        The path holds an array of another shape, dtype or other points.
    """

    kind = "zarr"
    FLUSH_SECONDS = 2.0

    def __init__(self, path, points: list[dict], size, keys: list[str]):
        import zarr

        self.path = Path(path)
        w, h = size
        shape = (len(points), h, w, 4)
        self.points = points
        self.size = (w, h)
        existing = None
        if self.path.exists():
            try:
                existing = zarr.open_array(store=str(self.path), mode="r+")
            except Exception as e:
                raise ValueError(f"render_sweep: output {str(self.path)!r} exists and is not a "
                                 f"Zarr array ({type(e).__name__}); remove it or pick another path") from None
            if existing.shape != shape or existing.dtype != np.uint8:
                raise ValueError(f"render_sweep: Zarr array {str(self.path)!r} has shape "
                                 f"{existing.shape} {existing.dtype}, this sweep needs {shape} uint8; "
                                 "remove it or pick another path")
            if dumps(existing.attrs.get("params")) != dumps(points):
                raise ValueError(f"render_sweep: Zarr array {str(self.path)!r} holds other points; "
                                 "remove it or pick another path")
        if existing is None:
            self.array = zarr.open_array(store=str(self.path), mode="w", shape=shape,
                                         chunks=(1, h, w, 4), dtype="uint8", fill_value=0)
            self.array.attrs.update({"params": points, "keys": keys, "size": [w, h],
                                     "checksums": [None] * len(points), "complete": False,
                                     "layout": "(point, row from the top, column, RGBA)"})
        else:
            self.array = existing
            self.array.attrs["complete"] = False
        self.checksums = list(self.array.attrs.get("checksums") or [None] * len(points))
        self.failed: dict[int, str] = {}
        self._flushed = time.monotonic()

    def existing(self, i: int) -> str | None:
        expected = self.checksums[i]
        if not expected:
            return None
        return expected if image_checksum(np.asarray(self.array[i])) == expected else None

    def skip(self, i: int, checksum: str) -> None:
        pass

    def write(self, i: int, result: dict) -> None:
        self.array[i] = result["data"]
        self.checksums[i] = result["checksum"]
        self.failed.pop(i, None)
        if time.monotonic() - self._flushed > self.FLUSH_SECONDS:
            self.array.attrs["checksums"] = self.checksums
            self._flushed = time.monotonic()

    def fail(self, i: int, error: str) -> None:
        self.checksums[i] = None
        self.failed[i] = error

    def abort(self) -> None:
        """An interrupted run: save the checksums of what was written (for a re-run)."""
        self.array.attrs["checksums"] = self.checksums

    def finish(self, meta: dict) -> Path:
        for i, c in enumerate(self.checksums):
            if c is None and i not in self.failed:
                self.failed[i] = "not rendered (the run was interrupted)"
        attrs = dict(meta)
        attrs.update({"checksums": self.checksums, "complete": not self.failed,
                      "failed": {str(k): v for k, v in sorted(self.failed.items())}})
        self.array.attrs.update(attrs)
        return self.path
