"""Occlusion queries (spec 4.1.7, GL 1.5 / ARB_occlusion_query).

glBeginQuery(GL_SAMPLES_PASSED, q) .. glEndQuery counts the samples that pass
every per-fragment test (one per fragment: texgl's contexts do not
multisample).  Draws only record (the deferred frame,
texgl/pipeline/scene.py); the active query gives the draws' state rows a
scene slot, the tile kernel counts into it, and glGetQueryObject* of
GL_QUERY_RESULT runs the pending frame first, as a flush point.  The
results are therefore always available once the query has ended.

Behaviour follows Mesa's compatibility profile: glGenQueries returns an
array of names, as PyOpenGL does; a name exists (glIsQuery, glGetQueryObject)
once glBeginQuery used it; glBeginQuery accepts a name glGenQueries did not
make.
"""

from __future__ import annotations

import numpy as np

from ..state.queries import QueryObject
from . import _check as V
from . import _context as C
from . import constants as K

__all__ = ["glGenQueries", "glDeleteQueries", "glIsQuery", "glBeginQuery", "glEndQuery",
           "glGetQueryiv", "glGetQueryObjectiv", "glGetQueryObjectuiv"]

_SAMPLES_PASSED = int(K.GL_SAMPLES_PASSED)


def _queries():
    return C.current().state.queries


def _target(op, args, target) -> bool:
    if V.integer(op, "target", target) != _SAMPLES_PASSED:
        C.invalid_enum(op, *args, hint="the target must be GL_SAMPLES_PASSED")
        return False
    return True


def glGenQueries(n):
    """``n`` unused query names, as a uint32 array (PyOpenGL's form for queries)."""
    op = "glGenQueries"
    if not C.outside_begin_end(op, (n,)):
        return None
    count = V.sizei(op, (n,), n, "n")
    if count is None or not V.fits(op, (n,), count * 8, f"{count} query names"):
        return None
    qs = _queries()
    if qs.next_name + count - 1 > V.GLUINT_MAX:
        return C.out_of_memory(op, n, hint=f"fewer than {count} unused query names are left")
    names = np.arange(qs.next_name, qs.next_name + count, dtype=np.uint32)
    qs.next_name += count
    return names


def glDeleteQueries(n, ids=None):
    """Delete query objects; deleting the active one ends it first (spec 4.1.7)."""
    op = "glDeleteQueries"
    args = (n, ids)
    if not C.outside_begin_end(op, args):
        return
    if ids is None:
        n, ids = None, n
    names = np.atleast_1d(np.asarray(ids)).reshape(-1)
    if names.dtype.kind not in "biu":
        names = np.array([V.integer(op, "ids", v) for v in names.tolist()], np.int64)
    if n is not None:
        count = V.sizei(op, args, n, "n")
        if count is None:
            return
        names = names[:count]
    qs = _queries()
    for name in names.astype(np.int64).tolist():
        obj = qs.objects.pop(int(name), None)
        if obj is not None and obj is qs.active:
            _end(C.current(), qs)


def glIsQuery(id):
    """1 for the name of a query object glBeginQuery has used (Mesa: once bound)."""
    if not C.outside_begin_end("glIsQuery", (id,)):
        return 0
    obj = _queries().objects.get(V.integer("glIsQuery", "id", id))
    return 1 if obj is not None and obj.ever_begun else 0


def glBeginQuery(target, id):
    """Start counting the samples that pass into query ``id`` (spec 4.1.7)."""
    op = "glBeginQuery"
    args = (target, id)
    if not C.outside_begin_end(op, args) or not _target(op, args, target):
        return
    name = V.integer(op, "id", id)
    qs = _queries()
    if qs.active is not None:
        return C.invalid_operation(op, *args, hint="a GL_SAMPLES_PASSED query is active")
    if name <= 0 or name > V.GLUINT_MAX:
        return C.invalid_operation(op, *args, hint="query name 0 is not a query")
    ctx = C.current()
    obj = qs.objects.get(name)
    if obj is None:
        obj = qs.objects[name] = QueryObject(name)
        qs.next_name = max(qs.next_name, name + 1)
    obj.ever_begun = True
    obj.samples = 0
    qs.active = obj
    ctx.state.fragment.query_slot = ctx.framebuffer.scene.open_query(obj)


def _end(ctx, qs) -> None:
    fr = ctx.state.fragment
    ctx.framebuffer.scene.close_query(fr.query_slot)
    fr.query_slot = -1
    qs.active = None


def glEndQuery(target):
    """Stop counting into the active query (spec 4.1.7)."""
    op = "glEndQuery"
    if not C.outside_begin_end(op, (target,)) or not _target(op, (target,), target):
        return
    qs = _queries()
    if qs.active is None:
        return C.invalid_operation(op, target, hint="no GL_SAMPLES_PASSED query is active")
    _end(C.current(), qs)


def glGetQueryiv(target, pname):
    """GL_CURRENT_QUERY (the active query's name or 0) or GL_QUERY_COUNTER_BITS (64)."""
    op = "glGetQueryiv"
    args = (target, pname)
    if not C.outside_begin_end(op, args) or not _target(op, args, target):
        return None
    key = V.integer(op, "pname", pname)
    qs = _queries()
    if key == int(K.GL_CURRENT_QUERY):
        return np.int32(qs.active.name if qs.active is not None else 0)
    if key == int(K.GL_QUERY_COUNTER_BITS):
        return np.int32(64)             # Mesa's count
    return C.invalid_enum(op, *args, hint="pname must be GL_CURRENT_QUERY or "
                          "GL_QUERY_COUNTER_BITS")


def _query_object(op, id, pname, dtype):
    args = (id, pname)
    if not C.outside_begin_end(op, args):
        return None
    name = V.integer(op, "id", id)
    key = V.integer(op, "pname", pname)
    if key not in (int(K.GL_QUERY_RESULT), int(K.GL_QUERY_RESULT_AVAILABLE)):
        return C.invalid_enum(op, *args, hint="pname must be GL_QUERY_RESULT or "
                              "GL_QUERY_RESULT_AVAILABLE")
    ctx = C.current()
    qs = ctx.state.queries
    obj = qs.objects.get(name)
    if obj is None or not obj.ever_begun:
        return C.invalid_operation(op, *args, hint="not the name of a query object")
    if obj is qs.active:
        return C.invalid_operation(op, *args, hint="the query is active")
    if key == int(K.GL_QUERY_RESULT_AVAILABLE):
        return dtype(1)          # the result is computed on demand, below
    ctx.framebuffer.execute()    # run the recorded draws the query counted
    info = np.iinfo(dtype)
    return dtype(min(obj.samples, info.max))


def glGetQueryObjectiv(id, pname):
    """GL_QUERY_RESULT (samples passed, clamped to GLint) or GL_QUERY_RESULT_AVAILABLE."""
    return _query_object("glGetQueryObjectiv", id, pname, np.int32)


def glGetQueryObjectuiv(id, pname):
    """GL_QUERY_RESULT (samples passed) or GL_QUERY_RESULT_AVAILABLE (always 1 once ended)."""
    return _query_object("glGetQueryObjectuiv", id, pname, np.uint32)
