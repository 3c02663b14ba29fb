"""texgl.bump: normal maps, height maps, tangent frames (mirroring), tangent-space light
colours and the DOT3 identity, the normalization cube map, quadric and GLUT meshes."""

from __future__ import annotations

import numpy as np
import pytest

from texgl import bump

# --- encoding and normal maps ----------------------------------------------------------------


def test_encoding_rounds_half_up_and_clips():
    v = np.array([0.0, 1.0, -1.0, 0.5, -0.5, 2.0, -3.0, 1 / 255])
    e = bump.encode_vectors(v)
    assert e.tolist() == [128, 255, 0, 191, 64, 255, 0, 128]
    assert np.allclose(bump.decode_vectors(np.array([0, 255, 128], np.uint8)), [-1, 1, 1 / 255])
    with pytest.raises(TypeError, match="rgb must be uint8"):
        bump.decode_vectors(np.zeros(3))
    with pytest.raises(ValueError, match="non-finite"):
        bump.encode_vectors([np.nan])


def test_flat_height_gives_128_128_255():
    for wrap in (True, False, (True, False)):
        nm = bump.normal_map(np.full((5, 7), 0.3), wrap=wrap)
        assert nm.shape == (5, 7, 3) and nm.dtype == np.uint8
        assert np.all(nm == [128, 128, 255])
    assert np.all(bump.normal_map(np.zeros((4, 4, 1), np.uint8)) == [128, 128, 255])


def test_ramp_in_s_tilts_the_normal_against_the_slope():
    i = np.arange(8, dtype=float)
    h = np.tile(0.1 * i, (6, 1))                      # h rises with s (column i)
    n = bump.normal_map(h, strength=2.0, wrap=False, encode=False)
    expect = np.array([-0.2, 0.0, 1.0]) / np.hypot(0.2, 1.0)
    assert np.allclose(n, expect)                     # one-sided edges see the same slope
    enc = bump.normal_map(h, strength=2.0, wrap=False)
    assert np.array_equal(enc[2, 3], np.floor((expect + 1) * 127.5 + 0.5).astype(np.uint8))
    # Rows are t: a ramp along the rows tilts y.
    nt = bump.normal_map(h.T.copy(), strength=2.0, wrap=False, encode=False)
    assert np.allclose(nt[3, 2], [0.0, -0.2 / np.hypot(0.2, 1), 1 / np.hypot(0.2, 1)])


def test_central_differences_and_wrap():
    rng = np.random.default_rng(0)
    h = rng.random((6, 9))
    n = bump.normal_map(h, strength=1.5, encode=False)
    j, i = 0, 8                                        # a corner: wrap reaches across both edges
    ds = (h[j, 0] - h[j, 7]) / 2
    dt = (h[1, i] - h[5, i]) / 2
    v = np.array([-1.5 * ds, -1.5 * dt, 1.0])
    assert np.allclose(n[j, i], v / np.linalg.norm(v))
    ns = bump.normal_map(h, strength=1.5, wrap=(True, False), encode=False)
    dt1 = h[1, i] - h[0, i]                            # one-sided at the clamped t edge
    v = np.array([-1.5 * ds, -1.5 * dt1, 1.0])
    assert np.allclose(ns[j, i], v / np.linalg.norm(v))
    assert np.allclose(np.linalg.norm(n, axis=-1), 1.0)


def test_uint8_heights_scale_to_unit_range():
    h8 = (np.arange(16, dtype=np.uint8) * 17).reshape(4, 4)
    assert np.array_equal(bump.normal_map(h8), bump.normal_map(h8 / 255.0))


@pytest.mark.parametrize("call, exc, match", [
    (lambda: bump.normal_map(np.zeros((4, 4, 3))), ValueError, "height_from_image"),
    (lambda: bump.normal_map(np.zeros(4)), ValueError, "height must be"),
    (lambda: bump.normal_map(np.zeros((4, 4)), strength="x"), TypeError, "strength"),
    (lambda: bump.normal_map(np.zeros((4, 4)), wrap="yes"), TypeError, "wrap must be"),
    (lambda: bump.normal_map(np.full((4, 4), np.inf)), ValueError, "non-finite"),
    (lambda: bump.height_from_image(np.zeros((4, 4, 5))), ValueError, "c in 1..4"),
    (lambda: bump.height_from_image(np.zeros((4, 4), np.int32)), TypeError, "uint8 or uint16"),
    (lambda: bump.height_from_image(np.array([["a"]])), TypeError, "numeric image"),
    (lambda: bump.height_from_image(np.zeros((0, 3))), ValueError, "no pixels"),
    (lambda: bump.normalization_cube_map(0), ValueError, "1..4096"),
    (lambda: bump.normalization_cube_map(2.0), TypeError, "size must be an int"),
])
def test_bad_image_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_height_from_image_formats(tmp_path):
    rgb = np.zeros((2, 3, 3), np.uint8)
    rgb[0, 0] = (255, 0, 0)
    rgb[1, 2] = (10, 200, 30)
    h = bump.height_from_image(rgb)
    assert h.shape == (2, 3)
    assert np.isclose(h[0, 0], 0.299)
    assert np.isclose(h[1, 2], (0.299 * 10 + 0.587 * 200 + 0.114 * 30) / 255)
    rgba = np.concatenate([rgb, np.full((2, 3, 1), 7, np.uint8)], axis=2)
    assert np.array_equal(bump.height_from_image(rgba), h)             # alpha ignored
    la = np.stack([rgb[..., 1], rgb[..., 0]], axis=2)
    assert np.allclose(bump.height_from_image(la), rgb[..., 1] / 255)
    assert np.allclose(bump.height_from_image(np.array([[65535, 0]], np.uint16)), [[1, 0]])
    assert np.array_equal(bump.height_from_image(np.array([[0.25, 2.0]])), [[0.25, 2.0]])
    # A file is read top row first and returned in GL row order (row 0 = t = 0).
    from PIL import Image
    grey = np.array([[0, 50], [100, 250]], np.uint8)        # top row first, as PNG stores it
    Image.fromarray(grey).save(tmp_path / "h.png")
    assert np.allclose(bump.height_from_image(tmp_path / "h.png"), grey[::-1] / 255)


# --- normalization cube map -------------------------------------------------------------------

def test_normalization_cube_map_encodes_face_directions():
    n = 8
    cube = bump.normalization_cube_map(n)
    assert cube.shape == (6, n, n, 3) and cube.dtype == np.uint8
    # Spec 3.8.6 table inverted: face -> direction (ma, sc, tc) for s, t at texel centres.
    s = (np.arange(n) + 0.5) / n
    sc, tc = np.meshgrid(2 * s - 1, 2 * s - 1)             # [j, i]: tc from row j, sc from column i
    one = np.ones_like(sc)
    faces = [np.stack([one, -tc, -sc], -1), np.stack([-one, -tc, sc], -1),
             np.stack([sc, one, tc], -1), np.stack([sc, -one, -tc], -1),
             np.stack([sc, -tc, one], -1), np.stack([-sc, -tc, -one], -1)]
    for f, d in enumerate(faces):
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        assert np.array_equal(cube[f], bump.encode_vectors(d)), f


# --- tangent frames ---------------------------------------------------------------------------

def _quad_grid(n=3, s_sign=1.0, mirror_right=False):
    c = np.linspace(-1, 1, n + 1)
    x, y = np.meshgrid(c, c)
    pos = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    s = s_sign * pos[:, 0]
    if mirror_right:
        s = -np.abs(pos[:, 0])                              # s mirrored about x = 0
    tex = np.stack([s, pos[:, 1]], -1)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c2, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    tri = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c2], -1).reshape(-1, 3)])
    nrm = np.tile([0.0, 0.0, 1.0], (len(pos), 1))
    return pos, nrm, tex, tri


def _check_orthonormal(fr):
    for v in (fr.tangents, fr.bitangents, fr.normals):
        assert np.allclose(np.linalg.norm(v, axis=1), 1.0)
    assert np.allclose(np.einsum("ij,ij->i", fr.tangents, fr.normals), 0.0, atol=1e-12)
    assert np.allclose(fr.bitangents, fr.handedness[:, None] * np.cross(fr.normals, fr.tangents))
    assert set(np.unique(fr.handedness)) <= {-1.0, 1.0}


def test_planar_frames_follow_the_texture_axes():
    pos, nrm, tex, tri = _quad_grid()
    fr = bump.tangent_frames(pos, nrm, tex, tri)
    _check_orthonormal(fr)
    assert np.allclose(fr.tangents, [1, 0, 0]) and np.allclose(fr.bitangents, [0, 1, 0])
    assert np.all(fr.handedness == 1)
    # Texture rotated by 90 degrees on the surface: s runs along +y, t along -x.
    fr = bump.tangent_frames(pos, nrm, np.stack([pos[:, 1], -pos[:, 0]], -1), tri.reshape(-1))
    assert np.allclose(fr.tangents, [0, 1, 0]) and np.allclose(fr.bitangents, [-1, 0, 0])
    assert np.all(fr.handedness == 1)


def test_mirrored_texture_has_negative_handedness():
    pos, nrm, tex, tri = _quad_grid(s_sign=-1.0)
    fr = bump.tangent_frames(pos, nrm, tex, tri)
    _check_orthonormal(fr)
    assert np.allclose(fr.tangents, [-1, 0, 0]) and np.allclose(fr.bitangents, [0, 1, 0])
    assert np.all(fr.handedness == -1)


def test_mirror_seam_keeps_valid_frames():
    pos, nrm, tex, tri = _quad_grid(n=4, mirror_right=True)
    fr = bump.tangent_frames(pos, nrm, tex, tri)
    _check_orthonormal(fr)
    left, right = pos[:, 0] < -1e-9, pos[:, 0] > 1e-9
    # Left half: s = x (T = +x, right-handed); right half: s = -x (T = -x, mirrored).
    assert np.allclose(fr.tangents[left], [1, 0, 0]) and np.all(fr.handedness[left] == 1)
    assert np.allclose(fr.tangents[right], [-1, 0, 0]) and np.all(fr.handedness[right] == -1)
    assert np.allclose(fr.bitangents, [0, 1, 0])          # t runs the same way on both sides
    # The seam vertices take one side's frame instead of a cancelled mixture.
    seam = ~(left | right)
    assert np.allclose(np.abs(fr.tangents[seam, 0]), 1.0)


def test_frames_on_a_curved_mesh_match_the_analytic_sphere():
    mesh = bump.quadric_mesh("sphere", 2.0, 48, 24)
    fr = bump.tangent_frames(mesh.positions, mesh.normals, mesh.texcoords, mesh.triangles)
    _check_orthonormal(fr)
    _check_orthonormal(mesh.frames)
    away = np.abs(mesh.normals[:, 2]) < 0.95               # away from the poles
    assert np.min(np.einsum("ij,ij->i", fr.tangents[away], mesh.frames.tangents[away])) > 0.995
    assert np.min(np.einsum("ij,ij->i", fr.bitangents[away], mesh.frames.bitangents[away])) > 0.995
    assert np.all(fr.handedness[away] == 1)


def test_degenerate_texture_mapping_and_unused_vertices():
    pos = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], float)
    nrm = np.tile([0, 0, 1.0], (4, 1))
    tex = np.array([[0.3, 0.2]] * 4)                          # every vertex the same (s, t)
    fr = bump.tangent_frames(pos, nrm, tex, [[0, 1, 2]])
    _check_orthonormal(fr)
    assert np.all(fr.handedness == 1)


@pytest.mark.parametrize("call, exc, match", [
    (lambda: bump.tangent_frames(np.zeros((3, 2)), np.zeros((3, 3)), np.zeros((3, 2))), ValueError,
     r"positions must be \(n, 3\)"),
    (lambda: bump.tangent_frames(np.zeros((3, 3)), np.zeros((2, 3)), np.zeros((3, 2))), ValueError,
     "normals has 2 rows"),
    (lambda: bump.tangent_frames(np.zeros((4, 3)), np.ones((4, 3)), np.zeros((4, 2))), ValueError,
     "multiple of 3"),
    (lambda: bump.tangent_frames(np.zeros((3, 3)), np.ones((3, 3)), np.zeros((3, 2)), [0, 1, 3]),
     ValueError, "indices must be in 0..2"),
    (lambda: bump.tangent_frames(np.zeros((3, 3)), np.ones((3, 3)), np.zeros((3, 2)), [0.0, 1, 2]),
     TypeError, "indices must be integers"),
    (lambda: bump.tangent_frames(np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 2))), ValueError,
     "zero-length"),
    (lambda: bump.tangent_frames(np.full((3, 3), np.nan), np.ones((3, 3)), np.zeros((3, 2))),
     ValueError, "non-finite"),
])
def test_bad_mesh_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


# --- tangent-space light and the DOT3 identity --------------------------------------------------

def test_light_in_tangent_space_on_a_flat_wall():
    pos, nrm, tex, tri = _quad_grid()
    fr = bump.tangent_frames(pos, nrm, tex, tri)
    light = np.array([0.3, -0.4, 1.5, 1.0])
    v = bump.light_to_tangent_space(pos, fr, light, encode=False)
    ref = light[:3] - pos
    assert np.allclose(v, ref / np.linalg.norm(ref, axis=1, keepdims=True))
    c = bump.light_to_tangent_space(pos, fr, light)
    assert np.allclose(c, (v + 1) / 2)
    # Directional light (w = 0, or a 3-vector): the same everywhere.
    d = bump.light_to_tangent_space(pos, fr, (0.0, 0.0, 2.0, 0.0), encode=False)
    assert np.allclose(d, [0, 0, 1])
    assert np.allclose(bump.light_to_tangent_space(pos, fr, (0.0, 3.0, 4.0)), [0.5, 0.8, 0.9])
    # A mirrored texture flips the tangent-space x of the same object-space light.
    frm = bump.tangent_frames(pos, nrm, tex * [-1, 1], tri)
    vm = bump.light_to_tangent_space(pos, frm, light, encode=False)
    assert np.allclose(vm, v * [-1, 1, 1])
    # A vertex at the light gets straight up.
    at = bump.light_to_tangent_space(pos[:1], _slice(fr, 0), (*pos[0], 1.0), encode=False)
    assert np.allclose(at, [0, 0, 1])


def _slice(fr, i):
    return bump.TangentFrames(fr.tangents[i:i + 1], fr.bitangents[i:i + 1], fr.normals[i:i + 1],
                              fr.handedness[i:i + 1])


def test_dot3_of_encoded_light_and_normal_is_the_diffuse_term():
    """GL's DOT3_RGB: 4 sum (a0 - 1/2)(a1 - 1/2) on the encoded vectors = L . n (to 8 bits)."""
    rng = np.random.default_rng(3)
    h = rng.random((8, 8))
    n = bump.normal_map(h, strength=2.0, encode=False)
    nm = bump.normal_map(h, strength=2.0)
    mesh = bump.quadric_mesh("sphere", 1.0, 12, 6)
    col = bump.light_to_tangent_space(mesh.positions, mesh.frames, (1.0, 2.0, 3.0, 0.0))
    lv = bump.light_to_tangent_space(mesh.positions, mesh.frames, (1.0, 2.0, 3.0, 0.0), encode=False)
    c8 = np.floor(col * 255 + 0.5) / 255                    # the colour as an 8-bit GL colour
    dot = 4 * np.einsum("ik,jk->ij", c8 - 0.5, nm.reshape(-1, 3) / 255 - 0.5)
    assert np.allclose(dot, lv @ n.reshape(-1, 3).T, atol=0.03)


def test_light_bad_input():
    pos, nrm, tex, tri = _quad_grid()
    fr = bump.tangent_frames(pos, nrm, tex, tri)
    with pytest.raises(ValueError, match="3 or 4 finite numbers"):
        bump.light_to_tangent_space(pos, fr, (1, 2))
    with pytest.raises(TypeError, match="frames must be a TangentFrames"):
        bump.light_to_tangent_space(pos, (1, 2, 3), (1, 2, 3))
    with pytest.raises(ValueError, match="positions has"):
        bump.light_to_tangent_space(pos[:3], fr, (1, 2, 3))
    with pytest.raises(TypeError, match="encode must be a bool"):
        bump.light_to_tangent_space(pos, fr, (1, 2, 3), encode="yes")


# --- quadrics: the vertices gluSphere / gluCylinder / gluDisk draw -------------------------------

def _captured(monkeypatch, draw):
    """Run a GLU call on a texgl context and capture the primitives it sends to the pipeline."""
    import texgl
    import texgl.GLU as GLU
    from texgl.state import draw as state_draw
    segments = []
    def capture_runs(ctx, runs, positions, records):
        for _kind, modes, starts, rows in runs:
            for i, mode in enumerate(modes):
                sl = slice(rows.start + starts[i], rows.start + starts[i + 1])
                segments.append((mode, positions[sl], records[sl]))

    monkeypatch.setattr(state_draw, "draw_runs", capture_runs)
    texgl.Context(16, 16)
    q = GLU.gluNewQuadric()
    GLU.gluQuadricTexture(q, True)
    draw(GLU, q)
    return segments


def _vertex_rows(segments):
    from texgl.pipeline.vertex import VertexRecord
    pos = np.concatenate([s[1][:, :3] for s in segments]).astype(np.float32)
    rec = np.concatenate([s[2] for s in segments])
    nrm = rec[:, VertexRecord.NORMAL]
    tex = rec[:, VertexRecord.texcoord(0)][:, :2]
    return pos, nrm, tex


@pytest.mark.parametrize("kind, args, glu", [
    ("sphere", (1.5, 10, 7), lambda G, q: G.gluSphere(q, 1.5, 10, 7)),
    ("cylinder", (1.0, 0.4, 2.0, 9, 3), lambda G, q: G.gluCylinder(q, 1.0, 0.4, 2.0, 9, 3)),
    ("disk", (0.3, 1.2, 8, 3), lambda G, q: G.gluDisk(q, 0.3, 1.2, 8, 3)),
    ("partial_disk", (0.0, 1.0, 7, 2, 20.0, 250.0), lambda G, q: G.gluPartialDisk(q, 0.0, 1.0, 7, 2, 20.0, 250.0)),
])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
def test_quadric_mesh_has_the_vertices_glu_draws(monkeypatch, kind, args, glu, orientation):
    def call(G, q):
        G.gluQuadricOrientation(q, G.GLU_OUTSIDE if orientation == "outside" else G.GLU_INSIDE)
        glu(G, q)
    segs = _captured(monkeypatch, call)
    assert segs
    pos, nrm, tex = _vertex_rows(segs)
    mesh = bump.quadric_mesh(kind, *args, orientation=orientation)
    mp, mn, mt = (mesh.positions.astype(np.float32), mesh.normals.astype(np.float32),
                  mesh.texcoords.astype(np.float32))
    # Every vertex GLU emits is a mesh vertex, bit for bit (position, normal, texcoord).
    key = {tuple(np.r_[p, t].tolist()): k for k, (p, t) in enumerate(zip(mp, mt))}
    for p, n, t in zip(pos, nrm, tex):
        k = key.get(tuple(np.r_[p, t].tolist()))
        assert k is not None, (p, t)
        if kind in ("sphere", "cylinder"):
            assert np.array_equal(mn[k], n)
    # The triangles cover the same surface, with the same facing.
    from texgl.pipeline import primitive as assembly
    area_glu, abs_glu = np.zeros(3), 0.0
    for mode, p4, _rec in segs:
        tri = assembly.assemble(mode, len(p4)).triangles
        a, b, c = (p4[tri[:, k], :3] for k in range(3))
        cr = np.cross(b - a, c - a)
        area_glu += cr.sum(axis=0)
        abs_glu += np.linalg.norm(cr, axis=1).sum()
    a, b, c = (mesh.positions[mesh.triangles[:, k]] for k in range(3))
    cr = np.cross(b - a, c - a)
    assert np.allclose(cr.sum(axis=0), area_glu, atol=1e-5)
    assert np.isclose(np.linalg.norm(cr, axis=1).sum(), abs_glu, rtol=1e-6)
    _check_orthonormal(mesh.frames)
    assert np.all(mesh.frames.handedness == (1 if orientation == "outside" else -1))


def test_quadric_mesh_bad_input():
    with pytest.raises(ValueError, match="kind must be one of"):
        bump.quadric_mesh("torus", 1, 2, 3)
    with pytest.raises(ValueError, match=r"sphere takes \(radius, slices, stacks\)"):
        bump.quadric_mesh("sphere", 1.0, 8)
    with pytest.raises(ValueError, match="GLU_INVALID_VALUE"):
        bump.quadric_mesh("sphere", 1.0, 1, 8)
    with pytest.raises(ValueError, match="orientation must be"):
        bump.quadric_mesh("disk", 0, 1, 8, 2, orientation="in")
    with pytest.raises(TypeError, match="slices must be an int"):
        bump.quadric_mesh("cylinder", 1, 1, 1, 8.5, 2)


def test_quadric_mesh_does_not_change_drawing(monkeypatch):
    segs_before = _captured(monkeypatch, lambda G, q: G.gluSphere(q, 1.0, 8, 4))
    bump.quadric_mesh("sphere", 1.0, 8, 4)
    segs_after = _captured(monkeypatch, lambda G, q: G.gluSphere(q, 1.0, 8, 4))
    assert len(segs_before) == len(segs_after)
    for (m0, p0, r0), (m1, p1, r1) in zip(segs_before, segs_after):
        assert m0 == m1 and np.array_equal(p0, p1) and np.array_equal(r0, r1)


# --- GLUT shapes ----------------------------------------------------------------------------------

def test_teapot_mesh_uses_freeglut_texcoords():
    from texgl.glut import teapot
    geom = teapot.freeglut_teapot(1.0, False)
    mesh = bump.shape_mesh("teapot", 1.0)
    assert np.array_equal(mesh.positions, geom.vertices.astype(np.float64))
    assert np.array_equal(mesh.texcoords, geom.texcoords.astype(np.float64))
    assert np.array_equal(mesh.triangles.reshape(-1), geom.batch()[1])
    _check_orthonormal(mesh.frames)


def test_shapes_with_texgen_planes():
    planes = ((0.5, 0.0, 0.0, 0.5), (0.0, 0.5, 0.0, 0.5))
    cube = bump.shape_mesh("cube", 2.0, planes=planes)
    _check_orthonormal(cube.frames)
    front = cube.normals[:, 2] > 0.5
    back = cube.normals[:, 2] < -0.5
    assert np.allclose(cube.frames.tangents[front], [1, 0, 0]) and np.all(cube.frames.handedness[front] == 1)
    assert np.allclose(cube.frames.tangents[back], [1, 0, 0]) and np.all(cube.frames.handedness[back] == -1)
    assert np.allclose(cube.texcoords, 0.5 * cube.positions[:, :2] + 0.5)
    torus = bump.shape_mesh("torus", 0.3, 1.0, 8, 12, planes=planes)
    _check_orthonormal(torus.frames)
    assert torus.indices.dtype == np.uint32 and torus.indices.size == torus.triangles.size


def test_shape_mesh_bad_input():
    with pytest.raises(ValueError, match="glutSolidTorus has no texture coordinates"):
        bump.shape_mesh("torus", 0.3, 1.0, 8, 12)
    with pytest.raises(ValueError, match="kind must be one of"):
        bump.shape_mesh("teacup", 1.0)
    with pytest.raises(ValueError, match=r"cube takes \(size\)"):
        bump.shape_mesh("cube")
    with pytest.raises(ValueError, match="planes must be two finite 4-vectors"):
        bump.shape_mesh("cube", 1.0, planes=(1, 2, 3))
    with pytest.raises(TypeError, match="slices must be an int"):
        bump.shape_mesh("sphere", 1.0, 8.0, 4)
