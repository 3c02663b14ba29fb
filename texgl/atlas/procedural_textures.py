"""Chapter: procedural (solid) textures."""

from ._figure import Chapter, Figure

SOLID = Figure(
    name="solid_textures",
    title="Painted on against carved out: solid textures",
    panels=("a 2D wood image on the teapot's own (s, t)", "solid wood: a 3D texture, texgen (x, y, z)",
            "solid marble", "solid blocks on a sphere"),
    columns=2,
    mesa_note="""
The scattered pixels in the difference are on the 3D-textured objects only:
softpipe samples a few pixels per row far from the interpolated (s, t, r)
(see the 3D textures chapter); llvmpipe agrees with texgl on them.
""",
    text="""
A *solid texture* (Peachey; Perlin, SIGGRAPH 1985) is a function of the
point in space, not of the surface coordinates: the object looks carved out
of the material.  `texgl.procedural` evaluates the classic ones (Perlin
noise, turbulence, wood, marble, blocks) with NumPy and Numba, and
`solid_texture` bakes one into a 3D image for glTexImage3D (96^3 texels
for the wood, filtered over a texel so that the rings do not alias, 64^3
for the others).  The 3D
texture coordinates are the object-space position, generated with
`GL_OBJECT_LINEAR` texgen on s, t and r: every point of the teapot looks
up the wood at its own place in the block.

Top left: the same wood pattern as a 2D image, on the teapot's own texture
coordinates: each of the 32 patches repeats the same rings, and they break
at the patch edges.  Top right: solid wood; the texture matrix turns and
shifts the block, so the teapot is cut from the log at an angle and off its
centre line, and the rings and grain run on across every edge, into the
spout and the lid.  Bottom: marble (a sine bent by turbulence) and blocks.
Lighting is MODULATEd in.  The next figure evaluates the function per
pixel instead of baking it.
""",
    code='''
import numpy as np
import texgl
from texgl import procedural
from texgl.GL import *
from texgl.GLU import *
from texgl.GLUT import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.4, 0.7, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0.35, 0.35, 0.35, 1.0))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
glEnable(GL_NORMALIZE)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

wood = dict(colormap="wood", frequency=16, noise=0.08, seed=3, filter_width="texel")
solids = {
    "wood": procedural.solid_texture("wood", 96, **wood),
    "marble": procedural.solid_texture("marble", 64, colormap="marble", frequency=2.5, seed=11),
    "block": procedural.solid_texture("block", 64, colormap="block", frequency=6, noise=0.05),
}
flat_wood = procedural.solid_texture("wood", (96, 96), z=0.5, **wood)    # a 2D slice

def texture(target, image):
    tex = glGenTextures(1)
    glBindTexture(target, tex)
    for wrap in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
        glTexParameteri(target, wrap, GL_CLAMP_TO_EDGE)
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    if target == GL_TEXTURE_3D:
        d, h, w = image.shape[:3]
        glTexImage3D(target, 0, GL_RGB, w, h, d, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    else:
        h, w = image.shape[:2]
        glTexImage2D(target, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    return tex

def solid_texgen(scale, on=True):
    """s, t, r = scale (x, y, z) + 1/2: object space onto the block."""
    planes = ((GL_S, GL_TEXTURE_GEN_S, (scale, 0, 0, 0.5)),
              (GL_T, GL_TEXTURE_GEN_T, (0, scale, 0, 0.5)),
              (GL_R, GL_TEXTURE_GEN_R, (0, 0, scale, 0.5)))
    for coord, cap, plane in planes:
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
        (glEnable if on else glDisable)(cap)

def panel(col, row):
    glViewport(col * S, (1 - row) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6.5)
    glRotatef(20, 1, 0, 0)
    glRotatef(-30, 0, 1, 0)

def teapot():
    glFrontFace(GL_CW)                    # the teapot's patches wind clockwise
    glutSolidTeapot(1.1)
    glFrontFace(GL_CCW)

panel(0, 0)                               # 2D image, the teapot's own coordinates
texture(GL_TEXTURE_2D, flat_wood)
glEnable(GL_TEXTURE_2D)
teapot()
glDisable(GL_TEXTURE_2D)

glEnable(GL_TEXTURE_3D)
solid_texgen(0.3)                         # the teapot spans about -1.7 .. 1.7
panel(1, 0)
texture(GL_TEXTURE_3D, solids["wood"])
glMatrixMode(GL_TEXTURE)                  # cut the teapot from the log at an angle,
glTranslatef(0.5, 0.5, 0.5)               # off the log's centre line
glRotatef(70, 1, 0, 0.4)
glTranslatef(-0.5, -0.1, -0.5)
glMatrixMode(GL_MODELVIEW)
teapot()
glMatrixMode(GL_TEXTURE)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
panel(0, 1)
texture(GL_TEXTURE_3D, solids["marble"])
teapot()
panel(1, 1)
texture(GL_TEXTURE_3D, solids["block"])
solid_texgen(0.42)
gluSphere(gluNewQuadric(), 1.15, 48, 32)

ctx.save("solid_textures.png")
''')

PER_FRAGMENT = Figure(
    name="procedural_per_fragment",
    title="Baked into a mipmap, or evaluated per pixel",
    panels=("baked: a 64^3 mipmapped 3D texture, trilinear", "per fragment, band limited",
            "per fragment, at the pixel centre only", "reference: 4 x 4 samples per pixel"),
    columns=2,
    mesa="it uses GL_TEXGL_procedural_texture, a texgl extension Mesa does not have",
    text="""
The same solid wood (`frequency=16`, a little turbulence) on a floor that
runs to the horizon and on a block standing on it, drawn four ways.  Top
left, the classic route: `solid_mipmaps` bakes the function into a 64^3 3D
texture with every mipmap level prefiltered, sampled with
`GL_LINEAR_MIPMAP_LINEAR`.  The other panels bind the texture units to the
function itself with texgl's extension: `glTexParameteri(GL_TEXTURE_3D,
GL_TEXTURE_PROCEDURAL_TEXGL, GL_PROCEDURAL_WOOD_TEXGL)`.  Every fragment then
evaluates the wood at its own (s, t, r), after texgen and the texture
matrix.

Top right: band limited.  Under a mipmap minification filter the fragment's
footprint is the box of its texture-coordinate derivatives (the ones the
LOD uses).  Noise octaves finer than that box are dropped, and the ring
edges are box filtered over it.  The near rings stay sharp where the baked
texture is blurred by its 64 texels, and the far ones fade to their mean
without moire.  Bottom left: `GL_NEAREST`, the function at the pixel centre
only, aliases as any unfiltered texture does.  Bottom right: the reference,
the point-sampled function averaged over 4 x 4 samples per pixel.  The
band-limited panel is the one closest to it.
""",
    code='''
import numpy as np
import texgl
from texgl import procedural
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
WOOD = dict(frequency=16.0, noise=0.04, seed=3)
OPTION = {"frequency": GL_PROCEDURAL_FREQUENCY_TEXGL, "noise": GL_PROCEDURAL_NOISE_AMOUNT_TEXGL,
          "seed": GL_PROCEDURAL_SEED_TEXGL}
stops = procedural.colormap_stops("wood")

def baked_wood():
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for level, img in enumerate(procedural.solid_mipmaps("wood", 64, colormap="wood", **WOOD)):
        d, h, w = img.shape[:3]
        glTexImage3D(GL_TEXTURE_3D, level, GL_RGB, w, h, d, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)

def procedural_wood(min_filter):
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_PROCEDURAL_TEXGL, GL_PROCEDURAL_WOOD_TEXGL)
    for name, value in WOOD.items():
        glTexParameterf(GL_TEXTURE_3D, OPTION[name], value)
    glProceduralColormapTEXGL(GL_TEXTURE_3D, stops[0], stops[1])
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, min_filter)

def object_texgen(s_plane, t_plane, r_plane):
    """OBJECT_LINEAR texgen: s, t, r are the planes' dot products with (x, y, z, 1)."""
    for coord, cap, plane in ((GL_S, GL_TEXTURE_GEN_S, s_plane), (GL_T, GL_TEXTURE_GEN_T, t_plane),
                              (GL_R, GL_TEXTURE_GEN_R, r_plane)):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
        glEnable(cap)

def scene(size, texture):
    """The floor and the block on a size x size context, with ``texture()`` bound."""
    ctx = texgl.Context(size, size)
    glClearColor(0.12, 0.12, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, 1, 0.1, 100)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 1.5, 3.0, 0, 0, -2, 0, 1, 0)
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    texture()
    glEnable(GL_TEXTURE_3D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    # The floor is cut across the log (t runs along -z): its rings are circles
    # about the origin, 0.5 unit apart, and far away many fall in one pixel.
    object_texgen((0.125, 0, 0, 0.5), (0, 0, -0.125, 0.5), (0, 0.125, 0, 0))
    glBegin(GL_QUADS)
    for x, z in ((-6, 3), (6, 3), (6, -40), (-6, -40)):
        glVertex3f(x, 0, z)
    glEnd()
    # The block is cut along the log: rings on its front, grain on its sides and top.
    object_texgen((0.5, 0, 0, 0.5), (0, 0.5, 0, 0.5), (0, 0, 0.5, 0))
    glPushMatrix()
    glTranslatef(1.0, 0.5, 0.4)
    glRotatef(-30, 0, 1, 0)
    glBegin(GL_QUADS)
    for n, quad in (((0, 0, 1), ((-.5, -.5, .5), (.5, -.5, .5), (.5, .5, .5), (-.5, .5, .5))),
                    ((1, 0, 0), ((.5, -.5, .5), (.5, -.5, -.5), (.5, .5, -.5), (.5, .5, .5))),
                    ((-1, 0, 0), ((-.5, -.5, -.5), (-.5, -.5, .5), (-.5, .5, .5), (-.5, .5, -.5))),
                    ((0, 1, 0), ((-.5, .5, .5), (.5, .5, .5), (.5, .5, -.5), (-.5, .5, -.5)))):
        for v in quad:
            glVertex3f(*v)
    glEnd()
    glPopMatrix()
    return ctx.image()

panels = [scene(S, baked_wood),
          scene(S, lambda: procedural_wood(GL_LINEAR_MIPMAP_LINEAR)),
          scene(S, lambda: procedural_wood(GL_NEAREST))]
fine = scene(4 * S, lambda: procedural_wood(GL_NEAREST)).astype(np.float64)
panels.append(np.rint(fine.reshape(S, 4, S, 4, 4).mean(axis=(1, 3))).astype(np.uint8))

sheet = texgl.Context(2 * S, 2 * S)       # the four panels side by side
glWindowPos2i(0, 0)
glDrawPixels(2 * S, 2 * S, GL_RGBA, GL_UNSIGNED_BYTE,
             np.vstack([np.hstack(panels[:2]), np.hstack(panels[2:])])[::-1].copy())
sheet.save("procedural_per_fragment.png")
''')


CHAPTER = Chapter(
    key="procedural",
    title="Procedural textures",
    intro="""
A procedural texture is computed from a formula rather than painted or
photographed: it has no fixed resolution and no seams, and a few
parameters change its look.  With fixed-function GL the formula is
evaluated ahead of time and stored in a texture; texgl can also evaluate it
per fragment, as an extension.
""",
    figures=(SOLID, PER_FRAGMENT),
)
