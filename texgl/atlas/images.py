"""Chapter: texture images and pixel types."""

from ._figure import Chapter, Figure

PIXEL_TYPES = Figure(
    name="pixel_types",
    title="One ramp, four pixel types",
    panels=("GL_UNSIGNED_BYTE", "GL_BYTE (signed)", "GL_UNSIGNED_BYTE_3_3_2", "GL_FLOAT"),
    columns=2,
    text="""
glTexImage2D's `type` says how the numbers in your array are to be read, and
the GL converts them to colour components in [0, 1].  All four panels are
made from the same 64x64 ramp: red grows from left to right, green from
bottom to top.

* `GL_UNSIGNED_BYTE`: c/255, the usual case.
* `GL_BYTE` holds signed values: c/127, and negative values clamp to 0.  The
  ramp stored as -128..127 is black over its whole lower/left half and reaches
  full intensity twice as fast.  The program reads the texels back with
  glGetTexImage (its output is below the figure): negative values are stored
  as 0 and c as round(255 c/127), so 66 becomes 133 and 127 becomes 255.
  (GL 4.1 and earlier used (2c + 1)/255; Mesa and texgl use the modern
  rule.)
* `GL_UNSIGNED_BYTE_3_3_2` packs a whole RGB texel into one byte, 3 bits of red,
  3 of green, 2 of blue: eight steps of red and green, the bands you see.
* `GL_FLOAT` takes the components as they are and clamps them to [0, 1]: the
  ramp here runs from -0.5 to 1.5, so a quarter of it clamps at each end.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

# The ramp: red grows along x, green along y (row 0 is the bottom, t = 0).
x = np.linspace(0.0, 1.0, 64)
red, green = np.meshgrid(x, x)
blue = np.full_like(red, 0.5)

unsigned = (255 * np.stack([red, green, blue], -1)).round().astype(np.uint8)
signed = (unsigned.astype(np.int16) - 128).astype(np.int8)        # -128 .. 127
r3 = (7 * red).round().astype(np.uint8)
g3 = (7 * green).round().astype(np.uint8)
packed = (r3 << 5) | (g3 << 2) | 2                                  # RRRGGGBB
floats = (2 * np.stack([red, green, blue], -1) - 0.5).astype(np.float32)

images = [(GL_UNSIGNED_BYTE, unsigned), (GL_BYTE, signed),
          (GL_UNSIGNED_BYTE_3_3_2, packed), (GL_FLOAT, floats)]

glPixelStorei(GL_UNPACK_ALIGNMENT, 1)     # rows of 64 * 3 bytes need no padding
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
for i, (gltype, data) in enumerate(images):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, gltype, data)
    if gltype == GL_BYTE:
        texels = glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE)
        stored = np.frombuffer(bytes(texels), np.uint8).reshape(64, 64, 3)
        for col in (0, 31, 32, 48, 63):   # red along the bottom row
            print(f"GL_BYTE {signed[0, col, 0]:4d} is stored as {stored[0, col, 0]:3d}")
    col, row = i % 2, i // 2
    glViewport(col * S, (1 - row) * S, S, S)  # panels left to right, top row first
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.9)
    glTexCoord2f(1, 0); glVertex2f(0.9, -0.9)
    glTexCoord2f(1, 1); glVertex2f(0.9, 0.9)
    glTexCoord2f(0, 1); glVertex2f(-0.9, 0.9)
    glEnd()

ctx.save("pixel_types.png")
''')

BASE_FORMATS = Figure(
    name="base_formats",
    title="The six base internal formats",
    panels=("GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
            "GL_RGBA"),
    columns=3,
    text="""
The `internalformat` argument of glTexImage2D decides which components the
texture keeps; the `format` argument only describes the array.  Here one
RGBA image (red ramp along x, green along y, blue checks, alpha falling
from left to right) is uploaded six times with a different internal format,
and drawn with GL_REPLACE, blended over a grey checkerboard so that alpha
shows.

ALPHA keeps only A (the colour is the fragment's, white here).  LUMINANCE
keeps L = R and is opaque.  LUMINANCE_ALPHA keeps both.  INTENSITY keeps I
= R and uses it for alpha too.  RGB drops alpha, and RGBA keeps everything.
The texture environment (next chapters) reads the formats by the table in
spec section 3.8.13.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

# One RGBA image: red ramp in x, green ramp in y, blue checks, alpha falling in x.
yy, xx = np.mgrid[0:32, 0:32]
rgba = np.stack([8 * xx + 4, 8 * yy + 4,
                 np.where((xx // 8 + yy // 8) % 2, 230, 40),
                 255 - 7 * xx], axis=-1).astype(np.uint8)
checks = np.where((np.indices((2, 2)).sum(0) % 2)[..., None], 200, 120)
checks = np.repeat(checks, 3, axis=2).astype(np.uint8)

def texture(internal, data, fmt):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    h, w = data.shape[:2]
    glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, GL_UNSIGNED_BYTE, data)
    return tex

def quad(s1):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.9)
    glTexCoord2f(s1, 0); glVertex2f(0.9, -0.9)
    glTexCoord2f(s1, s1); glVertex2f(0.9, 0.9)
    glTexCoord2f(0, s1); glVertex2f(-0.9, 0.9)
    glEnd()

glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
background = texture(GL_RGB, checks, GL_RGB)
formats = [GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA]
textures = [texture(f, rgba, GL_RGBA) for f in formats]

glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glColor4f(1, 1, 1, 1)
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
for i, tex in enumerate(textures):
    glViewport((i % 3) * S, (1 - i // 3) * S, S, S)
    glDisable(GL_BLEND)
    glBindTexture(GL_TEXTURE_2D, background)
    quad(4)                               # the checkerboard, repeated 4 x 4 times
    glEnable(GL_BLEND)
    glBindTexture(GL_TEXTURE_2D, tex)
    quad(1)

ctx.save("base_formats.png")
''')

UNPACK_ALIGNMENT = Figure(
    name="unpack_alignment",
    title="Row alignment: GL_UNPACK_ALIGNMENT",
    panels=("rows padded to 4 bytes, UNPACK_ALIGNMENT 4", "the same bytes, UNPACK_ALIGNMENT 1"),
    text="""
The GL reads an image row by row, and by default (`GL_UNPACK_ALIGNMENT` 4)
it expects every row to start on a multiple of 4 bytes.  An RGB image 30
texels wide has 90-byte rows; files such as BMP pad them to 92 bytes, and
that padded layout is what alignment 4 reads correctly (left).  Given the
same bytes with alignment 1, the GL takes the two padding bytes as the start
of the next row, so every row starts two bytes further along than the one
before: the picture shears, and its red, green and blue bytes trade places
(right).

The opposite case is the common mistake: a tightly packed NumPy array with
the default alignment 4.  PyOpenGL then reads past the end of the array;
texgl refuses with GL_INVALID_OPERATION and says how many bytes were
needed.  Set `glPixelStorei(GL_UNPACK_ALIGNMENT, 1)` for packed arrays.
""",
    pixelated=True,
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

# A 30 x 30 RGB picture: a white ring and a diagonal on blue.
W = H = 30
yy, xx = np.mgrid[0:H, 0:W]
ring = np.abs(np.hypot(xx - 14.5, yy - 14.5) - 9) < 1.5
picture = np.zeros((H, W, 3), np.uint8)
picture[...] = (40, 60, 160)
picture[ring | (xx == yy)] = (250, 250, 250)

# Rows padded to a multiple of 4 bytes, as in a BMP file: 90 bytes + 2.
padded = np.zeros((H, 92), np.uint8)
padded[:, :90] = picture.reshape(H, 90)

glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
for i, alignment in enumerate((4, 1)):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, W, H, 0, GL_RGB, GL_UNSIGNED_BYTE, padded)
    glViewport(i * S, 0, S, S)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.9)
    glTexCoord2f(1, 0); glVertex2f(0.9, -0.9)
    glTexCoord2f(1, 1); glVertex2f(0.9, 0.9)
    glTexCoord2f(0, 1); glVertex2f(-0.9, 0.9)
    glEnd()

ctx.save("unpack_alignment.png")
''')

COMPRESSED = Figure(
    name="compressed_textures",
    title="Compressed textures: S3TC / DXT1 blocks",
    panels=("GL_RGB8: 64x64 texels, 12 KiB", "GL_COMPRESSED_RGB_S3TC_DXT1: 2 KiB",
            "RGB8, the top left 16x16 texels", "DXT1, the same texels: 4x4 blocks"),
    columns=2,
    pixelated=True,
    text="""
Texture memory was scarce, and S3TC (EXT_texture_compression_s3tc, the
DXTn formats of Direct3D) packs an image into fixed-size blocks that the
hardware decodes while sampling.  DXT1 stores each 4x4 block of texels in 8
bytes: two end colours in 16-bit RGB 5:6:5 and a 2-bit index per texel,
choosing one of the ends or one of two colours a third and two thirds of the
way between them.  That is 4 bits per texel, a sixth of RGB8.

The GL decodes these formats but does not have to encode them well, so
programs ship images compressed offline and upload the blocks as they are
with `glCompressedTexImage2D` (GL 1.3; PyOpenGL fills in its `imageSize`,
the byte count: 8 per block for DXT1, 16 for DXT3 and DXT5, which add 8
bytes of alpha).  The program here is its own
offline compressor, the simplest there is: per block, the brightest and
darkest texels are the end colours, and every texel takes the nearest of the
four colours between them.

Top: the original and the compressed texture.  Bottom: the top left corner
magnified with `GL_NEAREST`: every 4x4 block now holds colours on one line
through colour space, so a block on an edge between three colours cannot
keep them all (the rings), and the 5:6:5 ends band smooth gradients.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
DXT1 = 0x83F0                             # GL_COMPRESSED_RGB_S3TC_DXT1_EXT
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.1, 0.1, 0.12, 1)
glClear(GL_COLOR_BUFFER_BIT)

# The image: a colour wheel fading to grey, crossed by white rings.
c = (np.arange(64) + 0.5) / 64 - 0.5
x, y = np.meshgrid(c, -c)
angle, radius = np.arctan2(y, x), np.hypot(x, y)
wheel = 0.5 + 0.5 * np.cos(angle[..., None] - [0, 2.09, 4.19]) * np.clip(2 * radius, 0, 1)[..., None]
rings = (np.abs(np.sin(40 * radius)) < 0.3)[..., None]
image = (255 * np.where(rings, 1.0, wheel)).round().astype(np.uint8)        # (64, 64, 3)

def dxt1(image):
    """The DXT1 blocks of an (h, w, 3) uint8 image, block rows from the top."""
    h, w, _ = image.shape
    texels = image.reshape(h // 4, 4, w // 4, 4, 3).swapaxes(1, 2).reshape(-1, 16, 3)
    texels = texels.astype(np.float64)
    brightness = texels @ (0.299, 0.587, 0.114)
    blocks = np.arange(len(texels))
    ends = [texels[blocks, brightness.argmax(1)], texels[blocks, brightness.argmin(1)]]
    c0, c1 = [(np.round(e * (31, 63, 31) / 255).astype(np.uint16) << (11, 5, 0)).sum(1,
              dtype=np.uint16) for e in ends]
    c0, c1 = np.maximum(c0, c1), np.minimum(c0, c1)   # c0 > c1: the four-colour mode
    def rgb(c):                                       # a 5:6:5 colour as the GL decodes it
        return np.stack([c >> 11, (c >> 5) & 63, c & 31], -1) * (255 / 31, 255 / 63, 255 / 31)
    e0, e1 = rgb(c0), rgb(c1)
    palette = np.stack([e0, e1, (2 * e0 + e1) / 3, (e0 + 2 * e1) / 3], 1)
    index = ((texels[:, :, None] - palette[:, None]) ** 2).sum(-1).argmin(-1)
    index[c0 == c1] = 0                               # one colour: index 3 would be black
    bits = (index.astype(np.uint32) << (2 * np.arange(16, dtype=np.uint32))).sum(1,
            dtype=np.uint32)
    out = np.zeros(len(texels), [("c0", "<u2"), ("c1", "<u2"), ("bits", "<u4")])
    out["c0"], out["c1"], out["bits"] = c0, c1, bits
    return out.tobytes()

blocks = dxt1(image[::-1])                # GL images start at the bottom row
plain, packed = glGenTextures(2)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glBindTexture(GL_TEXTURE_2D, plain)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image[::-1])
glBindTexture(GL_TEXTURE_2D, packed)
glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 64, 64, 0, blocks)   # imageSize: len(blocks)
print("DXT1 image:", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE),
      "bytes")
for tex in (plain, packed):
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
for row, (s0, t0, s1, t1) in enumerate(((0, 0, 1, 1), (0, 0.75, 0.25, 1))):
    for col, tex in enumerate((plain, packed)):
        glViewport(col * S, (1 - row) * S, S, S)  # panels left to right, top row first
        glBindTexture(GL_TEXTURE_2D, tex)
        glBegin(GL_QUADS)
        for s, t, vx, vy in ((s0, t0, -0.9, -0.9), (s1, t0, 0.9, -0.9), (s1, t1, 0.9, 0.9),
                             (s0, t1, -0.9, 0.9)):
            glTexCoord2f(s, t)
            glVertex2f(vx, vy)
        glEnd()

ctx.save("compressed_textures.png")
''')

CHAPTER = Chapter(
    key="images",
    title="Texture images and pixel types",
    intro="""
A texture starts as an array of numbers in your program.  glTexImage2D is
told its size, how its rows are laid out in memory (glPixelStore), what
each number means (`format` and `type`) and which components the texture
should keep (`internalformat`).  The figures show each of these choices on
one image.
""",
    figures=(PIXEL_TYPES, BASE_FORMATS, UNPACK_ALIGNMENT, COMPRESSED),
)
