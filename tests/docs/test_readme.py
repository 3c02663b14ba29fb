"""README.md: every ```python block runs as it is shown, and its promises hold.

Each fenced block is classified by its fence language: ``python`` blocks are
programs and are run, each alone in a fresh interpreter in an empty
directory (so a block cannot lean on an earlier one); ``console``, ``sh``,
``text`` and the like are shown, not run.  A fence without a language is an
error: every block must say which kind it is.  (The two set-up commands at
the top are indented blocks, run by tests/install.)
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
SHOWN_ONLY = {"console", "sh", "bash", "shell", "text", "pycon"}

_FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```\s*$", re.M | re.S)


def _blocks():
    text = README.read_text()
    out = []
    for m in _FENCE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        out.append((m.group(1).strip(), m.group(2), line))
    return out


def test_every_fence_names_its_language():
    blocks = _blocks()
    assert blocks, "README.md has no fenced code blocks"
    for lang, _, line in blocks:
        assert lang == "python" or lang in SHOWN_ONLY, \
            f"README.md line {line}: fence language {lang!r}; use python (run) or one of {SHOWN_ONLY}"


PYTHON_BLOCKS = [(line, code) for lang, code, line in _blocks() if lang == "python"]


@pytest.mark.parametrize("line,code", PYTHON_BLOCKS, ids=[f"line{ln}" for ln, _ in PYTHON_BLOCKS])
def test_python_block_runs(line, code, tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in env.get("PYTHONPATH", "")
                                                       .split(os.pathsep) if p])
    (tmp_path / "block.py").write_text(code)
    before = set(os.listdir(tmp_path))
    p = subprocess.run([sys.executable, "block.py"], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, f"README.md block at line {line} failed:\n{p.stderr}"
    # A block that says it saves a PNG does.
    for name in re.findall(r"""\.save\(["']([^"']+\.png)["']\)""", code):
        assert (tmp_path / name).is_file(), f"README.md line {line}: {name} was not written"
    assert set(os.listdir(tmp_path)) >= before


def test_readme_points_to_the_speed_table_and_the_atlas():
    text = README.read_text()
    assert "## texgl or PyOpenGL with Mesa?" in text
    assert "](#speed)" in text and "\n## Speed\n" in text
    assert "texgl gallery --catalogue" in text and "--compare-mesa" in text


def test_the_corpus_counts_in_the_readme_are_the_tests():
    """The README's "N of the M run unchanged and match Mesa" is what tests/corpus expects."""
    from collections import Counter

    from tests.corpus.test_pyopengl_demo import PROGRAMS
    got = re.search(r"\*\*(\d+) of the (\d+) run\s+unchanged and match Mesa\*\*", README.read_text())
    assert got, "the README no longer states the corpus counts"
    kinds = Counter(p.expect for p in PROGRAMS.values())
    assert (int(got.group(1)), int(got.group(2))) == (kinds["match"], len(PROGRAMS))
