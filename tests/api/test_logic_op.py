"""glLogicOp and GL_COLOR_LOGIC_OP (spec 4.1.10, table 4.3).

Each operation is checked on one pixel against its bitwise definition on the
8-bit codes of source and destination; the Mesa scenes logic_op_* compare
whole images with softpipe.
"""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError

_TABLE = {  # spec table 4.3: s = source code, d = destination code
    "CLEAR": lambda s, d: 0, "AND": lambda s, d: s & d, "AND_REVERSE": lambda s, d: s & ~d,
    "COPY": lambda s, d: s, "AND_INVERTED": lambda s, d: ~s & d, "NOOP": lambda s, d: d,
    "XOR": lambda s, d: s ^ d, "OR": lambda s, d: s | d, "NOR": lambda s, d: ~(s | d),
    "EQUIV": lambda s, d: ~(s ^ d), "INVERT": lambda s, d: ~d, "OR_REVERSE": lambda s, d: s | ~d,
    "COPY_INVERTED": lambda s, d: ~s, "OR_INVERTED": lambda s, d: ~s | d,
    "NAND": lambda s, d: ~(s & d), "SET": lambda s, d: 0xFF,
}
SRC = (200, 17, 96, 255)
DST = (51, 170, 204, 128)


@pytest.mark.parametrize("name", list(_TABLE))
def test_each_operation_is_its_bitwise_definition(name):
    ctx = texgl.Context(4, 4)
    glClearColor(*(c / 255 for c in DST))
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(getattr(texgl.GL, "GL_" + name))
    glColor4ub(*SRC)
    glRectf(-1, -1, 1, 1)
    want = tuple(_TABLE[name](s, d) & 0xFF for s, d in zip(SRC, DST))
    assert tuple(ctx.image()[1, 1]) == want


def test_logic_op_replaces_blending_and_keeps_the_colour_mask():
    ctx = texgl.Context(4, 4)
    glClearColor(*(c / 255 for c in DST))
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColorMask(True, False, True, False)
    glColor4ub(*SRC)
    glRectf(-1, -1, 1, 1)
    assert tuple(ctx.image()[1, 1]) == (SRC[0] ^ DST[0], DST[1], SRC[2] ^ DST[2], DST[3])
    glDisable(GL_COLOR_LOGIC_OP)
    glColorMask(True, True, True, True)
    glRectf(-1, -1, 1, 1)                       # blending again: ONE, ONE adds
    assert tuple(ctx.image()[1, 1])[0] == 255


def test_state_queries_errors_and_attribute_stack():
    texgl.Context(4, 4)
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_COPY
    assert not glIsEnabled(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    with pytest.raises(GLError) as e:
        glLogicOp(GL_ZERO)
    assert e.value.err == GL_INVALID_ENUM
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_XOR          # unchanged by the error
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_NAND)
    glPopAttrib()
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_XOR and not glIsEnabled(GL_COLOR_LOGIC_OP)
    glBegin(GL_POINTS)
    glLogicOp(GL_AND)
    with pytest.raises(GLError):
        glEnd()
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_XOR
