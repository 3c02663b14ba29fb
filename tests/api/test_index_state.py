"""Colour-index and multisample state of an RGBA context, glIndexPointer, glGetPointerv.

Values as Mesa 22.3 (OSMesa, softpipe) reports them for the same calls:
glIndexf(3.5) -> GL_CURRENT_INDEX 3.5, glClearIndex(2) -> GL_INDEX_CLEAR_VALUE
2, glIndexMask(5) -> GL_INDEX_WRITEMASK 5, GL_RGBA_MODE true, GL_INDEX_MODE
false, GL_INDEX_BITS 0, glSampleCoverage(0.5, GL_TRUE) -> 0.5 / true,
GL_SAMPLE_BUFFERS 0, all without errors.  In RGBA mode none of it changes
the image (spec 2.7, 4.2.2, 4.2.3; 3.2.1 for multisample with no sample
buffers), which the last test checks.
"""

import ctypes

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


@pytest.fixture(autouse=True)
def ctx():
    return texgl.Context(16, 16)


def test_index_values_are_kept_and_queried():
    assert glGetFloatv(GL_CURRENT_INDEX) == 1.0
    glIndexf(3.5)
    assert glGetFloatv(GL_CURRENT_INDEX) == 3.5
    glIndexubv([7])
    assert glGetFloatv(GL_CURRENT_INDEX) == 7.0
    glClearIndex(2.0)
    assert glGetFloatv(GL_INDEX_CLEAR_VALUE) == 2.0
    glIndexMask(5)
    assert glGetIntegerv(GL_INDEX_WRITEMASK) == 5
    assert glGetBooleanv(GL_RGBA_MODE) and not glGetBooleanv(GL_INDEX_MODE)
    assert glGetIntegerv(GL_INDEX_BITS) == 0


def test_index_state_is_saved_by_push_attrib():
    glIndexf(4)
    glClearIndex(3)
    mask = glGetIntegerv(GL_INDEX_WRITEMASK)
    glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT)
    glIndexf(9)
    glClearIndex(8)
    glIndexMask(1)
    glPopAttrib()
    assert glGetFloatv(GL_CURRENT_INDEX) == 4.0
    assert glGetFloatv(GL_INDEX_CLEAR_VALUE) == 3.0
    assert glGetIntegerv(GL_INDEX_WRITEMASK) == mask != 1


def test_sample_coverage_is_kept_and_clamped():
    glSampleCoverage(0.5, GL_TRUE)
    assert glGetFloatv(GL_SAMPLE_COVERAGE_VALUE) == 0.5
    assert glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT)
    glSampleCoverage(2.0, GL_FALSE)
    assert glGetFloatv(GL_SAMPLE_COVERAGE_VALUE) == 1.0
    assert glGetIntegerv(GL_SAMPLE_BUFFERS) == 0 and glGetIntegerv(GL_SAMPLES) == 0
    assert glIsEnabled(GL_MULTISAMPLE)            # initially TRUE (spec table 6.x)
    glPushAttrib(GL_MULTISAMPLE_BIT)
    glSampleCoverage(0.25, GL_FALSE)
    glPopAttrib()
    assert glGetFloatv(GL_SAMPLE_COVERAGE_VALUE) == 1.0


def test_index_pointer_and_get_pointerv():
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) is None
    verts = np.zeros((4, 3), np.float32)
    glVertexPointer(3, GL_FLOAT, 0, verts)
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) == verts.ctypes.data
    idx = (ctypes.c_float * 4)()
    glIndexPointer(GL_FLOAT, 0, idx)
    assert glGetPointerv(GL_INDEX_ARRAY_POINTER) == ctypes.addressof(idx)
    assert glGetIntegerv(GL_INDEX_ARRAY_TYPE) == GL_FLOAT
    glEnableClientState(GL_INDEX_ARRAY)
    assert glIsEnabled(GL_INDEX_ARRAY)
    buf = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, buf)
    glBufferData(GL_ARRAY_BUFFER, 64, None, GL_STATIC_DRAW)
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ctypes.c_void_p(16))
    assert glGetPointerv(GL_COLOR_ARRAY_POINTER) == 16
    sel = glSelectBuffer(8)
    assert glGetPointerv(GL_SELECTION_BUFFER_POINTER) is not None
    with pytest.raises(GLError) as e:
        glGetPointerv(GL_VERTEX_ARRAY)
    assert e.value.err == GL_INVALID_ENUM
    with pytest.raises(GLError) as e:
        glIndexPointer(GL_UNSIGNED_SHORT, 0, idx)      # not an index array type
    assert e.value.err == GL_INVALID_ENUM
    assert glGetIntegerv(GL_INDEX_ARRAY_TYPE) == GL_FLOAT


def test_bad_arguments_name_themselves():
    with pytest.raises(TypeError, match="glIndexf"):
        glIndexf("red")
    with pytest.raises(TypeError, match="glClearIndex"):
        glClearIndex(None)
    with pytest.raises(TypeError, match="glSampleCoverage"):
        glSampleCoverage("half", GL_FALSE)
    glBegin(GL_POINTS)
    glIndexf(2)                                       # allowed between glBegin and glEnd
    glEnd()
    glBegin(GL_POINTS)
    glClearIndex(1)                                   # not allowed: INVALID_OPERATION at glEnd
    with pytest.raises(GLError) as e:
        glEnd()
    assert e.value.err == GL_INVALID_OPERATION
    assert glGetFloatv(GL_INDEX_CLEAR_VALUE) == 0.0


def test_index_and_multisample_state_do_not_change_the_image():
    def frame(setup):
        texgl.Context(16, 16)
        setup()
        glClearColor(0.2, 0.3, 0.4, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0.5, 0)
        glVertex2f(-1, -1)
        glVertex2f(1, -1)
        glVertex2f(0, 1)
        glEnd()
        return texgl.current_context().image() if hasattr(texgl, "current_context") else \
            np.frombuffer(glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)

    plain = frame(lambda: None)

    def index_setup():
        glIndexf(5)
        glClearIndex(3)
        glIndexMask(0)
        glSampleCoverage(0.0, GL_TRUE)
        glEnable(GL_SAMPLE_COVERAGE)
        glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE)
        glEnableClientState(GL_INDEX_ARRAY)
    assert np.array_equal(frame(index_setup), plain)
