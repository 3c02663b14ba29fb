"""Global switches, like PyOpenGL's ``OpenGL.ERROR_CHECKING``.

ERROR_CHECKING : bool
    When True (the default), a GL call that sets an error raises
    :class:`texgl.GLError` after the call; when False, the error is kept for
    glGetError, as in C.
GL1_LAMBDA_SWITCH : bool
    The magnification/minification switch point c (spec 3.8.8).  False (the
    default) uses c = 0 everywhere, as Mesa's gallium drivers (softpipe,
    llvmpipe) do: lambda <= 0 magnifies.  True applies GL 1.x's rule instead:
    c = 0.5 when MAG_FILTER is LINEAR and MIN_FILTER is NEAREST_MIPMAP_NEAREST
    or NEAREST_MIPMAP_LINEAR, else 0
    (:meth:`texgl.pipeline.texture_sample.SamplerParams.gl1x_switch`).  It
    is read when a texture's sampler is built at draw time
    (:meth:`texgl.state.texture.TextureObject.sampler_params`), so it may be
    changed between frames.
MAX_ALLOCATION : int
    The memory budget, in bytes, of one call.  Every entry point whose
    arguments size an allocation (texture images, glReadPixels,
    glBufferData, draw counts, glGen* counts, glBitmap, GLU tessellations,
    evaluator meshes, GLUT shapes, contexts) estimates what the call needs
    *before* allocating and, when that is more, reports GL_OUT_OF_MEMORY
    (GLU: GLU_OUT_OF_MEMORY) and changes nothing.  Proxy textures answer
    with the same rule.  Default: a quarter of the physical memory (and at
    most half of the address-space limit, ``RLIMIT_AS``, when one is set).
    Read at every call, so it may be changed at any time.
CHECK_DERIVED_STATE : bool
    A debugging switch (False by default; the test suite turns it on): every
    draw that reuses the derived draw-time parameters cached since the last
    state change (texgl/state/draw.py) also rebuilds them and raises
    AssertionError if the two differ -- a state change that was not counted.
MAX_IMAGE_PIXELS : int
    The largest image (width x height) :func:`texgl.imagefile.read_image`
    decodes; larger files (decompression bombs included) are rejected with
    a ValueError before any pixel is decoded.  Default 2**27 (16384 x 8192);
    Pillow's own limit (twice ``PIL.Image.MAX_IMAGE_PIXELS``) applies too.
"""

import os


def _default_allocation() -> int:
    try:
        phys = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):      # pragma: no cover - not POSIX
        phys = 8 << 30
    budget = max(phys // 4, 256 << 20)
    try:
        import resource
        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
        if soft not in (resource.RLIM_INFINITY, -1) and soft > 0:
            budget = min(budget, soft // 2)
    except (ImportError, ValueError, OSError):          # pragma: no cover
        pass
    return int(budget)


ERROR_CHECKING = True
GL1_LAMBDA_SWITCH = False
CHECK_DERIVED_STATE = False
MAX_ALLOCATION = _default_allocation()
MAX_IMAGE_PIXELS = 1 << 27
