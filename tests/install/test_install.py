"""The install layout: the README's commands in either order, and a read-only install.

Regression for issue 13: the gallery run wrote Numba cache files into
``site-packages/texgl/**/__pycache__``; a later ``pip install -e .`` left those
folders behind, and they shadowed the editable install (``cd /tmp && python
-c "import texgl.GL"`` gave ModuleNotFoundError).  texgl now caches its
kernels in a per-user directory (texgl/_cache.py).

One fresh venv (``--system-site-packages``, so numpy/numba/Pillow come from the
test environment) serves every step, and installs are ``--no-deps`` from a copy
of the sources.  The compiled kernels are shared with the test run through the
per-user cache (it is keyed by content, not by install location), so no step
pays for a cold compile.  Run only these with ``pytest -m install``.
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.install

ROOT = Path(__file__).resolve().parents[2]

TINY_RENDER = textwrap.dedent("""
    import texgl
    from texgl.GL import *
    ctx = texgl.Context(8, 8)
    glClearColor(0, 1, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 0, 0)
    glRectf(-1, -1, 0, 0)
    glFinish()
    img = ctx.image()
    assert img[7, 0].tolist() == [255, 0, 0, 255], img[7, 0]       # bottom-left quarter
    assert img[0, 7].tolist() == [0, 255, 0, 255], img[0, 7]
    print(texgl.__file__)
""")


def _run(cmd, cwd, env=None, check=True):
    full_env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    full_env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    full_env.update(env or {})
    p = subprocess.run(cmd, cwd=cwd, env=full_env, capture_output=True, text=True, timeout=900)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, cmd))} failed ({p.returncode}) in {cwd}:\n"
                             f"{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def _offline_build_ok() -> bool:
    """setuptools >= 64 (PEP 660 editable wheels) and wheel: build without network."""
    try:
        import setuptools
        import wheel  # noqa: F401
    except ImportError:
        return False
    return int(setuptools.__version__.split(".")[0]) >= 64


class Venv:
    def __init__(self, root: Path):
        self.root = root
        self.src = root / "src"
        self.dir = root / "venv"
        self.work = root / "elsewhere"          # an empty directory, like /tmp
        self.work.mkdir()
        shutil.copytree(ROOT / "texgl", self.src / "texgl",
                        ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
        for f in ("pyproject.toml", "README.md"):
            shutil.copy2(ROOT / f, self.src / f)
        subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(self.dir)],
                       check=True, capture_output=True)
        self.py = self.dir / "bin" / "python"
        self.texgl = self.dir / "bin" / "texgl"
        self.site = Path(_run([self.py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                              self.work).stdout.strip())

    def pip_install(self, *spec):
        flags = ["--no-deps", "-q"]
        if _offline_build_ok():
            flags += ["--no-build-isolation", "--no-index"]
        _run([self.py, "-m", "pip", "install", *flags, *spec], self.src)

    def python(self, code, env=None, check=True):
        return _run([self.py, "-c", code], self.work, env, check)

    def stray_caches(self):
        return sorted(str(p) for p in self.site.rglob("*") if p.suffix in (".nbi", ".nbc"))

    def check_import_and_render(self, expect_in: Path):
        self.python("import texgl.GL")                              # cd /tmp && python -c ...
        where = Path(self.python(TINY_RENDER).stdout.strip().splitlines()[-1]).resolve()
        assert expect_in.resolve() in where.parents, f"texgl imported from {where}, not {expect_in}"


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    return Venv(tmp_path_factory.mktemp("install"))


def test_readme_commands_in_both_orders(venv):
    # README order: pip install . && texgl gallery ..., then pip install -e ".[test,batch]".
    venv.pip_install(".")
    _run([venv.texgl, "gallery", "--size", "32", str(venv.root / "gallery1"), "magnify"], venv.work)
    assert (venv.root / "gallery1" / "index.html").exists()
    assert venv.stray_caches() == [], "the gallery wrote Numba caches into site-packages"
    venv.pip_install("-e", ".[test,batch]")
    leftovers = [p for p in (venv.site / "texgl").rglob("*")] if (venv.site / "texgl").exists() else []
    assert leftovers == [], f"pip install -e left files of the regular install: {leftovers[:5]}"
    venv.check_import_and_render(venv.src)
    # The other order: editable first, gallery, then a regular install over it.
    _run([venv.texgl, "gallery", "--size", "32", str(venv.root / "gallery2"), "magnify"], venv.work)
    assert not list(venv.src.rglob("*.nbi")), "the gallery wrote Numba caches into the source tree"
    venv.pip_install(".")
    venv.check_import_and_render(venv.site / "texgl")
    assert venv.stray_caches() == []
    out = _run([venv.texgl, "cache", "--info"], venv.work).stdout
    assert "cache directory:" in out and "stray" not in out


def _snapshot(path: Path) -> dict:
    return {str(p): (p.stat().st_mtime_ns, p.stat().st_size) for p in sorted(path.rglob("*"))}


def test_read_only_install(venv):
    if not (venv.site / "texgl" / "__init__.py").exists():
        venv.pip_install(".")
    pkg = venv.site / "texgl"
    modes = {p: p.stat().st_mode for p in [pkg, *pkg.rglob("*")]}
    try:
        for p in modes:
            p.chmod(modes[p] & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
        before = _snapshot(pkg)
        # numba imported before texgl, and a fresh TEXGL_CACHE_DIR: every texgl kernel's
        # cache lives under that directory (nothing is compiled here, so this is quick).
        fresh = venv.root / "fresh-cache"
        check = textwrap.dedent(f"""
            import numba, numba.core.caching
            import importlib, pkgutil, pathlib
            import texgl, texgl.pipeline.kernels as K
            fresh = pathlib.Path({str(fresh)!r}).resolve()
            seen = 0
            for m in pkgutil.iter_modules(K.__path__):
                mod = importlib.import_module(K.__name__ + "." + m.name)
                for obj in vars(mod).values():
                    cache = getattr(obj, "_cache", None)
                    path = getattr(cache, "cache_path", None)
                    if path is None:
                        continue
                    seen += 1
                    assert fresh in pathlib.Path(path).resolve().parents, (obj, path)
            assert seen > 10, seen
            print(seen)
        """)
        venv.python(check, env={"TEXGL_CACHE_DIR": str(fresh)})
        out = _run([venv.texgl, "cache", "--clear"], venv.work,
                   env={"TEXGL_CACHE_DIR": str(fresh)}).stdout
        assert "removed" in out and not fresh.exists()
        # A render and a gallery run from the read-only install change nothing in it.
        venv.check_import_and_render(pkg)
        _run([venv.texgl, "gallery", "--size", "32", str(venv.root / "gallery3"), "magnify"], venv.work)
        assert _snapshot(pkg) == before, "running texgl wrote into its installed package"
    finally:
        for p, m in modes.items():
            p.chmod(m)
