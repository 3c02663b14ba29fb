"""The imaging subset (GL_ARB_imaging) is absent, as it is in Mesa.

Mesa 22 on this machine (OSMesa, softpipe) does not list GL_ARB_imaging;
PyOpenGL's glConvolutionFilter2D, glHistogram, glMinmax and glColorTable are
null functions there, and glMatrixMode(GL_COLOR), glEnable(GL_HISTOGRAM) and
glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, ...) set GL_INVALID_ENUM.
texgl behaves the same, so a program that checks for the extension takes the
same path on both.
"""

import pytest

import texgl
from texgl import GL
from texgl.errors import GLError, NullFunctionError


@pytest.fixture(autouse=True)
def ctx():
    return texgl.Context(8, 8)


@pytest.mark.parametrize("name", ["glConvolutionFilter2D", "glHistogram", "glMinmax",
                                  "glColorTable", "glSeparableFilter2D", "glHistogramEXT",
                                  "glColorTableSGI"])
def test_imaging_entry_points_are_null_functions(name):
    fn = getattr(GL, name)
    assert not fn
    with pytest.raises(NullFunctionError, match=name):
        fn(1, 2, 3)
    assert GL.glGetError() == GL.GL_NO_ERROR


def test_extension_string_does_not_list_imaging():
    assert b"GL_ARB_imaging" not in GL.glGetString(GL.GL_EXTENSIONS)


@pytest.mark.parametrize("call", [
    lambda: GL.glMatrixMode(GL.GL_COLOR),
    lambda: GL.glEnable(GL.GL_HISTOGRAM),
    lambda: GL.glEnable(GL.GL_CONVOLUTION_2D),
    lambda: GL.glEnable(GL.GL_COLOR_TABLE),
    lambda: GL.glPixelTransferf(GL.GL_POST_COLOR_MATRIX_RED_SCALE, 2.0),
    lambda: GL.glPixelTransferf(GL.GL_POST_CONVOLUTION_RED_SCALE, 2.0),
    lambda: GL.glGetFloatv(GL.GL_COLOR_MATRIX),
])
def test_imaging_enums_are_invalid(call):
    with pytest.raises(GLError) as e:
        call()
    assert e.value.err == GL.GL_INVALID_ENUM
    assert GL.glGetInteger(GL.GL_MATRIX_MODE) == GL.GL_MODELVIEW
