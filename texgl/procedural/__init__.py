"""Procedural solid textures: Perlin noise, fbm, turbulence, wood, block, marble, checker.

A procedural texture computes its value from the point (x, y, z) instead of
looking it up in an image (Peachey and Perlin, SIGGRAPH 1985: "solid
textures").  Every function here is vectorised over NumPy arrays (broadcast
together), computes in float64 with the Numba kernels of
:mod:`texgl.pipeline.kernels.noise`, and takes an optional ``filter_width``
that band limits it (0 gives the exact classic value): octaves of noise
above the filter's frequency are dropped, and ring and block edges are box
filtered over the width.

The images :func:`solid_texture` bakes are ordinary texel arrays for
glTexImage3D / glTexImage2D on texgl or any GL.  texgl can also evaluate
them per fragment, band limited by each pixel's footprint: a texture unit
bound to a procedural texture (``api.Renderer.procedural_texture`` or the
GL_TEXGL_procedural_texture extension, docs/procedural_and_bump.md).

Examples
--------
>>> from texgl import procedural as pt
>>> pt.noise(3.14, 42, 7)
0.13691995878400012
>>> pt.wood(0.5, 0.6, 0.1)                 # int(32 * 0.1) % 2
1.0
>>> tex = pt.solid_texture("wood", (32, 32, 32), colormap="wood", frequency=8, noise=0.3)
>>> tex.shape, tex.dtype
((32, 32, 32, 3), dtype('uint8'))
"""

from ._functions import (PATTERNS, block, checker, evaluate, fbm, marble, noise,
                         pattern_options, pattern_spec, permutation, turbulence, wood)
from ._solid import (COLORMAPS, colormap, colormap_stops, solid_mipmaps, solid_texture,
                     texel_centres)

__all__ = ["noise", "fbm", "turbulence", "wood", "block", "marble", "checker", "evaluate",
           "permutation", "PATTERNS", "pattern_options", "pattern_spec", "COLORMAPS",
           "colormap", "colormap_stops", "solid_texture", "solid_mipmaps", "texel_centres"]
