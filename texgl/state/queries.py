"""Occlusion query objects (spec 4.1.7, GL 1.5)."""

from __future__ import annotations

__all__ = ["QueryObject", "QueryState"]


class QueryObject:
    """One query object.

    Attributes
    ----------
    name : int
    ever_begun : bool
        Whether glBeginQuery used it: only then does it exist for glIsQuery
        and glGetQueryObject (Mesa's ``EverBound``).
    samples : int
        GL_QUERY_RESULT: the samples that passed while it was active (the
        pipeline's scene adds to it when the frame runs).
    """

    def __init__(self, name: int):
        self.name = int(name)
        self.ever_begun = False
        self.samples = 0


class QueryState:
    """Query names, objects and the active GL_SAMPLES_PASSED query."""

    def __init__(self):
        self.objects: dict[int, QueryObject] = {}
        self.next_name = 1
        self.active: QueryObject | None = None
