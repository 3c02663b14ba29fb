"""Chapter: texture files."""

from ._figure import Chapter, Figure

FILE_FORMATS = Figure(
    name="texture_files",
    title="PNG, PPM, SGI and PGM files as textures",
    panels=("PNG with alpha", "PPM (P6)", "SGI .rgb", "PGM as GL_LUMINANCE"),
    text="""
The program first writes a picture (a Mandelbrot set made with NumPy) in
four file formats -- a PNG with Pillow, and a binary PPM, an uncompressed SGI
image and a PGM with a few lines of Python each, so the formats are plain
to see -- then reads each file back with `texgl.imagefile.read_image` and
uploads it with glTexImage2D.

`read_image` returns (height, width, channels) uint8 arrays, top row first
as image files store them, whatever the file's own row order (SGI files
store the bottom row first).  glTexImage2D's first row is the *bottom* of
the texture (t = 0), hence the `[::-1]` before uploading.  The PNG keeps
its alpha channel, and the quad is blended over a checkerboard to show it.
A truncated or mislabelled file is a ValueError that names the problem.
""",
    code='''
import struct
import numpy as np
from PIL import Image
import texgl
from texgl.GL import *
from texgl.imagefile import read_image

S = 256                                   # panel size in pixels

# The picture: a Mandelbrot set, 128 x 128, top row first as in image files.
yy, xx = np.mgrid[0:128, 0:128]
c = (xx / 128 * 2.6 - 2.0) + 1j * (1.3 - yy / 128 * 2.6)
z = np.zeros_like(c)
escape = np.full(c.shape, 40)
for k in range(40):
    z = np.where(escape == 40, z * z + c, z)
    escape[(np.abs(z) > 2) & (escape == 40)] = k
v = escape / 40
rgb = (255 * np.stack([v ** 0.5, v ** 1.5, 0.6 * (1 - v) + 0.4 * v], -1)).astype(np.uint8)
alpha = np.where(escape == 40, 255, (255 * v ** 0.3)).astype(np.uint8)

# Write the four files.
Image.fromarray(np.dstack([rgb, alpha]), "RGBA").save("mandelbrot.png")
with open("mandelbrot.ppm", "wb") as f:              # binary PPM: header, then RGB rows
    f.write(b"P6 128 128 255\\n" + rgb.tobytes())
with open("mandelbrot.pgm", "wb") as f:              # binary PGM: one grey byte per pixel
    f.write(b"P5 128 128 255\\n" + rgb[..., 0].tobytes())
with open("mandelbrot.rgb", "wb") as f:              # SGI: 512-byte header, then planes
    header = struct.pack(">hbbHHHHii4x80si", 474, 0, 1, 3, 128, 128, 3, 0, 255,
                         b"mandelbrot", 0)
    f.write(header.ljust(512, b"\\0"))
    for channel in range(3):                         # each plane bottom row first
        f.write(rgb[::-1, :, channel].tobytes())

ctx = texgl.Context(4 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)
glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)     # keep the picture opaque
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

def upload(image):
    formats = {1: GL_LUMINANCE, 3: GL_RGB, 4: GL_RGBA}
    fmt = formats[image.shape[2]]
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    h, w = image.shape[:2]
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, w, h, 0, fmt, GL_UNSIGNED_BYTE,
                 np.ascontiguousarray(image[::-1]))  # GL's first row is the bottom one
    return tex

def quad(repeats=1):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.92, -0.92)
    glTexCoord2f(repeats, 0); glVertex2f(0.92, -0.92)
    glTexCoord2f(repeats, repeats); glVertex2f(0.92, 0.92)
    glTexCoord2f(0, repeats); glVertex2f(-0.92, 0.92)
    glEnd()

checks = np.where(np.indices((2, 2)).sum(0)[..., None] % 2, 190, 120).astype(np.uint8)
background = upload(np.repeat(checks, 3, axis=2))
glBindTexture(GL_TEXTURE_2D, background)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

for i, name in enumerate(("mandelbrot.png", "mandelbrot.ppm", "mandelbrot.rgb",
                          "mandelbrot.pgm")):
    image = read_image(name)
    print(f"{name}: {image.shape[1]} x {image.shape[0]}, {image.shape[2]} channel(s)")
    glViewport(i * S, 0, S, S)
    if image.shape[2] == 4:               # blend the PNG over a checkerboard
        glBindTexture(GL_TEXTURE_2D, background)
        quad(6)
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    upload(image)
    quad()
    glDisable(GL_BLEND)

ctx.save("texture_files.png")
''')

API_FILE = Figure(
    name="api_texture_file",
    title="The Pythonic API takes a path",
    panels=("Renderer.texture(\"wall.ppm\", filter=\"linear_mipmap_linear\")",),
    mesa="it uses texgl.api, texgl's own Python API, which PyOpenGL does not have",
    text="""
`texgl.api.Renderer.texture` accepts a file name as well as an array: it
reads the file with `texgl.imagefile`, flips it into GL's row order itself,
and builds the mipmaps when the filter needs them (`"linear_mipmap_linear"`
here; with `mipmaps=False` that filter would be an error instead of a
silently untextured surface).  Keyword strings replace the GL enums, and a
wrong one is a ValueError listing the valid choices.  `tex.nbytes` is the
memory of all levels, again 4/3 of the base level.
""",
    code='''
import numpy as np
from texgl import api

S = 256                                   # panel size in pixels

# A brick wall, written as a binary PPM (P6).
yy, xx = np.mgrid[0:64, 0:128]
row = yy // 16
mortar = (yy % 16 < 2) | ((xx + 16 * (row % 2)) % 32 < 2)
wall = np.where(mortar[..., None], [180, 180, 170], [170, 70, 45]).astype(np.uint8)
with open("wall.ppm", "wb") as f:
    f.write(b"P6 128 64 255\\n" + wall.tobytes())

r = api.Renderer(2 * S, S, projection="perspective")
r.clear((0.55, 0.7, 0.9))
tex = r.texture("wall.ppm", filter="linear_mipmap_linear", wrap="repeat")
print(tex, "levels:", tex.levels[:3], "...", f"{tex.nbytes} bytes in all")
# A wall receding to the right, the picture repeated 12 x 2 times.
r.draw("quads", [[-2.2, -0.8, -2.6], [6, -0.8, -16], [6, 1.6, -16], [-2.2, 1.6, -2.6]],
       texcoords=[[0, 0], [12, 0], [12, 2], [0, 2]], texture=tex, env="replace")
r.save("api_texture_file.png")
''')

CHAPTER = Chapter(
    key="files",
    title="Texture files",
    intro="""
Most textures come from files.  OpenGL itself reads no files: a program
decodes the file into an array and hands it to glTexImage2D.
`texgl.imagefile` reads the formats of the classic course material
(PPM/PGM, SGI .rgb, PNG) into arrays.
""",
    figures=(FILE_FORMATS, API_FILE),
)
