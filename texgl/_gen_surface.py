"""Generate texgl's record of PyOpenGL's GL 1.x surface, and the report of what texgl lacks.

::

    python -m texgl._gen_surface            # rewrite both files
    python -m texgl._gen_surface --check    # exit 1 if either file is out of date

Reads the installed PyOpenGL (a test dependency, pinned in pyproject.toml)
and writes

- ``texgl/_surface_data.py``: every public name of PyOpenGL's ``OpenGL.GL``
  for GL 1.0-1.5 (``OpenGL.raw.GL.VERSION.GL_1_x``), of the extension modules
  folded into GL 1.x (:data:`EXTENSIONS`), of ``OpenGL.GLU`` and
  ``OpenGL.GLUT``: constants with their values, functions with the argument
  names of PyOpenGL's wrappers, and the ctypes type names
  (``GLfloat``, ``GLuint``, ...).  texgl.GL, texgl.GLU and texgl.GLUT build
  their namespaces from it (:mod:`texgl._surface`), so every name exists:
  the ones texgl does not implement raise NotImplementedError naming
  themselves;
- ``docs/pyopengl_surface.md``: what texgl implements of it, and the list
  of names it does not.

texgl itself never imports PyOpenGL: only this script and the tests do.
"""

from __future__ import annotations

import argparse
import ctypes
import importlib
import inspect
import pprint
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "texgl" / "_surface_data.py"
REPORT = ROOT / "docs" / "pyopengl_surface.md"

VERSIONS = ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5")

#: Extension modules (OpenGL.GL.<VENDOR>.<name>) whose functionality GL 1.1-1.5
#: took into the core (spec appendices C-G), plus the GL 1.x-era extensions
#: texgl implements or programs of that era use.
EXTENSIONS = (
    # GL 1.1
    "EXT.vertex_array", "EXT.polygon_offset", "EXT.blend_logic_op", "EXT.texture",
    "EXT.copy_texture", "EXT.subtexture", "EXT.texture_object",
    # GL 1.2 (and the imaging subset)
    "EXT.texture3D", "EXT.bgra", "EXT.packed_pixels", "EXT.rescale_normal",
    "EXT.separate_specular_color", "SGIS.texture_edge_clamp", "SGIS.texture_lod",
    "EXT.draw_range_elements", "ARB.imaging", "SGI.color_table", "EXT.convolution",
    "EXT.histogram", "EXT.color_subtable", "EXT.blend_color", "EXT.blend_minmax",
    "EXT.blend_subtract",
    # GL 1.2.1, 1.3
    "ARB.multitexture", "ARB.texture_compression", "ARB.texture_cube_map", "ARB.multisample",
    "ARB.texture_env_add", "ARB.texture_env_combine", "ARB.texture_env_dot3",
    "ARB.texture_border_clamp", "ARB.transpose_matrix",
    # GL 1.4
    "SGIS.generate_mipmap", "NV.blend_square", "ARB.depth_texture", "ARB.shadow",
    "EXT.fog_coord", "EXT.multi_draw_arrays", "ARB.point_parameters", "EXT.secondary_color",
    "EXT.blend_func_separate", "EXT.stencil_wrap", "ARB.texture_env_crossbar",
    "EXT.texture_lod_bias", "ARB.texture_mirrored_repeat", "ARB.window_pos",
    # GL 1.5
    "ARB.vertex_buffer_object", "ARB.occlusion_query", "EXT.shadow_funcs",
    # GL 1.x-era extensions texgl implements or legacy programs use
    "EXT.texture_filter_anisotropic", "EXT.texture_env_combine", "EXT.texture_env_add",
    "EXT.texture_env_dot3", "EXT.texture_cube_map", "IBM.texture_mirrored_repeat",
    "EXT.point_parameters", "EXT.abgr", "NV.texgen_reflection", "ARB.texture_non_power_of_two",
)


def _argnames(func):
    """The Python-level argument names of a PyOpenGL entry point, or None."""
    for attr in ("pyConverterNames", "argNames"):
        names = getattr(func, attr, None)
        if names:
            return tuple(str(n) for n in names)
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return None
    params = [p for p in sig.parameters.values()
              if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if not params and any(p.kind == p.VAR_POSITIONAL for p in sig.parameters.values()):
        wrapped = getattr(func, "wrappedOperation", None)
        return _argnames(wrapped) if wrapped is not None else None
    return tuple(p.name for p in params)


def _ctype(value):
    """("simple", "c_float") / ("array", "c_float", 3) for a ctypes type, else None."""
    if not isinstance(value, type):
        return None
    simple = {getattr(ctypes, n)._type_: n for n in (
        "c_byte", "c_ubyte", "c_short", "c_ushort", "c_int", "c_uint", "c_long", "c_ulong",
        "c_float", "c_double", "c_char", "c_void_p", "c_char_p")}
    if issubclass(value, ctypes._SimpleCData):
        if value.__name__ in simple.values():
            return ("simple", value.__name__)
        return ("simple", simple.get(value._type_, "c_void_p"))
    if issubclass(value, ctypes.Array) and issubclass(value._type_, ctypes._SimpleCData):
        return ("array", value._type_.__name__, int(value._length_))
    return None


def _namespace(modname: str) -> dict:
    ns: dict = {}
    exec(f"from {modname} import *", ns)  # noqa: S102  (PyOpenGL's public names)
    return ns


def _split(mod, prefix_fn: str, prefix_const: str, names=None):
    consts, funcs = {}, {}
    for name in sorted(names if names is not None else dir(mod)):
        if not hasattr(mod, name):
            continue
        value = getattr(mod, name)
        if name.startswith(prefix_const):
            if isinstance(value, int):
                consts[name] = int(value)
            else:
                consts[name] = None           # an object (GLUT font handles)
        elif name.startswith(prefix_fn) and callable(value):
            funcs[name] = _argnames(value)
    return consts, funcs


def collect() -> dict:
    """Everything the data file records, read from the installed PyOpenGL."""
    import OpenGL
    import OpenGL.GL as GL
    data = {"pyopengl_version": OpenGL.__version__, "gl_constants": {}, "gl_functions": {},
            "gl_origin": {}, "extensions": {}}
    for v in VERSIONS:
        raw = importlib.import_module(f"OpenGL.raw.GL.VERSION.{v}")
        names = [n for n in dir(raw) if n.startswith(("gl", "GL_"))]
        consts, funcs = _split(GL, "gl", "GL_", names)
        for n, val in consts.items():
            data["gl_constants"].setdefault(n, val)
            data["gl_origin"].setdefault(n, v)
        for n, args in funcs.items():
            data["gl_functions"].setdefault(n, args)
            data["gl_origin"].setdefault(n, v)
    for ext in EXTENSIONS:
        mod = importlib.import_module(f"OpenGL.GL.{ext}")
        names = [n for n in dir(mod) if n.startswith(("gl", "GL_"))
                 and not n.startswith("glInit")]
        consts, funcs = _split(mod, "gl", "GL_", names)
        data["extensions"][ext] = sorted(names)
        for n, val in consts.items():
            data["gl_constants"].setdefault(n, val)
            data["gl_origin"].setdefault(n, ext)
        for n, args in funcs.items():
            data["gl_functions"].setdefault(n, args)
            data["gl_origin"].setdefault(n, ext)
    gl_ns = _namespace("OpenGL.GL")
    data["gl_types"] = {n: t for n, v in sorted(gl_ns.items())
                        if n.startswith("GL") and not n.startswith("GL_")
                        and (t := _ctype(v)) is not None}
    for key, modname, pfn, pconst in (("glu", "OpenGL.GLU", "glu", "GLU_"),
                                      ("glut", "OpenGL.GLUT", "glut", "GLUT_")):
        ns = _namespace(modname)
        mod = importlib.import_module(modname)
        names = [n for n in ns if n.startswith((pfn, pconst))]
        consts, funcs = _split(mod, pfn, pconst, names)
        data[f"{key}_constants"], data[f"{key}_functions"] = consts, funcs
        data[f"{key}_types"] = {n: t for n, v in sorted(ns.items())
                                if n.startswith("GL") and not n.startswith("GL_")
                                and (t := _ctype(v)) is not None}
    return data


def render_data(data: dict) -> str:
    out = ['"""PyOpenGL\'s GL 1.x, GLU and GLUT surface (generated by texgl._gen_surface; do not edit).',
           "",
           f"Read from PyOpenGL {data['pyopengl_version']}.  See :mod:`texgl._surface`.",
           '"""', "", "# flake8: noqa", ""]
    for key, value in data.items():
        out.append(f"{key.upper()} = {pprint.pformat(value, width=100, sort_dicts=True)}")
        out.append("")
    return "\n".join(out)


def render_report(data: dict) -> str:
    """The Markdown report, from the data and texgl's namespaces as built now."""
    from . import GL, GLU, GLUT, _surface  # noqa: F401  (building them fills the status)
    lines = [
        "# PyOpenGL surface: what texgl implements",
        "",
        "Generated by `python -m texgl._gen_surface` from PyOpenGL "
        f"{data['pyopengl_version']} (a test checks that this file is current).",
        "",
        "Every public name of PyOpenGL's `OpenGL.GL` for GL 1.0-1.5 and of the "
        "extension modules folded into GL 1.x, of `OpenGL.GLU` and of `OpenGL.GLUT` "
        "exists in texgl's `texgl.GL`, `texgl.GLU` and `texgl.GLUT` (and under "
        "`texgl run`), with PyOpenGL's values for constants. Extension entry points "
        "whose core function texgl implements with the same arguments are that "
        "function (`glActiveTextureARB` is `glActiveTexture`). The functions below "
        "are not implemented: calling one raises `NotImplementedError` naming it.",
        "",
    ]
    for label, module, fn_key, origin in (
            ("GL", "GL", "gl_functions", data["gl_origin"]),
            ("GLU", "GLU", "glu_functions", None),
            ("GLUT", "GLUT", "glut_functions", None)):
        names = sorted(data[fn_key])
        status = _surface.status(module)
        missing = [n for n in names if status.get(n) == "missing"]
        aliased = [n for n in names if status.get(n) == "alias"]
        lines.append(f"## {label}: {len(names) - len(missing)} of {len(names)} functions")
        lines.append("")
        lines.append(f"{len(names) - len(missing) - len(aliased)} implemented, "
                     f"{len(aliased)} as aliases of implemented core functions, "
                     f"{len(missing)} not implemented.")
        lines.append("")
        if origin is not None:
            groups: dict = {}
            for n in missing:
                groups.setdefault(origin.get(n, "?"), []).append(n)
            order = list(VERSIONS) + list(EXTENSIONS)
            for grp in sorted(groups, key=lambda g: order.index(g) if g in order else 999):
                note = (" (Mesa lacks these too: null functions, false in a boolean test, "
                        "raising NullFunctionError as PyOpenGL on Mesa does)"
                        if "GL_" + grp.replace(".", "_") in _surface.ABSENT_IN_MESA else "")
                lines.append(f"- **{grp}**{note}: " + ", ".join(f"`{n}`" for n in groups[grp]))
        else:
            lines.append(", ".join(f"`{n}`" for n in missing) or "(none)")
        lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if the files are out of date")
    args = ap.parse_args(argv)
    data = collect()
    text = render_data(data)
    if args.check:
        stale = []
        if not DATA.exists() or DATA.read_text() != text:
            stale.append(str(DATA))
        elif not REPORT.exists() or REPORT.read_text() != render_report(data):
            stale.append(str(REPORT))
        if stale:
            print("out of date (run python -m texgl._gen_surface): " + ", ".join(stale),
                  file=sys.stderr)
            return 1
        return 0
    DATA.write_text(text)
    # The report describes texgl's namespaces built from the data just written.
    for mod in [m for m in list(sys.modules) if m.startswith("texgl")]:
        del sys.modules[mod]
    from texgl import _gen_surface as fresh
    REPORT.write_text(fresh.render_report(data))
    print(DATA)
    print(REPORT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
