"""Bump mapping for fixed-function GL: normal maps, tangent frames, the DOT3 recipe.

Everything here is NumPy data preparation; the images and per-vertex colours
it returns are drawn with ordinary GL calls, on texgl or on any GL 1.3+:

1. a height map (:func:`height_from_image`) becomes a tangent-space normal
   map (:func:`normal_map`), normals encoded round((n + 1) 127.5);
2. each vertex gets a tangent frame (T along +s, B along +t, N) from its
   texture coordinates (:func:`tangent_frames`; :func:`quadric_mesh` and
   :func:`shape_mesh` for the GLU quadrics and GLUT solids);
3. the vector to the light is taken into that frame per vertex and encoded
   as a colour (:func:`light_to_tangent_space`);
4. GL_COMBINE with GL_DOT3_RGB on a texture unit dots the normal map texel
   with the primary colour: 4 sum (Ct - 1/2)(Cf - 1/2) = N'.L, the diffuse
   term per pixel; a second unit modulates it with the base texture.
   :func:`normalization_cube_map` renormalises an interpolated vector.

On texgl the normal map can instead feed per-pixel lighting (texgl's
GL_PER_FRAGMENT_LIGHTING_TEXGL, with the map on a unit in the
GL_NORMAL_MAP_TEXGL mode): the whole lighting equation per fragment, with
the tangent frame built per pixel, no per-vertex frames or colours needed.

Image arrays follow glTexImage's row order (row 0 is t = 0).  See
docs/procedural_and_bump.md for the formulas and the GL setup.

Examples
--------
>>> import numpy as np
>>> from texgl import bump
>>> bump.normal_map(np.zeros((4, 4)))[0, 0]
array([128, 128, 255], dtype=uint8)
>>> mesh = bump.quadric_mesh("sphere", 1.0, 16, 8)
>>> colours = bump.light_to_tangent_space(mesh.positions, mesh.frames, (2.0, 3.0, 4.0, 1.0))
"""

from ._normal_map import (decode_vectors, encode_vectors, height_from_image, normal_map,
                          normalization_cube_map)
from ._shapes import QUADRICS, SHAPES, Mesh, quadric_mesh, shape_mesh
from ._tangent import TangentFrames, light_to_tangent_space, orthonormal_frames, tangent_frames

__all__ = ["normal_map", "height_from_image", "encode_vectors", "decode_vectors",
           "normalization_cube_map", "TangentFrames", "tangent_frames", "orthonormal_frames",
           "light_to_tangent_space", "Mesh", "quadric_mesh", "shape_mesh", "QUADRICS", "SHAPES"]
