"""Third-party programs run unchanged: PyOpenGL-Demo's GLUT programs on texgl against Mesa.

Every program of the PyPI package PyOpenGL-Demo (pinned in pyproject.toml)
that calls glutMainLoop is in :data:`PROGRAMS`:

- ``match``: it runs on real Mesa + freeglut (softpipe, the reference, and
  llvmpipe) and unchanged under ``texgl run``, and texgl's frame passes the
  differential tests' bar (tests/differential/compare.py) against softpipe's;
- ``mesa_fails``: it fails on Mesa as well (the reason is given; the test
  checks that Mesa still fails);
- ``feature``: it needs a renderer feature texgl lacks (listed with the
  reason; the test checks that it still does not match, so the entry goes
  when the feature lands);
- ``not_gl1``: it is not a GL 1.x fixed-function program (shaders, GLE,
  another platform); the test checks the reason in its source.

Animated programs get the same number of frames on both sides, in virtual
time (see tests/corpus/mesa_glut_run.py and texgl/glut/window.py); random
numbers are seeded on both sides.  Failing comparisons leave
texgl/softpipe/llvmpipe/diff PNGs under test-artifacts/corpus/.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from tests.differential.compare import judge, write_artifacts
from tests.differential.conftest import artifacts_root

from .conftest import Corpus, discover


@dataclass(frozen=True)
class Program:
    """How a corpus program is run and what is expected of it."""

    expect: str = "match"          # match | mesa_fails | feature | not_gl1
    reason: str = ""
    frames: int = 3
    args: tuple = ()
    marker: str = ""               # not_gl1: text of the source that shows the reason

    @property
    def mesa(self) -> bool:
        return self.expect in ("match", "mesa_fails", "feature")

    @property
    def texgl(self) -> bool:
        return self.expect in ("match", "feature")


M = Program()

PROGRAMS = {
    "GLE/maintest.py": Program("not_gl1", "uses the GLE extrusion library (OpenGL.GLE)",
                               marker="from OpenGL.GLE import"),
    "GLUT/gears.py": M,
    "GLUT/glutplane.py": M,
    "GLUT/gluttimerfunc_testCase.py": M,
    "GLUT/molehill.py": M,
    "GLUT/shader_test.py": Program("not_gl1", "GLSL shaders (OpenGL.GL.shaders, GL 2.0)",
                                   marker="OpenGL.GL.shaders"),
    "GLUT/tom/arraytest.py": M,
    "GLUT/tom/checker.py": M,
    "GLUT/tom/cone.py": M,
    "GLUT/tom/conechecker.py": M,
    "GLUT/tom/conesave.py": M,
    "GLUT/tom/lorentz.py": M,
    "GLUT/tom/text.py": M,
    "NeHe/lesson1.py": M,
    "NeHe/lesson11.py": M,
    "NeHe/lesson12.py": M,
    "NeHe/lesson13.py": Program("not_gl1", "Windows-only (WGL bitmap fonts)",
                                marker="This is a windows only demo"),
    "NeHe/lesson16.py": M,
    "NeHe/lesson18.py": M,
    # 1000 glBegin/glEnd strips per frame, the corpus's heaviest: one frame keeps CI short.
    "NeHe/lesson19.py": Program(frames=1),
    "NeHe/lesson2.py": M,
    "NeHe/lesson23.py": M,
    "NeHe/lesson26.py": M,
    "NeHe/lesson3.py": M,
    "NeHe/lesson4.py": M,
    "NeHe/lesson41.py": M,
    "NeHe/lesson42.py": Program("mesa_fails", "calls numpy.ndarray.tostring, removed in NumPy 2"),
    "NeHe/lesson43/lesson43.py": Program(
        "mesa_fails", "its FreeType font rendering fails in Pillow (raqm_layout() failed)"),
    "NeHe/lesson44/lesson44.py": M,
    "NeHe/lesson45.py": M,
    "NeHe/lesson48/NeHeGL.py": M,
    "NeHe/lesson5.py": M,
    "NeHe/lesson6-multi.py": M,
    "NeHe/lesson6.py": M,
    "da/dots.py": M,
    "proesch/bezier/bezier.py": M,
    "proesch/colorCube/colorCube.py": M,
    "proesch/interactionMatrix/interactionPot.py": M,
    "proesch/nurbs/nurbs.py": M,
    "proesch/nurbsCurve/nurbsCircle.py": M,
    "proesch/nurbsCurve/nurbsCurve.py": M,
    "proesch/shaderProg/textureShader.py": Program(
        "not_gl1", "GLSL shaders (ARB_shader_objects, GL 2.0)", marker="shader_objects"),
    "proesch/shaderProg/torusShader.py": Program(
        "not_gl1", "GLSL shaders (ARB_shader_objects, GL 2.0)", marker="shader_objects"),
    "proesch/simple/simpleAnimation.py": M,
    "proesch/simple/simpleInteraction.py": M,
    "proesch/simple/simpleQuad.py": M,
    "proesch/simpleTexture/texturedQuad.py": M,
    "proesch/stereo/stereoDemo.py": Program(args=("NONE",)),
    "redbook/cube.py": M,
    "redbook/double.py": M,
    "redbook/drawf.py": M,
    "redbook/fog.py": M,
    "redbook/hello.py": M,
    "redbook/lines.py": M,
    "redbook/movelight.py": M,
    "redbook/scene.py": M,
    "redbook/smooth.py": M,
    "redbook/teapots.py": M,
}


OUTCOMES: dict = {}


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    """The runs; at the end, test-artifacts/corpus/summary.json gets the counts and timings."""
    c = Corpus(PROGRAMS, tmp_path_factory.mktemp("corpus"))
    yield c
    if not c._done:
        return
    import json
    counts = {}
    for prog, spec in PROGRAMS.items():
        counts.setdefault(spec.expect, 0)
        counts[spec.expect] += 1
    summary = {"programs": len(PROGRAMS), "by_expectation": counts,
               "matched": sorted(p for p, o in OUTCOMES.items() if o == "match"),
               "texgl_seconds": {p: round(r.seconds, 1) for p, r in c.texgl.items()},
               "outcomes": OUTCOMES}
    out = artifacts_root() / "corpus"
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))


def test_every_glut_program_of_the_package_is_classified():
    found = set(discover())
    assert found == set(PROGRAMS), (f"unclassified: {sorted(found - set(PROGRAMS))}; "
                                    f"gone from the package: {sorted(set(PROGRAMS) - found)}")


def _describe(run) -> str:
    return f"status {run.returncode}, error {run.error!r}\n--- log (tail) ---\n{run.log[-3000:]}"


@pytest.mark.parametrize("prog", sorted(PROGRAMS))
def test_program(prog, corpus):
    spec = PROGRAMS[prog]
    if spec.expect == "not_gl1":
        source = (corpus.root / prog).read_text(errors="replace")
        assert spec.marker in source, f"{prog}: listed as '{spec.reason}' but its source changed"
        return
    soft = corpus.mesa_run(prog, "softpipe")
    if spec.expect == "mesa_fails":
        assert soft.error or not soft.images, (
            f"{prog} is listed as failing on Mesa ({spec.reason}) but ran: remove the entry")
        return
    assert not soft.error and soft.images, f"{prog} failed on Mesa softpipe: {_describe(soft)}"
    llvm = corpus.mesa_run(prog, "llvmpipe")
    assert not llvm.error and llvm.images, f"{prog} failed on Mesa llvmpipe: {_describe(llvm)}"
    tex = corpus.texgl_run(prog)
    ok = tex.returncode == 0 and tex.images and set(tex.images) == set(soft.images)
    verdicts = {}
    if ok:
        for wid, ref in soft.images.items():
            img = tex.images[wid]
            if img.shape != ref.shape:
                ok = False
                verdicts[wid] = f"size {img.shape} vs Mesa {ref.shape}"
                continue
            v = judge(img, ref, llvm.images[wid])
            verdicts[wid] = str(v)
            if not v.passed:
                ok = False
                write_artifacts(artifacts_root() / "corpus" / f"{prog.replace('/', '__')}-{wid}",
                                img, ref, llvm.images[wid])
    OUTCOMES[prog] = "match" if ok else "differs"
    if spec.expect == "feature":
        assert not ok, f"{prog} now matches Mesa (was listed: {spec.reason}): make it 'match'"
        return
    assert tex.returncode == 0 and tex.images, f"{prog} failed under texgl run: {_describe(tex)}"
    assert ok, f"{prog} differs from Mesa softpipe: {verdicts}\n{_describe(tex)}"
