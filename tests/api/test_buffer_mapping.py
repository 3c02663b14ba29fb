"""glMapBuffer, glUnmapBuffer, glGetBufferPointerv (spec 2.9, GL 1.5)."""

import ctypes

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _buffer(data):
    b = glGenBuffers(1)
    glBindBuffer(GL_ARRAY_BUFFER, b)
    glBufferData(GL_ARRAY_BUFFER, np.asarray(data, np.float32), GL_DYNAMIC_DRAW)
    return b


def test_a_mapped_buffer_is_its_store_by_address_and_as_numpy():
    texgl.Context(4, 4)
    _buffer([0, 0, 0, 0])
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)
    assert isinstance(p, int) and p.array.dtype == np.uint8 and p.array.size == 16
    (ctypes.c_float * 4).from_address(p)[0] = 1.5          # PyOpenGL programs' way
    p.array.view(np.float32)[1] = 2.5                        # texgl's numpy view
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED) == 1
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS) == GL_READ_WRITE
    assert glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER) == p
    assert glUnmapBuffer(GL_ARRAY_BUFFER)
    assert glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER) is None
    got = np.frombuffer(glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16), np.float32)
    assert got.tolist() == [1.5, 2.5, 0.0, 0.0]


def test_vertices_written_through_the_mapping_are_drawn():
    ctx = texgl.Context(8, 8)
    _buffer(np.zeros(8))
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)
    p.array.view(np.float32)[:] = [-1, -1, 1, -1, 1, 1, -1, 1]
    glUnmapBuffer(GL_ARRAY_BUFFER)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, None)
    glDrawArrays(GL_QUADS, 0, 4)
    assert (ctx.image()[..., 0] == 255).all()


def test_read_only_mappings_cannot_be_written():
    texgl.Context(4, 4)
    _buffer([1, 2])
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY)
    assert p.array.view(np.float32).tolist() == [1.0, 2.0]
    with pytest.raises(ValueError):
        p.array[0] = 7


def test_errors_while_mapped_and_unmapped():
    texgl.Context(4, 4)
    _buffer([1, 2])

    def err(call):
        with pytest.raises(GLError) as e:
            call()
        return e.value.err
    assert err(lambda: glUnmapBuffer(GL_ARRAY_BUFFER)) == GL_INVALID_OPERATION
    assert err(lambda: glMapBuffer(GL_ARRAY_BUFFER, GL_RGBA)) == GL_INVALID_ENUM
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)
    assert err(lambda: glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE)) == GL_INVALID_OPERATION
    assert err(lambda: glBufferSubData(GL_ARRAY_BUFFER, 0, np.zeros(1, np.float32))) \
        == GL_INVALID_OPERATION
    assert err(lambda: glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4)) == GL_INVALID_OPERATION
    assert err(lambda: glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE)) == GL_INVALID_ENUM
    glBufferData(GL_ARRAY_BUFFER, 8, None, GL_STATIC_DRAW)   # new data unmaps
    assert glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED) == 0
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    assert err(lambda: glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY)) == GL_INVALID_OPERATION
