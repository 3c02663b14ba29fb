"""GLUT stroke fonts (freeglut's fg_font.c semantics; the scene glut_stroke_fonts
compares the drawing with freeglut itself)."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.GLUT import *  # noqa: F403
from texgl.glut import stroke_data


def test_metrics_are_freeglut_s():
    roman = stroke_data.FONTS["GLUT_STROKE_ROMAN"][1]
    assert glutStrokeHeight(GLUT_STROKE_ROMAN) == pytest.approx(152.381)
    assert glutStrokeWidthf(GLUT_STROKE_ROMAN, ord("A")) == roman[65][0]
    assert glutStrokeWidth(GLUT_STROKE_ROMAN, "A") == int(roman[65][0] + 0.5)
    assert glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, "i") == glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, "W")
    two = roman[ord("a")][0] + roman[ord("b")][0]
    assert glutStrokeLengthf(GLUT_STROKE_ROMAN, b"ab\na") == pytest.approx(two)
    assert glutStrokeLength(GLUT_STROKE_ROMAN, b"") == 0
    assert glutStrokeWidth(GLUT_STROKE_ROMAN, 200) == 0          # past the 128 codes


def test_a_character_is_line_strips_then_a_translation():
    texgl.Context(8, 8)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glutStrokeCharacter(GLUT_STROKE_ROMAN, ord("H"))
    m = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).reshape(4, 4)
    assert m[3, 0] == pytest.approx(glutStrokeWidthf(GLUT_STROKE_ROMAN, ord("H")))
    glLoadIdentity()
    glutStrokeString(GLUT_STROKE_ROMAN, b"Hi\nx")
    m = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).reshape(4, 4)
    assert m[3, 0] == pytest.approx(glutStrokeWidthf(GLUT_STROKE_ROMAN, ord("x")))
    assert m[3, 1] == pytest.approx(-152.381)


def test_strokes_record_into_display_lists_and_draw():
    ctx = texgl.Context(64, 64)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 400, -50, 350, -1, 1)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, "OK")
    glEndList()
    assert not ctx.image()[..., 0].any()
    glCallList(lst)
    assert ctx.image()[..., 0].any()


def test_an_unknown_font_warns_like_freeglut(capsys):
    texgl.Context(4, 4)
    glutStrokeCharacter(GLUT_BITMAP_8_BY_13, 65)
    assert "stroke font" in capsys.readouterr().err
