"""GLU quadrics: spheres, cylinders, disks and partial disks (SGI GLU libutil/quad.c).

The tessellation is SGI's (the code behind Mesa's libGLU, which PyOpenGL
uses), reproduced primitive for primitive: the same glBegin modes, vertex
order, normals, texture coordinates and float32 arithmetic (quad.c keeps its
sine/cosine caches and radii in GLfloat and passes everything through
glVertex3f/glNormal3f/glTexCoord2f).  Each primitive's vertices are built
with NumPy and drawn as one batch through :func:`texgl.state.draw.draw`.

What quad.c does that a reader might not expect:

* slices (and, for the sphere, stacks) are capped at 239 (CACHE_SIZE - 1);
* angles are 2 pi i / slices starting at +y and turning towards +x
  (vertex = r (sin a, cos a, z)); texture s = 1 - i / slices;
* the sphere runs from +z (stack 0, t = 1) to -z (t = 0); without texture
  coordinates its two end stacks are GL_TRIANGLE_FANs, with them every stack
  is a GL_QUAD_STRIP emitting (i, j + 1) before (i, j) (GLU_OUTSIDE);
* GLU_INSIDE swaps the two vertices of every strip pair and reverses the
  fans, and negates the normals; disks get normal (0, 0, -1);
* GLU_FLAT normals are set once per face, between the two vertices of a
  pair, so some vertices keep the normal current before them -- including,
  for the sphere's first fan apex, the normal that was current before the
  call;
* GLU_LINE draws the rings then the meridians as line strips; the sphere's
  GLU_SILHOUETTE is identical to GLU_LINE; the cylinder's silhouette is the
  two end rings and the meridians; the disk's silhouette the outer and inner
  circles (and the two radial edges of a partial disk);
* gluPartialDisk maps a sweep below -360 to +360 (sic) and a negative sweep
  to (start + sweep, -sweep);
* errors (GLU_INVALID_VALUE through the GLU_ERROR callback, nothing drawn):
  sphere: slices < 2, stacks < 1, radius < 0; cylinder: slices < 2,
  stacks < 1, a radius or the height < 0, or base == top with height 0;
  disk: slices < 2, loops < 1, outer <= 0, inner < 0, inner > outer.

Deliberate deviations (undefined behaviour in quad.c):

* GLU_FLAT normals with GLU_POINT (all quadrics) and with GLU_SILHOUETTE
  (cylinder, sphere meridians) read caches quad.c never filled; texgl uses
  the smooth normals there.
* The GLU_SMOOTH sphere's bottom apex normal reads the slice cache at index
  ``stacks``; when stacks > slices that entry is uninitialised and texgl
  uses 0 (the normal is then (0, 0, cos(pi)) up to rounding).

After a call the current normal and texture coordinate are the last ones
the quadric issued, as after SGI's glNormal3f/glTexCoord2f calls.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np

from ..errors import ArgumentTypeError, ArgumentValueError
from ..gl import _check as V
from ..gl import _context as C

try:
    # Display lists (spec 5.4): a quadric drawn while a list is compiled is
    # recorded as one call and redrawn, with the quadric's state of compile
    # time, when the list is executed.
    from ..gl.lists import recordable
except ImportError:                      # pragma: no cover - lists not available
    def recordable(fn):
        return fn
from ..pipeline.modes import Primitive
from ..pipeline.vertex import VertexRecord

# GLU constants (values from PyOpenGL's OpenGL.GLU).
GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002
GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013
GLU_OUTSIDE = 100020
GLU_INSIDE = 100021
GLU_ERROR = 100103
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902

_CACHE_SIZE = 240
_PI = 3.14159265358979323846
f32 = np.float32


class GLUquadric:
    """A quadric object (gluNewQuadric): draw style, normals, orientation, texturing.

    Attributes
    ----------
    normals : int
        GLU_SMOOTH (default), GLU_FLAT or GLU_NONE.
    texture : bool
        Generate texture coordinates (default False).
    orientation : int
        GLU_OUTSIDE (default) or GLU_INSIDE.
    draw_style : int
        GLU_FILL (default), GLU_LINE, GLU_SILHOUETTE or GLU_POINT.
    error_callback : callable or None
        Called with the GLU error code (GLU_ERROR callback).
    """

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.texture = False
        self.orientation = GLU_OUTSIDE
        self.draw_style = GLU_FILL
        self.error_callback = None
        self.callbacks = {}

    def addCallback(self, which, function):
        """PyOpenGL's method behind gluQuadricCallback."""
        if int(which) != GLU_ERROR:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        self.error_callback = function
        self.callbacks[GLU_ERROR] = function
        return function

    def __repr__(self):
        names = {GLU_SMOOTH: "SMOOTH", GLU_FLAT: "FLAT", GLU_NONE: "NONE", GLU_POINT: "POINT",
                 GLU_LINE: "LINE", GLU_FILL: "FILL", GLU_SILHOUETTE: "SILHOUETTE",
                 GLU_OUTSIDE: "OUTSIDE", GLU_INSIDE: "INSIDE"}
        return (f"GLUquadric(draw_style={names[self.draw_style]}, normals={names[self.normals]}, "
                f"orientation={names[self.orientation]}, texture={self.texture})")


GLUQuadric = GLUquadric          # PyOpenGL exports both spellings


def _error(q: GLUquadric, code: int) -> None:
    if q.error_callback is not None:
        q.error_callback(code)


def _quadric(op: str, quad) -> GLUquadric:
    """``quad`` itself, or a TypeError naming the call (SGI GLU would crash on it)."""
    if not isinstance(quad, GLUquadric):
        raise ArgumentTypeError(op, "quad", quad, "a GLUquadric object from gluNewQuadric()")
    return quad


def _count(op: str, name: str, v) -> int:
    """A GLint count of a quadric: an int, or a named error (beyond GLint too)."""
    n = V.integer(op, name, v, "an integer (GLint)")
    if not V.GLINT_MIN <= n <= V.GLINT_MAX:
        raise ArgumentValueError(op, name, v, "an integer within GLint (-2**31 .. 2**31 - 1)")
    return n


def _affordable(op: str, quad: GLUquadric, vertices: int, segments: int) -> bool:
    """The memory budget of a tessellation (texgl.config.MAX_ALLOCATION).

    Over budget: GLU_OUT_OF_MEMORY through the quadric's error callback or,
    without one, GL_OUT_OF_MEMORY from the call (never a silent no-op).
    """
    nbytes = vertices * V.VERTEX_BYTES + segments * V.SEGMENT_BYTES
    if V.within_budget(nbytes):
        return True
    if quad.error_callback is not None:
        _error(quad, GLU_OUT_OF_MEMORY)
        return False
    return V.fits(op, (quad,), nbytes, f"a tessellation of {vertices} vertices")


# --- the quadric object ------------------------------------------------------------------

def gluNewQuadric():
    """A new quadric object with GLU's defaults (quad.c gluNewQuadric)."""
    return GLUquadric()


def gluDeleteQuadric(quad):
    """Release a quadric (nothing to free in Python)."""
    return None


def gluQuadricCallback(quad, which=GLU_ERROR, function=None):
    """Set the GLU_ERROR callback; other ``which`` raise ValueError, as in PyOpenGL."""
    _quadric("gluQuadricCallback", quad)
    if function is not None and not callable(function):
        raise ArgumentTypeError("gluQuadricCallback", "function", function,
                                "a callable taking the GLU error code, or None")
    return quad.addCallback(which, function)


def _setter(op, attr, allowed):
    def set_(quad, value):
        _quadric(op, quad)
        v = V.integer(op, attr, value, "a GLU enum (an int such as GLU_FILL)")
        if v not in allowed:
            return _error(quad, GLU_INVALID_ENUM)
        setattr(quad, attr, v)
    return set_


def gluQuadricNormals(quad, normals):
    """GLU_NONE, GLU_FLAT or GLU_SMOOTH; anything else is GLU_INVALID_ENUM."""
    _setter("gluQuadricNormals", "normals", (GLU_SMOOTH, GLU_FLAT, GLU_NONE))(quad, normals)


def gluQuadricDrawStyle(quad, drawStyle):
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT; else GLU_INVALID_ENUM."""
    _setter("gluQuadricDrawStyle", "draw_style",
            (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE))(quad, drawStyle)


def gluQuadricOrientation(quad, orientation):
    """GLU_OUTSIDE or GLU_INSIDE; else GLU_INVALID_ENUM."""
    _setter("gluQuadricOrientation", "orientation", (GLU_OUTSIDE, GLU_INSIDE))(quad, orientation)


def gluQuadricTexture(quad, textureCoords):
    """Switch texture-coordinate generation on or off."""
    _quadric("gluQuadricTexture", quad).texture = bool(textureCoords)


# --- tessellations, recorded once per parameters -----------------------------------------

_NAN3 = np.full(3, np.nan, np.float32)
_DEFAULT_TEX = np.array([0.0, 0.0, 0.0, 1.0], np.float32)


class _Recorder:
    """Collects a quadric's primitives (SGI's glBegin/glNormal/glTexCoord/glVertex
    sequence) independently of the current attributes, as a :class:`Tessellation`.

    Normals given as NaN rows mean "no glNormal before this vertex": the
    vertex keeps the normal current at that point of SGI's call sequence,
    which before the quadric's first glNormal is the normal current before
    the call (marked to be filled in at draw time).  Texture coordinates
    likewise.
    """

    def __init__(self):
        self.normal = None           # the normal current so far; None: the caller's
        self.texcoord = None
        self.normal_set = False
        self.texcoord_set = False
        self.prims = []

    def prim(self, mode, verts, normals=None, tex=None):
        n = verts.shape[0]
        if n == 0:
            return
        if normals is not None:
            normals = np.asarray(normals, np.float32)
            valid = ~np.isnan(normals[:, 0])
            last = np.maximum.accumulate(np.where(valid, np.arange(n), -1))
            filled = normals[np.maximum(last, 0)]
            before = last < 0
            inherit_n = None
            if before.any():
                if self.normal is None:
                    filled[before] = 0.0
                    inherit_n = before
                else:
                    filled[before] = self.normal
            if valid.any():
                self.normal = filled[-1].copy()
            self.normal_set = True
        else:
            filled = np.empty((n, 3), np.float32)
            filled[:] = 0.0 if self.normal is None else self.normal
            inherit_n = np.ones(n, bool) if self.normal is None else None
        block = np.empty((n, 4), np.float32)
        inherit_t = None
        if tex is not None:
            block[:, :2] = tex
            block[:, 2:] = (0.0, 1.0)
            self.texcoord = block[-1].copy()
            self.texcoord_set = True
        elif self.texcoord is None:
            block[:] = _DEFAULT_TEX
            inherit_t = np.ones(n, bool)
        else:
            block[:] = self.texcoord
        pos = np.ones((n, 4), np.float64)
        pos[:, :3] = verts
        self.prims.append((mode, pos, filled, inherit_n, block, inherit_t))

    def set_normal(self, nrm):
        self.normal = np.asarray(nrm, np.float32)
        self.normal_set = True

    def tessellation(self) -> "Tessellation":
        return Tessellation(self)


class Tessellation:
    """A quadric call's vertices, drawn with the attributes current at each draw.

    Attributes
    ----------
    runs : list
        texgl.state.draw.segment_runs' ``(kind, modes, starts, rows)``.
    positions : ndarray, float64 (n, 4)
    normals, texcoords : ndarray, float32 (n, 3) and (n, 4)
    inherit_normal, inherit_texcoord : ndarray of bool (n,) or None
        Rows that take the normal (texture coordinate) current before the call.
    last_normal, last_texcoord : ndarray or None
        What the call leaves current (None: unchanged).
    """

    def __init__(self, rec: _Recorder):
        from ..state.draw import segment_runs
        prims = rec.prims
        self.runs = segment_runs([(m, p, np.empty((p.shape[0], 0), np.float32))
                                  for m, p, *_ in prims])[0] if prims else []
        cat = (lambda k: np.concatenate([p[k] for p in prims])) if prims else None
        self.positions = cat(1) if prims else np.empty((0, 4))
        self.normals = cat(2) if prims else np.empty((0, 3), np.float32)
        self.texcoords = cat(4) if prims else np.empty((0, 4), np.float32)
        self.inherit_normal = self._mask(prims, 3)
        self.inherit_texcoord = self._mask(prims, 5)
        self.last_normal = rec.normal if rec.normal_set else None
        self.last_texcoord = rec.texcoord if rec.texcoord_set else None
        self.nbytes = (self.positions.nbytes + self.normals.nbytes + self.texcoords.nbytes
                       + 2 * self.positions.shape[0])

    @staticmethod
    def _mask(prims, k):
        if not any(p[k] is not None for p in prims):
            return None
        return np.concatenate([p[k] if p[k] is not None else np.zeros(p[1].shape[0], bool)
                               for p in prims])

    def draw(self, ctx) -> None:
        """Draw on ``ctx`` with its current colour, fog coordinate and other units'
        coordinates; leave the normal and texture coordinate SGI's calls leave."""
        from ..state.draw import draw_runs
        cur = ctx.state.current
        n = self.positions.shape[0]
        if n:
            base = np.asarray(cur.short_record(), np.float32)
            rec = np.empty((n, base.shape[0]), np.float32)
            rec[:] = base
            rec[:, VertexRecord.NORMAL] = self.normals
            if self.inherit_normal is not None:
                rec[self.inherit_normal, VertexRecord.NORMAL] = cur.normal
            tex0 = VertexRecord.texcoord(0)
            rec[:, tex0] = self.texcoords
            if self.inherit_texcoord is not None:
                rec[self.inherit_texcoord, tex0] = cur.texcoords[0]
            draw_runs(ctx, self.runs, self.positions, rec)
        if self.last_normal is not None:
            cur.normal = tuple(float(c) for c in self.last_normal)
        if self.last_texcoord is not None:
            cur.texcoords[0] = tuple(float(c) for c in self.last_texcoord)
        cur._record = None


#: Tessellations by (call, parameters, quadric state), least recently used first;
#: at most _CACHE_BYTES of vertex data is kept.
_TESSELLATIONS: "OrderedDict[tuple, Tessellation]" = OrderedDict()
_CACHE_BYTES = 64 << 20
_cached_bytes = 0


def _draw_tessellation(op: str, quad: GLUquadric, params: tuple, build) -> None:
    """Draw the tessellation of ``op`` with ``params`` for ``quad``'s draw style,
    normals, orientation and texturing, recording it with ``build(recorder)``
    the first time.  Between glBegin and glEnd nothing is drawn (GLU's own
    glBegin would fail with GL_INVALID_OPERATION)."""
    global _cached_bytes
    ctx = C.current()
    if ctx.state.batch is not None:
        C.invalid_operation(op, hint="GLU quadric between glBegin and glEnd")
        return
    key = (op, params, quad.normals, quad.draw_style, quad.orientation, bool(quad.texture))
    tess = _TESSELLATIONS.get(key)
    if tess is None:
        rec = _Recorder()
        build(rec)
        tess = rec.tessellation()
        if tess.nbytes <= _CACHE_BYTES // 4:
            _TESSELLATIONS[key] = tess
            _cached_bytes += tess.nbytes
            while _cached_bytes > _CACHE_BYTES:
                _cached_bytes -= _TESSELLATIONS.popitem(last=False)[1].nbytes
    else:
        _TESSELLATIONS.move_to_end(key)
    tess.draw(ctx)


def _interleave(a, b):
    """Rows a0, b0, a1, b1, ... (the two vertices of each strip pair)."""
    out = np.empty((a.shape[0] * 2,) + a.shape[1:], np.result_type(a, b))
    out[0::2] = a
    out[1::2] = b
    return out


def _xyz(x, y, z):
    n = max(np.size(x), np.size(y), np.size(z))
    out = np.empty((n, 3), np.float32)
    out[:, 0], out[:, 1], out[:, 2] = x, y, z
    return out


def _st(s, t):
    n = max(np.size(s), np.size(t))
    out = np.empty((n, 2), np.float32)
    out[:, 0], out[:, 1] = s, t
    return out


def _sincos(angles):
    """float32 angles -> float32 (sin, cos) evaluated in double, as quad.c's SIN/COS."""
    a = np.asarray(angles, np.float32).astype(np.float64)
    return np.sin(a).astype(np.float32), np.cos(a).astype(np.float32)


def _frac(num, den):
    """(float) num / den in float32 (quad.c's ``(float) j / stacks``)."""
    return f32(num) / f32(den) if np.isscalar(num) else np.asarray(num, np.float32) / f32(den)


def _nan_rows(n):
    return np.broadcast_to(_NAN3, (n, 3))


# --- gluCylinder --------------------------------------------------------------------------

@recordable
def gluCylinder(quad, base, top, height, slices, stacks):
    """Cylinder (cone) along +z from radius ``base`` at z = 0 to ``top`` at z = height."""
    op = "gluCylinder"
    _quadric(op, quad)
    base, top = V.number(op, "base", base), V.number(op, "top", top)
    height = V.number(op, "height", height)
    slices, stacks = _count(op, "slices", slices), _count(op, "stacks", stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        return _error(quad, GLU_INVALID_VALUE)
    if not _affordable(op, quad, 2 * (stacks + 1) * (slices + 1), stacks + slices + 2):
        return
    delta = f32(base - top)
    length = f32(math.sqrt(float(f32(delta * delta)) + height * height))
    if length == 0.0:
        return _error(quad, GLU_INVALID_VALUE)

    def build(em):
        outside = quad.orientation == GLU_OUTSIDE
        normals, style, tex = quad.normals, quad.draw_style, quad.texture
        z_normal = f32(delta / length)
        xy_ratio = f32(height / float(length))
        sign = 1.0 if outside else -1.0

        i = np.arange(slices + 1)
        ang = (2 * _PI * i[:slices].astype(np.float64) / slices).astype(np.float32)
        sin_, cos_ = _sincos(ang)
        sin_c, cos_c = np.append(sin_, sin_[0]), np.append(cos_, cos_[0])
        # Cache2: vertex normals; cache3: face normals at angles (i - 1/2).
        a64 = ang.astype(np.float64)
        sin2 = (sign * float(xy_ratio) * np.sin(a64)).astype(np.float32)
        cos2 = (sign * float(xy_ratio) * np.cos(a64)).astype(np.float32)
        sin2, cos2 = np.append(sin2, sin2[0]), np.append(cos2, cos2[0])
        ang3 = (2 * _PI * (i[:slices] - 0.5) / slices).astype(np.float32).astype(np.float64)
        sin3 = (sign * float(xy_ratio) * np.sin(ang3)).astype(np.float32)
        cos3 = (sign * float(xy_ratio) * np.cos(ang3)).astype(np.float32)
        sin3, cos3 = np.append(sin3, sin3[0]), np.append(cos3, cos3[0])

        s_tex = f32(1) - _frac(i, slices)                        # 1 - (float) i / slices

        def z_at(j):
            return f32(j * height / stacks)

        def radius_at(j):
            return f32(base - float(f32(delta * _frac(j, stacks))))

        def ring_normals(z):
            if normals == GLU_FLAT:
                return _xyz(sin3, cos3, z)
            if normals == GLU_SMOOTH:
                return _xyz(sin2, cos2, z)
            return None

        def ring(j):
            r, z = radius_at(j), z_at(j)
            verts = _xyz(r * sin_c, r * cos_c, z)
            t = _st(s_tex, _frac(j, stacks)) if tex else None
            em.prim(Primitive.LINE_STRIP, verts, ring_normals(z_normal), t)

        if style == GLU_FILL:
            for j in range(stacks):
                zl, zh = z_at(j), z_at(j + 1)
                rl, rh = radius_at(j), radius_at(j + 1)
                low = _xyz(rl * sin_c, rl * cos_c, zl)
                high = _xyz(rh * sin_c, rh * cos_c, zh)
                t_low = _st(s_tex, _frac(j, stacks))
                t_high = _st(s_tex, _frac(j + 1, stacks))
                nrm = ring_normals(z_normal)
                if outside:
                    verts, t = _interleave(low, high), _interleave(t_low, t_high)
                else:
                    verts, t = _interleave(high, low), _interleave(t_high, t_low)
                em.prim(Primitive.QUAD_STRIP, verts, None if nrm is None else np.repeat(nrm, 2, axis=0),
                        t if tex else None)
        elif style == GLU_POINT:
            j = np.arange(stacks + 1)
            z = (j * height / stacks).astype(np.float32)
            r = (base - (delta * (j.astype(np.float32) / f32(stacks))).astype(np.float64)).astype(np.float32)
            verts = _xyz((r[None, :] * sin_c[:slices, None]).reshape(-1),
                         (r[None, :] * cos_c[:slices, None]).reshape(-1), np.tile(z, slices))
            nrm = None
            if normals != GLU_NONE:
                nrm = np.repeat(_xyz(sin2[:slices], cos2[:slices], z_normal), stacks + 1, axis=0)
            t = None
            if tex:
                t = _st(np.repeat(s_tex[:slices], stacks + 1), np.tile(_frac(j, stacks), slices))
            em.prim(Primitive.POINTS, verts, nrm, t)
        elif style in (GLU_LINE, GLU_SILHOUETTE):
            if style == GLU_LINE:
                for j in range(1, stacks):
                    ring(j)
            for j in (0, stacks):
                ring(j)
            j = np.arange(stacks + 1)
            z = (j * height / stacks).astype(np.float32)
            r = (base - (delta * (j.astype(np.float32) / f32(stacks))).astype(np.float64)).astype(np.float32)
            t_col = _frac(j, stacks)
            for ii in range(slices):
                verts = _xyz(r * sin_c[ii], r * cos_c[ii], z)
                nrm = None
                if normals != GLU_NONE:
                    nrm = np.broadcast_to(np.array([sin2[ii], cos2[ii], 0.0], np.float32), (stacks + 1, 3))
                t = _st(s_tex[ii], t_col) if tex else None
                em.prim(Primitive.LINE_STRIP, verts, nrm, t)

    _draw_tessellation("gluCylinder", quad, (base, top, height, slices, stacks), build)


# --- gluDisk / gluPartialDisk -------------------------------------------------------------

@recordable
def gluDisk(quad, inner, outer, slices, loops):
    """Disk in the z = 0 plane between radii ``inner`` and ``outer``."""
    _disk("gluDisk", quad, inner, outer, slices, loops, 0.0, 360.0)


@recordable
def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    """Disk sector from ``start`` degrees (from +y towards +x) over ``sweep`` degrees."""
    _disk("gluPartialDisk", quad, inner, outer, slices, loops, start, sweep)


def _disk(op, quad, inner, outer, slices, loops, start, sweep):
    _quadric(op, quad)
    inner, outer = V.number(op, "inner", inner), V.number(op, "outer", outer)
    start, sweep = V.number(op, "start", start), V.number(op, "sweep", sweep)
    slices, loops = _count(op, "slices", slices), _count(op, "loops", loops)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        return _error(quad, GLU_INVALID_VALUE)
    if not _affordable(op, quad, 2 * (loops + 1) * (slices + 2), loops + slices + 4):
        return
    if sweep < -360.0:
        sweep = 360.0                    # quad.c, sic
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep

    def build(em):
        full = sweep == 360.0
        slices2 = slices if full else slices + 1
        outside = quad.orientation == GLU_OUTSIDE
        normals, style, tex = quad.normals, quad.draw_style, quad.texture
        delta = f32(outer - inner)

        i = np.arange(slices + 1)
        offset = f32(start / 180.0 * _PI)
        ang = (float(offset) + ((_PI * sweep) / 180.0) * i / slices).astype(np.float32)
        sin_, cos_ = _sincos(ang)
        if full:
            sin_[slices], cos_[slices] = sin_[0], cos_[0]

        if normals != GLU_NONE:
            em.set_normal((0.0, 0.0, 1.0) if outside else (0.0, 0.0, -1.0))

        def radius_at(j):
            return f32(outer - float(f32(delta * _frac(j, loops))))

        def tex_at(r, s, c):
            tl = f32(float(r) / outer / 2)
            return _st((tl * s).astype(np.float64) + 0.5, (tl * c).astype(np.float64) + 0.5)

        def circle(j, prim=Primitive.LINE_STRIP):
            r = radius_at(j)
            em.prim(prim, _xyz(r * sin_, r * cos_, 0.0), None, tex_at(r, sin_, cos_) if tex else None)

        def radial(ii):
            j = np.arange(loops + 1)
            r = (outer - (delta * (j.astype(np.float32) / f32(loops))).astype(np.float64)).astype(np.float32)
            t = None
            if tex:
                tl = (r.astype(np.float64) / outer / 2).astype(np.float32)
                t = _st((tl * sin_[ii]).astype(np.float64) + 0.5, (tl * cos_[ii]).astype(np.float64) + 0.5)
            em.prim(Primitive.LINE_STRIP, _xyz(r * sin_[ii], r * cos_[ii], 0.0), None, t)

        if style == GLU_FILL:
            if inner == 0.0:
                finish = loops - 1
                r = radius_at(loops - 1)
                order = slice(None, None, -1) if outside else slice(None)
                rim = _xyz(r * sin_, r * cos_, 0.0)[order]
                verts = np.concatenate([np.zeros((1, 3), np.float32), rim])
                t = None
                if tex:
                    t = np.concatenate([np.array([[0.5, 0.5]], np.float32), tex_at(r, sin_, cos_)[order]])
                em.prim(Primitive.TRIANGLE_FAN, verts, None, t)
            else:
                finish = loops
            for j in range(finish):
                rl, rh = radius_at(j), radius_at(j + 1)
                low = _xyz(rl * sin_, rl * cos_, 0.0)
                high = _xyz(rh * sin_, rh * cos_, 0.0)
                tl, th = tex_at(rl, sin_, cos_), tex_at(rh, sin_, cos_)
                if outside:
                    verts, t = _interleave(low, high), _interleave(tl, th)
                else:
                    verts, t = _interleave(high, low), _interleave(th, tl)
                em.prim(Primitive.QUAD_STRIP, verts, None, t if tex else None)
        elif style == GLU_POINT:
            j = np.arange(loops + 1)
            r = (outer - (delta * (j.astype(np.float32) / f32(loops))).astype(np.float64)).astype(np.float32)
            s_, c_ = sin_[:slices2, None], cos_[:slices2, None]
            verts = _xyz((r[None, :] * s_).reshape(-1), (r[None, :] * c_).reshape(-1), 0.0)
            t = None
            if tex:
                tl = (r.astype(np.float64) / outer / 2).astype(np.float32)[None, :]
                t = _st(((tl * s_).astype(np.float64) + 0.5).reshape(-1),
                        ((tl * c_).astype(np.float64) + 0.5).reshape(-1))
            em.prim(Primitive.POINTS, verts, None, t)
        elif style == GLU_LINE:
            if inner == outer:
                verts = _xyz((inner * sin_.astype(np.float64)).astype(np.float32),
                             (inner * cos_.astype(np.float64)).astype(np.float32), 0.0)
                t = None
                if tex:
                    t = _st((sin_ / f32(2)).astype(np.float64) + 0.5, (cos_ / f32(2)).astype(np.float64) + 0.5)
                em.prim(Primitive.LINE_STRIP, verts, None, t)
            else:
                for j in range(loops + 1):
                    circle(j)
                for ii in range(slices2):
                    radial(ii)
        elif style == GLU_SILHOUETTE:
            if sweep < 360.0:
                for ii in (0, slices):
                    radial(ii)
            for j in (0, loops):
                circle(j)
                if inner == outer:
                    break

    _draw_tessellation(op, quad, (inner, outer, slices, loops, start, sweep), build)


# --- gluSphere ------------------------------------------------------------------------------

@recordable
def gluSphere(quad, radius, slices, stacks):
    """Sphere of ``radius`` about the origin, poles on the z axis (stack 0 at +z)."""
    op = "gluSphere"
    _quadric(op, quad)
    radius = V.number(op, "radius", radius)
    slices, stacks = _count(op, "slices", slices), _count(op, "stacks", stacks)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        return _error(quad, GLU_INVALID_VALUE)
    if not _affordable(op, quad, 2 * (stacks + 1) * (slices + 1), stacks + slices + 2):
        return

    def build(em):
        outside = quad.orientation == GLU_OUTSIDE
        normals, style, tex = quad.normals, quad.draw_style, quad.texture
        sign = 1.0 if outside else -1.0

        i = np.arange(slices + 1)
        j = np.arange(stacks + 1)
        ang_a = (2 * _PI * i[:slices].astype(np.float64) / slices).astype(np.float32)
        sin1a, cos1a = _sincos(ang_a)
        sin1a, cos1a = np.append(sin1a, sin1a[0]), np.append(cos1a, cos1a[0])
        sin2a, cos2a = sin1a, cos1a
        ang_b = (_PI * j.astype(np.float64) / stacks).astype(np.float32).astype(np.float64)
        sin2b = (sign * np.sin(ang_b)).astype(np.float32)
        cos2b = (sign * np.cos(ang_b)).astype(np.float32)
        sin1b = (radius * np.sin(ang_b)).astype(np.float32)
        cos1b = (radius * np.cos(ang_b)).astype(np.float32)
        sin1b[0] = 0.0                       # "Make sure it comes to a point"
        sin1b[stacks] = 0.0
        ang3a = (2 * _PI * (i[:slices] - 0.5) / slices).astype(np.float32)
        sin3a, cos3a = _sincos(ang3a)
        sin3a, cos3a = np.append(sin3a, sin3a[0]), np.append(cos3a, cos3a[0])
        ang3b = (_PI * (j - 0.5) / stacks).astype(np.float32).astype(np.float64)
        sin3b = (sign * np.sin(ang3b)).astype(np.float32)
        cos3b = (sign * np.cos(ang3b)).astype(np.float32)

        s_tex = f32(1) - _frac(i, slices)                    # 1 - (float) i / slices

        def t_tex(jj):
            return f32(1) - _frac(jj, stacks)                # 1 - (float) j / stacks

        if style == GLU_FILL:
            if not tex:
                start, finish = 1, stacks - 1
                # Top cap (the j == 0 stack) as a fan around +z.
                st2, z = sin1b[1], cos1b[1]
                rim = _xyz(st2 * sin1a, st2 * cos1a, z)
                order = slice(None, None, -1) if outside else slice(None)
                nrm = None
                if normals == GLU_SMOOTH:
                    st3, ct3 = sin2b[1], cos2b[1]
                    apex_n = np.array([[sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]]], np.float32)
                    nrm = np.concatenate([apex_n, _xyz(sin2a * st3, cos2a * st3, ct3)[order]])
                elif normals == GLU_FLAT:
                    st3, ct3 = sin3b[1], cos3b[1]
                    if outside:
                        # i = slices .. 0, normal sin3a[i + 1] set before all but i == slices.
                        face = _xyz(sin3a[1:] * st3, cos3a[1:] * st3, ct3)[::-1]     # i = slices-1 .. 0
                        nrm = np.concatenate([_nan_rows(2), face])
                    else:
                        nrm = np.concatenate([_nan_rows(1), _xyz(sin3a * st3, cos3a * st3, ct3)])
                verts = np.concatenate([np.array([[0.0, 0.0, radius]], np.float32), rim[order]])
                em.prim(Primitive.TRIANGLE_FAN, verts, nrm, None)
                # Bottom cap (the j == stacks - 1 stack) as a fan around -z.
                st2, z = sin1b[stacks - 1], cos1b[stacks - 1]
                rim = _xyz(st2 * sin1a, st2 * cos1a, z)
                order = slice(None) if outside else slice(None, None, -1)
                nrm = None
                if normals == GLU_SMOOTH:
                    st3, ct3 = sin2b[stacks - 1], cos2b[stacks - 1]
                    # quad.c indexes the slice cache with ``stacks`` here (see module notes).
                    sa = sin2a[stacks] if stacks <= slices else f32(0.0)
                    ca = cos2a[stacks] if stacks <= slices else f32(0.0)
                    apex_n = np.array([[sa * sin2b[stacks], ca * sin2b[stacks], cos2b[stacks]]], np.float32)
                    nrm = np.concatenate([apex_n, _xyz(sin2a * st3, cos2a * st3, ct3)[order]])
                elif normals == GLU_FLAT:
                    st3, ct3 = sin3b[stacks], cos3b[stacks]
                    if outside:
                        nrm = np.concatenate([_nan_rows(1), _xyz(sin3a * st3, cos3a * st3, ct3)])
                    else:
                        face = _xyz(sin3a[1:] * st3, cos3a[1:] * st3, ct3)[::-1]
                        nrm = np.concatenate([_nan_rows(2), face])
                verts = np.concatenate([np.array([[0.0, 0.0, -radius]], np.float32), rim[order]])
                em.prim(Primitive.TRIANGLE_FAN, verts, nrm, None)
            else:
                start, finish = 0, stacks
            for jj in range(start, finish):
                z_low, z_high = cos1b[jj], cos1b[jj + 1]
                st1, st2 = sin1b[jj], sin1b[jj + 1]
                low = _xyz(st1 * sin1a, st1 * cos1a, z_low)
                high = _xyz(st2 * sin1a, st2 * cos1a, z_high)
                t_low, t_high = _st(s_tex, t_tex(jj)), _st(s_tex, t_tex(jj + 1))
                if outside:
                    verts, t = _interleave(high, low), _interleave(t_high, t_low)
                else:
                    verts, t = _interleave(low, high), _interleave(t_low, t_high)
                nrm = None
                if normals == GLU_SMOOTH:
                    a, b = (jj + 1, jj) if outside else (jj, jj + 1)
                    nrm = _interleave(_xyz(sin2a * sin2b[a], cos2a * sin2b[a], cos2b[a]),
                                      _xyz(sin2a * sin2b[b], cos2a * sin2b[b], cos2b[b]))
                elif normals == GLU_FLAT:
                    st4, ct4 = sin3b[jj + 1], cos3b[jj + 1]
                    nrm = _interleave(_nan_rows(slices + 1), _xyz(sin3a * st4, cos3a * st4, ct4))
                em.prim(Primitive.QUAD_STRIP, verts, nrm, t if tex else None)
        elif style == GLU_POINT:
            sa, ca = sin1a[:slices][None, :], cos1a[:slices][None, :]
            verts = _xyz((sin1b[:, None] * sa).reshape(-1), (sin1b[:, None] * ca).reshape(-1),
                         np.repeat(cos1b, slices))
            nrm = None
            if normals != GLU_NONE:
                nrm = _xyz((sin2b[:, None] * sin2a[:slices][None, :]).reshape(-1),
                           (sin2b[:, None] * cos2a[:slices][None, :]).reshape(-1), np.repeat(cos2b, slices))
                # quad.c multiplies sinCache2a[i] * sintemp2: same product, same rounding.
            t = _st(np.tile(s_tex[:slices], stacks + 1), np.repeat(t_tex(j), slices)) if tex else None
            em.prim(Primitive.POINTS, verts, nrm, t)
        elif style in (GLU_LINE, GLU_SILHOUETTE):
            for jj in range(1, stacks):
                st1, ct1 = sin1b[jj], cos1b[jj]
                verts = _xyz(st1 * sin1a, st1 * cos1a, ct1)
                nrm = None
                if normals == GLU_FLAT:
                    nrm = _xyz(sin3a * sin2b[jj], cos3a * sin2b[jj], cos2b[jj])
                elif normals == GLU_SMOOTH:
                    nrm = _xyz(sin2a * sin2b[jj], cos2a * sin2b[jj], cos2b[jj])
                t = _st(s_tex, t_tex(jj)) if tex else None
                em.prim(Primitive.LINE_STRIP, verts, nrm, t)
            t_col = t_tex(j)
            for ii in range(slices):
                verts = _xyz(sin1a[ii] * sin1b, cos1a[ii] * sin1b, cos1b)
                nrm = None
                if normals == GLU_FLAT:
                    nrm = _xyz(sin2a[ii] * sin3b, cos2a[ii] * sin3b, cos3b)
                elif normals == GLU_SMOOTH:
                    nrm = _xyz(sin2a[ii] * sin2b, cos2a[ii] * sin2b, cos2b)
                t = _st(s_tex[ii], t_col) if tex else None
                em.prim(Primitive.LINE_STRIP, verts, nrm, t)

    _draw_tessellation("gluSphere", quad, (radius, slices, stacks), build)


__all__ = [
    "GLUquadric", "GLUQuadric", "gluNewQuadric", "gluDeleteQuadric", "gluQuadricCallback",
    "gluQuadricNormals", "gluQuadricDrawStyle", "gluQuadricOrientation", "gluQuadricTexture",
    "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk",
    "GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_POINT", "GLU_LINE", "GLU_FILL",
    "GLU_SILHOUETTE", "GLU_OUTSIDE", "GLU_INSIDE", "GLU_ERROR",
]
