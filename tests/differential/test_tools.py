"""The scene registry's contract and the tools built on it (cli, gallery)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from texgl.cli import REDIRECTS, main
from texgl.scenes import REGISTRY, scene

ROOT = Path(__file__).resolve().parents[2]


def test_scene_decorator_validates():
    reg = {}

    @scene(16, 16, tags=("t",), registry=reg)
    def one(GL, GLU):
        """Doc line."""

    assert reg["one"].doc == "Doc line." and reg["one"].module == "test_tools"
    with pytest.raises(ValueError):
        scene(16, 16, registry=reg)(one)           # duplicate name

    def undocumented(GL, GLU):
        pass
    with pytest.raises(ValueError):
        scene(16, 16, registry=reg)(undocumented)
    with pytest.raises(ValueError):
        scene(4, 16, registry=reg, name="tiny")(one)


def test_scenes_use_only_the_modules_passed_in():
    """Scene modules must not import a GL binding themselves (same code on both sides)."""
    from texgl.scenes import SCENE_MODULES

    for mod in SCENE_MODULES + ("_util",):
        src = (ROOT / "texgl" / "scenes" / f"{mod}.py").read_text()
        for bad in ("import OpenGL", "from OpenGL", "texgl.GL", "texgl import GL"):
            assert bad not in src, (mod, bad)


def test_cli_list(capsys):
    assert main(["list"]) == 0
    names = capsys.readouterr().out.split()
    assert names == list(REGISTRY)
    assert main(["list", "--tag", "fog", "-v"]) == 0
    out = capsys.readouterr().out
    assert "fog_exp2" in out and "wrap_repeat_nearest" not in out


def test_cli_run_redirects_pyopengl_imports(tmp_path):
    prog = tmp_path / "prog.py"
    prog.write_text(textwrap.dedent("""
        import sys
        import OpenGL
        OpenGL.ERROR_CHECKING = False
        from OpenGL.GL import *
        import OpenGL.GLU as glu_mod
        import texgl.GL
        assert glClear is texgl.GL.glClear
        assert glu_mod.__name__ == "texgl.GLU", glu_mod.__name__
        try:
            import OpenGL.arrays
        except ImportError as e:
            assert "not provided by texgl" in str(e)
        else:
            raise AssertionError("OpenGL.arrays should not import")
        print("ran", __name__, sys.argv[1:])
        sys.exit(3)
    """))
    p = subprocess.run([sys.executable, "-m", "texgl.cli", "run", str(prog), "x", "--y"],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert p.returncode == 3, p.stderr
    assert "ran __main__ ['x', '--y']" in p.stdout
    assert {"OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT", "OpenGL.error"} <= set(REDIRECTS)


def test_cli_render_and_gallery(tmp_path):
    from PIL import Image

    out = tmp_path / "wrap.png"
    assert main(["render", "wrap_repeat_nearest", "-o", str(out)]) == 0
    assert Image.open(out).size == (64, 64)
    assert main(["gallery", "--catalogue", str(tmp_path / "gal"), "wrap_repeat_nearest",
                 "texenv_blend"]) == 0
    html = (tmp_path / "gal" / "index.html").read_text()
    assert "def texenv_blend(GL, GLU)" in html and "texenv_blend.png" in html
    assert (tmp_path / "gal" / "texenv_blend.png").is_file()
    assert "failed to render" not in html
