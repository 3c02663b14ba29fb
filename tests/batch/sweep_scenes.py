"""Sweep functions the batch tests send to Dask workers (pickled by value)."""

import time

import numpy as np

from texgl.GL import (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, GL_LIGHT0,
                      GL_LIGHTING, GL_LINEAR, GL_LUMINANCE, GL_MODELVIEW, GL_NEAREST,
                      GL_PROJECTION, GL_PROXY_TEXTURE_2D, GL_QUADS, GL_RGBA, GL_TEXTURE_2D,
                      GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WIDTH,
                      GL_UNSIGNED_BYTE, glBegin, glBindTexture, glClear, glClearColor, glColor3f,
                      glEnable, glEnd, glGenTextures, glGetTexLevelParameteriv, glLoadIdentity,
                      glMatrixMode, glRotatef, glTexCoord2f, glTexImage2D, glTexParameteri,
                      glTranslatef, glVertex3f)
from texgl.GLU import gluPerspective
from texgl.GLUT import glutSolidTeapot

_CHECKER = ((np.indices((8, 8)).sum(0) % 2) * 255).astype(np.uint8)


def textured_quad(angle, filter="nearest", delay=0.0):
    """A perspective, rotated, checker-textured quad (nearest or linear), then a lit teapot."""
    if delay:
        time.sleep(delay)
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(50, 40 / 32, 0.5, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -3)
    glRotatef(angle, 0.3, 0.2, 1)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, _CHECKER)
    f = {"nearest": GL_NEAREST, "linear": GL_LINEAR}[filter]
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, -1, -1), (3, 0, 1, -1), (3, 3, 1, 1), (0, 3, -1, 1)):
        glTexCoord2f(s, t)
        glVertex3f(x, y, 0)
    glEnd()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColor3f(1, 1, 1)
    glutSolidTeapot(0.4)


def api_quad(renderer, shade):
    """The Pythonic API: asks for a Renderer by naming the parameter."""
    renderer.clear((shade, 0.0, 1.0 - shade, 1.0))
    renderer.draw("triangles", [[-1, -1], [1, -1], [0, 1]], colors=[[1, 1, 0, 1]] * 3)


def proxy_fits(side):
    """Green if a side x side proxy texture fits texgl.config.MAX_ALLOCATION, else red."""
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, side, side, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    fits = int(glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH)) == side
    glClearColor(0.0 if fits else 1.0, 1.0 if fits else 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)


def fails_at(angle, bad=-1):
    """Raises for angle == bad (a failing point), else draws the quad."""
    if angle == bad:
        raise RuntimeError(f"no picture at angle {angle}")
    textured_quad(angle)


def worker_state():
    """(warmed up, kernel cache folder) of the process it runs in."""
    from texgl import _cache
    from texgl.batch import tasks
    return tasks._WARM["done"], str(_cache.numba_cache_dir())
