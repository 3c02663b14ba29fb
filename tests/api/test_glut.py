"""texgl.GLUT: freeglut 3.x geometry (fg_geometry.c, fg_teapot.c), the classic
evaluator teapot (GLUT 3.7 teapot.c, spec 5.1 evaluators) and the headless
window system / main loop (freeglut fg_main.c semantics).

Geometry formulas are freeglut's; the differential scenes (tag "glut")
compare the rendered shapes with freeglut itself on Mesa.
"""

from __future__ import annotations

import math
import os
import textwrap

import numpy as np
import pytest

import texgl
import texgl.GLUT as G
from texgl import GL
from texgl.errors import GLError
from texgl.glut import shapes, teapot, window
from texgl.pipeline.modes import Primitive


@pytest.fixture(autouse=True)
def _fresh_glut(monkeypatch):
    monkeypatch.delenv("TEXGL_GLUT_OUTPUT", raising=False)
    monkeypatch.delenv("TEXGL_GLUT_FRAMES", raising=False)
    window.reset()
    yield
    window.reset()


def _count(geom, mode):
    return sum(1 for m, _ in geom.parts if m == mode)


# --- geometry counts (fg_geometry.c) -------------------------------------------------

@pytest.mark.parametrize("slices,stacks", [(7, 5), (16, 2), (3, 9), (1, 4)])
def test_sphere_counts(slices, stacks):
    solid = shapes.sphere(1.0, slices, stacks, False)
    assert solid.n_vertices == slices * (stacks - 1) + 2
    assert [m for m, _ in solid.parts] == [Primitive.TRIANGLE_STRIP] * stacks
    assert all(len(i) == (slices + 1) * 2 for _, i in solid.parts)
    wire = shapes.sphere(1.0, slices, stacks, True)
    assert _count(wire, Primitive.LINE_STRIP) == slices
    assert _count(wire, Primitive.LINE_LOOP) == stacks - 1
    assert all(len(i) == (stacks + 1 if m == Primitive.LINE_STRIP else slices)
               for m, i in wire.parts)


@pytest.mark.parametrize("slices,stacks", [(9, 3), (4, 1)])
def test_cone_and_cylinder_counts(slices, stacks):
    cone = shapes.cone(1.0, 2.0, slices, stacks, False)
    assert cone.n_vertices == slices * (stacks + 2) + 1
    assert len(cone.parts) == stacks + 1
    wcone = shapes.cone(1.0, 2.0, slices, stacks, True)
    assert [m for m, _ in wcone.parts] == [Primitive.LINES] + [Primitive.LINE_LOOP] * stacks
    assert len(wcone.parts[0][1]) == 2 * slices
    cyl = shapes.cylinder(1.0, 2.0, slices, stacks, False)
    assert cyl.n_vertices == slices * (stacks + 3) + 2
    assert len(cyl.parts) == stacks + 2
    wcyl = shapes.cylinder(1.0, 2.0, slices, stacks, True)
    assert [m for m, _ in wcyl.parts] == [Primitive.LINES] + [Primitive.LINE_LOOP] * (stacks + 1)


def test_torus_counts():
    solid = shapes.torus(0.3, 1.0, 6, 9, False)
    assert solid.n_vertices == 54
    assert len(solid.parts) == 6 and all(len(i) == (9 + 1) * 2 for _, i in solid.parts)
    wire = shapes.torus(0.3, 1.0, 6, 9, True)
    assert len(wire.parts) == 9 + 6


@pytest.mark.parametrize("name,faces,per", [
    ("tetrahedron", 4, 3), ("cube", 6, 4), ("octahedron", 8, 3), ("dodecahedron", 12, 5),
    ("icosahedron", 20, 3), ("rhombic_dodecahedron", 12, 4)])
def test_polyhedron_counts_and_outward_ccw_faces(name, faces, per):
    solid = shapes.polyhedron(name, False)
    assert solid.n_vertices == faces * per
    mode, order = solid.batch()
    assert mode == Primitive.TRIANGLES and len(order) == 3 * faces * (per - 2)
    tri = solid.vertices[order].reshape(-1, 3, 3).astype(np.float64)
    nrm = solid.normals[order].reshape(-1, 3, 3)[:, 0]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.einsum("ij,ij->i", cross, nrm) > 0)       # CCW seen from outside
    wire = shapes.polyhedron(name, True)
    assert [len(i) for _, i in wire.parts] == [per] * faces


def test_teapot_counts():
    solid = teapot.freeglut_teapot(1.0, False)
    assert solid.n_vertices == 32 * 64
    mode, order = solid.batch()
    assert mode == Primitive.TRIANGLES and len(order) == 32 * 49 * 2 * 3
    wire = teapot.freeglut_teapot(1.0, True)
    assert wire.n_vertices == 32 * 100
    assert len(wire.parts) == 32 * 10 * 2 and all(len(i) == 10 for _, i in wire.parts)
    classic = teapot.classic_mesh(7, True)
    assert classic.n_vertices == 32 * 64 and len(classic.parts) == 32 * 7


# --- sample vertices and normals against freeglut's formulas --------------------------

def test_circle_table_is_float32_like_freeglut():
    sint, cost = shapes.circle_table(-7)
    angle = np.float32(2) * np.float32(math.pi) / np.float32(-7)
    for k in range(7):
        assert sint[k] == np.float32(math.sin(float(np.float32(angle * np.float32(k)))))
    assert (sint[7], cost[7]) == (sint[0], cost[0]) == (0.0, 1.0)
    s2, c2 = shapes.circle_table(5, half=True)
    assert (s2[5], c2[5]) == (0.0, -1.0)


def test_sphere_vertices_run_clockwise_from_the_north_pole():
    r, sl, st = 1.5, 8, 4
    g = shapes.sphere(r, sl, st, False)
    assert np.allclose(g.vertices[0], (0, 0, r)) and np.allclose(g.vertices[-1], (0, 0, -r))
    phi = math.pi / st
    # ring 1, slice 1: angle -2 pi / slices (freeglut negates the slice count)
    th = -2 * math.pi / sl
    expect = (math.cos(th) * math.sin(phi), math.sin(th) * math.sin(phi), math.cos(phi))
    assert np.allclose(g.normals[2], expect, atol=1e-6)
    assert np.allclose(g.vertices[2], np.array(expect) * r, atol=1e-6)
    assert np.allclose(np.linalg.norm(g.normals, axis=1), 1.0, atol=1e-6)


def test_cone_normals_and_rings():
    b, h = 1.2, 2.3
    g = shapes.cone(b, h, 9, 3, False)
    cosn, sinn = h / math.hypot(h, b), b / math.hypot(h, b)
    side = g.normals[1 + 9:]
    assert np.allclose(side[:, 2], sinn, atol=1e-6)
    assert np.allclose(np.hypot(side[:, 0], side[:, 1]), cosn, atol=1e-6)
    assert np.allclose(g.normals[:10], (0, 0, -1))
    apex_ring = g.vertices[-9:]
    assert np.allclose(apex_ring[:, :2], 0, atol=1e-6) and np.allclose(apex_ring[:, 2], h, atol=1e-6)


def test_cylinder_caps_and_torus_formula():
    g = shapes.cylinder(1.1, 2.7, 8, 3, False)
    assert np.allclose(g.vertices[-1], (0, 0, 2.7)) and np.allclose(g.normals[-1], (0, 0, 1))
    assert np.allclose(g.vertices[-9:-1, 2], 2.7, atol=1e-6)
    t = shapes.torus(0.4, 1.3, 6, 9, False)
    j, i = 2, 1                                # ring 2, side 1
    psi, phi = 2 * math.pi * j / 9, -2 * math.pi * i / 6
    expect = (math.cos(psi) * (1.3 + math.cos(phi) * 0.4),
              math.sin(psi) * (1.3 + math.cos(phi) * 0.4), math.sin(phi) * 0.4)
    assert np.allclose(t.vertices[j * 6 + i], expect, atol=1e-6)


def test_cube_size_and_polyhedron_tables():
    g = shapes.cube(1.7, False)
    assert np.allclose(np.abs(g.vertices), 0.85)
    assert np.allclose(g.vertices[:4], np.array([[.5, .5, .5], [-.5, .5, .5], [-.5, -.5, .5],
                                                 [.5, -.5, .5]]) * 1.7)
    ico = shapes.polyhedron("icosahedron", False)
    assert np.allclose(np.linalg.norm(ico.vertices, axis=1), 1.0, atol=1e-6)


def test_teapot_lid_knob_bottom_and_texcoords():
    s = 1.3
    g = teapot.freeglut_teapot(s, False)
    lid = g.vertices[3 * 4 * 64: 3 * 4 * 64 + 8]           # patch 3 (lid top), row 0
    assert np.allclose(lid, (0, (3.15 - 1.575) * s / 2, 0), atol=2e-3)
    assert np.allclose(g.normals[3 * 4 * 64: 3 * 4 * 64 + 8], (0, 1, 0))
    bottom = g.normals[5 * 4 * 64: 5 * 4 * 64 + 8]
    assert np.allclose(bottom, (0, -1, 0))
    assert np.allclose(g.vertices[5 * 4 * 64], (0, -1.575 * s / 2, 0), atol=1e-6)
    r, c = np.divmod(np.arange(64), 8)
    assert np.allclose(g.texcoords[:64], np.stack([r / 7, c / 7], 1))
    assert np.allclose(g.texcoords[64 * 31:], g.texcoords[:64])
    assert np.allclose(np.linalg.norm(g.normals, axis=1), 1.0, atol=1e-5)


@pytest.mark.parametrize("which", ["freeglut", "classic"])
def test_teapot_outside_winds_clockwise(which):
    if which == "freeglut":
        g = teapot.freeglut_teapot(1.0, False)
        normals = g.normals
    else:
        g = teapot.classic_mesh(7, True)
        normals = g.normals
    mode, order = g.batch()
    tri = g.vertices[order].reshape(-1, 3, 3).astype(np.float64)
    n = normals[order].reshape(-1, 3, 3).mean(axis=1)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    dots = np.einsum("ij,ij->i", cross, n)
    big = np.abs(dots) > 1e-6
    assert np.mean(dots[big] < 0) > 0.99


# --- bad input behaves as freeglut ---------------------------------------------------

@pytest.mark.parametrize("make", [
    lambda: shapes.sphere(1.0, 5, 1, False), lambda: shapes.sphere(1.0, 0, 5, True),
    lambda: shapes.cone(1.0, 1.0, 5, 0, False), lambda: shapes.cylinder(1.0, 1.0, 0, 3, True),
    lambda: shapes.torus(0.2, 1.0, 1, 5, False), lambda: shapes.torus(0.2, 1.0, -3, 5, False)])
def test_degenerate_counts_draw_nothing(make):
    g = make()
    assert g.n_vertices == 0 and g.parts == []


@pytest.mark.parametrize("call", [lambda: G.glutSolidSphere(1.0, -3, 4),
                                  lambda: G.glutWireCone(1.0, 1.0, -3, 2),
                                  lambda: G.glutSolidCylinder(1.0, 1.0, -2, 2)])
def test_negative_slices_are_fatal_like_freeglut(call, capsys):
    texgl.Context(8, 8)
    with pytest.raises(SystemExit) as e:
        call()
    assert e.value.code == 1
    assert "Failed to allocate memory in fghGenerate" in capsys.readouterr().err


def test_negative_radius_mirrors_the_sphere():
    g = shapes.sphere(-1.5, 6, 4, False)
    assert np.allclose(g.vertices, -1.5 * g.normals, atol=1e-6)


# --- drawing on texgl -----------------------------------------------------------------

def test_shapes_draw_and_leave_current_attributes_and_disable_arrays():
    ctx = texgl.Context(32, 32)
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glNormal3f(0.0, 1.0, 0.0)
    GL.glTexCoord2f(0.25, 0.75)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glColor3f(1.0, 0.0, 0.0)
    G.glutSolidTeapot(0.8)
    img = ctx.image()
    assert (img[..., 0] == 255).sum() > 50 and img[..., 1].max() == 0
    assert np.allclose(GL.glGetFloatv(GL.GL_CURRENT_NORMAL), (0, 1, 0))
    assert np.allclose(GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS)[:2], (0.25, 0.75))
    assert not GL.glIsEnabled(GL.GL_VERTEX_ARRAY)


def test_shape_inside_begin_end_is_invalid_operation():
    texgl.Context(8, 8)
    GL.glBegin(GL.GL_TRIANGLES)
    G.glutSolidCube(1.0)
    with pytest.raises(GLError) as e:
        GL.glEnd()
    assert e.value.err == GL.GL_INVALID_OPERATION


def test_classic_numpy_mesh_matches_the_evaluator_path():
    """The NumPy fallback and texgl's evaluators draw the same classic teapot."""
    from texgl.glut import _classic_numpy
    imgs = []
    for use_numpy in (False, True):
        ctx = texgl.Context(48, 48)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glRotatef(31.0, 1, 0, 0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        if use_numpy:
            _classic_numpy(0.9, False)
        else:
            G.glutSolidTeapot(0.9, classic=True)
        assert not GL.glIsEnabled(GL.GL_NORMALIZE) and not GL.glIsEnabled(GL.GL_AUTO_NORMAL)
        imgs.append(ctx.image().astype(int))
    diff = np.abs(imgs[0] - imgs[1]).max(axis=2)
    assert (imgs[0][..., :3].sum(axis=2) > 0).sum() > 300
    assert np.mean(diff > 2) < 0.01


def test_module_switch_selects_the_classic_teapot():
    try:
        G.set_classic_teapot(True)
        from texgl import glut
        assert glut.CLASSIC_TEAPOT
    finally:
        G.set_classic_teapot(False)


# --- windows and the headless main loop ---------------------------------------------------

def test_glut_init_needs_no_display(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    args = G.glutInit(["prog", "-geometry", "40x30+5+6", "-iconic", "rest"])
    assert args == [b"prog", b"rest"]
    assert G.glutGet(G.GLUT_INIT_STATE) == 1
    assert G.glutGet(G.GLUT_INIT_WINDOW_WIDTH) == 40 and G.glutGet(G.GLUT_INIT_WINDOW_X) == 5
    G.glutInitDisplayMode(G.GLUT_RGBA | G.GLUT_DOUBLE | G.GLUT_DEPTH)
    win = G.glutCreateWindow(b"title")
    assert win == 1 and G.glutGetWindow() == 1
    assert (G.glutGet(G.GLUT_WINDOW_WIDTH), G.glutGet(G.GLUT_WINDOW_HEIGHT)) == (40, 30)
    assert G.glutGet(G.GLUT_WINDOW_DOUBLEBUFFER) == 1
    assert G.glutGet(G.GLUT_WINDOW_DEPTH_SIZE) == 32        # no stencil asked: Mesa gives Z32
    ctx = texgl.gl._context.current()
    assert (ctx.width, ctx.height) == (40, 30)
    assert G.glutGet(G.GLUT_ELAPSED_TIME) == 0


def test_default_window_is_300_square_and_window_switching():
    G.glutInit()
    a = G.glutCreateWindow("a")
    G.glutInitWindowSize(20, 10)
    b = G.glutCreateWindow("b")
    assert G.glutGetWindow() == b and G.glutGet(G.GLUT_WINDOW_WIDTH) == 20
    G.glutSetWindow(a)
    assert G.glutGet(G.GLUT_WINDOW_WIDTH) == 300
    G.glutDestroyWindow(a)
    assert G.glutGetWindow() == 0


def test_create_window_before_init_is_fatal():
    with pytest.raises(SystemExit) as e:
        G.glutCreateWindow("x")
    assert e.value.code == 1


def _program(calls, w=24, h=16):
    G.glutInit()
    G.glutInitWindowSize(w, h)
    G.glutCreateWindow("t")
    G.glutSetOption(G.GLUT_ACTION_ON_WINDOW_CLOSE, G.GLUT_ACTION_GLUTMAINLOOP_RETURNS)

    def reshape(width, height):
        calls.append(("reshape", width, height))
        GL.glViewport(0, 0, width, height)

    def display():
        calls.append(("display", G.glutGet(G.GLUT_ELAPSED_TIME)))
        GL.glClearColor(0.0, 1.0, 0.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        G.glutSwapBuffers()

    G.glutReshapeFunc(reshape)
    G.glutDisplayFunc(display)


def test_main_loop_reshape_then_display_and_output(tmp_path, monkeypatch):
    out = tmp_path / "frame.png"
    monkeypatch.setenv("TEXGL_GLUT_OUTPUT", str(out))
    calls = []
    _program(calls)
    G.glutMainLoop()
    assert calls == [("reshape", 24, 16), ("display", 0)]
    from PIL import Image
    img = np.asarray(Image.open(out))
    assert img.shape == (16, 24, 4) and (img[..., :3] == (0, 255, 0)).all()
    assert G.glutGet(G.GLUT_INIT_STATE) == 0            # deinitialised, as freeglut


def test_main_loop_frames_idle_and_timers(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "3")
    calls = []
    _program(calls)
    fired = []

    def timer(value):
        fired.append((value, G.glutGet(G.GLUT_ELAPSED_TIME)))
        G.glutPostRedisplay()

    G.glutTimerFunc(100, timer, 7)
    G.glutTimerFunc(50, timer, 5)
    G.glutMainLoop()
    assert [c[0] for c in calls] == ["reshape", "display", "display", "display"]
    assert fired == [(5, 50), (7, 100)]                  # due order, virtual clock
    assert [c[1] for c in calls[1:]] == [0, 50, 100]


def test_idle_posting_redisplay_is_bounded(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "4")
    calls = []
    _program(calls)
    G.glutIdleFunc(G.glutPostRedisplay)
    G.glutMainLoop()
    assert sum(c[0] == "display" for c in calls) == 4


def test_leave_main_loop_and_default_action_exits(monkeypatch):
    monkeypatch.setenv("TEXGL_GLUT_FRAMES", "50")
    calls = []
    _program(calls)
    G.glutSetOption(G.GLUT_ACTION_ON_WINDOW_CLOSE, G.GLUT_ACTION_EXIT)
    closed = []
    G.glutCloseFunc(lambda: closed.append(True))
    G.glutIdleFunc(lambda: (G.glutPostRedisplay(), len(calls) > 3 and G.glutLeaveMainLoop()))
    with pytest.raises(SystemExit) as e:
        G.glutMainLoop()
    assert e.value.code == 0 and closed == [True]
    assert 3 <= sum(c[0] == "display" for c in calls) < 50


def test_missing_display_callback_is_fatal():
    G.glutInit()
    G.glutCreateWindow("no display func")
    with pytest.raises(SystemExit) as e:
        G.glutMainLoop()
    assert e.value.code == 1


def test_texgl_run_serves_opengl_glut(tmp_path):
    """A classic PyOpenGL GLUT program runs under ``texgl run`` and leaves its frame."""
    from texgl.cli import main
    prog = tmp_path / "prog.py"
    prog.write_text(textwrap.dedent("""
        import sys
        from OpenGL.GL import *
        from OpenGL.GLUT import *

        def display():
            glClearColor(0.0, 0.0, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glColor3f(1.0, 1.0, 0.0)
            glutSolidSphere(0.8, 12, 8)
            glutSwapBuffers()

        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
        glutInitWindowSize(32, 32)
        glutCreateWindow(b"sphere")
        glutDisplayFunc(display)
        glutMainLoop()
    """))
    out = tmp_path / "sphere.png"
    old = dict(os.environ)
    os.environ["TEXGL_GLUT_OUTPUT"] = str(out)
    try:
        assert main(["run", str(prog)]) == 0          # freeglut's exit(0) on close
    finally:
        os.environ.clear()
        os.environ.update(old)
    from PIL import Image
    img = np.asarray(Image.open(out))
    assert img[16, 16, :3].tolist() == [255, 255, 0] and img[0, 0, :3].tolist() == [0, 0, 0]
