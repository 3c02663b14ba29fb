"""The compile notice (once per kernel tree on a machine) and ``texgl warmup`` (issue 8, cold start)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

from texgl.cli import main

ROOT = Path(__file__).resolve().parents[2]

# Compiles one small kernel of texgl's (a fresh cache directory compiles it).
_COMPILE_ONE = textwrap.dedent(f"""
    import sys
    sys.path.insert(0, {str(ROOT)!r})
    import numpy as np
    import texgl
    from texgl.pipeline.kernels import matrix
    matrix.{{name}}(np.eye(4), np.eye(4)) if "{{name}}" == "multiply" else matrix.{{name}}(np.eye(4), 1.0, 2.0, 3.0)
""")


def _run(cache: Path, name: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, TEXGL_CACHE_DIR=str(cache), TEXGL_COMPILE_NOTICE_AFTER="0.01",
               TEXGL_PROGRESS="0")
    return subprocess.run([sys.executable, "-c", _COMPILE_ONE.format(name=name)],
                          capture_output=True, text=True, timeout=300, env=env)


def test_compiling_says_so_once_per_kernel_tree(tmp_path):
    first = _run(tmp_path, "multiply")
    assert first.returncode == 0, first.stderr
    assert "texgl: compiling its rendering kernels for this machine" in first.stderr
    assert "texgl warmup" in first.stderr
    assert list(tmp_path.rglob(".compile-notice-shown")), "no marker written"
    # Another kernel compiles in the same cache: the notice is not repeated.
    second = _run(tmp_path, "translate")
    assert second.returncode == 0, second.stderr
    assert "compiling its rendering kernels" not in second.stderr


def test_nothing_to_compile_says_nothing(tmp_path):
    _run(tmp_path, "multiply")
    (next(tmp_path.rglob(".compile-notice-shown"))).unlink()
    again = _run(tmp_path, "multiply")          # loaded from the cache
    assert again.returncode == 0, again.stderr
    assert "compiling" not in again.stderr


def test_warmup_renders_every_scene(capsys):
    from texgl.scenes import REGISTRY
    status = main(["warmup", "--quiet", "--size", "16"])
    out, err = capsys.readouterr()
    assert status == 0, err
    n = len(REGISTRY)
    assert f"compiled or loaded the kernels of {n} of {n} scenes in " in out
    assert "error" not in err.lower()


def test_warmup_rejects_a_bad_size(capsys):
    status = main(["warmup", "--size", "0"])
    _, err = capsys.readouterr()
    assert status == 2 and err.startswith("texgl warmup: error: ") and "--size" in err


def _cli_stderr(tmp_path, *argv) -> str:
    env = dict(os.environ, TEXGL_PROGRESS="1")
    p = subprocess.run([sys.executable, "-m", "texgl.cli", *argv], capture_output=True, text=True,
                       timeout=600, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    return p.stderr


def test_long_commands_show_a_progress_bar(tmp_path):
    from texgl.scenes import REGISTRY
    n = len(REGISTRY)
    err = _cli_stderr(tmp_path, "warmup", "--size", "8")
    assert f"texgl warmup: {n}/{n}" in err                     # tqdm: name, count ...
    assert "00:" in err                                        # ... and the elapsed time
    err = _cli_stderr(tmp_path, "gallery", "--size", "32", str(tmp_path / "out"), "minification")
    done = re.findall(r"atlas: (\d+)/(\d+)", err)
    assert done and done[-1][0] == done[-1][1] != "0", err       # the atlas's bar, to the end
    assert (tmp_path / "out" / "index.html").exists()
