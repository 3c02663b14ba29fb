"""Test-suite wide setup: make the repository importable without installing it."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    # Every draw that reuses cached derived state also rebuilds it and compares:
    # a state change the version counters missed fails the test that caused it.
    import texgl
    texgl.config.CHECK_DERIVED_STATE = True
    config.addinivalue_line("markers", "mesa: compares texgl with Mesa softpipe/llvmpipe (OSMesa)")
    config.addinivalue_line("markers", "install: installs texgl into a fresh venv (tests/install)")
    config.addinivalue_line("markers", "fuzz: property-based fuzzing of every entry point (tests/fuzz)")
