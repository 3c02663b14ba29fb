"""A comparable snapshot of a context's GL state, for "a failing call changes nothing".

Every value glGet can report (the registry texgl.gl.query answers from), the
capabilities glIsEnabled knows, the bound textures' level sizes and
parameters, buffer objects, display lists and the error flag.  The PACK_*
pixel-store values are left out: PyOpenGL's own image wrappers set them
before calling the GL, and texgl reproduces that (README, "Errors").
"""

from __future__ import annotations

import numpy as np

from texgl.gl import constants as K
from texgl.gl._get_registry import GETTERS

_PACK = {int(getattr(K, n)) for n in dir(K) if n.startswith("GL_PACK_")}


def _plain(v):
    if isinstance(v, np.ndarray):
        return ("array", v.dtype.str, v.shape, v.tobytes())
    if isinstance(v, (list, tuple)):
        return tuple(_plain(x) for x in v)
    if isinstance(v, float) and v != v:
        return "nan"
    if isinstance(v, np.generic):
        return _plain(v.item())
    return v


def snapshot(ctx) -> dict:
    """Everything observable about ``ctx``'s state, as plain comparable values."""
    st = ctx.state
    out = {}
    for pname, fn in GETTERS.items():
        if pname in _PACK:
            continue
        try:
            out[pname] = _plain(fn(st))
        except Exception as e:          # a getter that cannot answer in this state
            out[pname] = ("raises", type(e).__name__)
    out["enables"] = tuple(sorted(st.stored_enables.items()))
    ts = st.texture
    texs = []
    for name, obj in sorted(ts.objects.items()):
        texs.append((name, getattr(obj.target, "name", None), _texture(obj)))
    out["textures"] = tuple(texs)
    out["texture_defaults"] = tuple(_texture(o) for o in ts.defaults.values())
    out["bindings"] = tuple(tuple((t.name, o.name) for t, o in u.bindings.items()) for u in ts.units)
    bs = st.buffers
    out["buffers"] = tuple((n, None if o is None else (o.data.size, o.usage))
                           for n, o in sorted(bs.objects.items()))
    out["buffer_next"] = bs.next_name
    ls = st.lists
    out["lists"] = (tuple(sorted((n, len(ops)) for n, ops in ls.lists.items())),
                    tuple(map(tuple, getattr(ls, "reserved", []))), ls.max_name, ls.base,
                    ls.building is None)
    out["error"] = st.error
    out["batch"] = st.batch is None
    out["raster_pos"] = _plain((st.raster_pos.window, st.raster_pos.valid, st.raster_pos.zoom))
    return out


def _texture(obj):
    faces = []
    for face in obj.faces:
        faces.append(tuple((lvl, img.size, img.internal_format, img.texels.tobytes()
                            if img.texels.size <= 4096 else img.texels.shape)
                           for lvl, img in sorted(face.items())))
    params = tuple((k, _plain(v)) for k, v in sorted(vars(obj).items())
                   if k not in ("faces",) and not k.startswith("_"))
    return tuple(faces), params


def diff(a: dict, b: dict) -> list:
    """Keys whose values differ (for assertion messages)."""
    keys = set(a) | set(b)
    return sorted((str(k) for k in keys if a.get(k) != b.get(k)))
