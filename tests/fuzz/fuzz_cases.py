"""The property-based fuzz cases (hypothesis); run by tests/fuzz/test_fuzz.py in a subprocess.

Not collected on its own (the file name does not match ``test_*.py``): the
parent test starts ``pytest tests/fuzz/fuzz_cases.py`` in a child process that,
after warming up the kernels, limits its own address space with
``resource.setrlimit(RLIMIT_AS)`` and sets ``texgl.config.MAX_ALLOCATION`` to
256 MiB.  Every call must then

* succeed, or raise GLError (GLUError), or a TypeError/ValueError that is one
  of texgl's named errors (``texgl.errors.ArgumentError``: function, argument,
  what it accepts) -- never a raw Python error;
* when it fails, change no state (tests/fuzz/glstate.py compares everything
  glGet reports, textures, buffers, lists); and replaying only the calls that
  succeeded on a fresh context gives the same state and a bit-identical
  re-render;
* never need more memory than the budget: a GL_OUT_OF_MEMORY caused by a real
  MemoryError (the guard's fallback) means a budget check is missing;
* take at most a few seconds.

Hypothesis runs derandomized (the same examples on every run, so CI is
stable); ``TEXGL_FUZZ_SCALE=10`` runs ten times as many examples.
"""

from __future__ import annotations

import copy
import inspect
import os
import resource
import time

import numpy as np
import pytest

if os.environ.get("TEXGL_FUZZ_CHILD") != "1":
    pytest.skip("run by tests/fuzz/test_fuzz.py in a memory-limited subprocess",
                allow_module_level=True)

from hypothesis import HealthCheck, Phase, given, settings, strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

import texgl  # noqa: E402
from texgl import GL, GLU, GLUT, api  # noqa: E402
from texgl.errors import ArgumentError, GLError, GLUError  # noqa: E402
from texgl.gl import CONSTANTS  # noqa: E402
from texgl.scenes import render_texgl  # noqa: E402
from tests.fuzz.glstate import diff, snapshot  # noqa: E402

SCALE = float(os.environ.get("TEXGL_FUZZ_SCALE", "1"))
BUDGET = 256 << 20
LIMIT = int(os.environ.get("TEXGL_FUZZ_MEMORY", str(1536 << 20)))   # beyond the warm process
CALL_SECONDS = 5.0


def _vm_size() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) * 1024
    return 0


def _setup_process():
    # Load (or compile) the kernels and start Numba's thread pool before limiting memory.
    for name in ("wrap_repeat_linear", "texenv_blend", "blend_equations"):
        render_texgl(name)
    soft = _vm_size() + LIMIT
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    texgl.config.MAX_ALLOCATION = BUDGET


_setup_process()


def fuzz(n: int) -> settings:
    """Derandomized settings for ``n`` examples (times TEXGL_FUZZ_SCALE)."""
    return settings(max_examples=max(1, int(n * SCALE)), deadline=None, database=None,
                    derandomize=True, print_blob=True, suppress_health_check=list(HealthCheck),
                    phases=(Phase.explicit, Phase.generate, Phase.shrink))

# --- values -------------------------------------------------------------------------------

ENUMS = sorted({int(v) for v in CONSTANTS.values() if isinstance(v, int)})
COMMON_ENUMS = [int(getattr(GL, n)) for n in (
    "GL_TEXTURE_2D", "GL_TEXTURE_1D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_PROXY_TEXTURE_2D",
    "GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_BYTE",
    "GL_UNSIGNED_SHORT", "GL_TRIANGLES", "GL_POINTS", "GL_LINES", "GL_QUADS", "GL_TRIANGLE_STRIP",
    "GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE", "GL_COLOR_BUFFER_BIT", "GL_DEPTH_TEST",
    "GL_BLEND", "GL_LIGHTING", "GL_LIGHT0", "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER",
    "GL_LINEAR", "GL_NEAREST", "GL_REPEAT", "GL_CLAMP", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE",
    "GL_MODULATE", "GL_REPLACE", "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", "GL_AMBIENT",
    "GL_DIFFUSE", "GL_POSITION", "GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_ARRAY_BUFFER",
    "GL_STATIC_DRAW", "GL_COMPILE", "GL_COMPILE_AND_EXECUTE", "GL_MAP1_VERTEX_3",
    "GL_MAP2_VERTEX_3", "GL_FILL", "GL_LINE", "GL_POINT", "GL_UNPACK_ALIGNMENT", "GL_FOG",
    "GL_S", "GL_T", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR", "GL_LESS", "GL_ALWAYS",
    "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_ONE", "GL_ZERO", "GL_UNSIGNED_INT")]
SIZES = [0, 1, 2, 3, 4, 7, 8, 16, 33, 64, 255, 256, 1024, 4096, 16384, 16385,
         2 ** 31 - 1, 2 ** 31, 2 ** 32, 2 ** 32 + 1, 2 ** 40, 2 ** 63, 2 ** 64 + 5, -1, -2 ** 31,
         -2 ** 31 - 1]

ints = st.one_of(st.integers(-3, 20), st.sampled_from(SIZES), st.integers(-2 ** 70, 2 ** 70))
floats = st.one_of(st.floats(-4, 4), st.sampled_from([0.0, 1.0, 0.5, -1.0, float("inf"),
                                                      float("-inf"), float("nan"), 1e300, 5e-324]),
                   st.floats())
enums = st.one_of(st.sampled_from(COMMON_ENUMS), st.sampled_from(ENUMS))
dtypes = st.sampled_from([np.uint8, np.int8, np.uint16, np.int16, np.uint32, np.int32, np.float32,
                          np.float64, np.bool_, np.int64, np.complex64])
arrays = hnp.arrays(dtypes, hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=6))
numbers = st.one_of(ints, floats)
values = st.one_of(
    enums, enums, ints, floats, st.none(), st.booleans(),
    st.lists(numbers, max_size=20), st.lists(st.lists(floats, max_size=4), max_size=5),
    arrays, st.binary(max_size=80), st.text(max_size=3), st.just(object()), st.just({}),
    st.builds(GLU.gluNewQuadric),
)


from texgl.gl._guard import _DATA_PARAMS, _ENUM_PARAMS, _INT_PARAMS  # noqa: E402

_plausible_ints = st.one_of(st.integers(-1, 16), st.sampled_from([0, 1, 2, 4, 8, 16, 32, 64]))
_plausible_data = st.one_of(
    hnp.arrays(st.sampled_from([np.uint8, np.float32, np.uint16, np.int32]),
               hnp.array_shapes(min_dims=1, max_dims=3, min_side=1, max_side=8),
               elements=st.integers(0, 200)),
    st.lists(st.floats(-2, 2), min_size=1, max_size=64), st.binary(min_size=1, max_size=256))


def _param_values(pname):
    """Mostly plausible values for a parameter of this name, sometimes hostile ones."""
    if pname in _ENUM_PARAMS:
        good = st.sampled_from(COMMON_ENUMS)
    elif pname in _DATA_PARAMS:
        good = _plausible_data
    elif pname in _INT_PARAMS:
        good = _plausible_ints
    else:
        good = st.one_of(st.floats(-2, 2), _plausible_ints)
    return st.one_of(good, good, good, good, good, good, good, values)   # 1 in 8 hostile


def _params(fn):
    try:
        return [p.name for p in inspect.signature(fn).parameters.values()
                if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    except (TypeError, ValueError):
        return []


def _arity(fn):
    """(required, optional) positional counts, or None for ``*args`` functions."""
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return None
    req = opt = 0
    for p in sig.parameters.values():
        if p.kind == p.VAR_POSITIONAL:
            return None
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD):
            if p.default is p.empty:
                req += 1
            else:
                opt += 1
    return req, opt


def _call_strategy(module, names):
    names = sorted(names)

    @st.composite
    def call(draw):
        name = draw(st.sampled_from(names))
        fn = getattr(module, name)
        ar = _arity(fn)
        if ar is None:
            n = draw(st.integers(0, 6))
        else:
            req, opt = ar
            n = req + draw(st.integers(0, opt)) if draw(st.integers(0, 9)) else draw(st.integers(0, req + opt + 1))
        names_ = _params(fn)
        return name, [draw(_param_values(names_[i]) if i < len(names_) else values)
                      for i in range(n)]
    return call()


GL_NAMES = [n for n in dir(GL) if n.startswith("gl") and callable(getattr(GL, n))]
GLU_NAMES = [n for n in dir(GLU) if n.startswith("glu") and callable(getattr(GLU, n))]
GLUT_NAMES = [n for n in dir(GLUT) if n.startswith(("glutSolid", "glutWire", "glutBitmap"))]

# Failing calls that still act (spec: glEnd draws the batch it closes; a list keeps running
# after an error; glBegin's errors are deferred): their state change is expected.
ACTS_ON_ERROR = {"glEnd", "glCallList", "glCallLists"}


class Misbehaviour(AssertionError):
    pass


def run(ctx, fn, name, args, replay):
    """One fuzzed call with every check; appends it to ``replay`` when it took effect."""
    in_batch = ctx.state.batch is not None
    before = snapshot(ctx)
    saved = copy.deepcopy(args)
    t0 = time.perf_counter()
    failed = None
    try:
        fn(*args)
    except (GLError, GLUError) as e:
        failed = e
        if isinstance(e.__cause__, MemoryError):
            raise Misbehaviour(f"{name}{tuple(saved)!r}: a real MemoryError ({e.__cause__}): "
                               "a budget check is missing") from e
    except ArgumentError as e:
        failed = e
        assert str(e).startswith(name.split(".")[-1]) or name.split(".")[-1] in str(e) or \
            e.function, (name, str(e))
    except NotImplementedError as e:
        failed = e
    except SystemExit as e:
        # freeglut's fatal errors (a negative slice count: "Failed to allocate memory").
        if not name.startswith("glut"):
            raise Misbehaviour(f"{name}{tuple(saved)!r} raised SystemExit") from e
        failed = e
    except Exception as e:                     # noqa: BLE001 - what the fuzzer looks for
        raise Misbehaviour(f"{name}{tuple(saved)!r} raised a raw {type(e).__name__}: {e}") from e
    elapsed = time.perf_counter() - t0
    if elapsed > CALL_SECONDS:
        raise Misbehaviour(f"{name}{tuple(saved)!r} took {elapsed:.1f} s")
    if failed is not None and name not in ACTS_ON_ERROR:
        after = snapshot(ctx)
        if after != before:
            raise Misbehaviour(f"{name}{tuple(saved)!r} failed ({type(failed).__name__}: {failed}) "
                               f"but changed {diff(before, after)}")
        return
    replay.append((name, saved, in_batch))


def _probe(module=GL):
    """Draw a little over whatever state the calls left, and read it back."""
    ctx = texgl.gl._context.current()
    try:
        if ctx.state.batch is not None:
            GL.glEnd()
    except GLError:
        pass
    try:
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor3f(0.9, 0.4, 0.1)
        GL.glTexCoord2f(0.3, 0.7)
        GL.glVertex3f(-0.9, -0.9, 0)
        GL.glVertex3f(0.9, -0.6, 0.2)
        GL.glVertex3f(0.1, 0.9, -0.3)
        GL.glEnd()
    except (GLError, ArgumentError):
        pass
    GL.glFinish()
    return ctx.image()


def check_program(calls, module, setup=None):
    ctx = texgl.Context(16, 16)
    if setup:
        setup()
    replay = []
    for name, args in calls:
        run(ctx, getattr(module, name), name, args, replay)
    image = _probe()
    state = snapshot(ctx)
    # The calls that took effect, replayed on a fresh context, give the same state and image.
    fresh = texgl.Context(16, 16)
    if setup:
        setup()
    for name, args, _ in replay:
        try:
            getattr(module, name)(*args)
        except (GLError, GLUError, ArgumentError, NotImplementedError, SystemExit):
            pass
    assert np.array_equal(_probe(), image), "failed calls changed the image"
    assert snapshot(fresh) == state, diff(snapshot(fresh), state)


def _scene_setup():
    """A context with some state to disturb: a texture, arrays, a buffer, a list."""
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    (np.arange(64) * 4 % 256).astype(np.uint8))
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.zeros((6, 3), np.float32))
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GL.glColor3f(1, 0, 0)
    GL.glEndList()


@st.composite
def programs(draw, call, begin_end=True):
    calls = draw(st.lists(call, min_size=1, max_size=10))
    if begin_end and draw(st.booleans()):
        # Some calls between glBegin and glEnd.
        i = draw(st.integers(0, len(calls)))
        j = draw(st.integers(i, len(calls)))
        mode = draw(st.sampled_from([0, 4, 7, 9, 12, -1]))
        calls = calls[:i] + [("glBegin", [mode])] + calls[i:j] + [("glEnd", [])] + calls[j:]
    return calls


@fuzz(200)
@given(programs(_call_strategy(GL, GL_NAMES)))
def test_gl_entry_points(calls):
    check_program(calls, GL, _scene_setup)


class _Both:
    """GL and GLU/GLUT names in one namespace (programs mix them)."""

    def __getattr__(self, name):
        for mod in (GLU, GLUT, GL):
            if hasattr(mod, name):
                return getattr(mod, name)
        raise AttributeError(name)


_BOTH = _Both()


@fuzz(80)
@given(programs(st.one_of(_call_strategy(GLU, GLU_NAMES), _call_strategy(GLUT, GLUT_NAMES),
                          _call_strategy(GL, GL_NAMES))))
def test_glu_and_glut_entry_points(calls):
    check_program(calls, _BOTH, _scene_setup)


# --- the Pythonic API -----------------------------------------------------------------------

KEYWORDS = sorted({w for kind in ("wrap", "filter", "env", "format", "primitive", "blend",
                                  "compare", "capability") for w in api.choices(kind)})
api_values = st.one_of(st.sampled_from(KEYWORDS), values, st.lists(st.lists(floats, min_size=2,
                                                                          max_size=4), max_size=6))
METHODS = {"clear": 2, "enable": 2, "disable": 2, "blend": 2, "depth": 2, "texture": 1,
           "draw": 2, "image": 0}
KWARGS = {"texture": ["format", "wrap", "filter", "border_color", "mipmaps"],
          "draw": ["colors", "texcoords", "indices", "texture", "env", "env_color"]}


@st.composite
def api_calls(draw):
    method = draw(st.sampled_from(sorted(METHODS)))
    args = draw(st.lists(api_values, max_size=METHODS[method] + 1))
    kwargs = {}
    for k in KWARGS.get(method, []):
        if draw(st.integers(0, 3)) == 0:
            kwargs[k] = draw(st.one_of(api_values, st.just("TEXTURE")))
    return method, args, kwargs


@fuzz(150)
@given(st.lists(api_calls(), min_size=1, max_size=8), st.integers(1, 40), st.integers(1, 40))
def test_pythonic_api(calls, w, h):
    r = api.Renderer(w, h)
    other = api.Renderer(4, 4)
    textures = [r.texture(np.zeros((2, 2, 3), np.uint8)), other.texture(np.zeros((2, 2), np.uint8))]
    for method, args, kwargs in calls:
        kwargs = {k: (textures[len(args) % 2] if isinstance(v, str) and v == "TEXTURE" else v)
                  for k, v in kwargs.items()}
        t0 = time.perf_counter()
        try:
            got = getattr(r, method)(*args, **kwargs)
            if isinstance(got, api.Texture):
                textures.append(got)
        except (GLError, ArgumentError, NotImplementedError):
            pass
        except (TypeError, ValueError) as e:
            # The API's own messages: they must name the method.
            assert f"Renderer.{method}" in str(e) or "Renderer" in str(e) or "Texture" in str(e) \
                or "choices" in str(e), (method, args, kwargs, str(e))
        except Exception as e:                 # noqa: BLE001
            raise Misbehaviour(f"Renderer.{method}{tuple(args)} {kwargs}: raw "
                               f"{type(e).__name__}: {e}") from e
        assert time.perf_counter() - t0 < CALL_SECONDS
    assert r.image().shape == (h, w, 4)


# --- file readers ------------------------------------------------------------------------------

def _files(tmp):
    from PIL import Image
    img = (np.arange(6 * 5 * 3) * 37 % 256).astype(np.uint8).reshape(6, 5, 3)
    out = {}
    for ext, fmt in ((".png", "PNG"), (".ppm", "PPM"), (".rgb", "SGI")):
        p = tmp / f"seed{ext}"
        Image.fromarray(img).save(p, format=fmt)
        out[ext] = p.read_bytes()
    Image.fromarray(img[..., 0]).save(tmp / "g.pgm", format="PPM")
    out[".pgm"] = (tmp / "g.pgm").read_bytes()
    return out


@st.composite
def mutated(draw, seeds):
    ext = draw(st.sampled_from(sorted(seeds)))
    data = bytearray(seeds[ext])
    for _ in range(draw(st.integers(0, 6))):
        kind = draw(st.integers(0, 4))
        if kind == 0 and data:                                 # flip a byte
            i = draw(st.integers(0, len(data) - 1))
            data[i] = draw(st.integers(0, 255))
        elif kind == 1:                                        # truncate
            data = data[: draw(st.integers(0, len(data)))]
        elif kind == 2:                                        # a huge size in the header
            i = draw(st.integers(0, min(len(data), 40)))
            data[i:i + 4] = draw(st.sampled_from([b"\xff\xff\xff\xff", b"\x00\x01\x86\xa0",
                                                  b"99999 99999 ", b"\x7f\xff\x7f\xff"]))
        elif kind == 3:                                        # junk appended
            data += draw(st.binary(max_size=64))
        else:                                                  # a header of another format
            data = bytearray(draw(st.sampled_from([b"P6\n", b"P5\n70000 70000\n255\n",
                                                   b"\x01\xda\x01\x01", b"\x89PNG\r\n\x1a\n"]))) + data
    return ext, bytes(data)


def test_file_readers(tmp_path):
    from texgl.imagefile import read_image
    seeds = _files(tmp_path)

    @fuzz(250)
    @given(mutated(seeds))
    def case(sample):
        ext, data = sample
        p = tmp_path / f"fuzz{ext}"
        p.write_bytes(data)
        t0 = time.perf_counter()
        try:
            img = read_image(p)
        except ValueError:
            pass
        except Exception as e:                 # noqa: BLE001
            raise Misbehaviour(f"read_image on a bad {ext} file raised {type(e).__name__}: {e}") from e
        else:
            assert img.dtype == np.uint8 and img.ndim == 3 and 1 <= img.shape[2] <= 4
        assert time.perf_counter() - t0 < CALL_SECONDS

    case()
