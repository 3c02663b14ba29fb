"""Run the hypothesis fuzz cases (fuzz_cases.py) in a memory-limited subprocess.

The child process limits its own address space (``resource.setrlimit``) once
its kernels are loaded and sets texgl.config.MAX_ALLOCATION to 256 MiB, so a
missing budget check shows as a real MemoryError (reported by the cases)
instead of swapping the machine.  Derandomized and bounded: about a minute of
CPU.  ``pytest -m fuzz`` runs just this; ``TEXGL_FUZZ_SCALE=10`` runs more.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.fuzz

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="uses /proc and RLIMIT_AS")
def test_fuzz_cases_in_a_memory_limited_subprocess():
    env = dict(os.environ, TEXGL_FUZZ_CHILD="1", PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        "-x", "--tb=short", str(HERE / "fuzz_cases.py")],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=1200)
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-8000:]
    assert " passed" in out and "failed" not in out, out[-3000:]
