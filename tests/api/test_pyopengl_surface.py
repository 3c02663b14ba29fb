"""texgl has PyOpenGL's GL 1.x surface: names, values, call forms and return types.

Derived from PyOpenGL itself (a pinned test dependency): every public name of
``OpenGL.GL`` for GL 1.0-1.5 and of the extension modules folded into GL 1.x
(texgl._gen_surface.EXTENSIONS), of ``OpenGL.GLU`` and ``OpenGL.GLUT``, is
looked up in texgl; the call forms of tests/api/pyopengl_forms.py run on
PyOpenGL (Mesa OSMesa) and on texgl (under ``texgl run``) and must give the
same results and types.
"""

from __future__ import annotations

import ctypes
import importlib
import inspect
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import texgl
from texgl import GL, GLU, GLUT, _gen_surface, _surface
from texgl.cli import opengl_redirect

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]



def _pyopengl():
    import OpenGL.GL as pgl
    return pgl


def _gl1_names() -> dict:
    """name -> PyOpenGL object, for GL 1.0-1.5 and the folded extensions."""
    pgl = _pyopengl()
    out = {}
    for v in _gen_surface.VERSIONS:
        raw = importlib.import_module(f"OpenGL.raw.GL.VERSION.{v}")
        for n in dir(raw):
            if n.startswith(("gl", "GL_")) and hasattr(pgl, n):
                out[n] = getattr(pgl, n)
    for ext in _gen_surface.EXTENSIONS:
        mod = importlib.import_module(f"OpenGL.GL.{ext}")
        for n in dir(mod):
            if n.startswith(("gl", "GL_")) and not n.startswith("glInit"):
                out.setdefault(n, getattr(mod, n))
    return out


def _star(modname: str) -> dict:
    ns: dict = {}
    exec(f"from {modname} import *", ns)  # noqa: S102
    return ns


def _arity_ok(fn, n: int) -> bool:
    try:
        inspect.signature(fn).bind(*range(n))
        return True
    except TypeError:
        return False


def test_every_gl1_name_of_pyopengl_exists_with_its_value_and_arity():
    problems = []
    for name, obj in sorted(_gl1_names().items()):
        if not hasattr(GL, name):
            problems.append(f"{name}: missing")
            continue
        ours = getattr(GL, name)
        if name.startswith("GL_"):
            if not isinstance(obj, int):      # GL_CHAR, GL_VOID_P: type objects in PyOpenGL
                continue
            if int(ours) != int(obj):
                problems.append(f"{name}: {int(ours)} != PyOpenGL's {int(obj)}")
            continue
        if not callable(ours):
            problems.append(f"{name}: not callable")
            continue
        args = _gen_surface._argnames(obj)
        if args is not None and not _arity_ok(ours, len(args)):
            problems.append(f"{name}: does not take PyOpenGL's arguments {args}: "
                            f"{inspect.signature(ours)}")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("modname,mod,prefixes", [
    ("OpenGL.GLU", GLU, ("glu", "GLU_")), ("OpenGL.GLUT", GLUT, ("glut", "GLUT_"))])
def test_every_glu_and_glut_name_of_pyopengl_exists(modname, mod, prefixes):
    problems = []
    for name, obj in sorted(_star(modname).items()):
        if not name.startswith(prefixes) or inspect.ismodule(obj):   # PyOpenGL's submodules
            continue
        if not hasattr(mod, name):
            problems.append(f"{name}: missing")
        elif isinstance(obj, int) and not isinstance(obj, bool):
            if int(getattr(mod, name)) != int(obj):
                problems.append(f"{name}: {int(getattr(mod, name))} != {int(obj)}")
        elif callable(obj) and not callable(getattr(mod, name)):
            problems.append(f"{name}: not callable")
    assert not problems, "\n".join(problems)


def test_ctypes_type_names_are_pyopengls():
    theirs = _star("OpenGL.GL")
    names = [n for n, v in theirs.items() if n.startswith("GL") and not n.startswith("GL_")
             and _gen_surface._ctype(v) is not None]
    assert {"GLfloat", "GLuint", "GLint", "GLdouble", "GLubyte", "GLboolean", "GLsizei",
            "GLenum", "GLfloat_3", "GLdouble_4"} <= set(names)
    for n in names:
        ours, ref = getattr(GL, n), theirs[n]
        assert ctypes.sizeof(ours) == ctypes.sizeof(ref), n
        if issubclass(ref, ctypes.Array):
            assert issubclass(ours, ctypes.Array) and ours._length_ == ref._length_, n
            assert ours._type_ is ref._type_, n
        else:
            assert ours is ref, n


def test_unimplemented_functions_raise_not_implemented_error_naming_them():
    missing = [n for module in ("GL", "GLU", "GLUT")
               for n, st in _surface.status(module).items() if st == "missing"]
    assert "gluNewTess" not in missing
    # GLU NURBS is implemented (texgl/glu/nurbs).
    assert not [n for n in missing if "Nurbs" in n or n in (
        "gluBeginCurve", "gluEndCurve", "gluBeginSurface", "gluEndSurface", "gluBeginTrim",
        "gluEndTrim", "gluPwlCurve", "gluLoadSamplingMatrices")]
    for module, name in [(m, n) for m in ("GL", "GLU", "GLUT")
                         for n, st in _surface.status(m).items() if st == "missing"]:
        fn = getattr({"GL": GL, "GLU": GLU, "GLUT": GLUT}[module], name)
        with pytest.raises(NotImplementedError, match=rf"\b{name}\b"):
            fn(1, 2, 3)


def test_extension_aliases_are_the_core_functions():
    texgl.Context(4, 4)
    assert _surface.status("GL")["glBindTextureEXT"] == "alias"
    t = GL.glGenTexturesEXT(1)
    GL.glBindTextureEXT(GL.GL_TEXTURE_2D, t)
    assert GL.glGetIntegerv(GL.GL_TEXTURE_BINDING_2D) == t
    GL.glActiveTextureARB(GL.GL_TEXTURE1_ARB)
    assert GL.glGetIntegerv(GL.GL_ACTIVE_TEXTURE) == GL.GL_TEXTURE1
    GL.glBlendEquationEXT(GL.GL_FUNC_SUBTRACT_EXT)
    assert GL.glGetIntegerv(GL.GL_BLEND_EQUATION) == GL.GL_FUNC_SUBTRACT


@pytest.mark.parametrize("ext", _gen_surface.EXTENSIONS)
def test_extension_modules_under_texgl_run(ext):
    ref = importlib.import_module(f"OpenGL.GL.{ext}")
    names = [n for n in dir(ref) if n.startswith(("gl", "GL_"))]
    with opengl_redirect():
        mod = importlib.import_module(f"OpenGL.GL.{ext}")
        for n in names:
            assert hasattr(mod, n), f"OpenGL.GL.{ext}.{n} is missing under texgl run"
            if n.startswith("GL_") and isinstance(getattr(ref, n), int):
                assert int(getattr(mod, n)) == int(getattr(ref, n)), n
        init = [n for n in names if n.startswith("glInit")]
        assert init and isinstance(getattr(mod, init[0])(), bool)


def test_star_import_under_texgl_run_gives_ctypes_types_and_pyopengl_helpers():
    with opengl_redirect():
        ns = _star("OpenGL.GL")
        ns_glut = _star("OpenGL.GLUT")
        import OpenGL.constants as consts
        from OpenGL._bytes import as_8_bit
    for n in ("GLfloat", "GLuint", "GLint", "GLdouble", "GLubyte", "GLboolean", "GLsizei",
              "GLenum", "GLshort", "GLclampf", "GLbitfield", "GLfloat_4", "as_8_bit", "ctypes"):
        assert n in ns, n
    assert ns["GLenum"] is ctypes.c_uint and ns["GLsizei"] is ctypes.c_uint  # as PyOpenGL's
    assert ns_glut["sys"] is sys and "GLUT_STROKE_ROMAN" in ns_glut
    assert consts.GLfloat is ctypes.c_float and as_8_bit("x") == b"x"


def test_non_gl1_extension_modules_are_a_clear_import_error():
    with opengl_redirect():
        with pytest.raises(ModuleNotFoundError, match="shader_objects"):
            importlib.import_module("OpenGL.GL.ARB.shader_objects")


def test_generated_surface_files_are_current():
    assert _gen_surface.main(["--check"]) == 0, (
        "texgl/_surface_data.py or docs/pyopengl_surface.md is stale: "
        "run python -m texgl._gen_surface")


# --- call forms and return types, against PyOpenGL on Mesa -------------------------------

@pytest.fixture(scope="module")
def forms():
    """Both sides of tests/api/pyopengl_forms.py (each in a fresh interpreter)."""
    script = HERE / "pyopengl_forms.py"
    out = {}
    for side in ("pyopengl", "texgl"):
        p = subprocess.run([sys.executable, "-W", "ignore", str(script), side], cwd=ROOT,
                           capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, f"{side} side failed:\n{p.stderr[-3000:]}"
        out[side] = json.loads(p.stdout)
    return out


from tests.api.pyopengl_forms import CALLS  # noqa: E402


@pytest.mark.parametrize("name", sorted(CALLS))
def test_call_form_matches_pyopengl(name, forms):
    ref, ours = forms["pyopengl"][name], forms["texgl"][name]
    assert "exception" not in ref, f"the form {name!r} fails on PyOpenGL itself: {ref}"
    assert ours == ref, f"{name}: texgl {ours} vs PyOpenGL {ref}\n{CALLS[name]}"


# --- output arguments, in detail ---------------------------------------------------------

def test_output_argument_forms():
    texgl.Context(4, 4)
    x = ctypes.c_int(0)
    r = GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE, ctypes.byref(x))
    assert x.value == int(GL.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE)) and r._obj is x
    p = (ctypes.c_float * 4)()
    GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, ctypes.cast(p, ctypes.POINTER(ctypes.c_float)))
    GL.glClearColor(0.25, 0.5, 0.75, 1)
    GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, p)
    assert list(p) == [0.25, 0.5, 0.75, 1.0]
    lst = [0, 0]
    assert GL.glGenTextures(2, lst) is lst and lst[0] > 0
    with pytest.raises(ValueError, match="glGetFloatv.*room for 2 values, 16 needed"):
        GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX, np.zeros(2, np.float32))
    with pytest.raises(TypeError, match="glGetFloatv.*output argument"):
        GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX, "nope")
    strided = np.zeros((4, 2), np.float32)[:, 0]
    GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE, strided)
    assert strided.tolist() == [0.25, 0.5, 0.75, 1.0]


def test_buffer_data_forms_and_errors():
    texgl.Context(4, 4)
    b = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, b)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, [1.0, 2.0, 3.0], GL.GL_STATIC_DRAW)   # lists as GLfloat
    assert GL.glGetBufferParameteriv(GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_SIZE) == 12
    GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 4, np.array([9.0], np.float32))
    got = np.frombuffer(GL.glGetBufferSubData(GL.GL_ARRAY_BUFFER, 0, 12), np.float32)
    assert got.tolist() == [1.0, 9.0, 3.0]
    with pytest.raises(TypeError, match="glBufferData expects"):
        GL.glBufferData(GL.GL_ARRAY_BUFFER, b"xx")


def test_short_params_arrays_read_zeros_past_their_end_but_empty_ones_are_errors():
    texgl.Context(4, 4)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 2, 3))
    assert GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_POSITION).tolist() == [1, 2, 3, 0]
    with pytest.raises(ValueError, match="glLightfv"):
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [])
    with pytest.raises(texgl.GLError):
        GL.glFogfv(GL.GL_FOG_COLOR, [])


def test_multi_draw_and_ext_vertex_array_forms_draw_like_the_core_calls():
    quad = np.array([[-1, -1], [1, -1], [-1, 1], [1, -1], [1, 1], [-1, 1]], np.float32)
    a = texgl.Context(8, 8)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, quad)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    GL.glDrawArrays(GL.GL_TRIANGLES, 3, 3)
    expect = a.image()
    b = texgl.Context(8, 8)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointerEXT(2, GL.GL_FLOAT, 0, 6, quad)
    GL.glMultiDrawArrays(GL.GL_TRIANGLES, [0, 3], [3, 3], 2)
    assert np.array_equal(b.image(), expect) and expect[..., 0].min() == 255
    c = texgl.Context(8, 8)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, quad)
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GL.glMultiDrawElements(GL.GL_TRIANGLES, [3, 3], GL.GL_UNSIGNED_INT,
                           [np.array([0, 1, 2], np.uint32), np.array([3, 4, 5], np.uint32)], 2)
    GL.glEndList()
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, quad * 0)      # the list keeps the arrays it saw
    GL.glCallList(lst)
    assert np.array_equal(c.image(), expect)
    with pytest.raises(texgl.GLError):
        GL.glMultiDrawArrays(GL.GL_TRIANGLES, [0], [-1], 1)
    with pytest.raises(ValueError, match="drawcount is 2"):
        GL.glMultiDrawArrays(GL.GL_TRIANGLES, [0], [3], 2)
