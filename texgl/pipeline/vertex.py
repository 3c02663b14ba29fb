"""The per-vertex attribute record the front end takes (spec 2.7).

The vertex stage itself (transforms, lighting, texgen) is kernels/vertex.py.
"""

from __future__ import annotations


class VertexRecord:
    """Columns of the per-vertex attribute records (float32 (n, WIDTH)).

    Immediate mode snapshots the current attributes in this layout and vertex
    arrays are gathered into it, so one draw path serves both.
    """

    COLOR = slice(0, 4)
    SECONDARY = slice(4, 8)
    NORMAL = slice(8, 11)
    FOG = 11
    TEX0 = 12
    MAX_UNITS = 8
    WIDTH = TEX0 + 4 * MAX_UNITS

    @staticmethod
    def texcoord(unit: int) -> slice:
        start = VertexRecord.TEX0 + 4 * unit
        return slice(start, start + 4)
