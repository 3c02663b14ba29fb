"""Test-suite wide setup: make the repository importable without installing it."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    config.addinivalue_line("markers", "mesa: compares texgl with Mesa softpipe/llvmpipe (OSMesa)")
    config.addinivalue_line("markers", "install: installs texgl into a fresh venv (tests/install)")
    config.addinivalue_line("markers", "fuzz: property-based fuzzing of every entry point (tests/fuzz)")
