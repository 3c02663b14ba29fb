"""GLU tessellator cases, and (run as a script) their callback sequences from Mesa's libGLU.

    python tests/glu/mesa_tess.py OUT.json

runs every case of :data:`CASES` through PyOpenGL's GLU (Mesa's libGLU,
SGI's libtess) and stores, per case, the exact sequence of callbacks it
made: begin types, vertex data, edge flags, combine calls (coordinates,
vertex data, weights), errors and property values.  The same cases run on
texgl in tests/glu/test_glu_tess_mesa.py.  libtess makes no GL calls, so no
GL context is needed; the platform is OSMesa's (PYOPENGL_PLATFORM=osmesa)
only so that PyOpenGL finds the same libGLU as the other tests.  The module
imports no OpenGL at import time, so the test can read CASES.
"""

from __future__ import annotations

import json
import math
import os
import sys

import numpy as np


def _poly(*contours, label0=0):
    """Operations for gluTessBeginPolygon .. gluTessEndPolygon over ``contours``,
    vertex data being the running vertex index."""
    ops = [("begin_polygon",)]
    k = label0
    for c in contours:
        ops.append(("begin_contour",))
        for p in c:
            ops.append(("vertex", [float(x) for x in p], k))
            k += 1
        ops.append(("end_contour",))
    ops.append(("end_polygon",))
    return ops


def _star(n=5, step=2, r=1.0, z=0.0, phase=0.0):
    return [(r * math.cos(phase + 2 * math.pi * i * step / n),
             r * math.sin(phase + 2 * math.pi * i * step / n), z) for i in range(n)]


def _circle(n, r=1.0, cx=0.0, cy=0.0, cw=False):
    pts = [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n), 0.0)
           for i in range(n)]
    return pts[::-1] if cw else pts


def _random_polygon(seed, n, scale=10.0):
    rng = np.random.default_rng(seed)
    return [tuple(p) for p in np.round(rng.uniform(-scale, scale, (n, 3)) * [1, 1, 0], 3)]


def _grid_polygon(seed, n, size=4):
    """Vertices on a small integer grid: coincident vertices, vertices on edges,
    overlapping collinear edges -- the sweep's degenerate cases."""
    rng = np.random.default_rng(1000 + seed)
    return [(float(x), float(y), 0.0) for x, y in rng.integers(0, size + 1, (n, 2))]


def _prop(name, value):
    return ("prop", name, value)


QUAD = [(0, 0, 0), (4, 0, 0), (4, 3, 0), (0, 3, 0)]
TRIANGLE = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
# A concave "arrow": the fan from its first vertex is not consistently oriented.
ARROW = [(0, 2, 0), (3, 0, 0), (2, 2, 0), (3, 4, 0), (6, 2, 0), (3, 6, 0)]
COMB = [(0, 0, 0), (5, 0, 0), (5, 3, 0), (4, 1, 0), (3, 3, 0), (2, 1, 0), (1, 3, 0), (0, 1, 0)]
OUTER = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
INNER_CW = [(3, 3, 0), (3, 7, 0), (7, 7, 0), (7, 3, 0)]
INNER_CCW = INNER_CW[::-1]
STAR = _star()
# Overlapping squares (two contours crossing each other).
SQ_A = [(0, 0, 0), (6, 0, 0), (6, 6, 0), (0, 6, 0)]
SQ_B = [(3, 3, 0), (9, 3, 0), (9, 9, 0), (3, 9, 0)]
# Two squares sharing an edge (coincident vertices are merged).
SHARED_A = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)]
SHARED_B = [(2, 0, 0), (4, 0, 0), (4, 2, 0), (2, 2, 0)]
# A contour with collinear runs and a repeated vertex.
COLLINEAR = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 0, 0), (3, 0, 0), (3, 2, 0), (1.5, 2, 0),
             (0, 2, 0), (0, 1, 0)]
# Tilted in 3D (normal computed from the vertices).
TILTED = [(0, 0, 0), (2, 0, 1), (3, 2, 2), (1, 3, 1), (-1, 1, 0), (1, 1, 3)]

_RULES = ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
          "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO"]

#: (name, callbacks, operations).  callbacks: a set of words -- "plain" (BEGIN, VERTEX,
#: END, ERROR, COMBINE), "data" (their _DATA forms), "edge" (EDGE_FLAG), "edge_data",
#: "nocombine" (leave the combine callback unset).
CASES = [
    ("convex_quad", {"plain"}, _poly(QUAD)),
    ("convex_quad_cw", {"plain"}, _poly(QUAD[::-1])),
    ("triangle", {"plain"}, _poly(TRIANGLE)),
    ("triangle_edge_flag", {"plain", "edge"}, _poly(TRIANGLE)),
    ("concave_arrow", {"plain"}, _poly(ARROW)),
    ("concave_comb", {"plain"}, _poly(COMB)),
    ("concave_comb_edge_flag", {"plain", "edge"}, _poly(COMB)),
    ("concave_comb_boundary", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1)] + _poly(COMB)),
    *[(f"star_{r[17:].lower()}", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", r)] + _poly(STAR))
      for r in _RULES],
    *[(f"star_{r[17:].lower()}_cw", {"plain"},
       [_prop("GLU_TESS_WINDING_RULE", r)] + _poly(STAR[::-1])) for r in _RULES],
    ("star_boundary_odd", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1)] + _poly(STAR)),
    ("star_boundary_nonzero", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1),
                                          _prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(STAR)),
    ("star_edge_flag", {"plain", "edge"}, _poly(STAR)),
    ("star_data", {"data", "edge_data"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + [("begin_polygon_data", "poly")] + _poly(STAR)[1:]),
    ("star_no_combine", {"plain", "nocombine"}, _poly(STAR)),
    ("star7", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_POSITIVE")]
     + _poly(_star(7, 3, phase=0.1))),
    *[(f"hole_{r[17:].lower()}", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", r)]
       + _poly(OUTER, INNER_CW)) for r in _RULES],
    ("hole_same_orientation_odd", {"plain"}, _poly(OUTER, INNER_CCW)),
    ("hole_same_orientation_abs2", {"plain"},
     [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_ABS_GEQ_TWO")] + _poly(OUTER, INNER_CCW)),
    ("hole_edge_flag", {"plain", "edge"}, _poly(OUTER, INNER_CW)),
    ("hole_boundary", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1)] + _poly(OUTER, INNER_CW)),
    ("hole_data_none", {"data"}, _poly(OUTER, INNER_CW)),
    ("overlap_odd", {"plain"}, _poly(SQ_A, SQ_B)),
    ("overlap_nonzero", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(SQ_A, SQ_B)),
    ("overlap_abs2", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_ABS_GEQ_TWO")]
     + _poly(SQ_A, SQ_B)),
    ("overlap_boundary_nonzero", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1),
                                             _prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(SQ_A, SQ_B)),
    ("shared_edge_nonzero", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(SHARED_A, SHARED_B)),
    ("shared_edge_boundary", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1),
                                         _prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(SHARED_A, SHARED_B)),
    ("collinear", {"plain"}, _poly(COLLINEAR)),
    ("collinear_two_contours", {"plain"}, _poly(COLLINEAR, [(4, 0, 0), (5, 0, 0), (5, 1, 0), (4, 1, 0)])),
    ("degenerate_line", {"plain"}, _poly([(0, 0, 0), (1, 1, 0), (2, 2, 0), (3, 3, 0)])),
    ("degenerate_line_two_contours", {"plain"}, _poly([(0, 0, 0), (1, 1, 0), (2, 2, 0)], TRIANGLE)),
    ("degenerate_two_vertices", {"plain"}, _poly([(0, 0, 0), (1, 0, 0)])),
    ("degenerate_point", {"plain"}, _poly([(1, 1, 1)] * 4)),
    ("empty_polygon", {"plain"}, [("begin_polygon",), ("end_polygon",)]),
    ("empty_contours", {"plain"}, [("begin_polygon",), ("begin_contour",), ("end_contour",),
                                   ("begin_contour",), ("end_contour",), ("end_polygon",)]),
    ("normal_down_quad", {"plain"}, [("normal", 0, 0, -1)] + _poly(QUAD)),
    ("normal_down_star_positive", {"plain"}, [("normal", 0, 0, -1),
                                              _prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_POSITIVE")]
     + _poly(STAR)),
    ("normal_down_hole", {"plain"}, [("normal", 0, 0, -1)] + _poly(OUTER, INNER_CW)),
    ("normal_x_quad_in_yz", {"plain"}, [("normal", 1, 0, 0)]
     + _poly([(0, 0, 0), (0, 2, 0), (0, 2, 2), (0, 0, 2)])),
    ("tilted", {"plain"}, _poly(TILTED)),
    ("tilted_two_contours", {"plain"}, _poly(TILTED, [(p[0] + 0.5, p[1] + 0.5, p[2]) for p in TILTED])),
    ("obsolete_api", {"plain"}, [("obsolete_begin",)]
     + [("vertex", list(map(float, p)), i) for i, p in enumerate(OUTER)]
     + [("next_contour", "GLU_INTERIOR")]
     + [("vertex", list(map(float, p)), 10 + i) for i, p in enumerate(INNER_CW)]
     + [("obsolete_end",)]),
    ("obsolete_api_single", {"plain"}, [("obsolete_begin",)]
     + [("vertex", list(map(float, p)), i) for i, p in enumerate(ARROW)] + [("obsolete_end",)]),
    ("circle_150", {"plain"}, _poly(_circle(150, 5.0))),
    ("circle_150_hole", {"plain"}, _poly(_circle(150, 5.0), _circle(40, 2.0, cw=True))),
    *[(f"random_{seed}_{rule[17:].lower()}", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", rule)]
       + _poly(_random_polygon(seed, n)))
      for seed, n, rule in [(1, 12, "GLU_TESS_WINDING_ODD"), (2, 20, "GLU_TESS_WINDING_NONZERO"),
                            (3, 30, "GLU_TESS_WINDING_POSITIVE"), (4, 25, "GLU_TESS_WINDING_ODD"),
                            (5, 40, "GLU_TESS_WINDING_ABS_GEQ_TWO"),
                            (6, 16, "GLU_TESS_WINDING_NEGATIVE")]],
    ("random_7_boundary", {"plain"}, [_prop("GLU_TESS_BOUNDARY_ONLY", 1)]
     + _poly(_random_polygon(7, 18))),
    ("random_8_edge_flag", {"plain", "edge"}, _poly(_random_polygon(8, 15))),
    ("random_9_two_contours", {"plain"}, _poly(_random_polygon(9, 10), _random_polygon(10, 10))),
    ("grid_merges", {"plain"}, [_prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_NONZERO")]
     + _poly(*[[(x, y, 0), (x + 1, y, 0), (x + 1, y + 1, 0), (x, y + 1, 0)]
               for x in range(3) for y in range(2)])),
    *[(f"grid_{seed}_{rule[17:].lower()}{'_edge' if seed % 4 == 3 else ''}"
       f"{'_boundary' if seed % 5 == 4 else ''}",
       {"plain", "edge"} if seed % 4 == 3 else {"plain"},
       [_prop("GLU_TESS_WINDING_RULE", rule)]
       + ([_prop("GLU_TESS_BOUNDARY_ONLY", 1)] if seed % 5 == 4 else [])
       + _poly(*[_grid_polygon(seed * 7 + k, 5 + (seed * 3 + k) % 9) for k in range(1 + seed % 3)]))
      for seed, rule in enumerate(_RULES * 6)],
    # Errors and properties.
    ("error_missing_begin_polygon", {"plain"}, [("vertex", [0.0, 0.0, 0.0], 0)]
     + [("vertex", list(map(float, p)), i + 1) for i, p in enumerate(QUAD[1:])] + [("end_polygon",)]),
    ("error_missing_begin_contour", {"plain"}, [("begin_polygon",)]
     + [("vertex", list(map(float, p)), i) for i, p in enumerate(QUAD)] + [("end_polygon",)]),
    ("error_missing_end_polygon", {"plain"}, _poly(QUAD)[:-1] + _poly(TRIANGLE, label0=20)),
    ("error_missing_end_contour_on_delete", {"plain"}, _poly(QUAD)[:-2] + [("delete",)]),
    ("error_end_contour_while_dormant", {"plain"}, [("end_contour",), ("end_polygon",)]),
    ("error_data_callback", {"data"}, [("begin_polygon_data", "poly"), ("begin_contour",),
                                       ("end_polygon",), ("begin_contour",)]),
    ("coord_too_large", {"plain"}, _poly([(0, 0, 0), (1e200, 0, 0), (0, 1e151, 0)])),
    ("properties", {"plain"}, [
        ("get", "GLU_TESS_WINDING_RULE"), ("get", "GLU_TESS_BOUNDARY_ONLY"),
        ("get", "GLU_TESS_TOLERANCE"),
        _prop("GLU_TESS_WINDING_RULE", "GLU_TESS_WINDING_ABS_GEQ_TWO"), ("get", "GLU_TESS_WINDING_RULE"),
        _prop("GLU_TESS_TOLERANCE", 0.25), ("get", "GLU_TESS_TOLERANCE"),
        _prop("GLU_TESS_TOLERANCE", 2.0), ("get", "GLU_TESS_TOLERANCE"),
        _prop("GLU_TESS_TOLERANCE", -0.5),
        _prop("GLU_TESS_BOUNDARY_ONLY", 1), ("get", "GLU_TESS_BOUNDARY_ONLY"),
        _prop("GLU_TESS_BOUNDARY_ONLY", 0), ("get", "GLU_TESS_BOUNDARY_ONLY"),
        _prop("GLU_TESS_WINDING_RULE", 100130.5), ("get", "GLU_TESS_WINDING_RULE"),
        _prop("GLU_TESS_WINDING_RULE", 5), ("get", "GLU_TESS_WINDING_RULE"),
        ("get", "GLU_TESS_BOUNDARY_ONLY"),
        _prop(100199, 1.0), ("get", 100199),
    ]),
    ("tolerance_is_ignored", {"plain"}, [_prop("GLU_TESS_TOLERANCE", 1.0)] + _poly(STAR)),
]


def run_case(GLU, case):
    """Run one case with the GLU module given; the list of callback events."""
    name, cbs, ops = case
    g = lambda n: getattr(GLU, n) if isinstance(n, str) else n       # noqa: E731
    events = []
    counter = [0]
    tess = GLU.gluNewTess()

    def combine(coords, data, weights, *poly):
        label = f"c{counter[0]}"
        counter[0] += 1
        events.append(["combine", [float(c) for c in coords],
                       [d if d is None or isinstance(d, (int, str)) else repr(d) for d in data],
                       [float(w) for w in weights]] + ([poly[0]] if poly else []))
        return label

    if "plain" in cbs:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_BEGIN, lambda k: events.append(["begin", int(k)]))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_VERTEX, lambda d: events.append(["vertex", d]))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_END, lambda: events.append(["end"]))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_ERROR, lambda e: events.append(["error", int(e)]))
        if "nocombine" not in cbs:
            GLU.gluTessCallback(tess, GLU.GLU_TESS_COMBINE, combine)
    if "data" in cbs:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_BEGIN_DATA,
                            lambda k, p: events.append(["begin", int(k), p]))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_VERTEX_DATA,
                            lambda d, *p: events.append(["vertex", d] + list(p)))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_END_DATA, lambda p: events.append(["end", p]))
        GLU.gluTessCallback(tess, GLU.GLU_TESS_ERROR_DATA,
                            lambda e, p: events.append(["error", int(e), p]))
        if "nocombine" not in cbs:
            GLU.gluTessCallback(tess, GLU.GLU_TESS_COMBINE_DATA, combine)
    if "edge" in cbs:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_EDGE_FLAG, lambda f: events.append(["edge", int(f)]))
    if "edge_data" in cbs:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_EDGE_FLAG_DATA,
                            lambda f, p: events.append(["edge", int(f), p]))
    deleted = False
    for op in ops:
        kind = op[0]
        if kind == "prop":
            v = op[2]
            GLU.gluTessProperty(tess, g(op[1]), float(g(v)) if isinstance(v, str) else float(v))
        elif kind == "get":
            events.append(["get", float(GLU.gluGetTessProperty(tess, g(op[1])))])
        elif kind == "normal":
            GLU.gluTessNormal(tess, *map(float, op[1:]))
        elif kind == "begin_polygon":
            GLU.gluTessBeginPolygon(tess, None)
        elif kind == "begin_polygon_data":
            GLU.gluTessBeginPolygon(tess, op[1])
        elif kind == "begin_contour":
            GLU.gluTessBeginContour(tess)
        elif kind == "vertex":
            GLU.gluTessVertex(tess, op[1], op[2])
        elif kind == "end_contour":
            GLU.gluTessEndContour(tess)
        elif kind == "end_polygon":
            GLU.gluTessEndPolygon(tess)
        elif kind == "obsolete_begin":
            GLU.gluBeginPolygon(tess)
        elif kind == "next_contour":
            GLU.gluNextContour(tess, g(op[1]))
        elif kind == "obsolete_end":
            GLU.gluEndPolygon(tess)
        elif kind == "delete":
            GLU.gluDeleteTess(tess)
            deleted = True
        else:                                   # pragma: no cover
            raise ValueError(kind)
        events.append(["op", kind])
    if not deleted:
        GLU.gluDeleteTess(tess)
    return events


def main(out_path: str) -> int:
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ.setdefault("GALLIUM_DRIVER", "softpipe")
    from OpenGL import GLU
    res = {case[0]: run_case(GLU, case) for case in CASES}
    with open(out_path, "w") as f:
        json.dump(res, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
