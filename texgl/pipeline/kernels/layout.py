"""Record layouts shared by the deferred frame (texgl/pipeline/scene.py) and its kernels.

A kernel sees plain arrays only.  These module-level integers say where
each field lives; Numba freezes them as compile-time constants, and the
Python side (scene.py, state_rows.py) fills the same slots.  Renumbering is
safe as long as both sides import from here.

Primitive kinds
---------------
Every entry of a tile's bin is a primitive index; ``prim_kind`` says what it is.
"""

from __future__ import annotations

# --- primitive kinds (scene.prim_kind) -------------------------------------------
TRIANGLE = 0      # geom: x0 y0 x1 y1 x2 y2 (window, y up); planes at info[0]
LINE = 1          # width-1 line, softpipe's Bresenham walk; geom: x0 y0 x1 y1
POINT = 2         # square point; geom: x y, size; planes at info[0]
CLEAR = 3         # info[0]: row of the clear table
FRAGMENTS = 4     # explicit fragments (pixel rectangles): info[0] planes (flat
                  # varyings), info[1] first fragment, info[2] count (this tile's)

# prim_info columns
I_PLANES = 0
I_FIRST = 1
I_COUNT = 2
N_INFO = 3

# --- draw-state rows (scene.state_i int64, scene.state_f float32) -----------------
# One row per distinct back-end state; primitives point at their row.
S_K = 0                # varying columns (VaryingLayout width)
S_FLAT = 1             # bit c set: column c is constant over the primitive (flat)
S_X0 = 2               # draw bounds: framebuffer ∩ scissor, x0 <= x < x1 (y up)
S_Y0 = 3
S_X1 = 4
S_Y1 = 5
S_ALPHA_ON = 6
S_ALPHA_FUNC = 7
S_STENCIL_ON = 8
S_STENCIL_FUNC = 9
S_STENCIL_REF = 10
S_STENCIL_VMASK = 11
S_STENCIL_FAIL = 12
S_STENCIL_ZFAIL = 13
S_STENCIL_ZPASS = 14
S_STENCIL_WMASK = 15
S_DEPTH_ON = 16
S_DEPTH_FUNC = 17
S_DEPTH_MASK = 18
S_BLEND_ON = 19
S_SRC_RGB = 20
S_DST_RGB = 21
S_SRC_ALPHA = 22
S_DST_ALPHA = 23
S_EQ_RGB = 24
S_EQ_ALPHA = 25
S_COLOR_MASK = 26      # bit i: channel i written
S_COLOR_SUM = 27
S_FOG_ON = 28
S_FOG_MODE = 29
S_NUNITS = 30          # texture units looked at: last enabled unit + 1
S_EARLY = 31           # 1: stencil/depth may run before texturing (no alpha test)
S_UNIT0 = 32           # first unit block

# per-unit block (int), at S_UNIT0 + u * U_STRIDE
U_ON = 0               # 1: the unit has a complete texture (else PREVIOUS passes)
U_SLOT = 1             # index into the scene's texture list
U_TARGET = 2           # TextureTarget
U_MIN = 3              # Filter
U_MAG = 4
U_WRAP_S = 5
U_WRAP_T = 6
U_WRAP_R = 7
U_ANISO = 8            # 1: softpipe's EWA (2D, *_MIPMAP_LINEAR, max aniso > 1)
U_SINGLE = 9           # 1: one image filter on the base level, no lambda
U_COLUMN = 10          # first of the unit's (s, t, r, q) varying columns
U_RGB_FUNC = 11        # CombineFunc
U_ALPHA_FUNC = 12
U_RGB_OP = 13          # 3 CombineOperand
U_ALPHA_OP = 16        # 3
U_RGB_SRC = 19         # 3 CombineSource codes (TEXTURE0 + n for unit n)
U_ALPHA_SRC = 22       # 3
U_PROCEDURAL = 25      # 1: the unit's texture is a procedural function (blob STORAGE_PROCEDURAL)
U_DEPTH = 26           # depth texture: DEPTH_TEXTURE_MODE, 1 LUMINANCE 2 INTENSITY 3 ALPHA; 0 other
U_COMPARE = 27         # COMPARE_R_TO_TEXTURE: 1 + CompareFunc; 0 off (ARB_shadow)
U_STRIDE = 28

MAX_UNITS = 8

# Per-fragment lighting (texgl extension GL_PER_FRAGMENT_LIGHTING_TEXGL,
# kernels/perpixel.py), after the unit blocks.  The lighting varyings start at
# S_LIGHT_COLUMN: eye position (x, y, z, 1), eye normal (3), current colour (4)
# (fragments.VaryingLayout.lighting); the secondary colour's alpha column
# carries the facing (+1 front, -1 back) under two-sided lighting.
MAX_LIGHTS = 8
S_LIGHTING = S_UNIT0 + MAX_UNITS * U_STRIDE   # 1: light per fragment
S_LIGHT_COLUMN = S_LIGHTING + 1
S_NORMAL_MAP = S_LIGHTING + 2                  # unit whose texel is a tangent-space normal, or -1
S_LFLAGS = S_LIGHTING + 3                      # kernels/vertex.py LG_* flags (LFLAGS)
S_LIGHTS_I = S_LFLAGS + 18                     # MAX_LIGHTS x LIGHT_I
S_LOGIC_ON = S_LIGHTS_I + MAX_LIGHTS * 3       # 1: GL_COLOR_LOGIC_OP (blending is then off)
S_LOGIC_OP = S_LOGIC_ON + 1                    # modes.LogicOp
S_POLY_STIPPLE = S_LOGIC_OP + 1                # 1: GL_POLYGON_STIPPLE on this row's triangles
S_STIPPLE_ROWS = S_POLY_STIPPLE + 1            # 32 rows, bit x of row y: pixel (x, y) mod 32
S_QUERY = S_STIPPLE_ROWS + 32                  # occlusion query slot counting samples, or -1
S_SMOOTH = S_QUERY + 1                         # SMOOTH_POINTS / SMOOTH_LINES: AA coverage, or 0
S_SKIP_SHADOW = S_SMOOTH + 1                   # 1: no float shadow writes (scene.py, per execution)
N_STATE_I = S_SKIP_SHADOW + 1
#: Antialiased primitives (kernels/setup.py setup_smooth_*): the row's S_SMOOTH, and
#: the words that follow each of their triangles' k + 2 attribute planes.
SMOOTH_POINTS = 1
SMOOTH_LINES = 2
AA_WORDS = 9
#: Occlusion queries a frame can count at once (scene.QUERY_SLOTS; more flush the frame).
MAX_QUERY_SLOTS = 16

# float row
F_ALPHA_REF = 0
F_BLEND_COLOR = 1      # 4
F_FOG = 5              # 4: Mesa's optimised fog constants p0..p3
F_FOG_COLOR = 9        # 3
F_UNIT0 = 12

# per-unit block (float), at F_UNIT0 + u * FU_STRIDE
FU_BORDER = 0          # 4, as the base format sees it
FU_MIN_LOD = 4
FU_MAX_LOD = 5
FU_BIAS = 6            # object + unit bias, quantised and clamped
FU_SWITCH = 7          # c of spec 3.8.8
FU_MAX_ANISO = 8
FU_ENV = 9             # 4: TEXTURE_ENV_COLOR
FU_RGB_SCALE = 13
FU_ALPHA_SCALE = 14
FU_STRIDE = 15

F_LIGHTS = F_UNIT0 + MAX_UNITS * FU_STRIDE  # MAX_LIGHTS x LIGHT_F (kernels/vertex.py LF_*)
F_MATS = F_LIGHTS + MAX_LIGHTS * 30            # 2 x MAT_F (front, back materials)
F_MODEL_AMBIENT = F_MATS + 2 * 17              # 4
N_STATE_F = F_MODEL_AMBIENT + 4

# --- clear table (scene.clear_i int64, scene.clear_f float32) ----------------------
C_X0 = 0
C_Y0 = 1
C_X1 = 2
C_Y1 = 3
C_COLOR = 4            # bit mask of colour channels cleared (0: colour untouched)
C_COLOR_WORD = 5       # the cleared channels' packed RGBA8 value
C_DEPTH = 6            # 1: clear depth
C_DEPTH_VALUE = 7      # 24-bit value stored
C_STENCIL_MASK = 8     # stencil bits cleared (0: stencil untouched)
C_STENCIL_VALUE = 9
N_CLEAR_I = 10
# clear_f: the exact clear colour (softpipe's tile holds it unquantised)

# --- texture blobs (one uint32 array per texture version) --------------------------
# Header words, then the level table, the code->value table and the texels.
TB_STORAGE = 0         # STORAGE_*: how a texel is stored
TB_TARGET = 1
TB_NFACES = 2
TB_NLEVELS = 3
TB_LEVELS = 4          # word offset of the level table: 4 words per (face, level):
                       # texel offset (from TB_DATA's word), width, height, depth
TB_LUT = 5             # word offset of the 4 x 256 float32 code -> value table
TB_DATA = 6            # word offset of the first texel
TB_HEADER = 8
STORAGE_CODES8 = 0     # packed RGBA8 codes, value = code / 255 in every channel
STORAGE_LUT = 1        # packed RGBA codes of up to 8 bits, value from the table
STORAGE_FLOAT = 2      # float32 RGBA, 4 words a texel (formats of more than 8 bits)
STORAGE_PROCEDURAL = 3  # no texels: a procedural function (texgl extension), header below

# Procedural blob (STORAGE_PROCEDURAL): after TB_HEADER words, at even word offsets
# so the float64 fields are aligned.
PB_KIND = 8            # pattern code (kernels/noise.py NOISE .. CHECKER)
PB_SIGNED = 9          # 1: the pattern is signed (noise, fbm): value = 0.5 + 0.5 v
PB_NSTOPS = 10         # colour-map stops (0: the value itself is the luminance)
PB_CHANNELS = 11       # colour-map channels, 1..4 (1 luminance, 2 LA, 3 RGB, 4 RGBA)
PB_PARAMS = 12         # word offset of the float64 parameters (noise.N_PARAMS)
PB_PERM = 13           # word offset of the int32 (512,) permutation table
PB_STOPS = 14          # word offset of the float64 stops: positions, then (stops, 4) colours
PB_HEADER = 16

# --- framebuffer config ----------------------------------------------------------
FB_HAS_ALPHA = 1
FB_HAS_DEPTH = 2
FB_HAS_STENCIL = 4
FB_SKIP_SHADOW = 8     # this execution neither reads nor keeps the float shadow (scene.py)
