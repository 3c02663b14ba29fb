"""texgl's GLUT: freeglut 3.x geometry and a headless window/main loop.

``texgl.GLUT`` re-exports the entry points and constants under PyOpenGL's
names; see :mod:`texgl.glut.window` (windows, callbacks, main loop),
:mod:`texgl.glut.shapes` and :mod:`texgl.glut.teapot` (geometry),
:mod:`texgl.glut.fonts` (bitmap fonts), :mod:`texgl.glut.strokes` (stroke fonts).
"""

from __future__ import annotations

import numpy as np

from ..pipeline.linalg import rows_times

from . import fonts, shapes, strokes, teapot, window
from .geometry import Geometry, draw

__all__ = ["entry_points", "CONSTANTS", "Geometry", "draw", "fonts", "shapes", "strokes",
           "teapot", "window",
           "set_classic_teapot"]

CONSTANTS = dict(window.CONSTANTS)
CONSTANTS.update(fonts.CONSTANTS)     # the GLUT_BITMAP_* font identifiers
CONSTANTS.update(strokes.CONSTANTS)   # GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN

#: Module switch: when True, glutSolidTeapot/glutWireTeapot draw the classic
#: GLUT (evaluator) teapot instead of freeglut 3.x's.  See :func:`set_classic_teapot`.
CLASSIC_TEAPOT = False


def set_classic_teapot(on: bool = True) -> None:
    """Make glutSolidTeapot/glutWireTeapot draw the classic GLUT teapot by default."""
    global CLASSIC_TEAPOT
    CLASSIC_TEAPOT = bool(on)


def _real(x, name):
    try:
        return float(x)
    except (TypeError, ValueError):
        raise TypeError(f"{name} expects a number, got {x!r}") from None


def _int(x, name, arg="slices"):
    from ..errors import ArgumentValueError
    from ..gl import _check as V
    n = V.integer(name, arg, x, "an integer (GLint)")
    if not V.GLINT_MIN <= n <= V.GLINT_MAX:
        raise ArgumentValueError(name, arg, x, "an integer within GLint (-2**31 .. 2**31 - 1)")
    return n


def _affordable(op, a, b) -> bool:
    """The memory budget of a parametric shape with a x b vertices (freeglut mallocs them;
    texgl reports GL_OUT_OF_MEMORY over texgl.config.MAX_ALLOCATION instead of exiting)."""
    from ..gl import _check as V
    verts = (abs(a) + 1) * (abs(b) + 2) * 2
    return V.fits(op, (a, b), verts * V.VERTEX_BYTES + (abs(a) + abs(b)) * V.SEGMENT_BYTES,
                  f"a shape of {verts} vertices")


# --- shapes --------------------------------------------------------------------------

def glutSolidSphere(radius, slices, stacks):
    """Sphere of ``radius`` about the origin, poles on the z axis (freeglut fghSphere)."""
    slices, stacks = _int(slices, "glutSolidSphere", "slices"), _int(stacks, "glutSolidSphere", "stacks")
    if not _affordable("glutSolidSphere", slices, stacks):
        return
    draw(shapes.sphere(_real(radius, "glutSolidSphere"), _int(slices, "glutSolidSphere", "slices"),
                       _int(stacks, "glutSolidSphere", "stacks"), False), "glutSolidSphere")


def glutWireSphere(radius, slices, stacks):
    slices, stacks = _int(slices, "glutWireSphere", "slices"), _int(stacks, "glutWireSphere", "stacks")
    if not _affordable("glutWireSphere", slices, stacks):
        return
    draw(shapes.sphere(_real(radius, "glutWireSphere"), _int(slices, "glutWireSphere", "slices"),
                       _int(stacks, "glutWireSphere", "stacks"), True), "glutWireSphere")


def glutSolidCone(base, height, slices, stacks):
    """Cone with its base disk (radius ``base``) at z = 0 and apex at z = ``height``."""
    slices, stacks = _int(slices, "glutSolidCone", "slices"), _int(stacks, "glutSolidCone", "stacks")
    if not _affordable("glutSolidCone", slices, stacks):
        return
    draw(shapes.cone(_real(base, "glutSolidCone"), _real(height, "glutSolidCone"),
                     _int(slices, "glutSolidCone", "slices"), _int(stacks, "glutSolidCone", "stacks"), False),
         "glutSolidCone")


def glutWireCone(base, height, slices, stacks):
    slices, stacks = _int(slices, "glutWireCone", "slices"), _int(stacks, "glutWireCone", "stacks")
    if not _affordable("glutWireCone", slices, stacks):
        return
    draw(shapes.cone(_real(base, "glutWireCone"), _real(height, "glutWireCone"),
                     _int(slices, "glutWireCone", "slices"), _int(stacks, "glutWireCone", "stacks"), True),
         "glutWireCone")


def glutSolidCylinder(radius, height, slices, stacks):
    """Closed cylinder from z = 0 to z = ``height`` (freeglut extension)."""
    slices, stacks = _int(slices, "glutSolidCylinder", "slices"), _int(stacks, "glutSolidCylinder", "stacks")
    if not _affordable("glutSolidCylinder", slices, stacks):
        return
    draw(shapes.cylinder(_real(radius, "glutSolidCylinder"), _real(height, "glutSolidCylinder"),
                         _int(slices, "glutSolidCylinder", "slices"), _int(stacks, "glutSolidCylinder", "stacks"),
                         False), "glutSolidCylinder")


def glutWireCylinder(radius, height, slices, stacks):
    slices, stacks = _int(slices, "glutWireCylinder", "slices"), _int(stacks, "glutWireCylinder", "stacks")
    if not _affordable("glutWireCylinder", slices, stacks):
        return
    draw(shapes.cylinder(_real(radius, "glutWireCylinder"), _real(height, "glutWireCylinder"),
                         _int(slices, "glutWireCylinder", "slices"), _int(stacks, "glutWireCylinder", "stacks"),
                         True), "glutWireCylinder")


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    """Torus about the z axis: tube radius ``innerRadius``, ring radius ``outerRadius``."""
    nsides, rings = _int(nsides, "glutSolidTorus", "nsides"), _int(rings, "glutSolidTorus", "rings")
    if not _affordable("glutSolidTorus", nsides, rings):
        return
    draw(shapes.torus(_real(innerRadius, "glutSolidTorus"), _real(outerRadius, "glutSolidTorus"),
                      _int(nsides, "glutSolidTorus", "nsides"), _int(rings, "glutSolidTorus", "rings"), False),
         "glutSolidTorus")


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    nsides, rings = _int(nsides, "glutWireTorus", "nsides"), _int(rings, "glutWireTorus", "rings")
    if not _affordable("glutWireTorus", nsides, rings):
        return
    draw(shapes.torus(_real(innerRadius, "glutWireTorus"), _real(outerRadius, "glutWireTorus"),
                      _int(nsides, "glutWireTorus", "nsides"), _int(rings, "glutWireTorus", "rings"), True),
         "glutWireTorus")


def glutSolidCube(size):
    """Axis-aligned cube of edge ``size`` centred on the origin."""
    draw(shapes.cube(_real(size, "glutSolidCube"), False), "glutSolidCube")


def glutWireCube(size):
    draw(shapes.cube(_real(size, "glutWireCube"), True), "glutWireCube")


def _sponge(op, num_levels, offset, scale, wire):
    levels = _int(num_levels, op, "num_levels")
    try:
        off = tuple(float(c) for c in offset)
    except (TypeError, ValueError):
        raise TypeError(f"{op} expects offset as 3 numbers, got {offset!r}") from None
    if len(off) != 3:
        raise TypeError(f"{op} expects offset as 3 numbers, got {offset!r}")
    # freeglut mallocs 4**levels tetrahedra: the memory budget decides (GL_OUT_OF_MEMORY).
    from ..gl import _check as V
    verts = 12 * 4 ** min(max(levels, 0), 40)
    if not V.fits(op, (num_levels, offset, scale), verts * V.VERTEX_BYTES,
                  f"a sponge of {verts} vertices"):
        return
    draw(shapes.sierpinski_sponge(levels, off, _real(scale, op), wire), op)


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    """freeglut's Sierpinski sponge: 4**num_levels tetrahedra (``offset``: 3 doubles)."""
    _sponge("glutSolidSierpinskiSponge", num_levels, offset, scale, False)


def glutWireSierpinskiSponge(num_levels, offset, scale):
    """The sponge's faces as line loops."""
    _sponge("glutWireSierpinskiSponge", num_levels, offset, scale, True)


def _polyhedron_pair(name, title):
    def solid():
        draw(shapes.polyhedron(name, False), f"glutSolid{title}")

    def wire():
        draw(shapes.polyhedron(name, True), f"glutWire{title}")
    solid.__name__ = solid.__qualname__ = f"glutSolid{title}"
    wire.__name__ = wire.__qualname__ = f"glutWire{title}"
    solid.__doc__ = f"freeglut's {name.replace('_', ' ')} (fixed size), solid."
    wire.__doc__ = f"freeglut's {name.replace('_', ' ')} (fixed size), one line loop per face."
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron_pair("tetrahedron", "Tetrahedron")
glutSolidOctahedron, glutWireOctahedron = _polyhedron_pair("octahedron", "Octahedron")
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron_pair("dodecahedron", "Dodecahedron")
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron_pair("icosahedron", "Icosahedron")
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron_pair(
    "rhombic_dodecahedron", "RhombicDodecahedron")


def _classic(size, wire, op):
    """The classic GLUT teapot: texgl's evaluators if present, else the same mesh in NumPy."""
    from ..gl import _context as C
    if not C.outside_begin_end(op):
        return
    try:
        from ..gl import evaluator as _ev  # noqa: F401  (texgl's evaluators, spec 5.1)
    except ImportError:
        _classic_numpy(size, wire)
        return
    import copy
    from .. import GL as _GL
    st = C.current().state
    # What glPushAttrib(GL_ENABLE_BIT | GL_EVAL_BIT) would save of what the teapot changes.
    saved_eval = copy.deepcopy(st.evaluator)
    saved_norm = st.transform.normalize
    try:
        teapot.classic_teapot_gl(_GL, float(size), wire, push_attrib=False)
    finally:
        st.evaluator = saved_eval
        st.transform.normalize = saved_norm


def _classic_numpy(size, wire):
    """Evaluate the Bezier patches with NumPy; draw with the classic transform and GL_NORMALIZE.

    Equivalent to GLUT's glPushMatrix/glRotate/glScale/glTranslate around
    glEvalMesh2 on the *current* matrix (as GLUT does), with GL_NORMALIZE on
    for the draw (GL_AUTO_NORMAL normals are unit in patch space, the 0.5 *
    size scale would shorten them).  Texture coordinates are (u, v).
    """
    from ..gl import _context as C
    ctx = C.current()
    st = ctx.state
    tr = st.transform
    geom = teapot.classic_mesh(teapot.CLASSIC_WIRE_GRID if wire else teapot.CLASSIC_SOLID_GRID,
                               not wire)
    # GLUT multiplies the current matrix; a texture or colour matrix current
    # is not emulated (deliberate deviation): the transform goes on the vertices.
    stack = {"modelview": tr.modelview, "projection": tr.projection}.get(tr.matrix_mode)
    saved_norm = tr.normalize
    saved_arrays = (st.arrays.vertex.enabled, st.arrays.normal.enabled)
    unit = st.arrays.client_active_texture
    saved_tex = st.arrays.texcoord[unit].enabled
    m = teapot.classic_transform(size)
    saved_top = None
    try:
        tr.normalize = True
        if stack is not None:
            saved_top = np.array(stack.top, copy=True)
            stack.multiply(m)
        else:
            geom = Geometry((rows_times(geom.vertices, m[:3, :3].T) + m[:3, 3]).astype(np.float32),
                            geom.normals, geom.texcoords, geom.parts)
        draw(geom, "glutSolidTeapot")
    finally:
        tr.normalize = saved_norm
        if stack is not None:
            stack.load(saved_top)
        # Evaluators use no client arrays: put back what draw() switched off.
        st.arrays.vertex.enabled, st.arrays.normal.enabled = saved_arrays
        st.arrays.texcoord[unit].enabled = saved_tex


def glutSolidTeapot(size, classic=None):
    """The Utah teapot, about ``size`` tall from its centre to the lid knob.

    Parameters
    ----------
    size : float
        freeglut's scale (vertices are the patch control points * size / 2).
    classic : bool, optional
        True: the classic GLUT teapot (evaluators, grid 7, GL_AUTO_NORMAL
        and GL_NORMALIZE, centred at z offset 1.5); False: freeglut 3.x's
        (8 x 8 vertices per patch, offset 1.575, texture coordinates
        (r/7, c/7)).  Default: the module switch :data:`CLASSIC_TEAPOT`.
        Both wind their outside clockwise: wrap them in glFrontFace(GL_CW)
        when culling or two-sided lighting.
    """
    size = _real(size, "glutSolidTeapot")
    if CLASSIC_TEAPOT if classic is None else classic:
        _classic(size, False, "glutSolidTeapot")
    else:
        draw(teapot.freeglut_teapot(size, False), "glutSolidTeapot")


def glutWireTeapot(size, classic=None):
    """Wireframe teapot: freeglut's 10 x 10 line grid per patch, or classic (grid 10)."""
    size = _real(size, "glutWireTeapot")
    if CLASSIC_TEAPOT if classic is None else classic:
        _classic(size, True, "glutWireTeapot")
    else:
        draw(teapot.freeglut_teapot(size, True), "glutWireTeapot")


def entry_points() -> dict:
    """Every glut* function, by name."""
    names = {n: f for n, f in vars(window).items() if n.startswith("glut") and callable(f)}
    names.update({n: f for n, f in vars(fonts).items() if n.startswith("glut") and callable(f)})
    names.update({n: f for n, f in vars(strokes).items() if n.startswith("glut") and callable(f)})
    names.update({n: f for n, f in globals().items() if n.startswith("glut") and callable(f)})
    return names


# GLUT shapes draw whole batches without gl* calls, so record them as single
# display-list commands (spec 5.4: they are then replayed by glCallList).
def _install_display_list_recording():
    import sys

    from ..gl.lists import install
    install(sys.modules[__name__], lambda n: n.startswith(("glutSolid", "glutWire")))


_install_display_list_recording()


# The main loop runs the program's callbacks: their exceptions are the program's
# and pass unchanged, so those three are not guarded (the guard leaves errors
# raised in user code alone anyway).
_UNGUARDED = {"glutMainLoop", "glutMainLoopEvent", "glutCheckLoop"}


def _install_guards():
    import sys

    from ..gl._guard import install
    for mod in (window, fonts, sys.modules[__name__]):
        install(mod, prefixes=("glut",),
                names={n for n in vars(mod) if n.startswith("glut") and n not in _UNGUARDED})


_install_guards()
