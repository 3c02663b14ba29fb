"""PyOpenGL call forms, run on PyOpenGL (OSMesa) or on texgl; prints what each call returns.

::

    python tests/api/pyopengl_forms.py pyopengl     # real PyOpenGL on Mesa OSMesa
    python tests/api/pyopengl_forms.py texgl        # texgl.GL

Each entry of :data:`CALLS` is a statement list run in a namespace with
``from OpenGL.GL import *``, ``ctypes`` and ``numpy as np`` (on the texgl
side under ``texgl run``'s import redirect); its last line is an
expression.  The script prints one JSON object: for each call, a description
of the result (type name, dtype, shape, the values) and of the output
argument ``out`` when the call defined one, or the exception type.
tests/api/test_pyopengl_surface.py compares the two sides.
"""

from __future__ import annotations

import json
import os
import sys

#: name -> code.  Each runs on a fresh 8x8 context; ``out`` (if set) is described too.
CALLS = {
    "genTextures_1": "glGenTextures(1)",
    "genTextures_3": "glGenTextures(3)",
    "genTextures_ctypes_out": "out = (GLuint * 2)()\nglGenTextures(2, out)",
    "genTextures_numpy_out": "out = np.zeros(2, np.uint32)\nglGenTextures(2, out)",
    "genLists": "glGenLists(2)",
    "genLists_ctypes_arg": "glGenLists(GLsizei(2))",
    "genBuffers_1": "glGenBuffers(1)",
    "genBuffers_ctypes_out": "out = (GLuint * 2)()\nglGenBuffers(2, out)",
    "genBuffers_numpy_out": "out = np.zeros(3, np.uint32)\nglGenBuffers(3, out)",
    "getFloatv_matrix": "glGetFloatv(GL_MODELVIEW_MATRIX)",
    "getFloatv_scalar": "glGetFloatv(GL_LINE_WIDTH)",
    "getFloatv_ctypes_out": "out = (GLfloat * 16)()\nglGetFloatv(GL_MODELVIEW_MATRIX, out)",
    "getFloatv_numpy_out": "out = np.zeros(4, np.float32)\nglGetFloatv(GL_COLOR_CLEAR_VALUE, out)",
    "getIntegerv_byref": "x = GLint(0)\nglGetIntegerv(GL_MAX_TEXTURE_SIZE, ctypes.byref(x))\nx.value",
    "getIntegerv_viewport": "glGetIntegerv(GL_VIEWPORT)",
    "getIntegerv_scalar": "glGetIntegerv(GL_MATRIX_MODE)",
    "getDoublev_matrix": "glGetDoublev(GL_PROJECTION_MATRIX)",
    "getBooleanv": "glGetBooleanv(GL_DEPTH_TEST)",
    "isEnabled": "glIsEnabled(GL_DEPTH_TEST)",
    "getString": "type(glGetString(GL_VENDOR)).__name__",
    "getError": "glGetError()",
    "light_position_3": "glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3))\nglGetLightfv(GL_LIGHT0, GL_POSITION)",
    "light_ambient_3": "glLightfv(GL_LIGHT0, GL_AMBIENT, [0.5, 0.25, 0.125])\nglGetLightfv(GL_LIGHT0, GL_AMBIENT)",
    "light_ctypes_array": "glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_3(.8, .8, .3))\nglGetLightfv(GL_LIGHT0, GL_DIFFUSE)",
    "light_spot_cutoff": "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, GLfloat(45))\nglGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF)",
    "material_3": "glMaterialfv(GL_FRONT, GL_DIFFUSE, [1, 0, 0])\nglGetMaterialfv(GL_FRONT, GL_DIFFUSE)",
    "material_scalar": "glMaterialfv(GL_FRONT, GL_SHININESS, 50)\nglGetMaterialfv(GL_FRONT, GL_SHININESS)",
    "fog_color_3": "glFogfv(GL_FOG_COLOR, (1, 0, 0))\nglGetFloatv(GL_FOG_COLOR)",
    "texenv_color_3": "glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.5, 0.5, 0.5))\nglGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR)",
    "texenv_mode": "glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE)",
    "bufferData_3arg": ("b = glGenBuffers(1)\nglBindBuffer(GL_ARRAY_BUFFER, b)\n"
                        "glBufferData(GL_ARRAY_BUFFER, np.zeros(4, np.float32), GL_STATIC_DRAW)\n"
                        "glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE)"),
    "bufferData_4arg": ("b = glGenBuffers(1)\nglBindBuffer(GL_ARRAY_BUFFER, b)\n"
                        "glBufferData(GL_ARRAY_BUFFER, 12, None, GL_STATIC_DRAW)\n"
                        "glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE)"),
    "newList_ctypes": ("n = glGenLists(1)\nglNewList(GLuint(n), GL_COMPILE)\nglEndList()\n"
                       "glIsList(n)"),
    "bindTexture_ctypes": ("t = glGenTextures(1)\nglBindTexture(GL_TEXTURE_2D, GLuint(t))\n"
                           "glGetIntegerv(GL_TEXTURE_BINDING_2D) == t"),
    "color_ctypes_scalar": "glColor3f(GLfloat(1), GLfloat(0.5), 0)\nglGetFloatv(GL_CURRENT_COLOR)",
    "loadMatrix_ctypes": ("glLoadMatrixd((GLdouble * 16)(2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1))\n"
                          "glGetDoublev(GL_MODELVIEW_MATRIX)"),
    "multMatrix_numpy": "glMultMatrixf(np.eye(4, dtype=np.float32) * 3)\nglGetFloatv(GL_MODELVIEW_MATRIX)",
    "getClipPlane": "glClipPlane(GL_CLIP_PLANE0, (1, 0, 0, 0.5))\nglGetClipPlane(GL_CLIP_PLANE0)",
    "getTexParameter": "glBindTexture(GL_TEXTURE_2D, glGenTextures(1))\nglGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER)",
    "getTexLevelParameter": ("glBindTexture(GL_TEXTURE_2D, glGenTextures(1))\n"
                             "glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))\n"
                             "glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH)"),
    "texImage_bytes_readback": ("glBindTexture(GL_TEXTURE_2D, glGenTextures(1))\n"
                                "glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b'\\x01\\x02\\x03')\n"
                                "glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE)"),
    "readPixels_bytes": "glClearColor(1, 0, 0, 1)\nglClear(GL_COLOR_BUFFER_BIT)\nglReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)",
    "readPixels_float": "glReadPixels(0, 0, 1, 1, GL_RGB, GL_FLOAT)",
    "activeTextureARB": ("from OpenGL.GL.ARB.multitexture import *\n"
                         "glActiveTextureARB(GL_TEXTURE1_ARB)\nglGetIntegerv(GL_ACTIVE_TEXTURE_ARB)"),
    "multisample_arb_constant": "from OpenGL.GL.ARB.multisample import *\nint(GL_MULTISAMPLE_ARB)",
    "vbo_arb": ("from OpenGL.GL.ARB.vertex_buffer_object import *\nb = glGenBuffersARB(1)\n"
                "glBindBufferARB(GL_ARRAY_BUFFER_ARB, b)\n"
                "glBufferDataARB(GL_ARRAY_BUFFER_ARB, np.zeros(6, np.float32), GL_STATIC_DRAW_ARB)\n"
                "glGetBufferParameterivARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB)"),
    "type_names": "[GLfloat.__name__, GLuint.__name__, GLint.__name__, GLdouble.__name__, "
                  "GLubyte.__name__, GLboolean.__name__, GLsizei.__name__, GLenum.__name__, "
                  "GLshort.__name__, GLbyte.__name__, GLushort.__name__, GLclampf.__name__, "
                  "GLbitfield.__name__, ctypes.sizeof(GLfloat_3), ctypes.sizeof(GLdouble_4)]",
}


def describe(v):
    """A JSON-able description of a value: type, dtype, shape and the values."""
    import ctypes

    import numpy as np
    if isinstance(v, np.ndarray):
        return {"type": "ndarray", "dtype": str(v.dtype), "shape": list(v.shape),
                "values": np.round(v.astype(np.float64), 5).reshape(-1).tolist()}
    if isinstance(v, np.generic):
        return {"type": type(v).__name__, "values": [round(float(v), 5)]}
    if isinstance(v, ctypes.Array):
        return {"type": "ctypes.Array", "elem": v._type_.__name__,
                "values": [round(float(x), 5) for x in v]}
    if isinstance(v, (bytes, bytearray)):
        return {"type": type(v).__name__, "values": list(v)}
    if isinstance(v, bool) or v is None or isinstance(v, (int, float, str)):
        return {"type": type(v).__name__, "values": v if not isinstance(v, float) else round(v, 5)}
    if isinstance(v, list):
        return {"type": "list", "values": [describe(x) for x in v]}
    return {"type": type(v).__name__}


def _context(side: str):
    if side == "pyopengl":
        os.environ["PYOPENGL_PLATFORM"] = "osmesa"
        os.environ.setdefault("GALLIUM_DRIVER", "softpipe")
        from OpenGL import GL, arrays, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((8, 8, 4))
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 8, 8)
        return (ctx, buf)
    # texgl as ``texgl run`` serves it: OpenGL.GL and OpenGL.GL.ARB.* are texgl's.
    import texgl
    from texgl.cli import install_opengl_redirect
    install_opengl_redirect()
    return texgl.Context(8, 8)


def run(side: str) -> dict:
    import ctypes

    import numpy as np
    _keep = _context(side)
    out = {}
    for name, code in CALLS.items():
        # A module name: PyOpenGL looks up handlers by the __module__ of ctypes array types.
        ns = {"ctypes": ctypes, "np": np, "__name__": "pyopengl_forms_call"}
        exec("from OpenGL.GL import *", ns)  # noqa: S102
        lines = code.split("\n")
        try:
            exec("\n".join(lines[:-1]), ns)  # noqa: S102
            value = eval(lines[-1], ns)  # noqa: S307
            entry = {"result": describe(value)}
            if "out" in ns:
                entry["out"] = describe(ns["out"])
                entry["returns_out"] = value is ns["out"]
        except Exception as e:  # noqa: BLE001  (the exception type is the observation)
            entry = {"exception": type(e).__name__}
        out[name] = entry
        # Leave no state behind for the next call.
        ns["glBindTexture"](ns["GL_TEXTURE_2D"], 0)
        ns["glBindBuffer"](ns["GL_ARRAY_BUFFER"], 0)
        ns["glMatrixMode"](ns["GL_MODELVIEW"])
        ns["glLoadIdentity"]()
        ns["glActiveTexture"](ns["GL_TEXTURE0"])
        while ns["glGetError"]():
            pass
    return out


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "texgl":
        sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[2]))
    print(json.dumps(run(sys.argv[1])))
