"""The GLU tessellator callback for callback against Mesa's libGLU.

Mesa's libGLU is SGI's libtess; PyOpenGL's GLU runs every case of
tests/glu/mesa_tess.py in a subprocess and records the callbacks it makes.
texgl runs the same cases and must make the same calls in the same order:
the same primitives, the same vertex data, the same edge flags, errors and
property values, and combine calls with the same vertex data and weights
and coordinates within 1e-12.  The recordings are cached under
``TEXGL_MESA_CACHE`` (keyed by the case file and PyOpenGL's version) when
that is set.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import mesa_tess as M  # noqa: E402

pytestmark = pytest.mark.mesa


def _record(out: Path) -> None:
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa", GALLIUM_DRIVER="softpipe")
    p = subprocess.run([sys.executable, str(HERE / "mesa_tess.py"), str(out)], env=env,
                       capture_output=True, text=True, timeout=300)
    if p.returncode != 0 or not out.exists():
        if os.environ.get("TEXGL_ALLOW_NO_MESA") == "1":
            pytest.skip("Mesa's libGLU unavailable; TEXGL_ALLOW_NO_MESA=1")
        pytest.fail(f"running the cases on Mesa's libGLU failed:\n{p.stderr[-3000:]}",
                    pytrace=False)


@pytest.fixture(scope="module")
def mesa(tmp_path_factory):
    cache = os.environ.get("TEXGL_MESA_CACHE")
    if cache:
        try:
            import OpenGL
            version = OpenGL.__version__
        except ImportError:
            version = "none"
        key = hashlib.sha256((HERE / "mesa_tess.py").read_bytes() + version.encode()).hexdigest()
        out = Path(cache) / "glu_tess" / f"{key[:16]}.json"
        out.parent.mkdir(parents=True, exist_ok=True)
        if not out.exists():
            tmp = out.with_suffix(f".{os.getpid()}.tmp")
            _record(tmp)
            tmp.replace(out)
    else:
        out = tmp_path_factory.mktemp("glu_tess") / "mesa_tess.json"
        _record(out)
    return json.loads(out.read_text())


def _same(ours, ref):
    """Whether two recorded events agree (combine coordinates to 1e-12)."""
    if ours[0] != ref[0] or len(ours) != len(ref):
        return False
    if ours[0] == "combine":
        coords_ok = all(abs(a - b) <= 1e-12 * max(1.0, abs(b)) for a, b in zip(ours[1], ref[1]))
        return coords_ok and ours[2:] == ref[2:]
    return ours == ref


@pytest.mark.parametrize("case", M.CASES, ids=[c[0] for c in M.CASES])
def test_callbacks_match_libglu(case, mesa):
    from texgl import GLU
    ours = json.loads(json.dumps(M.run_case(GLU, case)))
    ref = mesa[case[0]]
    for i, (a, b) in enumerate(zip(ours, ref)):
        assert _same(a, b), (f"event {i} differs: texgl {a} vs libGLU {b}\n"
                             f"texgl:  {ours[max(0, i - 3):i + 4]}\nlibGLU: {ref[max(0, i - 3):i + 4]}")
    assert len(ours) == len(ref), f"texgl made {len(ours)} calls, libGLU {len(ref)}"


def test_cases_exercise_every_primitive_and_combine(mesa):
    """The cases are worth comparing: libGLU emitted fans, strips, triangles, line loops,
    edge flags, combines and each tessellator error in them."""
    events = [e for seq in mesa.values() for e in seq]
    begins = {e[1] for e in events if e[0] == "begin"}
    assert {2, 4, 5, 6} <= begins
    assert any(e[0] == "combine" and e[2][2] is None for e in events)      # vertex merges
    assert any(e[0] == "combine" and e[2][2] is not None for e in events)  # intersections
    assert any(e[0] == "edge" for e in events)
    errors = {e[1] for e in events if e[0] == "error"}
    assert {100151, 100152, 100153, 100154, 100155, 100156, 100900, 100901} <= errors
