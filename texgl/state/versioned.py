"""State that counts its changes, so derived draw-time values are rebuilt only when they moved.

Like Mesa's ``NewState`` bits: every assignment to a public attribute of a
:class:`Versioned` object that changes its value bumps the object's
``version``; a list or dict held in such an attribute reports its in-place
changes (``unit.enabled[target] = True``) the same way.  The draw path
(texgl/state/draw.py) keys its cache of derived parameters on these
versions.  NumPy arrays are not watched: code replaces them instead of
writing into them.

Private attributes (``_cache``) and the names in a class's ``_unversioned``
do not count: they are not state a draw depends on.
"""

from __future__ import annotations

import copy

import numpy as np

__all__ = ["Versioned", "epoch", "count_change"]

_MISSING = object()

#: Counts every change to any versioned state (and texture object) of any
#: context: while it stands still, no version a draw's cache key holds can
#: have moved, so the draw path need not rebuild the key (texgl.state.draw).
_EPOCH = [0]


def epoch() -> int:
    """The number of versioned changes made so far, in every context."""
    return _EPOCH[0]


def count_change() -> None:
    """Count a change made outside a :class:`Versioned` object (a texture object's image)."""
    _EPOCH[0] += 1


def _same(old, new) -> bool:
    if old is new:
        return True
    if old is _MISSING or isinstance(old, np.ndarray) or isinstance(new, np.ndarray):
        return False
    try:
        return bool(old == new) and type(old) is type(new)
    except Exception:
        return False


class _TrackedList(list):
    """A list that bumps its owner's version when changed in place."""

    __slots__ = ("_owner",)

    def __init__(self, owner, items=()):
        super().__init__(items)
        self._owner = owner

    def _touch(self):
        self._owner._bump()

    def __setitem__(self, i, v):
        super().__setitem__(i, v)
        self._touch()

    def __delitem__(self, i):
        super().__delitem__(i)
        self._touch()

    def __iadd__(self, other):
        r = super().__iadd__(other)
        self._touch()
        return r

    def append(self, v):
        super().append(v)
        self._touch()

    def extend(self, v):
        super().extend(v)
        self._touch()

    def insert(self, i, v):
        super().insert(i, v)
        self._touch()

    def pop(self, *a):
        r = super().pop(*a)
        self._touch()
        return r

    def remove(self, v):
        super().remove(v)
        self._touch()

    def clear(self):
        super().clear()
        self._touch()

    def sort(self, *a, **k):
        super().sort(*a, **k)
        self._touch()

    def reverse(self):
        super().reverse()
        self._touch()

    def __deepcopy__(self, memo):
        return [copy.deepcopy(v, memo) for v in self]

    def __copy__(self):
        return list(self)

    def __reduce__(self):
        return (list, (list(self),))


class _TrackedDict(dict):
    """A dict that bumps its owner's version when changed in place."""

    __slots__ = ("_owner",)

    def __init__(self, owner, items=()):
        super().__init__(items)
        self._owner = owner

    def _touch(self):
        self._owner._bump()

    def __setitem__(self, k, v):
        super().__setitem__(k, v)
        self._touch()

    def __delitem__(self, k):
        super().__delitem__(k)
        self._touch()

    def update(self, *a, **k):
        super().update(*a, **k)
        self._touch()

    def pop(self, *a):
        r = super().pop(*a)
        self._touch()
        return r

    def popitem(self):
        r = super().popitem()
        self._touch()
        return r

    def setdefault(self, k, d=None):
        r = super().setdefault(k, d)
        self._touch()
        return r

    def clear(self):
        super().clear()
        self._touch()

    def __deepcopy__(self, memo):
        return {copy.deepcopy(k, memo): copy.deepcopy(v, memo) for k, v in self.items()}

    def __copy__(self):
        return dict(self)

    def __reduce__(self):
        return (dict, (dict(self),))


class Versioned:
    """Mixin: ``version`` counts the changes to the object's public attributes."""

    _unversioned: frozenset = frozenset()
    version = 0

    def _bump(self) -> None:
        """Count a change."""
        d = self.__dict__
        d["version"] = d.get("version", 0) + 1
        _EPOCH[0] += 1

    def __setattr__(self, name, value):
        d = self.__dict__
        if name[0] == "_" or name == "version" or name in self._unversioned:
            d[name] = value
            return
        if isinstance(getattr(type(self), name, None), property):
            object.__setattr__(self, name, value)     # the setter counts what it changes
            return
        if type(value) is list:
            value = _TrackedList(self, value)
        elif type(value) is dict:
            value = _TrackedDict(self, value)
        old = d.get(name, _MISSING)
        d[name] = value
        if not _same(old, value):
            self._bump()
