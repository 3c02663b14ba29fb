"""Fixtures of the CLI tests: a clean GLUT state and no run variables from outside."""

from __future__ import annotations

import pytest

RUN_VARIABLES = ("TEXGL_GLUT_FRAMES", "TEXGL_GLUT_FPS", "TEXGL_GLUT_FRAME_MS", "TEXGL_GLUT_SIZE",
                 "TEXGL_GLUT_KEYS", "TEXGL_GLUT_OUTPUT", "TEXGL_GLUT_KEEP_ALPHA")


@pytest.fixture(autouse=True)
def _clean_run(monkeypatch):
    from texgl.glut import runconfig, window
    for var in RUN_VARIABLES:
        monkeypatch.delenv(var, raising=False)
    window.reset()
    runconfig.install(None)
    yield
    window.reset()
    runconfig.install(None)
