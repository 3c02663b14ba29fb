"""texgl.procedural: Perlin's improved noise against his reference code, the classic
wood/block formulas, fbm/turbulence sums, seeds, band limiting, colour maps, baking."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from texgl import procedural as pt
from texgl.pipeline.kernels import noise as K

# --- a direct transcription of Ken Perlin's reference Java (ImprovedNoise, 2002) ------------

_PERM = [151, 160, 137, 91, 90, 15,
         131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21, 10, 23,
         190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33,
         88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166,
         77, 146, 158, 231, 83, 111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244,
         102, 143, 54, 65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196,
         135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64, 52, 217, 226, 250, 124, 123,
         5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42,
         223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9,
         129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218, 246, 97, 228,
         251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107,
         49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254,
         138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180]
P_JAVA = _PERM + _PERM


def j_fade(t):
    return t * t * t * (t * (t * 6 - 15) + 10)


def j_lerp(t, a, b):
    return a + t * (b - a)


def j_grad(hash_, x, y, z):
    h = hash_ & 15
    u = x if h < 8 else y
    v = y if h < 4 else (x if h == 12 or h == 14 else z)
    return (u if (h & 1) == 0 else -u) + (v if (h & 2) == 0 else -v)


def j_noise(x, y, z, p=P_JAVA):
    X = int(math.floor(x)) & 255
    Y = int(math.floor(y)) & 255
    Z = int(math.floor(z)) & 255
    x -= math.floor(x)
    y -= math.floor(y)
    z -= math.floor(z)
    u, v, w = j_fade(x), j_fade(y), j_fade(z)
    A = p[X] + Y
    AA = p[A] + Z
    AB = p[A + 1] + Z
    B = p[X + 1] + Y
    BA = p[B] + Z
    BB = p[B + 1] + Z
    return j_lerp(w, j_lerp(v, j_lerp(u, j_grad(p[AA], x, y, z), j_grad(p[BA], x - 1, y, z)),
                            j_lerp(u, j_grad(p[AB], x, y - 1, z), j_grad(p[BB], x - 1, y - 1, z))),
                  j_lerp(v, j_lerp(u, j_grad(p[AA + 1], x, y, z - 1), j_grad(p[BA + 1], x - 1, y, z - 1)),
                         j_lerp(u, j_grad(p[AB + 1], x, y - 1, z - 1),
                                j_grad(p[BB + 1], x - 1, y - 1, z - 1))))


def _points(n=3000, seed=0):
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-300, 300, (n, 3))
    pts[: n // 4] = rng.integers(-50, 50, (n // 4, 3)) + rng.choice([0.0, 1e-9, 0.5, 1 - 1e-9], (n // 4, 3))
    return pts


# --- noise -------------------------------------------------------------------------------------

@pytest.mark.parametrize("p, expected", [((3.14, 42, 7), 0.13691995878400012),
                                         ((-4.2, 10, 6), 0.14208000000000043),
                                         ((0.5, 0.5, 0.5), -0.25)])
def test_reference_values(p, expected):
    assert abs(pt.noise(*p) - expected) <= 1e-12
    assert abs(j_noise(*p) - expected) <= 1e-12       # the transcription itself


def test_noise_equals_perlins_java_everywhere():
    pts = _points()
    got = pt.noise(pts[:, 0], pts[:, 1], pts[:, 2])
    ref = np.array([j_noise(*p) for p in pts])
    assert np.max(np.abs(got - ref)) <= 1e-12
    assert np.array_equal(got, ref)                   # same double operations: bit for bit


def test_noise_is_zero_on_the_lattice_and_bounded():
    g = np.arange(-5, 6, dtype=float)
    x, y, z = np.meshgrid(g, g, g)
    assert np.all(pt.noise(x, y, z) == 0.0)
    pts = _points(20000, 3)
    v = pt.noise(*pts.T)
    assert np.all(np.abs(v) <= 1.0)


def test_noise_broadcasts_and_returns_float_for_scalars():
    assert isinstance(pt.noise(0.3, 0.4, 0.5), float)
    v = pt.noise(np.linspace(0, 3, 7)[:, None], np.linspace(0, 2, 5)[None, :], 0.25)
    assert v.shape == (7, 5) and v.dtype == np.float64
    assert v[3, 2] == j_noise(1.5, 1.0, 0.25)
    assert pt.noise(0.3, 0.4) == j_noise(0.3, 0.4, 0.0)            # z defaults to 0


def test_mean_abs_noise_constant():
    """The value a faded turbulence octave is replaced by is the mean of |noise|."""
    rng = np.random.default_rng(11)
    pts = rng.uniform(-120, 120, (3, 400_000))
    for seed in (0, 1, 77):
        m = np.mean(np.abs(pt.noise(*pts, seed=seed)))
        assert abs(m - K.MEAN_ABS_NOISE) < 0.006, (seed, m)


# --- seeds -----------------------------------------------------------------------------------------

def _splitmix_shuffle(seed):
    """SplitMix64 (Steele et al. 2014) driving Fisher-Yates over Perlin's table, in Python."""
    m = (1 << 64) - 1
    p = list(_PERM)
    state = seed
    for i in range(255, 0, -1):
        state = (state + 0x9E3779B97F4A7C15) & m
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & m
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & m
        z ^= z >> 31
        j = z % (i + 1)
        p[i], p[j] = p[j], p[i]
    return p + p


def test_seed_zero_is_perlins_table():
    assert pt.permutation(0).tolist() == P_JAVA
    assert pt.permutation().dtype == np.int32


@pytest.mark.parametrize("seed", [1, 2, 12345, 2**64 - 1])
def test_seeded_tables_are_reproducible_shuffles(seed):
    t = pt.permutation(seed)
    assert t.tolist() == _splitmix_shuffle(seed)
    assert sorted(t[:256].tolist()) == list(range(256))
    assert np.array_equal(t[:256], t[256:])
    assert not t.flags.writeable


def test_seeded_noise_is_perlins_noise_on_the_seeded_table():
    pts = _points(500, 5)
    table = pt.permutation(42).tolist()
    got = pt.noise(*pts.T, seed=42)
    assert np.array_equal(got, [j_noise(*p, p=table) for p in pts])
    assert not np.array_equal(got, pt.noise(*pts.T, seed=43))
    assert np.array_equal(got, pt.noise(*pts.T, seed=42))


# --- fbm and turbulence ---------------------------------------------------------------------------

@pytest.mark.parametrize("octaves, lac, gain", [(1, 2.0, 0.5), (5, 2.0, 0.5), (4, 1.93, 0.61), (0, 2.0, 0.5)])
def test_fbm_and_turbulence_are_the_octave_sums(octaves, lac, gain):
    pts = _points(300, 7) * 0.05
    fb = pt.fbm(*pts.T, octaves=octaves, lacunarity=lac, gain=gain)
    tu = pt.turbulence(*pts.T, octaves=octaves, lacunarity=lac, gain=gain)
    ref_f, ref_t = [], []
    for p in pts:
        sf = st = 0.0
        for i in range(octaves):
            n = j_noise(*(p * lac ** i))
            sf += gain ** i * n
            st += gain ** i * abs(n)
        ref_f.append(sf)
        ref_t.append(st)
    assert np.max(np.abs(fb - ref_f)) <= 1e-12
    assert np.max(np.abs(tu - ref_t)) <= 1e-12


# --- the classic patterns ---------------------------------------------------------------------

def _grid_points():
    rng = np.random.default_rng(2)
    pts = rng.uniform(-0.5, 1.5, (4000, 3))
    # Points exactly on ring radii and block faces.
    k = rng.integers(0, 40, 500)
    pts[:500, 0] = 0.5 + k / 32.0
    pts[:500, 1] = 0.5
    pts[500:1000] = rng.integers(-10, 10, (500, 3)) / 5.0
    return pts


def test_wood_without_noise_is_the_classic_formula():
    pts = _grid_points()
    got = pt.wood(*pts.T)
    ref = [int(32 * math.sqrt((x - 0.5) ** 2 + (y - 0.5) ** 2)) % 2 for x, y, _ in pts]
    assert np.array_equal(got, np.array(ref, float))
    got8 = pt.wood(*pts.T, frequency=8.0)
    ref8 = [int(8 * math.sqrt((x - 0.5) ** 2 + (y - 0.5) ** 2)) % 2 for x, y, _ in pts]
    assert np.array_equal(got8, np.array(ref8, float))


def test_block_without_noise_is_the_classic_formula():
    pts = _grid_points()
    got = pt.block(*pts.T)
    ref = [(int(5 * x) + int(5 * y) + int(5 * z)) % 2 for x, y, z in pts]
    assert np.array_equal(got, np.array(ref, float))


def test_checker_uses_floor():
    pts = _grid_points()
    got = pt.checker(*pts.T, frequency=3.0)
    ref = [(math.floor(3 * x) + math.floor(3 * y) + math.floor(3 * z)) % 2 for x, y, z in pts]
    assert np.array_equal(got, np.array(ref, float))


def test_noise_perturbs_wood_and_block_by_turbulence():
    pts = _grid_points()[1000:2000]
    x, y, z = pts.T
    amount, scale = 0.1, 4.0
    turb = pt.turbulence(x * scale, y * scale, z * scale, octaves=4, seed=3)
    r = np.sqrt((x - 0.5) ** 2 + (y - 0.5) ** 2) + amount * turb
    ref = np.trunc(32 * r) % 2
    assert np.array_equal(pt.wood(x, y, z, noise=amount, seed=3), ref)
    assert not np.array_equal(ref, pt.wood(x, y, z))
    # Block: each coordinate moved by its own turbulence value.
    b = pt.block(x, y, z, noise=0.2, seed=3)
    assert set(np.unique(b)) <= {0.0, 1.0}
    assert 0.1 < np.mean(b != pt.block(x, y, z)) < 0.9


def test_marble_formula():
    pts = _grid_points()[:500]
    x, y, z = pts.T
    turb = pt.turbulence(3 * x, 3 * y, 3 * z, octaves=6)
    ref = 0.5 + 0.5 * np.sin(2 * np.pi * (2.0 * x + 0.6 * turb))
    assert np.max(np.abs(pt.marble(x, y, z) - ref)) < 1e-12
    assert np.max(np.abs(pt.marble(x, y, z, noise=0.0) - (0.5 + 0.5 * np.sin(4 * np.pi * x)))) < 1e-12


def test_evaluate_dispatches_by_name():
    assert pt.evaluate("wood", 0.5, 0.6, 0.1, frequency=8) == pt.wood(0.5, 0.6, 0.1, frequency=8)
    assert pt.evaluate("noise", 3.14, 42, 7) == pt.noise(3.14, 42, 7)
    with pytest.raises(ValueError, match="pattern must be one of"):
        pt.evaluate("granite", 0, 0, 0)


# --- band limiting ------------------------------------------------------------------------------

def test_zero_filter_width_is_the_exact_function():
    pts = _grid_points()
    for f, kw in ((pt.wood, {"noise": 0.1}), (pt.block, {"noise": 0.1}), (pt.marble, {}),
                  (pt.checker, {}), (pt.fbm, {}), (pt.turbulence, {}), (pt.noise, {})):
        base = f(*pts.T, **kw)
        assert np.array_equal(base, f(*pts.T, filter_width=0.0, **kw)), f.__name__
        assert np.array_equal(base, f(*pts.T, filter_width=(0.0, 0.0, 0.0), **kw)), f.__name__
        assert np.array_equal(base, f(*pts.T, filter_width=np.zeros(len(pts)), **kw)), f.__name__


def _box_average(func, centre, widths, n=48, **kw):
    """Midpoint-rule average of ``func`` over the axis-aligned box (dense supersampling)."""
    offs = [((np.arange(n) + 0.5) / n - 0.5) * w if w > 0 else np.zeros(1) for w in widths]
    gx, gy, gz = np.meshgrid(*[c + o for c, o in zip(centre, offs)], indexing="ij")
    return float(np.mean(func(gx, gy, gz, **kw)))


@pytest.mark.parametrize("func, kw", [(pt.block, {}), (pt.checker, {"frequency": 7.0})])
def test_block_and_checker_filter_is_the_exact_box_average(func, kw):
    rng = np.random.default_rng(4)
    for _ in range(6):
        c = rng.uniform(-0.7, 1.3, 3)
        w = rng.uniform(0.02, 0.5, 3)
        got = func(*c, filter_width=tuple(w), **kw)
        # Midpoint rule error on a piecewise-constant function: about 1/n per axis.
        assert abs(got - _box_average(func, c, w, **kw)) < 0.05


def test_wood_ring_filter_matches_supersampling():
    rng = np.random.default_rng(5)
    errs = []
    for _ in range(20):
        c = np.r_[rng.uniform(0.6, 1.0, 2), 0.3]
        w = (0.03, 0.03, 0.0)
        errs.append(abs(pt.wood(*c, filter_width=w) - _box_average(pt.wood, c, w, n=64)))
    assert np.mean(errs) < 0.03 and max(errs) < 0.1


def _minified(func, n=48, span=20.0, **kw):
    """Point samples and filtered samples of func on an n x n grid spanning ``span`` units."""
    c = (np.arange(n) + 0.5) / n * span
    x, y = np.meshgrid(c, c)
    w = span / n
    return func(x, y, 0.37, **kw), func(x, y, 0.37, filter_width=(w, w, 0.0), **kw)


@pytest.mark.parametrize("func, kw", [(pt.wood, {}), (pt.block, {}), (pt.checker, {}),
                                      (pt.marble, {"frequency": 9.0})])
def test_filtering_reduces_aliasing_of_a_minified_pattern(func, kw):
    """Each sample covers many rings/blocks: point samples alias into noise of
    variance ~0.25, the band-limited samples sit near the average."""
    point, filt = _minified(func, **kw)
    assert np.var(point) > 0.1
    assert np.var(filt) < 0.2 * np.var(point)
    assert abs(np.mean(filt) - 0.5) < 0.05


def test_noise_octaves_above_the_pixel_frequency_are_dropped():
    point, filt = _minified(pt.fbm, span=200.0, octaves=8)
    assert np.var(filt) < 0.02 * np.var(point)
    tp, tf = _minified(pt.turbulence, span=200.0, octaves=8)
    assert np.var(tf) < 0.02 * np.var(tp)
    assert abs(np.mean(tf) - np.mean(tp)) < 0.03      # faded octaves keep their mean
    # A narrow filter keeps the coarse octaves untouched.
    x = np.linspace(0.0, 3.0, 50)
    assert np.max(np.abs(pt.fbm(x, 0.3, 0.1, octaves=3, filter_width=0.01)
                         - pt.fbm(x, 0.3, 0.1, octaves=3))) < 1e-12


def test_filtered_noise_fades_with_smoothstep():
    x = np.linspace(0.1, 5.0, 40)
    base = pt.noise(x, 0.3, 0.7)
    for w, k in ((0.1, 1.0), (0.2, 1.0), (0.475, 0.5), (0.75, 0.0), (2.0, 0.0)):
        assert np.allclose(pt.noise(x, 0.3, 0.7, filter_width=w), k * base, atol=1e-15), w


# --- the kernels are callable from other njit code (per fragment, later) --------------------------

@njit(cache=False)
def _per_fragment(kind, xs, perm, params):
    out = np.empty(xs.shape[0])
    for i in range(xs.shape[0]):
        out[i] = K.evaluate(kind, xs[i], 0.25, 0.5, 0.0, 0.0, 0.0, perm, params)
    return out


def test_scalar_kernels_compose_in_njit():
    xs = np.linspace(0, 1, 33)
    params = np.zeros(K.N_PARAMS)
    params[K.P_FREQUENCY] = 32.0
    params[K.P_SCALE] = 1.0
    got = _per_fragment(K.WOOD, xs, pt.permutation(0), params)
    assert np.array_equal(got, pt.wood(xs, 0.25, 0.5))


# --- colour maps and baking -----------------------------------------------------------------------

def test_colormaps():
    v = np.array([0.0, 1.0, -3.0, 7.0])
    for name, (pos, cols) in pt.COLORMAPS.items():
        c = pt.colormap(v, name)
        assert c.shape == (4, 3)
        assert np.allclose(c[0], cols[0]) and np.allclose(c[1], cols[-1])
        assert np.allclose(c[2], cols[0]) and np.allclose(c[3], cols[-1])     # clipped
    custom = pt.colormap([0.25], [[0, 0, 0, 0], [1, 1, 1, 1]])
    assert np.allclose(custom, 0.25)
    stops = pt.colormap([0.5], ((0.0, 0.4, 1.0), ((0, 0, 0), (1, 0, 0), (1, 1, 1))))
    assert np.allclose(stops, [[1.0, 1 / 6, 1 / 6]])
    w = pt.colormap(0.5, "wood")
    assert w[0] > w[1] > w[2]                           # browns
    with pytest.raises(ValueError, match="colormap must be one of"):
        pt.colormap(v, "jet")
    with pytest.raises(ValueError, match="increasing"):
        pt.colormap(v, ((0.0, 1.0, 0.5), ((0, 0, 0),) * 3))
    with pytest.raises(ValueError, match="non-finite"):
        pt.colormap([np.nan], "gray")


def test_solid_texture_layout_and_texel_centres():
    img = pt.solid_texture("block", (8, 4, 2), colormap=None, frequency=3.0)
    assert img.shape == (2, 4, 8, 1) and img.dtype == np.uint8
    for k, j, i in ((0, 0, 0), (1, 3, 7), (1, 2, 5), (0, 1, 3)):
        v = pt.block((i + 0.5) / 8, (j + 0.5) / 4, (k + 0.5) / 2, frequency=3.0)
        assert img[k, j, i, 0] == round(255 * v)
    cube = pt.solid_texture("wood", 16, colormap="wood", frequency=4)
    assert cube.shape == (16, 16, 16, 3)
    flat = pt.solid_texture("marble", (16, 8), colormap="marble", z=0.25)
    assert flat.shape == (8, 16, 3)
    c = pt.colormap(pt.marble((3 + 0.5) / 16, (5 + 0.5) / 8, 0.25), "marble")
    assert np.array_equal(flat[5, 3], np.floor(c * 255 + 0.5).astype(np.uint8))
    # Signed noise is mapped by 0.5 + 0.5 v.
    n = pt.solid_texture("noise", (4, 4), z=0.5)
    assert n[1, 2, 0] == np.floor(255 * (0.5 + 0.5 * pt.noise(2.5 / 4, 1.5 / 4, 0.5)) + 0.5)


def test_solid_texture_callable_and_colours():
    def grad(x, y, z):
        return np.stack(np.broadcast_arrays(x, y, z), axis=-1)
    img = pt.solid_texture(grad, (4, 2, 2))
    assert img.shape == (2, 2, 4, 3)
    assert tuple(img[1, 0, 3]) == (round(255 * 7 / 8), round(255 * 1 / 4), round(255 * 3 / 4))
    seen = {}

    def spy(x, y, z, **kw):
        seen.update(kw)
        return x * 0 + 0.5
    pt.solid_texture(spy, 4, colormap="gray", frequency=3)
    assert seen == {"frequency": 3}
    pt.solid_texture(spy, 4, filter_width="texel")
    assert seen["filter_width"] == (0.25, 0.25, 0.25)
    with pytest.raises(ValueError, match="colormap must be None"):
        pt.solid_texture(grad, 4, colormap="wood")


def test_texel_filter_gives_the_area_average():
    # Frequency 8 over 4 texels: each texel covers exactly 2 x 2 cells -> 0.5.
    img = pt.solid_texture("checker", (4, 4), frequency=8.0, filter_width="texel")
    assert np.all(img == 128)
    point = pt.solid_texture("checker", (4, 4), frequency=8.0)
    assert np.all(point == 0)        # centres (2i + 1) / 8 all land on even sums: aliasing


def test_solid_mipmaps():
    levels = pt.solid_mipmaps("checker", (16, 8), colormap="block", frequency=8.0)
    assert [lv.shape[:2] for lv in levels] == [(8, 16), (4, 8), (2, 4), (1, 2), (1, 1)]
    for lv in levels:
        h, w = lv.shape[:2]
        assert np.array_equal(lv, pt.solid_texture("checker", (w, h), "block", frequency=8.0,
                                                   filter_width="texel"))
    mid = np.floor(pt.colormap(0.5, "block") * 255 + 0.5).astype(np.uint8)
    assert np.array_equal(levels[-1][0, 0], mid)
    assert len(pt.solid_mipmaps("wood", 8)) == 4


# --- bad input -------------------------------------------------------------------------------------

@pytest.mark.parametrize("call, exc, match", [
    (lambda: pt.noise(0, 0, 0, seed=-1), ValueError, "seed must be in"),
    (lambda: pt.noise(0, 0, 0, seed=2**64), ValueError, "seed must be in"),
    (lambda: pt.noise(0, 0, 0, seed=1.5), TypeError, "seed must be an int"),
    (lambda: pt.noise(0, 0, 0, seed=True), TypeError, "seed must be an int"),
    (lambda: pt.noise(np.nan, 0, 0), ValueError, "x has non-finite"),
    (lambda: pt.noise("a", 0, 0), TypeError, "x must hold real numbers"),
    (lambda: pt.noise(0, 1j, 0), TypeError, "y must hold real numbers"),
    (lambda: pt.noise(np.zeros(3), np.zeros(4), 0), ValueError, "do not broadcast"),
    (lambda: pt.noise(0, 0, 0, filter_width=-1), ValueError, "filter_width must be >= 0"),
    (lambda: pt.noise(0, 0, 0, filter_width=(1, 2)), ValueError, r"\(wx, wy, wz\)"),
    (lambda: pt.fbm(0, 0, 0, octaves=33), ValueError, "octaves must be in 0..32"),
    (lambda: pt.fbm(0, 0, 0, octaves=2.5), TypeError, "octaves must be an int"),
    (lambda: pt.turbulence(0, 0, 0, lacunarity=0), ValueError, "lacunarity must be > 0"),
    (lambda: pt.turbulence(0, 0, 0, gain=np.inf), ValueError, "gain must be finite"),
    (lambda: pt.wood(0, 0, 0, frequency=-2), ValueError, "frequency must be >= 0"),
    (lambda: pt.wood(0, 0, 0, noise="x"), TypeError, "noise must be a real number"),
    (lambda: pt.block(0, 0, 0, scale=0), ValueError, "scale must be > 0"),
    (lambda: pt.marble(0, 0, 0, octaves=-1), ValueError, "octaves must be in"),
    (lambda: pt.solid_texture("wood", 0), ValueError, "every size must be in 1..4096"),
    (lambda: pt.solid_texture("wood", (4, 4, 4, 4)), TypeError, "size must be an int or 2 or 3"),
    (lambda: pt.solid_texture("wood", 4.0), TypeError, "size must be an int"),
    (lambda: pt.solid_texture("granite", 4), ValueError, "func must be one of"),
    (lambda: pt.solid_texture(42, 4), TypeError, "func must be a pattern name or a callable"),
    (lambda: pt.solid_texture("wood", 4, filter_width="pixel"), ValueError, "'texel'"),
    (lambda: pt.solid_texture("wood", 4, z="a"), TypeError, "z must be a finite real"),
    (lambda: pt.solid_texture(lambda x, y, z: np.zeros(5), 4), ValueError, "func returned shape"),
    (lambda: pt.permutation("1"), TypeError, "seed must be an int"),
])
def test_bad_input_names_function_and_argument(call, exc, match):
    with pytest.raises(exc, match=match):
        call()
    try:
        call()
    except exc as e:
        assert "texgl.procedural." in str(e)
