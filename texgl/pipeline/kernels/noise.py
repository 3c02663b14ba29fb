"""Numba kernels for procedural solid textures: Perlin noise, fbm, turbulence, patterns.

Every function here is a plain ``@njit(cache=True)`` function of scalars, a
permutation table and a parameter vector, so the same code serves
:mod:`texgl.procedural` (through the array wrappers at the end) and the
fragment kernel (kernels/procedural.py), which calls them once per fragment.
Nothing here reads a global that changes or touches a Python object.

Noise
-----
:func:`noise3` is Ken Perlin's *improved noise* (SIGGRAPH 2002, "Improving
Noise"; reference Java code at https://mrl.nyu.edu/~perlin/noise/): the
lattice cell is ``floor(p) mod 256``, the fade curve 6t^5 - 15t^4 + 10t^3,
the gradient of a corner the one of 12 cube-edge directions (16 with four
repeated) picked by the low four bits of its hash, and the hash is the
doubled 256-entry permutation table ``perm`` applied as
``perm[perm[perm[X] + Y] + Z]``.  With Perlin's table it equals his Java
code to the last bit (the arithmetic is the same sequence of double
operations).  Deliberate deviation: Java's ``(int) Math.floor(x)``
saturates beyond 2^31; here the cell index is ``floor(x) mod 256`` for every
finite x, which is the same for |x| < 2^31.

Band limiting (the ``w*`` arguments)
------------------------------------
Every pattern takes the width of the filter footprint along x, y and z
(``wx, wy, wz``, in the pattern's own units: the axis-aligned box around a
pixel's footprint).  Zero widths give the exact, unfiltered classic value.

* A noise octave of lattice frequency f sees the width ``w f`` lattice cells,
  with w = max(wx, wy, wz).  Its amplitude is faded by
  ``1 - smoothstep(0.2, 0.75, w f)`` (the "filteredsnoise" clamp of Apodaca
  and Gritz, *Advanced RenderMan*, 2000, ch. 11; Ebert et al., *Texturing
  and Modeling*, 3rd ed., ch. 2) and octaves with ``w f >= 0.75`` are not
  evaluated at all.  In turbulence the faded part is replaced by its mean
  (:data:`MEAN_ABS_NOISE` times the amplitude), so a minified turbulence
  keeps its average brightness instead of going dark.
* The square waves of the ring and block patterns are box filtered exactly:
  the filtered value is (G(u + h) - G(u - h)) / 2h with G the integral of
  the wave and 2h the width in wave units, so an edge fades linearly over
  the filter width.  The block pattern is the parity of three such waves; a
  3D box filter of a product of separable +-1 waves is the product of the
  1D box filters, so its filtered value is exact too.  For the ring pattern
  the box is projected on the gradient of r and replaced by the 1D box of
  the same variance, width frequency * sqrt((dr/dx wx)^2 + (dr/dy wy)^2);
  the stretching a noise perturbation adds is ignored.
* The marble carrier sin(2 pi phase) averaged over a phase interval of
  width W becomes sin(2 pi phase) * sinc(W) (exact for the carrier, the
  turbulence inside is band limited as above).

Parameter vector ``params`` (float64, :data:`N_PARAMS` entries)
--------------------------------------------------------------
``[P_FREQUENCY]`` pattern frequency (rings or blocks per unit), ``[P_AMOUNT]``
noise amount, ``[P_OCTAVES]`` octave count (truncated to an int),
``[P_LACUNARITY]`` frequency ratio between octaves, ``[P_GAIN]`` amplitude
ratio, ``[P_SCALE]`` lattice frequency of the perturbing turbulence.

Pattern codes (``kind`` of :func:`evaluate`): :data:`NOISE`, :data:`FBM`,
:data:`TURBULENCE`, :data:`WOOD`, :data:`BLOCK`, :data:`MARBLE`,
:data:`CHECKER`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .link import INTERNAL

# Ken Perlin's permutation of 0..255 (reference implementation of 2002).
PERLIN_PERMUTATION = np.array([
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225,
    140, 36, 103, 30, 69, 142, 8, 99, 37, 240, 21, 10, 23, 190, 6, 148,
    247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32,
    57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175,
    74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122,
    60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54,
    65, 25, 63, 161, 1, 216, 80, 73, 209, 76, 132, 187, 208, 89, 18, 169,
    200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186, 3, 64,
    52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212,
    207, 206, 59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213,
    119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9,
    129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104,
    218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162, 241,
    81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157,
    184, 84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93,
    222, 114, 67, 29, 24, 72, 243, 141, 128, 195, 78, 66, 215, 61, 156, 180,
], dtype=np.int32)

# Pattern codes.
NOISE = 0
FBM = 1
TURBULENCE = 2
WOOD = 3
BLOCK = 4
MARBLE = 5
CHECKER = 6

# Parameter vector layout.
P_FREQUENCY = 0
P_AMOUNT = 1
P_OCTAVES = 2
P_LACUNARITY = 3
P_GAIN = 4
P_SCALE = 5
N_PARAMS = 6

#: Mean of |noise3| over space: 0.220 on average over permutation tables
#: (0.216 to 0.225 for seeds 0..39, 0.2200 for Perlin's own; 400 000 random
#: points each; tests/test_procedural.py checks it).  A turbulence octave
#: faded out by the band limit is replaced by it.
MEAN_ABS_NOISE = 0.220

# smoothstep edges of the octave fade, in lattice cells per filter width.
FADE_START = 0.2
FADE_END = 0.75

_TWO_PI = 2.0 * math.pi


# --- the permutation table ---------------------------------------------------------

@njit(cache=True, **INTERNAL)
def _splitmix64(state):
    """One step of SplitMix64 (Steele, Lea, Flood 2014): (new state, output)."""
    state = (state + np.uint64(0x9E3779B97F4A7C15))
    z = state
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return state, z ^ (z >> np.uint64(31))


@njit(cache=True)
def permutation_table(seed, base):
    """The doubled (512,) hash table for ``seed``.

    Seed 0 is ``base`` (Perlin's permutation) as it is; any other seed
    shuffles it with a Fisher-Yates shuffle driven by SplitMix64 seeded with
    ``seed``, so a seed names the same lattice on every platform and NumPy
    version.  Entry i + 256 repeats entry i (Perlin's ``p[256 + i] = p[i]``),
    which lets the hash add a coordinate without wrapping.
    """
    p = np.empty(512, np.int32)
    for i in range(256):
        p[i] = base[i]
    if seed != 0:
        state = np.uint64(seed)
        for i in range(255, 0, -1):
            state, r = _splitmix64(state)
            j = np.int64(r % np.uint64(i + 1))
            t = p[i]
            p[i] = p[j]
            p[j] = t
    for i in range(256):
        p[256 + i] = p[i]
    return p


# --- improved noise ------------------------------------------------------------------

@njit(cache=True)
def fade(t):
    """Perlin's quintic fade 6t^5 - 15t^4 + 10t^3, in his operation order."""
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


@njit(cache=True)
def lerp(t, a, b):
    """a + t (b - a)."""
    return a + t * (b - a)


@njit(cache=True)
def grad(hash_, x, y, z):
    """Dot product of (x, y, z) with the gradient the low 4 bits of ``hash_`` pick."""
    h = hash_ & 15
    u = x if h < 8 else y
    if h < 4:
        v = y
    elif h == 12 or h == 14:
        v = x
    else:
        v = z
    return (u if (h & 1) == 0 else -u) + (v if (h & 2) == 0 else -v)


@njit(cache=True)
def _cell(x):
    """floor(x) mod 256 as an int, for every finite x."""
    f = math.floor(x)
    return int(f - 256.0 * math.floor(f / 256.0)) & 255


@njit(cache=True)
def noise3(x, y, z, perm):
    """Perlin's improved noise at (x, y, z) with hash table ``perm`` (512,); in [-1, 1]."""
    X = _cell(x)
    Y = _cell(y)
    Z = _cell(z)
    x -= math.floor(x)
    y -= math.floor(y)
    z -= math.floor(z)
    u = fade(x)
    v = fade(y)
    w = fade(z)
    A = perm[X] + Y
    AA = perm[A] + Z
    AB = perm[A + 1] + Z
    B = perm[X + 1] + Y
    BA = perm[B] + Z
    BB = perm[B + 1] + Z
    return lerp(w, lerp(v, lerp(u, grad(perm[AA], x, y, z),
                                grad(perm[BA], x - 1.0, y, z)),
                        lerp(u, grad(perm[AB], x, y - 1.0, z),
                             grad(perm[BB], x - 1.0, y - 1.0, z))),
                lerp(v, lerp(u, grad(perm[AA + 1], x, y, z - 1.0),
                             grad(perm[BA + 1], x - 1.0, y, z - 1.0)),
                     lerp(u, grad(perm[AB + 1], x, y - 1.0, z - 1.0),
                          grad(perm[BB + 1], x - 1.0, y - 1.0, z - 1.0))))


# --- band limiting helpers --------------------------------------------------------------

@njit(cache=True)
def smoothstep(e0, e1, x):
    """0 below e0, 1 above e1, 3t^2 - 2t^3 between."""
    if x <= e0:
        return 0.0
    if x >= e1:
        return 1.0
    t = (x - e0) / (e1 - e0)
    return t * t * (3.0 - 2.0 * t)


@njit(cache=True)
def octave_weight(cells):
    """Amplitude kept of a noise octave whose filter spans ``cells`` lattice cells."""
    return 1.0 - smoothstep(FADE_START, FADE_END, cells)


@njit(cache=True)
def filtered_noise3(x, y, z, w, perm):
    """noise3 faded by the band limit for a filter ``w`` lattice cells wide."""
    if w <= 0.0:
        return noise3(x, y, z, perm)
    k = octave_weight(w)
    if k == 0.0:
        return 0.0
    return k * noise3(x, y, z, perm)


@njit(cache=True)
def fbm3(x, y, z, w, perm, octaves, lacunarity, gain):
    """Fractional Brownian motion: sum_i gain^i noise(lacunarity^i p), band limited by ``w``."""
    total = 0.0
    amp = 1.0
    f = 1.0
    for _ in range(octaves):
        k = octave_weight(w * f) if w > 0.0 else 1.0
        if k == 0.0:
            break                      # this and every finer octave is above the band
        total += k * amp * noise3(x * f, y * f, z * f, perm)
        amp *= gain
        f *= lacunarity
    return total


@njit(cache=True)
def turbulence3(x, y, z, w, perm, octaves, lacunarity, gain):
    """Perlin's turbulence: sum_i gain^i |noise(lacunarity^i p)|, band limited by ``w``.

    The faded part of an octave (and every octave above the band) is
    replaced by its mean amplitude * :data:`MEAN_ABS_NOISE`.
    """
    total = 0.0
    amp = 1.0
    f = 1.0
    for _ in range(octaves):
        k = octave_weight(w * f) if w > 0.0 else 1.0
        if k == 0.0:
            total += amp * MEAN_ABS_NOISE
        else:
            total += amp * (k * abs(noise3(x * f, y * f, z * f, perm)) + (1.0 - k) * MEAN_ABS_NOISE)
        amp *= gain
        f *= lacunarity
    return total


# --- square waves and their box filters ------------------------------------------------

@njit(cache=True, **INTERNAL)
def _parity(k):
    """k mod 2 in {0, 1} for an integral float k (Python's %, never negative)."""
    return k - 2.0 * math.floor(0.5 * k)


@njit(cache=True, **INTERNAL)
def _floor_wave_integral(u):
    """Integral from 0 to u of floor(v) mod 2 (0 on [0, 1), 1 on [1, 2), period 2)."""
    h = math.floor(0.5 * u)
    return h + max(0.0, u - 2.0 * h - 1.0)


@njit(cache=True)
def floor_wave(u, w):
    """floor(u) mod 2 box filtered over width ``w`` (exact value when w == 0)."""
    if w <= 0.0:
        return _parity(math.floor(u))
    h = 0.5 * w
    v = (_floor_wave_integral(u + h) - _floor_wave_integral(u - h)) / w
    return min(1.0, max(0.0, v))


@njit(cache=True, **INTERNAL)
def _trunc_wave_integral(u):
    """Integral from 0 to u of int(v) mod 2 (truncation: an even function of v)."""
    if u >= 0.0:
        return _floor_wave_integral(u)
    return -_floor_wave_integral(-u)


@njit(cache=True)
def trunc_wave(u, w):
    """int(u) mod 2 (Python's int and %) box filtered over width ``w``."""
    if w <= 0.0:
        return _parity(math.trunc(u))
    h = 0.5 * w
    v = (_trunc_wave_integral(u + h) - _trunc_wave_integral(u - h)) / w
    return min(1.0, max(0.0, v))


@njit(cache=True, **INTERNAL)
def _sinc(x):
    """sin(pi x) / (pi x), 1 at 0."""
    if abs(x) < 1e-8:
        return 1.0
    return math.sin(math.pi * x) / (math.pi * x)


# --- patterns -----------------------------------------------------------------------------

# Offsets that decorrelate the three turbulence values perturbing the block
# coordinates (any fixed non-lattice offsets serve).
_OFF_Y = (31.416, 17.329, 5.871)
_OFF_Z = (11.732, 43.117, 27.183)


@njit(cache=True)
def wood3(x, y, z, wx, wy, wz, perm, params):
    """Rings about the line x = y = 0.5: int(frequency r) mod 2, r perturbed by turbulence."""
    f = params[P_FREQUENCY]
    amount = params[P_AMOUNT]
    dx = x - 0.5
    dy = y - 0.5
    r0 = math.sqrt(dx * dx + dy * dy)
    r = r0
    if amount != 0.0:
        s = params[P_SCALE]
        w = max(wx, max(wy, wz)) * s
        r += amount * turbulence3(x * s, y * s, z * s, w, perm, int(params[P_OCTAVES]),
                                  params[P_LACUNARITY], params[P_GAIN])
    if wx <= 0.0 and wy <= 0.0:
        return trunc_wave(f * r, 0.0)
    # Width of the footprint across the rings: the box projected on grad r has
    # the variance of a box of width sqrt((dr/dx wx)^2 + (dr/dy wy)^2).
    wr = math.sqrt((dx * wx) ** 2 + (dy * wy) ** 2) / r0 if r0 > 0.0 else max(wx, wy)
    return trunc_wave(f * r, f * wr)


@njit(cache=True)
def block3(x, y, z, wx, wy, wz, perm, params):
    """(int(f x) + int(f y) + int(f z)) mod 2, the coordinates perturbed by turbulence."""
    f = params[P_FREQUENCY]
    amount = params[P_AMOUNT]
    if amount != 0.0:
        s = params[P_SCALE]
        w = max(wx, max(wy, wz)) * s
        oct_ = int(params[P_OCTAVES])
        lac = params[P_LACUNARITY]
        gain = params[P_GAIN]
        px, py, pz = x * s, y * s, z * s
        tx = turbulence3(px, py, pz, w, perm, oct_, lac, gain)
        ty = turbulence3(px + _OFF_Y[0], py + _OFF_Y[1], pz + _OFF_Y[2], w, perm, oct_, lac, gain)
        tz = turbulence3(px + _OFF_Z[0], py + _OFF_Z[1], pz + _OFF_Z[2], w, perm, oct_, lac, gain)
        x += amount * tx
        y += amount * ty
        z += amount * tz
    if wx <= 0.0 and wy <= 0.0 and wz <= 0.0:
        return _parity(math.trunc(f * x) + math.trunc(f * y) + math.trunc(f * z))
    # Parity of a sum = product of +-1 waves; the box filter separates.
    sx = 1.0 - 2.0 * trunc_wave(f * x, f * wx)
    sy = 1.0 - 2.0 * trunc_wave(f * y, f * wy)
    sz = 1.0 - 2.0 * trunc_wave(f * z, f * wz)
    return 0.5 * (1.0 - sx * sy * sz)


@njit(cache=True)
def marble3(x, y, z, wx, wy, wz, perm, params):
    """0.5 + 0.5 sin(2 pi (frequency x + amount turbulence)): veined stripes across x."""
    f = params[P_FREQUENCY]
    amount = params[P_AMOUNT]
    phase = f * x
    if amount != 0.0:
        s = params[P_SCALE]
        w = max(wx, max(wy, wz)) * s
        phase += amount * turbulence3(x * s, y * s, z * s, w, perm, int(params[P_OCTAVES]),
                                      params[P_LACUNARITY], params[P_GAIN])
    v = math.sin(_TWO_PI * phase)
    if wx > 0.0:
        v *= _sinc(f * wx)
    return 0.5 + 0.5 * v


@njit(cache=True)
def checker3(x, y, z, wx, wy, wz, params):
    """(floor(f x) + floor(f y) + floor(f z)) mod 2: a regular 3D checkerboard."""
    f = params[P_FREQUENCY]
    if wx <= 0.0 and wy <= 0.0 and wz <= 0.0:
        return _parity(math.floor(f * x) + math.floor(f * y) + math.floor(f * z))
    sx = 1.0 - 2.0 * floor_wave(f * x, f * wx)
    sy = 1.0 - 2.0 * floor_wave(f * y, f * wy)
    sz = 1.0 - 2.0 * floor_wave(f * z, f * wz)
    return 0.5 * (1.0 - sx * sy * sz)


@njit(cache=True)
def evaluate(kind, x, y, z, wx, wy, wz, perm, params):
    """Pattern ``kind`` at one point with footprint widths (wx, wy, wz).

    NOISE, FBM and TURBULENCE are evaluated at ``P_SCALE`` * (x, y, z) and
    return signed noise / fbm / turbulence; the patterns return 0..1.
    """
    if kind == WOOD:
        return wood3(x, y, z, wx, wy, wz, perm, params)
    if kind == BLOCK:
        return block3(x, y, z, wx, wy, wz, perm, params)
    if kind == MARBLE:
        return marble3(x, y, z, wx, wy, wz, perm, params)
    if kind == CHECKER:
        return checker3(x, y, z, wx, wy, wz, params)
    s = params[P_SCALE]
    w = max(wx, max(wy, wz)) * s
    if kind == NOISE:
        return filtered_noise3(x * s, y * s, z * s, w, perm)
    if kind == FBM:
        return fbm3(x * s, y * s, z * s, w, perm, int(params[P_OCTAVES]),
                    params[P_LACUNARITY], params[P_GAIN])
    if kind == TURBULENCE:
        return turbulence3(x * s, y * s, z * s, w, perm, int(params[P_OCTAVES]),
                           params[P_LACUNARITY], params[P_GAIN])
    return math.nan


# --- array wrappers -------------------------------------------------------------------

@njit(cache=True)
def evaluate_array(kind, x, y, z, wx, wy, wz, perm, params, out):
    """``out[i] = evaluate(kind, x[i], y[i], z[i], wx[i], wy[i], wz[i], ...)``.

    All arrays are contiguous float64 (n,); ``out`` is written in place.
    """
    for i in range(x.shape[0]):
        out[i] = evaluate(kind, x[i], y[i], z[i], wx[i], wy[i], wz[i], perm, params)


@njit(cache=True)
def noise_array(x, y, z, perm, out):
    """``out[i] = noise3(x[i], y[i], z[i], perm)`` (the unfiltered reference noise)."""
    for i in range(x.shape[0]):
        out[i] = noise3(x[i], y[i], z[i], perm)
