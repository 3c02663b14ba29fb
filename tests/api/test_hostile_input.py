"""Issue 13, every case of the fuzz report as a regression test with its expected error.

Bounded memory and time before argument checks (texgl.config.MAX_ALLOCATION,
GLsizei ranges), GL errors or named TypeError/ValueError instead of raw
Python errors, glEnd naming the illegal call, read_image and decompression
bombs, and the Pythonic API's silent wrong images.  Each failing call must
also leave the state as it was (tests/fuzz/glstate.py compares everything
glGet reports, textures, buffers and lists).
"""

from __future__ import annotations

import inspect
import struct
import time
import zlib

import numpy as np
import pytest

import texgl
from texgl import GL, GLU, api
from texgl.errors import ArgumentError, GLError
from tests.fuzz.glstate import diff, snapshot

GL_OUT_OF_MEMORY, GL_INVALID_VALUE, GL_INVALID_OPERATION = 0x0505, 0x0501, 0x0502
INF = float("inf")


@pytest.fixture
def ctx():
    return texgl.Context(32, 32)


@pytest.fixture
def budget(monkeypatch):
    """A 1 GiB budget, so the expected errors do not depend on this machine's memory."""
    monkeypatch.setattr(texgl.config, "MAX_ALLOCATION", 1 << 30)
    return 1 << 30


def fails_cleanly(ctx, call, err=None, exc=GLError, seconds=2.0, match=None):
    """``call()`` raises ``exc`` (with GL error ``err``) quickly and changes no state."""
    before = snapshot(ctx)
    t0 = time.perf_counter()
    with pytest.raises(exc, match=match) as info:
        call()
    elapsed = time.perf_counter() - t0
    assert elapsed < seconds, f"took {elapsed:.1f} s"
    if err is not None:
        assert info.value.err == err, info.value
    assert snapshot(ctx) == before, diff(before, snapshot(ctx))
    return info.value


# --- memory and time: checked before anything is allocated ----------------------------------

def test_teximage2d_16384_squared_without_data(ctx, budget):
    e = fails_cleanly(ctx, lambda: GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 16384, 16384, 0,
                                                   GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None),
                      GL_OUT_OF_MEMORY)
    assert "MAX_ALLOCATION" in str(e)
    # The proxy gives the same answer (spec 3.8.11): it does not fit, so all zeros.
    GL.glTexImage2D(GL.GL_PROXY_TEXTURE_2D, 0, GL.GL_RGBA, 16384, 16384, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)
    assert GL.glGetTexLevelParameteriv(GL.GL_PROXY_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH) == 0
    GL.glTexImage2D(GL.GL_PROXY_TEXTURE_2D, 0, GL.GL_RGBA, 1024, 1024, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)
    assert GL.glGetTexLevelParameteriv(GL.GL_PROXY_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH) == 1024
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1024, 1024, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)                      # and the real call works


def test_teximage3d_2048_cubed_and_its_proxy_agree(ctx):
    # 2048^3 is within MAX_3D_TEXTURE_SIZE but needs ~400 GiB: the proxy says no,
    # the real call is OUT_OF_MEMORY, whatever this machine's default budget.
    GL.glTexImage3D(GL.GL_PROXY_TEXTURE_3D, 0, GL.GL_RGBA, 2048, 2048, 2048, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, None)
    assert GL.glGetTexLevelParameteriv(GL.GL_PROXY_TEXTURE_3D, 0, GL.GL_TEXTURE_WIDTH) == 0
    fails_cleanly(ctx, lambda: GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, 2048, 2048, 2048, 0,
                                               GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None),
                  GL_OUT_OF_MEMORY)
    # Beyond MAX_3D_TEXTURE_SIZE it stays INVALID_VALUE (spec 3.8.1).
    fails_cleanly(ctx, lambda: GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, 4096, 1, 1, 0,
                                               GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None),
                  GL_INVALID_VALUE)


def test_read_pixels_far_larger_than_the_window(ctx, budget):
    fails_cleanly(ctx, lambda: GL.glReadPixels(0, 0, 1 << 16, 1 << 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                  GL_OUT_OF_MEMORY)
    assert len(GL.glReadPixels(0, 0, 32, 32, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)) == 32 * 32 * 4


def test_read_pixels_with_a_huge_pack_row_length(ctx, budget):
    GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, 2 ** 31 - 1)
    # glReadPixels itself resets PACK_ROW_LENGTH only for 1D images (PyOpenGL), so it applies.
    with pytest.raises(GLError) as e:
        GL.glReadPixels(0, 0, 4, 4, GL.GL_RGBA, GL.GL_FLOAT)
    assert e.value.err == GL_OUT_OF_MEMORY


def test_get_tex_image_with_a_huge_pack_row_length(ctx, budget):
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
    GL.glPixelStorei(GL.GL_PACK_ROW_LENGTH, 2 ** 31 - 1)
    with pytest.raises(GLError) as e:
        GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_FLOAT)
    assert e.value.err == GL_OUT_OF_MEMORY


def test_draw_arrays_with_a_count_beyond_glsizei(ctx):
    fails_cleanly(ctx, lambda: GL.glDrawArrays(GL.GL_POINTS, 0, 1 << 31), GL_INVALID_VALUE)
    t0 = time.perf_counter()
    GL.glDrawArrays(GL.GL_POINTS, 0, 2 ** 31 - 1)      # no arrays enabled: nothing is drawn
    assert time.perf_counter() - t0 < 1.0
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, np.zeros((4, 2), np.float32))
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    fails_cleanly(ctx, lambda: GL.glDrawArrays(GL.GL_POINTS, 0, 2 ** 31 - 1), GL_INVALID_OPERATION)
    fails_cleanly(ctx, lambda: GL.glDrawElements(GL.GL_POINTS, 1 << 40, GL.GL_UNSIGNED_INT,
                                                 np.zeros(4, np.uint32)), GL_INVALID_VALUE)


def test_bitmap_checks_its_data_before_sizing_anything(ctx):
    e = fails_cleanly(ctx, lambda: GL.glBitmap(1 << 20, 1 << 20, 0, 0, 1, 1, b"\xff" * 16),
                      GL_INVALID_OPERATION)
    assert "needs" in str(e)


def test_buffer_data_of_a_terabyte(ctx, budget):
    buf = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buf)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, 16, None, GL.GL_STATIC_DRAW)
    fails_cleanly(ctx, lambda: GL.glBufferData(GL.GL_ARRAY_BUFFER, 1 << 40, None, GL.GL_STATIC_DRAW),
                  GL_OUT_OF_MEMORY)
    assert GL.glGetBufferParameteriv(GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_SIZE) == 16
    fails_cleanly(ctx, lambda: GL.glBufferData(GL.GL_ARRAY_BUFFER, 1 << 64, None, GL.GL_STATIC_DRAW),
                  GL_INVALID_VALUE)


@pytest.mark.parametrize("n", [1 << 32, 1 << 63, 2 ** 31])
def test_gen_buffers_counts_beyond_glsizei(ctx, n):
    fails_cleanly(ctx, lambda: GL.glGenBuffers(n), GL_INVALID_VALUE)
    first = int(GL.glGenBuffers(1))              # later calls still work (no OverflowError)
    assert int(GL.glGenBuffers(1)) == first + 1


def test_gen_buffers_large_count_is_cheap_and_names_run_out_with_an_error(ctx, budget):
    t0 = time.perf_counter()
    names = GL.glGenBuffers(1 << 20)
    assert names.shape == (1 << 20,) and time.perf_counter() - t0 < 1.0
    ctx.state.buffers.next_name = 2 ** 32 - 2
    fails_cleanly(ctx, lambda: GL.glGenBuffers(4), GL_OUT_OF_MEMORY)
    assert int(GL.glGenBuffers(1)) == 2 ** 32 - 2


def test_gen_textures_counts(ctx, budget):
    fails_cleanly(ctx, lambda: GL.glGenTextures(1 << 63), GL_INVALID_VALUE)
    t0 = time.perf_counter()
    GL.glGenTextures(1 << 20)
    assert time.perf_counter() - t0 < 1.0
    assert int(GL.glGenTextures(1)) == (1 << 20) + 1


def test_gen_lists_huge_range(ctx):
    fails_cleanly(ctx, lambda: GL.glGenLists(1 << 63), GL_INVALID_VALUE)
    t0 = time.perf_counter()
    first = GL.glGenLists(2 ** 31 - 1)               # O(1), whatever the range
    second = GL.glGenLists(2 ** 31 - 1)
    assert time.perf_counter() - t0 < 0.5
    assert first == 1 and second == 2 ** 31 and GL.glIsList(2 ** 32 - 2)
    # Spec 5.4: when the range cannot be had, 0 -- and no error.
    assert GL.glGenLists(2) == 0 and GL.glGetError() == 0
    GL.glDeleteLists(1, 2 ** 31 - 1)
    assert not GL.glIsList(5) and GL.glIsList(2 ** 31)


def test_glu_disk_with_many_loops(ctx, budget):
    q = GLU.gluNewQuadric()
    e = fails_cleanly(ctx, lambda: GLU.gluDisk(q, 0, 1, 32, 100000), GL_OUT_OF_MEMORY)
    assert "gluDisk" in str(e)
    got = []
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, got.append)
    before = snapshot(ctx)
    GLU.gluDisk(q, 0, 1, 32, 100000)                  # with a callback: GLU's own error path
    assert got == [GLU.GLU_OUT_OF_MEMORY] and snapshot(ctx) == before
    fails_cleanly(ctx, lambda: GLU.gluDisk(q, 0, 1, 32, 2 ** 64 + 5), exc=ValueError,
                  match="gluDisk: argument 'loops'")
    got.clear()
    GLU.gluCylinder(q, 1, 1, 1, 32, 10 ** 7)
    assert got == [GLU.GLU_OUT_OF_MEMORY]


def test_eval_mesh_grid_budget(ctx, budget):
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.zeros((2, 3), np.float32))
    GL.glEnable(GL.GL_MAP1_VERTEX_3)
    GL.glMapGrid1f(2 ** 31 - 1, 0, 1)
    fails_cleanly(ctx, lambda: GL.glEvalMesh1(GL.GL_POINT, 0, 2 ** 31 - 1), GL_OUT_OF_MEMORY)
    fails_cleanly(ctx, lambda: GL.glEvalMesh1(GL.GL_POINT, 0, 2 ** 40), GL_INVALID_VALUE)
    fails_cleanly(ctx, lambda: GL.glMapGrid1f(2 ** 40, 0, 1), GL_INVALID_VALUE)


def test_glut_shape_budget(ctx, budget):
    from texgl import GLUT
    fails_cleanly(ctx, lambda: GLUT.glutSolidSphere(1, 10 ** 5, 10 ** 5), GL_OUT_OF_MEMORY)


def test_context_budget(budget):
    with pytest.raises(GLError) as e:
        texgl.Context(16384, 16384)
    assert e.value.err == GL_OUT_OF_MEMORY


def test_memory_error_never_escapes(ctx, monkeypatch):
    # Should an allocation still fail, the guard reports GL_OUT_OF_MEMORY.
    from texgl.gl import texture
    def boom(*a, **k):
        raise MemoryError("simulated")
    monkeypatch.setattr(texture, "_unpack_image", boom)
    with pytest.raises(GLError) as e:
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
    assert e.value.err == GL_OUT_OF_MEMORY


# --- raw Python errors become GL errors or named TypeError/ValueError ------------------------

def test_glvertex_without_arguments(ctx):
    for fn in (GL.glVertex, GL.glColor, GL.glTexCoord, GL.glNormal, GL.glRasterPos):
        e = fails_cleanly(ctx, fn, exc=TypeError)
        assert isinstance(e, ArgumentError) and fn.__name__ in str(e) and "got 0" in str(e)
    fails_cleanly(ctx, lambda: GL.glVertex(1, 2, 3, 4, 5), exc=TypeError, match="2, 3 or 4")


@pytest.mark.parametrize("call", [
    lambda: GL.glTexImage2Dub(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 0, GL.GL_RGBA, [1, 2, 3, 4]),
    lambda: GL.glTexImage2Df(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 0, GL.GL_RGBA, np.zeros(16, np.float32)),
    lambda: GL.glTexSubImage2Dus(GL.GL_TEXTURE_2D, 0, 0, 0, GL.GL_RGBA, [1, 2]),
    lambda: GL.glTexImage1Dub(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 0, GL.GL_RGBA, 7),
])
def test_typed_image_calls_with_too_few_axes(ctx, call):
    e = fails_cleanly(ctx, call, exc=ValueError, match="argument 'pixels'")
    assert "shape" in str(e)


@pytest.mark.parametrize("call", [
    lambda: GLU.gluSphere(5, 1.0, 8, 8),
    lambda: GLU.gluCylinder(None, 1, 1, 1, 8, 8),
    lambda: GLU.gluDisk("quad", 0, 1, 8, 2),
    lambda: GLU.gluPartialDisk([], 0, 1, 8, 2, 0, 90),
    lambda: GLU.gluQuadricDrawStyle(3, GLU.GLU_FILL),
    lambda: GLU.gluQuadricNormals(None, GLU.GLU_SMOOTH),
    lambda: GLU.gluQuadricTexture(object(), True),
    lambda: GLU.gluQuadricOrientation(1.5, GLU.GLU_INSIDE),
    lambda: GLU.gluQuadricCallback(7, GLU.GLU_ERROR, print),
])
def test_glu_calls_with_a_non_quadric(ctx, call):
    fails_cleanly(ctx, call, exc=TypeError, match="argument 'quad' must be a GLUquadric")


INF_CALLS = [
    ("glViewport", lambda: GL.glViewport(0, 0, INF, 4), "width"),
    ("glTexImage2D", lambda: GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, INF, 4, 0, GL.GL_RGBA,
                                             GL.GL_UNSIGNED_BYTE, None), "width"),
    ("glGenTextures", lambda: GL.glGenTextures(INF), "n"),
    ("glGenBuffers", lambda: GL.glGenBuffers(float("nan")), "n"),
    ("glGenLists", lambda: GL.glGenLists(INF), "range"),
    ("glDrawArrays", lambda: GL.glDrawArrays(GL.GL_POINTS, 0, INF), "count"),
    ("glReadPixels", lambda: GL.glReadPixels(0, 0, INF, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), "width"),
    ("glBitmap", lambda: GL.glBitmap(INF, 1, 0, 0, 0, 0, b"\0"), "width"),
    ("glPixelStorei", lambda: GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, INF), "param"),
    ("glBindTexture", lambda: GL.glBindTexture(GL.GL_TEXTURE_2D, INF), "texture"),
    ("glEnable", lambda: GL.glEnable(INF), "cap"),
    ("glMapGrid1f", lambda: GL.glMapGrid1f(INF, 0, 1), "un"),
    ("glEvalMesh1", lambda: GL.glEvalMesh1(GL.GL_POINT, 0, INF), "i2"),
    ("glRasterPos2i", lambda: GL.glRasterPos2i(INF, 0), None),
    ("glVertex2i", lambda: GL.glVertex2i(0, INF), None),
    ("glColor3ub", lambda: GL.glColor3ub(INF, 0, 0), None),
    ("glNewList", lambda: GL.glNewList(INF, GL.GL_COMPILE), "list"),
    ("glScissor", lambda: GL.glScissor(0, 0, INF, 1), "width"),
    ("glStencilFunc", lambda: GL.glStencilFunc(GL.GL_ALWAYS, INF, 1), "ref"),
    ("gluSphere", lambda: GLU.gluSphere(GLU.gluNewQuadric(), 1, INF, 4), "slices"),
]


@pytest.mark.parametrize("name, call, arg", INF_CALLS, ids=[c[0] for c in INF_CALLS])
def test_inf_as_an_integer_argument(ctx, name, call, arg):
    e = fails_cleanly(ctx, call, exc=ValueError)
    assert isinstance(e, ArgumentError) and str(e).startswith(name), e
    if arg is not None:
        assert f"argument {arg!r}" in str(e), e


def _entry_points():
    names = [n for n in dir(GL) if n.startswith("gl") and callable(getattr(GL, n))]
    return sorted(set(names))


def _positional_count(fn):
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return None
    params = [p for p in sig.parameters.values() if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
              and p.default is p.empty]
    if any(p.kind == p.VAR_POSITIONAL for p in sig.parameters.values()):
        return None
    return len(params)


@pytest.mark.parametrize("bad", [INF, float("nan"), None, "x", 1 << 70],
                         ids=["inf", "nan", "None", "str", "2**70"])
def test_no_entry_point_lets_a_raw_python_error_escape(ctx, bad):
    """Every GL entry point, each positional argument in turn set to ``bad``."""
    escaped = []
    for name in _entry_points():
        fn = getattr(GL, name)
        n = _positional_count(fn)
        if not n:
            continue
        for i in range(n):
            args = [0] * n
            args[i] = bad
            texgl.Context(8, 8)
            try:
                fn(*args)
            except (GLError, ArgumentError):
                pass
            except NotImplementedError:
                pass
            except Exception as e:              # noqa: BLE001 - that is what we look for
                escaped.append(f"{name}{tuple(args)}: {type(e).__name__}: {e}")
    assert not escaped, "\n".join(escaped[:30])


def test_teximage2d_width_none_names_the_argument(ctx):
    fails_cleanly(ctx, lambda: GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, None, 4, 0,
                                               GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None),
                  exc=TypeError, match="glTexImage2D: argument 'width' must be an integer")
    fails_cleanly(ctx, lambda: GL.glTexImage2D(target=GL.GL_TEXTURE_2D, level=0, internalformat=GL.GL_RGBA,
                                               width=None, height=4, border=0, format=GL.GL_RGBA,
                                               type=GL.GL_UNSIGNED_BYTE),
                  exc=TypeError, match="argument 'width'")


# --- read_image: every bad file is a ValueError, bombs included ---------------------------------

def _png(w, h, body=b""):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(body)) + \
        chunk(b"IEND", b"")


@pytest.mark.parametrize("name, data", [
    ("bomb.png", _png(100000, 100000)),
    ("bomb.ppm", b"P6\n100000 100000\n255\n" + b"\0" * 64),
    ("bomb.pgm", b"P5\n65535 65535\n255\n" + b"\0" * 64),
    ("bomb.rgb", struct.pack(">hbbHHHH", 474, 0, 1, 3, 65535, 65535, 3) + b"\0" * 512),
    ("medium.png", _png(20000, 20000)),        # under Pillow's own bomb limit, over texgl's
])
def test_read_image_decompression_bombs(tmp_path, name, data):
    from texgl.imagefile import read_image
    (tmp_path / name).write_bytes(data)
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=name):
        read_image(tmp_path / name, max_pixels=1 << 24)
    assert time.perf_counter() - t0 < 2.0


def test_read_image_limit_is_configurable(tmp_path, monkeypatch):
    from PIL import Image

    from texgl.imagefile import read_image
    Image.fromarray(np.zeros((8, 8, 3), np.uint8)).save(tmp_path / "a.png")
    assert read_image(tmp_path / "a.png").shape == (8, 8, 3)
    with pytest.raises(ValueError, match="more than the 63 pixels"):
        read_image(tmp_path / "a.png", max_pixels=63)
    monkeypatch.setattr(texgl.config, "MAX_IMAGE_PIXELS", 10)
    with pytest.raises(ValueError, match="MAX_IMAGE_PIXELS"):
        read_image(tmp_path / "a.png")


def test_read_image_corrupt_files_are_value_errors(tmp_path):
    from PIL import Image

    from texgl.imagefile import read_image
    Image.fromarray((np.arange(300) % 256).astype(np.uint8).reshape(10, 10, 3)).save(tmp_path / "ok.png")
    Image.fromarray((np.arange(300) % 256).astype(np.uint8).reshape(10, 10, 3)).save(
        tmp_path / "ok.rgb", format="SGI")
    rng = np.random.default_rng(13)
    for src in ("ok.png", "ok.rgb"):
        raw = bytearray((tmp_path / src).read_bytes())
        for k in range(40):
            bad = bytearray(raw)
            for pos in rng.integers(0, len(bad), 1 + k % 5):
                bad[pos] = rng.integers(0, 256)
            cut = bad[: rng.integers(1, len(bad))] if k % 3 == 0 else bad
            p = tmp_path / f"bad{k}{src[2:]}"
            p.write_bytes(bytes(cut))
            try:
                img = read_image(p)
            except ValueError:
                continue
            assert img.dtype == np.uint8 and img.ndim == 3


# --- glBegin/glEnd: the error raised by glEnd names the illegal call ----------------------------

def test_gl_end_names_the_first_illegal_call(ctx):
    before = snapshot(ctx)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
    GL.glMatrixMode(GL.GL_PROJECTION)            # a second illegal call: the first one is named
    with pytest.raises(GLError) as e:
        GL.glEnd()
    assert e.value.err == GL_INVALID_OPERATION and e.value.baseOperation == "glEnd"
    assert e.value.origin == "glTexImage2D" and "glTexImage2D(" in str(e.value)
    assert snapshot(ctx) == before
    GL.glBegin(GL.GL_POINTS)
    GL.glGetError()
    with pytest.raises(GLError, match="glGetError"):
        GL.glEnd()


# --- the Pythonic API never draws a silently wrong image ----------------------------------------

QUAD = [[-1, -1], [1, -1], [1, 1], [-1, 1]]


def test_mipmap_filter_builds_mipmaps():
    r = api.Renderer(16, 16)
    checker = (np.indices((64, 64)).sum(0) % 2 * 255).astype(np.uint8)
    tex = r.texture(checker, filter="linear_mipmap_linear")
    assert len(tex.levels) == 7
    r.clear((0, 0, 0, 1))
    r.draw("quads", QUAD, texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], texture=tex, env="replace")
    img = r.image()[..., 0]
    assert 100 < img.mean() < 155 and img.max() < 200         # grey: averaged, not plain white
    with pytest.raises(ValueError, match="mipmaps=True"):
        r.texture(checker, filter="nearest_mipmap_nearest", mipmaps=False)
    plain = r.texture(checker, filter="nearest")
    plain.set_filter("linear_mipmap_nearest")                 # switching later builds them too
    assert len(plain.levels) == 7


def test_textures_belong_to_their_renderer():
    r1, r2 = api.Renderer(8, 8), api.Renderer(8, 8)
    t1 = r1.texture(np.full((2, 2, 3), 255, np.uint8))
    r2.texture(np.zeros((2, 2, 3), np.uint8))                  # same GL name in r2
    with pytest.raises(ValueError, match="belongs to another Renderer"):
        r2.draw("quads", QUAD, texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], texture=t1)


@pytest.mark.parametrize("dtype, value, expect", [
    (np.uint16, 32768, 128), (np.uint16, 65535, 255), (np.int16, 16384, 128),
    (np.uint32, 2 ** 31, 128), (np.int8, 127, 255), (np.uint8, 64, 64),
    (np.int64, 2 ** 62, 128), (np.bool_, True, 255),
])
def test_integer_images_are_normalised_by_their_range(dtype, value, expect):
    r = api.Renderer(4, 4)
    tex = r.texture(np.full((2, 2), value, dtype), filter="nearest")
    r.draw("quads", QUAD, texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], texture=tex, env="replace")
    assert abs(int(r.image()[2, 2, 0]) - expect) <= 1


@pytest.mark.parametrize("call, exc, words", [
    (lambda r, t: r.draw("triangles", [[0, 0], [1, 0], [0, 1]], colors=[1, 0, 0]), ValueError,
     ["colors", "(3, 3)", "(3, 4)"]),
    (lambda r, t: r.draw("points", [[0, 0], [1, 1]], indices=[0, -1]), ValueError, ["indices", "0..1"]),
    (lambda r, t: r.draw("points", [[0, 0]], texture=5), TypeError, ["texture", "Texture"]),
    (lambda r, t: api.choices("wrapmode"), ValueError, ["wrap", "filter", "capability"]),
    (lambda r, t: r.draw("point", [[0, 0]]), ValueError, ["points", "triangle_fan"]),
    (lambda r, t: r.clear((1, 0)), ValueError, ["3 or 4"]),
    (lambda r, t: t.set_wrap("wrapped"), ValueError, ["mirrored_repeat"]),
    (lambda r, t: t.set_filter("linear", "linear_mipmap_linear"), ValueError, ["mag", "nearest"]),
    (lambda r, t: r.texture(np.zeros((2, 2), complex)), TypeError, ["numeric"]),
    (lambda r, t: r.texture(np.zeros((0, 2))), ValueError, ["no texels"]),
    (lambda r, t: api.Renderer(0, 4), ValueError, ["width", "1..16384"]),
    (lambda r, t: api.Renderer(4.5, 4), TypeError, ["width"]),
    (lambda r, t: r.enable("depth"), ValueError, ["depth_test"]),
    (lambda r, t: r.draw("points", [[0, 0]], env_color="red"), (TypeError, ValueError), ["env_color"]),
])
def test_pythonic_api_errors_list_the_choices(call, exc, words):
    r = api.Renderer(4, 4)
    t = r.texture(np.zeros((2, 2), np.uint8))
    with pytest.raises(exc) as e:
        call(r, t)
    for w in words:
        assert w in str(e.value), (w, str(e.value))
