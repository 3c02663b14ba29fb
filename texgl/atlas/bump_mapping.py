"""Chapter: bump mapping with DOT3 texture combiners."""

from ._figure import Chapter, Figure

_DOT3_UNITS = '''
def dot3_units(normal_tex, base_tex):
    """Unit 0: DOT3_RGB(normal map, primary colour); unit 1: MODULATE by the base texture
    (or nothing when base_tex is None)."""
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, normal_tex)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR)
    glActiveTexture(GL_TEXTURE1)
    if base_tex is None:
        glDisable(GL_TEXTURE_2D)
    else:
        glBindTexture(GL_TEXTURE_2D, base_tex)
        glEnable(GL_TEXTURE_2D)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glActiveTexture(GL_TEXTURE0)

def texture2d(image, wrap=GL_REPEAT):
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, image.shape[1], image.shape[0], GL_RGB,
                      GL_UNSIGNED_BYTE, np.ascontiguousarray(image))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    return tex

def draw_mesh(positions, texcoords, colours, triangles, normals=None):
    """glDrawElements with per-vertex colours, and the same (s, t) on units 0 and 1."""
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, np.ascontiguousarray(positions, np.float32))
    if colours is not None:
        glEnableClientState(GL_COLOR_ARRAY)
        glColorPointer(3, GL_FLOAT, 0, np.ascontiguousarray(colours, np.float32))
    if normals is not None:
        glEnableClientState(GL_NORMAL_ARRAY)
        glNormalPointer(GL_FLOAT, 0, np.ascontiguousarray(normals, np.float32))
    tc = np.ascontiguousarray(texcoords, np.float32)
    for unit in (GL_TEXTURE0, GL_TEXTURE1):
        glClientActiveTexture(unit)
        glEnableClientState(GL_TEXTURE_COORD_ARRAY)
        glTexCoordPointer(2, GL_FLOAT, 0, tc)
    indices = np.ascontiguousarray(triangles, np.uint32).reshape(-1)
    glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_INT, indices)
    for unit in (GL_TEXTURE1, GL_TEXTURE0):
        glClientActiveTexture(unit)
        glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    for array in (GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY):
        glDisableClientState(array)
'''

BUMP_WALL = Figure(
    name="bump_dot3",
    title="DOT3 bump mapping, step by step",
    panels=("bricks, lit per vertex", "the normal map, as colours", "DOT3: N . L per pixel",
            "DOT3 x the bricks"),
    columns=2,
    text="""
Lighting per vertex cannot show bumps smaller than a triangle: the wall is
two triangles per grid cell and looks flat however it is lit (top left).
*Bump mapping* moves the diffuse term N . L to the pixels.

1. A height map (bricks 1, mortar 0, bevelled edges, some fbm noise from
   `texgl.procedural`) becomes a tangent-space *normal map* with
   `texgl.bump.normal_map`: each texel stores the surface normal relative to
   the surface, encoded (n + 1)/2 as RGB; flat is (0.5, 0.5, 1), the
   blue-violet of the top right panel.
2. Each vertex gets a tangent frame (T along +s, B along +t, N) from its
   texture coordinates (`texgl.bump.tangent_frames`), and the direction to
   the light in that frame, encoded as a colour
   (`texgl.bump.light_to_tangent_space`).  This is the primary colour.
3. `GL_COMBINE` with `GL_DOT3_RGB` on unit 0 computes
   4 ((r0 - 1/2)(r1 - 1/2) + (g0 - 1/2)(g1 - 1/2) + (b0 - 1/2)(b1 - 1/2)),
   which is exactly N . L for the decoded vectors (bottom left), and unit 1
   MODULATEs the bricks (bottom right).

The light is a point light in front of the wall's upper left.  The
interpolated light vector is not renormalised, so very near a point light
the result darkens slightly; a normalisation cube map fixes that
(`texgl.bump.normalization_cube_map`).
""",
    code='''
import numpy as np
import texgl
from texgl import bump, procedural
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.05, 0.05, 0.07, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

# The brick pattern, its colours and its heights (row 0 = t = 0).
yy, xx = np.mgrid[0:128, 0:128].astype(float)
row = yy // 16
xs = xx + (row % 2) * 16
dy = np.minimum(yy % 16, 16 - yy % 16) - 0.5     # texels to the nearest mortar line
dx = np.minimum(xs % 32, 32 - xs % 32) - 0.5
edge = np.clip(np.minimum(dx, dy) / 2.5, 0, 1)
rough = procedural.fbm(xx / 10, yy / 10, 0.5, octaves=4, seed=2)
height = 0.8 * edge + 0.12 * rough * edge
tint = 0.8 + 0.2 * np.sin(row * 2.3 + (xs // 32) * 1.9)
colour = np.where((edge > 0)[..., None], [175, 75, 50] * tint[..., None], [150, 150, 140])
colour = colour * (0.85 + 0.15 * rough[..., None])
bricks = np.clip(colour, 0, 255).astype(np.uint8)
normals = bump.normal_map(height, strength=4.0)          # (128, 128, 3) uint8
''' + _DOT3_UNITS + '''
brick_tex = texture2d(bricks)
normal_tex = texture2d(normals)

# The wall: a 12 x 12 grid over [-1, 1]^2 (z = 0), the bricks repeated twice.
g = np.linspace(-1, 1, 13)
x, y = np.meshgrid(g, g)
positions = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
wall_normals = np.tile([0.0, 0.0, 1.0], (len(positions), 1))
texcoords = positions[:, :2] + 1                          # 0 .. 2
cells = np.arange(13 * 13).reshape(13, 13)[:-1, :-1].reshape(-1)
triangles = np.stack([cells, cells + 1, cells + 14, cells, cells + 14, cells + 13], -1)
triangles = triangles.reshape(-1, 3)
frames = bump.tangent_frames(positions, wall_normals, texcoords, triangles)
light = (-0.6, 0.7, 0.9, 1.0)                             # object space, positional
light_colours = bump.light_to_tangent_space(positions, frames, light)

def camera(col, row):
    glViewport(col * S, (1 - row) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -2.6)
    glRotatef(-35, 0, 1, 0)
    glRotatef(-15, 1, 0, 0)

# 1. Per-vertex lighting with the same light, bricks MODULATEd.
camera(0, 0)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, light)  # transformed by the current modelview
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0, 0, 0, 1))
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
glBindTexture(GL_TEXTURE_2D, brick_tex)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
draw_mesh(positions, texcoords, None, triangles, wall_normals)
glDisable(GL_LIGHTING)

# 2. The normal map itself, drawn as a texture.
camera(1, 0)
glBindTexture(GL_TEXTURE_2D, normal_tex)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
draw_mesh(positions, texcoords, None, triangles)

# 3. DOT3 alone, 4. DOT3 times the bricks.
camera(0, 1)
dot3_units(normal_tex, None)
draw_mesh(positions, texcoords, light_colours, triangles)
camera(1, 1)
dot3_units(normal_tex, brick_tex)
draw_mesh(positions, texcoords, light_colours, triangles)

ctx.save("bump_dot3.png")
''')

BUMP_OBJECTS = Figure(
    name="bump_objects",
    title="Bump-mapped sphere and teapot",
    panels=("gluSphere's mesh, orange-peel normal map", "freeglut's teapot mesh, hammered metal"),
    text="""
`texgl.bump.quadric_mesh` and `texgl.bump.shape_mesh` give the vertices,
texture coordinates and tangent frames of the GLU quadrics and of
freeglut's solids exactly as those draw them, so the DOT3 recipe of the
previous figure applies to them unchanged: the light vector per vertex in
each vertex's frame, the normal map on unit 0, the base colour on unit 1.

The orange's height map is turbulence evaluated on the sphere itself (at
the 3D point of each texel), so it has no seam where s wraps around.  The
teapot's 32 patches each carry the whole texture, (s, t) = (r/7, c/7); the
hammered dents are a periodic pattern, so they meet across the patch edges.
The light is directional, from the upper left, given in eye space and
turned into each object's own space with the inverse of its rotation.
""",
    code='''
import numpy as np
import texgl
from texgl import bump, procedural
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.12, 0.1, 0.16, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
''' + _DOT3_UNITS + '''
def rotation(angle, axis):
    """The 3x3 matrix of glRotatef(angle, *axis)."""
    x, y, z = np.asarray(axis, float) / np.linalg.norm(axis)
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    return np.array([[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                     [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]])

light_eye = np.array([-0.55, 0.6, 0.75])                  # directional, towards the light

def panel(i):
    glViewport(i * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.15, 1.15, -1.15, 1.15, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

# The orange: turbulence on the sphere point of each texel (gluSphere's mapping).
s, t = np.meshgrid((np.arange(128) + 0.5) / 128, (np.arange(64) + 0.5) / 64)
theta, phi = 2 * np.pi * (1 - s), np.pi * (1 - t)
p = 13 * np.stack([np.sin(theta) * np.sin(phi), np.cos(theta) * np.sin(phi), np.cos(phi)])
pits = 1 - procedural.turbulence(*p, octaves=2, seed=9)
peel = np.stack([0.7 + 0.3 * pits, 0.3 + 0.3 * pits, 0.02 + 0.08 * pits], -1)
orange = bump.quadric_mesh("sphere", 1.0, 48, 24)
turn = rotation(-70, (1, 0, 0)) @ rotation(20, (0, 0, 1))  # as the glRotatef calls below
colours = bump.light_to_tangent_space(orange.positions, orange.frames, (*(turn.T @ light_eye), 0))
dot3_units(texture2d(bump.normal_map(pits, strength=1.5, wrap=(True, False))),
           texture2d((255 * peel).round().astype(np.uint8)))
panel(0)
glRotatef(-70, 1, 0, 0)
glRotatef(20, 0, 0, 1)
draw_mesh(orange.positions, orange.texcoords, colours, orange.triangles)

# The teapot: hammered dents, a periodic pattern of 6 x 6 per patch.
u, v = np.meshgrid((np.arange(64) + 0.5) / 64 * 6, (np.arange(64) + 0.5) / 64 * 6)
dents = 1 - 0.5 * (np.cos(2 * np.pi * u) + 1) * 0.5 * (np.cos(2 * np.pi * v) + 1)
dents = dents + 0.15 * procedural.fbm(u, v, 0.3, octaves=3, seed=4)
metal = np.stack([0.75 + 0.1 * dents, 0.75 + 0.1 * dents, 0.8 + 0.1 * dents], -1)
teapot = bump.shape_mesh("teapot", 0.75)
turn = rotation(20, (1, 0, 0)) @ rotation(-35, (0, 1, 0))
colours = bump.light_to_tangent_space(teapot.positions, teapot.frames, (*(turn.T @ light_eye), 0))
dot3_units(texture2d(bump.normal_map(dents, strength=2.0)),
           texture2d((255 * np.clip(metal, 0, 1)).round().astype(np.uint8)))
panel(1)
glTranslatef(0, -0.1, 0)
glRotatef(20, 1, 0, 0)
glRotatef(-35, 0, 1, 0)
draw_mesh(teapot.positions, teapot.texcoords, colours, teapot.triangles)

ctx.save("bump_objects.png")
''')

BUMP_PER_PIXEL = Figure(
    name="bump_per_pixel",
    title="DOT3 against per-pixel lighting: the orange",
    panels=("height map: turbulence pits", "its normal map, (n + 1) / 2 as RGB",
            "DOT3: N . L per pixel, L per vertex", "per-pixel lighting with the normal map"),
    columns=2,
    mesa="the last panel uses GL_TEXGL_per_fragment_lighting, a texgl extension Mesa does not have",
    text='''
The orange of the previous figure, with what it is made of.  Top: the
height map (turbulence evaluated on the sphere at each texel) and the normal
map `texgl.bump.normal_map` computes from it by central differences.
Bottom left: the DOT3 recipe.  The texture combiner takes the dot product
of the normal map with the light vector, which is computed per vertex in
each vertex's tangent frame and interpolated as a colour.  That is the
diffuse term only, with no specular and no attenuation; the light vector is
not renormalised, and the base colour is modulated in afterwards.

Bottom right: texgl's per-pixel lighting, `glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)`.
Every fragment evaluates the whole lighting equation of spec 2.14 with the
interpolated, normalised normal: here one directional light, a white
specular highlight of shininess 40 on the peel, and the ambient term.  The
normal map is bound to unit 1 with the environment mode `GL_NORMAL_MAP_TEXGL`:
its texel turns the normal in the tangent frame of (s, t), which is built per
pixel from the screen-space derivatives of the position and of (s, t).  No
per-vertex tangents are needed.  The peel texture on unit 0 modulates the lit
colour as usual.
''',
    code='''
import numpy as np
import texgl
from texgl import bump, procedural
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.12, 0.1, 0.16, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
''' + _DOT3_UNITS + '''
light_eye = np.array([-0.55, 0.6, 0.75])                  # directional, towards the light
turn = np.eye(3)

# Orange-peel pits on the sphere point of each texel (gluSphere's mapping), as before.
s, t = np.meshgrid((np.arange(128) + 0.5) / 128, (np.arange(64) + 0.5) / 64)
theta, phi = 2 * np.pi * (1 - s), np.pi * (1 - t)
p = 13 * np.stack([np.sin(theta) * np.sin(phi), np.cos(theta) * np.sin(phi), np.cos(phi)])
pits = 1 - procedural.turbulence(*p, octaves=2, seed=9)
peel = np.stack([0.7 + 0.3 * pits, 0.3 + 0.3 * pits, 0.02 + 0.08 * pits], -1)
normals = bump.normal_map(pits, strength=1.5, wrap=(True, False))
peel_tex = texture2d((255 * peel).round().astype(np.uint8))
normal_tex = texture2d(normals)
orange = bump.quadric_mesh("sphere", 1.0, 48, 24)

def panel(col, row):
    glViewport(col * S, (1 - row) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.15, 1.15, -1.15, 1.15, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

def image(col, row, rgb):
    # A 128 x 64 map zoomed to the panel's width, centred in it.
    glWindowPos2i(col * S, (1 - row) * S + S // 4)
    glPixelZoom(S / 128, S / 128)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glDrawPixels(128, 64, GL_RGB, GL_UNSIGNED_BYTE, np.ascontiguousarray(rgb))
    glPixelZoom(1, 1)

grey = (255 * pits).round().astype(np.uint8)
image(0, 0, np.stack([grey] * 3, -1))
image(1, 0, normals)

# DOT3: the light vector in each vertex's tangent frame, as a colour.
colours = bump.light_to_tangent_space(orange.positions, orange.frames, (*(turn.T @ light_eye), 0))
dot3_units(normal_tex, peel_tex)
panel(0, 1)
glRotatef(-90, 1, 0, 0)
colours = bump.light_to_tangent_space(
    orange.positions, orange.frames,
    (*(np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]]).T @ light_eye), 0))
draw_mesh(orange.positions, orange.texcoords, colours, orange.triangles)

# Per-pixel lighting: unit 0 the peel (MODULATE), unit 1 the normal map.
glActiveTexture(GL_TEXTURE0)
glBindTexture(GL_TEXTURE_2D, peel_tex)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
glActiveTexture(GL_TEXTURE1)
glBindTexture(GL_TEXTURE_2D, normal_tex)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NORMAL_MAP_TEXGL)
glActiveTexture(GL_TEXTURE0)
panel(1, 1)
glLightfv(GL_LIGHT0, GL_POSITION, (*light_eye, 0))        # given in eye space
glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 1, 1, 1))
glLightfv(GL_LIGHT0, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
glMaterialf(GL_FRONT, GL_SHININESS, 40)
glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_PER_FRAGMENT_LIGHTING_TEXGL)
glRotatef(-90, 1, 0, 0)
draw_mesh(orange.positions, orange.texcoords, None, orange.triangles, orange.normals)

ctx.save("bump_per_pixel.png")
''')


CHAPTER = Chapter(
    key="bump",
    title="Bump mapping",
    intro="""
Fixed-function GL has no per-pixel lighting, but since GL 1.3 its texture
combiners can compute a dot product per pixel, and that is enough for the
diffuse term of a bumpy surface: the "DOT3" bump mapping of the early 2000s.
`texgl.bump` prepares the data (normal maps, tangent frames, light vectors);
the drawing is plain GL.  The last figure sets it beside texgl's per-pixel
lighting extension, which evaluates the whole lighting equation per fragment.
""",
    figures=(BUMP_WALL, BUMP_OBJECTS, BUMP_PER_PIXEL),
)
