"""The texturing atlas (texgl gallery) and the conformance catalogue (texgl gallery --catalogue).

* Every atlas figure renders (at small panels, to keep the suite fast), and
  the page references exactly the PNGs it wrote.
* The program a figure shows is the program that ran: run on its own, in a
  fresh interpreter, it writes the same PNG.
* Catalogue programs (scene plus inlined helpers) run on their own too.
* ``--compare-mesa`` puts Mesa's picture and a difference beside texgl's.
"""

from __future__ import annotations

import ast
import html
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from texgl import atlas
from texgl.atlas import _mesa
from texgl.cli import main
from texgl.gallery import build_gallery, scene_program

ROOT = Path(__file__).resolve().parents[1]
SMALL = 32


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in env.get("PYTHONPATH", "")
                                                       .split(os.pathsep) if p])
    env["TEXGL_PROGRESS"] = "0"
    return env


def _pixels(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGBA"))


def _visible_text(page: str) -> str:
    """The page without its code, styles and scripts: what a reader sees as prose."""
    page = re.sub(r"<(pre|style|script)\b.*?</\1>", "", page, flags=re.S)
    return re.sub(r"<[^>]+>", " ", page)


@pytest.fixture(scope="module")
def small_atlas(tmp_path_factory):
    out = tmp_path_factory.mktemp("atlas")
    result = atlas.build_atlas(out, size=SMALL, quiet=True)
    return out, result


def test_every_figure_renders_and_the_page_references_its_pngs(small_atlas):
    out, result = small_atlas
    assert result.failures == {}
    assert result.figures == len(atlas.FIGURES) >= 25
    page = (out / "index.html").read_text()
    referenced = set(re.findall(r'<img src="([^"]+\.png)"', page))
    written = {p.name for p in out.glob("*.png")}
    assert referenced == written == {f"{n}.png" for n in atlas.FIGURES}
    for fig in atlas.FIGURES.values():
        w, h = Image.open(out / f"{fig.name}.png").size
        assert w % SMALL == 0 and h % SMALL == 0, (fig.name, w, h)
        assert f'id="{fig.name}"' in page
        # Timings are warm: no figure takes seconds at 32-pixel panels.
        assert result.seconds[fig.name] < 20, (fig.name, result.seconds[fig.name])
    # Chapters in the order, each with an explanation and its figures.
    headings = re.findall(r"<h2>\d+\. ([^<]+)</h2>", page)
    assert headings == [c.title for c in atlas.CHAPTERS]
    assert "Mesa" in page and "second run" in page


def test_page_has_no_raw_markup_or_dead_references(small_atlas):
    out, _ = small_atlas
    text = _visible_text((out / "index.html").read_text())
    for raw in ("``", ":mod:", ":func:", "REFERENCE.md", "`"):
        assert raw not in text, raw
    prose = _visible_text(re.sub(r"<code>.*?</code>", "", (out / "index.html").read_text(),
                                 flags=re.S))
    assert not re.search(r"(?<![\w*])\*\w", prose), "an *emphasis* mark was left raw"


def test_figures_are_documented_and_self_contained():
    for fig in atlas.FIGURES.values():
        code = atlas.program(fig, 64)
        tree = ast.parse(code)
        imported = {a.name for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
                    for a in n.names} | {n.module for n in ast.walk(tree)
                                         if isinstance(n, ast.ImportFrom)}
        # Only the public texgl modules and ordinary libraries: no hidden atlas helpers.
        assert not any(m and (m.startswith("texgl.atlas") or m.startswith("texgl.scenes"))
                       for m in imported), fig.name
        assert "S = 64" in code and f'.save("{fig.name}.png")' in code
        assert len(fig.text.split()) >= 40, fig.name
        if fig.panels:
            assert fig.columns >= 1 and fig.rows * fig.columns >= len(fig.panels)
    with pytest.raises(ValueError, match="32..512"):
        atlas.program(atlas.figure("magnify"), 8)
    with pytest.raises(ValueError, match="did you mean magnify"):
        atlas.figure("magnifi")


# One figure per kind of program: plain GL, GLUT, files written and read back,
# texgl.api, envmap + glGetTexImage, texgl.bump, 3D textures + procedural.
STANDALONE = ("texel_centres", "glut_objects", "texture_files", "api_texture_file",
              "sphere_and_paraboloid_maps", "bump_dot3", "solid_textures")


def test_shown_programs_run_on_their_own_and_draw_the_same_picture(small_atlas, tmp_path):
    out, _ = small_atlas
    # One interpreter runs them one after another, each as `python prog.py` would:
    # its own globals, its own working directory (this keeps the test quick).
    runner = ("import runpy, os, sys\n"
              "for d in sys.argv[1:]:\n"
              "    os.chdir(d)\n"
              "    runpy.run_path('prog.py', run_name='__main__')\n")
    dirs = []
    for name in STANDALONE:
        d = tmp_path / name
        d.mkdir()
        shown = re.search(rf'<article class="card" id="{name}">.*?<pre class="code"[^>]*>'
                          r'<code>(.*?)</code>', (out / "index.html").read_text(),
                          flags=re.S).group(1)
        (d / "prog.py").write_text(html.unescape(shown))
        dirs.append(str(d))
    # The first one truly alone: a fresh `python prog.py`.
    p = subprocess.run([sys.executable, "prog.py"], cwd=dirs[0], env=_env(),
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    p = subprocess.run([sys.executable, "-c", runner, *dirs[1:]], env=_env(),
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    for name, d in zip(STANDALONE, dirs):
        assert np.array_equal(_pixels(Path(d) / f"{name}.png"), _pixels(out / f"{name}.png")), \
            name


def test_cli_gallery_atlas_and_errors(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("TEXGL_PROGRESS", "0")
    assert main(["gallery", "--size", "32", str(tmp_path / "a"), "magnification"]) == 0
    assert capsys.readouterr().out.strip().endswith("index.html")
    assert sorted(p.name for p in (tmp_path / "a").glob("*.png")) == ["magnify.png",
                                                                       "texel_centres.png"]
    assert main(["gallery", str(tmp_path / "b"), "nosuch"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no figure or chapter 'nosuch'" in err and "images" in err
    for bad in ("0", "abc", "4096"):
        with pytest.raises(SystemExit) as e:
            main(["gallery", "--size", bad, str(tmp_path / "c")])
        assert e.value.code == 2
        assert "--size" in capsys.readouterr().err


def test_cli_compare_mesa_without_mesa_says_so_in_one_line(tmp_path, capsys, monkeypatch):
    def unavailable():
        raise _mesa.MesaUnavailable("PyOpenGL is not installed (pip install PyOpenGL)")
    monkeypatch.setattr(_mesa, "available", unavailable)
    monkeypatch.setenv("TEXGL_PROGRESS", "0")
    assert main(["gallery", "--compare-mesa", "--size", "32", str(tmp_path), "magnify"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no Mesa comparison" in err[0] and "PyOpenGL" in err[0]
    assert (tmp_path / "magnify.png").exists() and not (tmp_path / "mesa").exists()


@pytest.mark.mesa
def test_compare_mesa_shows_mesa_and_the_difference(tmp_path):
    try:
        _mesa.available()
    except _mesa.MesaUnavailable as e:
        if os.environ.get("TEXGL_ALLOW_NO_MESA") == "1":
            pytest.skip(f"Mesa unavailable ({e}); skipped because TEXGL_ALLOW_NO_MESA=1")
        pytest.fail(f"Mesa unavailable: {e}", pytrace=False)
    names = ["magnify", "texgen_linear", "api_texture_file"]     # plain GL, GLUT, texgl.api
    result = atlas.build_atlas(tmp_path, size=SMALL, names=names, compare_mesa=True, quiet=True)
    assert result.mesa_available and "softpipe" in result.mesa
    assert result.mesa_failures == {}
    page = (tmp_path / "index.html").read_text()
    for name in ("magnify", "texgen_linear"):
        assert (tmp_path / "mesa" / f"{name}.png").exists()
        assert f'src="diff/{name}.png"' in page
        # The same program on softpipe: the pictures agree.
        d = np.abs(_pixels(tmp_path / f"{name}.png").astype(int)
                   - _pixels(tmp_path / "mesa" / f"{name}.png").astype(int)).max(axis=2)
        assert np.mean(d > 2) < 0.005, name
    assert "Not compared with Mesa: it uses texgl.api" in page


def test_catalogue_builds_with_self_contained_programs(tmp_path):
    names = ["wrap_repeat_nearest", "floor_anisotropic_4x", "quadric_disk_line",
             "glut_bitmap_fonts", "cubemap_dynamic", "bump_dot3_orange"]
    index, failed = build_gallery(tmp_path, names=names, quiet=True)
    assert failed == 0
    page = index.read_text()
    assert set(re.findall(r'<img src="([^"]+\.png)"', page)) == {f"{n}.png" for n in names}
    text = _visible_text(page)
    for raw in ("``", ":mod:", "REFERENCE.md"):
        assert raw not in text, raw
    assert "_wrap_scene(GL, GL.GL_REPEAT" in page and "def _wrap_scene(GL, wrap, filt)" in page
    # Each program runs alone (helpers, constants and imports inlined).
    runner = ("import runpy, os, sys\n"
              "for d in sys.argv[1:]:\n"
              "    os.chdir(d)\n"
              "    runpy.run_path('prog.py', run_name='__main__')\n")
    dirs = []
    for n in names:
        d = tmp_path / "run" / n
        d.mkdir(parents=True)
        (d / "prog.py").write_text(scene_program(n))
        dirs.append(str(d))
    p = subprocess.run([sys.executable, "-c", runner, *dirs], env=_env(), capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    for n, d in zip(names, dirs):
        assert np.array_equal(_pixels(Path(d) / f"{n}.png"), _pixels(tmp_path / f"{n}.png")), n


def test_anisotropy_scenes_can_be_told_apart():
    from texgl.scenes import render_texgl
    imgs = [render_texgl(f"floor_anisotropic_{k}x").astype(int) for k in (1, 2, 4, 16)]
    for a, b in zip(imgs, imgs[1:]):
        assert np.mean(np.abs(a - b).max(axis=2) > 8) > 0.01


def test_every_catalogue_program_is_complete():
    """Every gallery scene's program parses, defines each name once, and defines or
    imports every global name it uses (the run test above draws a sample of them)."""
    import builtins

    from texgl.scenes import REGISTRY
    for name, sc in REGISTRY.items():
        if not sc.gallery:
            continue
        tree = ast.parse(scene_program(sc))
        defined = set(dir(builtins))
        tops = []
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                tops.append(node.name)
                defined.add(node.name)
            elif isinstance(node, (ast.Import, ast.ImportFrom)):
                defined |= {(a.asname or a.name).split(".")[0] for a in node.names}
            elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                defined |= {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}
        assert len(tops) == len(set(tops)), name
        local = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)
                 and isinstance(n.ctx, ast.Store)}
        local |= {a.arg for n in ast.walk(tree) if isinstance(n, ast.arguments)
                  for a in n.args + n.kwonlyargs + n.posonlyargs}
        local |= {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
        local |= {(a.asname or a.name).split(".")[0] for n in ast.walk(tree)
                  if isinstance(n, (ast.Import, ast.ImportFrom)) for a in n.names}
        used = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)
                and isinstance(n.ctx, ast.Load)}
        assert used <= defined | local, (name, sorted(used - defined - local))
