"""The ``texgl`` command line: --version, one-line errors with suggestions, help texts, pipes."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import texgl
from texgl.cli import build_parser, main

ROOT = Path(__file__).resolve().parents[2]


def _cli(capsys, *argv):
    try:
        status = main([str(a) for a in argv])
    except SystemExit as e:           # argparse's own errors and --version/--help
        status = e.code
    out, err = capsys.readouterr()
    return status, out, err


def _one_line_error(err: str, command: str) -> str:
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert err.startswith(f"texgl {command}: error: "), err
    return err


def test_version(capsys):
    status, out, _ = _cli(capsys, "--version")
    assert status == 0 and out.startswith(f"texgl {texgl.__version__} (Python ")
    assert "NumPy" in out and "Numba" in out


@pytest.mark.parametrize("name,hint", [
    ("wrap_reapet_nearest", "did you mean 'wrap_repeat_nearest'"),
    ("zzzzqqq", "`texgl list` shows the"),
])
def test_unknown_scene(capsys, name, hint):
    status, out, err = _cli(capsys, "render", name)
    assert status == 2 and out == ""
    assert hint in _one_line_error(err, "render") and f"no scene {name!r}" in err


def test_render_size_and_scale(capsys, tmp_path):
    out = tmp_path / "w.png"
    status, printed, _ = _cli(capsys, "render", "wrap_repeat_nearest", "--size", "40x24",
                              "--scale", "2", "-o", out)
    assert status == 0 and printed.strip() == str(out)
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 80, 4)
    assert np.array_equal(img[::2, ::2], img[1::2, 1::2])      # nearest-neighbour enlargement


@pytest.mark.parametrize("argv,message", [
    (("--size", "40"), "argument --size: '40' is not a size (expected WIDTHxHEIGHT"),
    (("--size", "0x10"), "argument --size: 0x10: width and height must be 1..16384"),
    (("--scale", "0"), "argument --scale: 0: the scale factor must be 1..64"),
    (("--scale", "two"), "argument --scale: 'two' is not an integer"),
])
def test_bad_render_sizes_and_scales(capsys, argv, message):
    status, _, err = _cli(capsys, "render", "wrap_repeat_nearest", *argv)
    assert status == 2 and message in err and "Traceback" not in err


def test_bad_render_outputs(capsys, tmp_path):
    status, _, err = _cli(capsys, "render", "wrap_repeat_nearest", "-o", tmp_path / "x.jpg")
    assert status == 2 and "texgl writes PNG files; name it" in _one_line_error(err, "render")
    status, _, err = _cli(capsys, "render", "wrap_repeat_nearest", "-o", tmp_path / "no" / "x.png")
    assert status == 2 and "does not exist" in _one_line_error(err, "render")


def test_list_tag_errors_suggest(capsys):
    status, _, err = _cli(capsys, "list", "--tag", "mipmaps")
    assert status == 2 and "did you mean 'mipmap'" in _one_line_error(err, "list")


def _list_into_a_closed_pipe(root: Path) -> subprocess.CompletedProcess:
    """``texgl list -v`` whose reader has gone before the first write (``| head`` at its worst)."""
    env = dict(os.environ, PYTHONPATH=str(root))
    p = subprocess.Popen([sys.executable, "-m", "texgl.cli", "list", "-v"], cwd=root, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()                    # the reader is gone before texgl has imported
    err = p.stderr.read().decode()
    p.wait(timeout=120)
    return subprocess.CompletedProcess(p.args, p.returncode, "", err)


def test_list_is_safe_in_a_pipe():
    p = _list_into_a_closed_pipe(ROOT)
    assert "BrokenPipeError" not in p.stderr and "Traceback" not in p.stderr, p.stderr
    assert p.returncode == 0


def test_run_missing_files_and_directories(capsys, tmp_path):
    (tmp_path / "lesson7.py").write_text("pass\n")
    status, _, err = _cli(capsys, "run", tmp_path / "lesson_7.py")
    assert status == 2 and "did you mean 'lesson7.py'" in _one_line_error(err, "run")
    status, _, err = _cli(capsys, "run", tmp_path)
    assert status == 2 and "is a directory: give the program's .py file (e.g." in err


@pytest.mark.parametrize("source,message,code", [
    ("def f(:\n    pass\n", "is not valid Python: invalid syntax (line 1)", 1),
    ("import OpenGL.GL.shaders\n", "needs OpenGL.GL.shaders: OpenGL.GL.shaders is not provided", 1),
    ("import not_a_module_xyz\n", "needs the module 'not_a_module_xyz', which is not installed", 1),
    ("def go():\n    return 1 / 0\ngo()\n",
     "failed: ZeroDivisionError: division by zero (prog.py, line 2, in go); --traceback", 1),
])
def test_bad_programs_are_one_line_errors(capsys, tmp_path, source, message, code):
    prog = tmp_path / "prog.py"
    prog.write_text(source)
    status, _, err = _cli(capsys, "run", prog)
    assert status == code and message in _one_line_error(err, "run")


def test_binary_files_are_not_programs(capsys, tmp_path):
    prog = tmp_path / "img.py"
    prog.write_bytes(b"\x89PNG\r\n\x1a\n\0\0\0")
    status, _, err = _cli(capsys, "run", prog)
    assert status == 2 and "is not a Python program (it is a binary file)" in err


def test_traceback_option_shows_the_traceback(capsys, tmp_path):
    prog = tmp_path / "prog.py"
    prog.write_text("raise KeyError('k')\n")
    status, _, err = _cli(capsys, "run", "--traceback", prog)
    assert status == 1 and "Traceback (most recent call last)" in err and "KeyError: 'k'" in err


def test_view_without_a_display_points_to_run(capsys, tmp_path, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    prog = tmp_path / "prog.py"
    prog.write_text("pass\n")
    status, _, err = _cli(capsys, "view", prog)
    assert status == 2
    assert "no display: DISPLAY is not set; run the program headless instead, e.g. texgl run " \
           "--keys" in _one_line_error(err, "view")


@pytest.mark.parametrize("command", ["list", "render", "run", "view", "cache"])
def test_help_texts_are_numpydoc_style_with_an_example(command):
    sub = build_parser()._subparsers._group_actions[0].choices[command]
    text = sub.format_help()
    assert "Examples\n--------\n  texgl " + command in text
    if command == "run":
        for var in ("TEXGL_GLUT_FRAMES", "TEXGL_GLUT_FPS", "TEXGL_GLUT_SIZE", "TEXGL_GLUT_KEYS",
                    "TEXGL_GLUT_OUTPUT", "TEXGL_GLUT_KEEP_ALPHA"):
            assert var in text
        assert "Environment\n-----------" in text and "Scripted input (--keys)" in text
    top = build_parser().format_help()
    assert "Examples\n--------" in top and "--version" in top
