"""Display list state (spec 5.4, table 6.x "Miscellaneous"): the lists, the list
under construction and GL_LIST_BASE.

A display list is a sequence of :class:`Op` records, TinyGL's idea: each
recorded GL call is kept as (function, arguments) and replayed by calling the
function again.  Recording and replay live in :mod:`texgl.gl.lists`; this
module holds only the data.
"""

from __future__ import annotations

#: GL_MAX_LIST_NESTING (spec 5.4; Mesa's MAX_LIST_NESTING).
MAX_LIST_NESTING = 64

__all__ = ["Op", "ListState", "list_state", "MAX_LIST_NESTING"]


class Op:
    """One recorded command: ``fn(*args, **kwargs)`` replays it.

    Parameters
    ----------
    name : str
        The GL entry point the record came from (for repr and debugging).
    fn : callable
        What replay calls: the entry point itself, or a closure that first
        installs state captured at compile time (vertex arrays, unpack state).
    args : tuple
        Arguments, already copied at compile time (spec 5.4: client data is
        dereferenced when the command is compiled).
    kwargs : dict
    """

    __slots__ = ("name", "fn", "args", "kwargs")

    def __init__(self, name: str, fn, args: tuple = (), kwargs: dict | None = None):
        self.name = name
        self.fn = fn
        self.args = args
        self.kwargs = kwargs or {}

    def __repr__(self):
        return f"<Op {self.name}{self.args!r}>"


class ListState:
    """All display list state of one context.

    Attributes
    ----------
    lists : dict int -> tuple of Op
        Defined lists.
    reserved : list of [first, last]
        Disjoint, ascending ranges of names reserved by glGenLists (Mesa
        inserts empty lists, so glIsList is true for them).  Ranges, not one
        entry per name, so reserving any number of names is O(1).
    max_name : int
        Largest name ever used: glGenLists returns names above it (Mesa's
        ``_mesa_HashFindFreeKeyBlock`` works from the hash's MaxKey, which
        deleting does not lower).
    base : int
        GL_LIST_BASE (attribute group LIST_BIT).
    building : list of Op or None
        The list under construction between glNewList and glEndList.
    building_name : int
        GL_LIST_INDEX while building.
    execute : bool
        True for GL_COMPILE_AND_EXECUTE.
    suspended : int
        > 0 while a recorded command runs (COMPILE_AND_EXECUTE, or a replay
        started from it): calls it makes are not recorded again.
    depth : int
        Current glCallList nesting depth.
    pending_error : GLError or None
        The first error raised by a replayed command; re-raised when the
        outermost glCallList returns, after the rest of the list has run
        (GL keeps executing a list after an error).
    """

    def __init__(self):
        self.lists: dict[int, tuple] = {}
        self.reserved: list[list[int]] = []
        self.max_name = 0
        self.base = 0
        self.building: list | None = None
        self.building_name = 0
        self.execute = False
        self.suspended = 0
        self.depth = 0
        self.pending_error = None

    @property
    def compiling(self) -> bool:
        return self.building is not None

    def gen_names(self, n: int) -> int:
        """Reserve ``n`` consecutive unused names; return the first.

        0 when n == 0 or when n names are not available below 2**32 (spec 5.4:
        "if range contiguous names are not available, zero is returned").
        """
        first = self.max_name + 1
        if n <= 0 or first + n - 1 > 0xFFFFFFFF:
            return 0
        last = first + n - 1
        if self.reserved and self.reserved[-1][1] == first - 1:
            self.reserved[-1][1] = last
        else:
            self.reserved.append([first, last])
        self.max_name = last
        return first

    def is_name(self, name: int) -> bool:
        """glIsList: a defined list or a name reserved by glGenLists."""
        if name in self.lists:
            return True
        for a, b in self.reserved:
            if a <= name <= b:
                return True
        return False

    def store(self, name: int, ops) -> None:
        """Define (or replace) list ``name``."""
        self.lists[int(name)] = tuple(ops)
        self.max_name = max(self.max_name, int(name))

    def delete(self, first: int, count: int) -> None:
        """Delete lists first .. first + count - 1 (unused names are ignored)."""
        last = first + count
        if count <= len(self.lists):
            doomed = [n for n in range(first, last) if n in self.lists]
        else:
            doomed = [n for n in self.lists if first <= n < last]
        for n in doomed:
            del self.lists[n]
        kept = []
        for a, b in self.reserved:
            if a < first:
                kept.append([a, min(b, first - 1)])
            if b >= last:
                kept.append([max(a, last), b])
        self.reserved = kept


def list_state(st) -> ListState:
    """The :class:`ListState` of a GLState."""
    return st.lists
