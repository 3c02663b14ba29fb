"""Small GLUT programs the CLI tests run with ``texgl run`` and ``texgl view``.

Each is PyOpenGL source (``from OpenGL.GL import *``) written to a file by
:func:`write`; they print what their callbacks receive, one line each, so the
tests can check the calls as well as the frames.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

#: A texture-filter toggle, as course programs have: 'l' switches GL_NEAREST /
#: GL_LINEAR on a magnified 4x4 checker; a left click moves a marker; the right
#: button has a menu (1: red clear colour, 2: blue); 'f' goes full screen; every
#: callback is logged.
FILTER_TOGGLE = r'''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

state = {"linear": False, "marker": None, "clear": (0.1, 0.1, 0.1)}

def log(*a):
    print(*a, flush=True)

def display():
    glClearColor(*state["clear"], 1)
    glClear(GL_COLOR_BUFFER_BIT)
    f = GL_LINEAR if state["linear"] else GL_NEAREST
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord2f(s, t); glVertex2f(s * 1.6 - 0.8, t * 1.6 - 0.8)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    if state["marker"]:
        x, y = state["marker"]
        w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
        glColor3f(1, 1, 0)
        glPointSize(5)
        glBegin(GL_POINTS); glVertex2f(2 * (x + 0.5) / w - 1, 1 - 2 * (y + 0.5) / h); glEnd()
        glColor3f(1, 1, 1)
    glutSwapBuffers()

def reshape(w, h):
    log("reshape", w, h)
    glViewport(0, 0, w, h)

def keyboard(key, x, y):
    log("keyboard", repr(key), x, y, glutGetModifiers())
    if key == b"l":
        state["linear"] = not state["linear"]
        glutSetWindowTitle(b"filter linear" if state["linear"] else b"filter nearest")
    elif key == b"f":
        glutFullScreen()
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()

def keyboard_up(key, x, y):
    log("keyboard_up", repr(key), x, y)

def special(key, x, y):
    log("special", key, x, y, glutGetModifiers())

def special_up(key, x, y):
    log("special_up", key, x, y)

def mouse(button, st, x, y):
    log("mouse", button, st, x, y, glutGetModifiers())
    if button == GLUT_LEFT_BUTTON and st == GLUT_DOWN:
        state["marker"] = (x, y)
        glutPostRedisplay()

def motion(x, y):
    log("motion", x, y)

def passive(x, y):
    log("passive", x, y)

def entry(st):
    log("entry", st)

def visibility(v):
    log("visibility", v)

def menu(value):
    log("menu", value, glutGetWindow())
    state["clear"] = (0.6, 0.1, 0.1) if value == 1 else (0.1, 0.1, 0.6)
    return 0

glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(96, 64)
glutCreateWindow(b"filter nearest")
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
pix = bytes(v for i in range(16) for v in ((230, 40, 40) if (i // 4 + i % 4) % 2 else (40, 200, 240)))
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, pix)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutKeyboardUpFunc(keyboard_up)
glutSpecialFunc(special)
glutSpecialUpFunc(special_up)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutPassiveMotionFunc(passive)
glutEntryFunc(entry)
glutVisibilityFunc(visibility)
glutCreateMenu(menu)
glutAddMenuEntry(b"red", 1)
glutAddMenuEntry(b"blue", 2)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
'''

#: An animation on a timer: a square moves 1 px per 100 ms of GLUT_ELAPSED_TIME.
TIMER_ANIMATION = r'''
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

def display():
    t = glutGet(GLUT_ELAPSED_TIME)
    print("display", t, flush=True)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 1, 1)
    x = (t // 100) % 32
    glRecti(x, 0, x + 4, 4)
    glutSwapBuffers()

def tick(v):
    glutPostRedisplay()
    glutTimerFunc(100, tick, v + 1)

glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
glutInitWindowSize(32, 8)
glutCreateWindow(b"timer")
glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 32, 0, 8, -1, 1)
glMatrixMode(GL_MODELVIEW)
glutDisplayFunc(display)
glutTimerFunc(100, tick, 0)
glutMainLoop()
'''


def write(folder: Path, name: str, source: str) -> Path:
    """Write ``source`` to ``folder/name`` and return the path."""
    path = Path(folder) / name
    path.write_text(textwrap.dedent(source))
    return path
