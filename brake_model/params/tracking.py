"""Which fields of the parameter files a computation uses: while :class:`track_use` is active,
every attribute read of a section object (:class:`Tracked`) is recorded, so that a command reports
the fields its computation never read (``unused_parameters``).

What makes the report true (tests/test_unused_parameters.py changes every field in turn and
checks that the output changes or the field is listed):
- a read counts for the parameter set the section belongs to (:func:`own`), also when the set
  was loaded before the computation began (a set passed to the Python API);
- the reads a dataclass's own ``__repr__``, ``__eq__`` and ``__hash__`` make do not count: a
  cache key built from ``repr(ac)`` touches every field without using one;
- a cache that keeps what a computation derived from the fields keeps the reads with it
  (:class:`reads_of` when it fills, :func:`replay` when it is hit), so that a second run in the
  same process reports what the first did;
- a field read only to check an input, or read where it takes no part (a quantity that cancels,
  a law that does not act in this computation), is read inside :class:`unrecorded` or
  :class:`ignoring`.
"""
from __future__ import annotations

import sys
from typing import Any, Iterable

#: while a command runs, the fields its computation reads: (section, attribute) pairs
_READS: set[tuple[str, str]] | None = None
#: the parameter sets loaded or read while a command runs
_LOADED: list[Any] = []
#: the open :class:`reads_of` recorders (a cache being filled inside another)
_RECORDERS: list[set[tuple[str, str]]] = []
#: the dataclass methods whose reads are not uses (they touch every field)
_NOT_USES = frozenset({"__repr__", "__eq__", "__hash__"})
#: attributes a section derives from another section's field when it is loaded: a read of the
#: one is a use of the other ((section, attribute) -> (section, attribute); the loader fills it)
ALIASES: dict[tuple[str, str], tuple[str, str]] = {}


#: reads that do not count while an :class:`ignoring` is open
_IGNORED: list[tuple[str, str]] = []


def _record(section: str, name: str, owner: Any) -> None:
    caller = sys._getframe(2).f_code.co_name
    if caller in _NOT_USES:
        return
    assert _READS is not None
    read = ALIASES.get((section, name), (section, name))
    if _IGNORED and ((section, name) in _IGNORED or read in _IGNORED):
        return
    replay((read,), owner)


class Tracked:
    """Records which fields are read while :func:`track_use` is active (a command reports the
    fields of its parameter file that its computation never read)."""

    _section = ""

    def __getattribute__(self, name: str) -> Any:
        if _READS is not None and not name.startswith("_"):
            _record(object.__getattribute__(self, "_section"), name,
                    object.__getattribute__(self, "__dict__").get("_owner"))
        return object.__getattribute__(self, name)


class track_use:
    """``with track_use() as use: ...; use.unused()``: the fields of the parameter files the
    computation inside loaded or read from that it did not read ("section.key" as in the file)."""

    def __enter__(self) -> "track_use":
        global _READS
        _READS = set()
        _LOADED.clear()
        return self

    def __exit__(self, *exc: Any) -> bool:
        global _READS
        self.reads, _READS = _READS or set(), None
        self.loaded = list(_LOADED)
        return False

    def marked(self, word: str) -> list[str]:
        """The fields the computation read whose source (the file's [sources]) begins with ``word``:
        "assumed" (no published value) or "calibrated" (fitted to one dataset)."""
        reads = _READS if _READS is not None else self.reads
        out: list[str] = []
        for ac in (_LOADED if _READS is not None else self.loaded):
            for section, key, attr in ac.given_fields():
                name = f"{section}.{key}"
                if (section, attr) in reads and name not in out and _source(ac, section, key).startswith(word):
                    out.append(name)
        return out

    def unused(self) -> list[str]:
        reads = _READS if _READS is not None else self.reads
        out: list[str] = []
        for ac in (_LOADED if _READS is not None else self.loaded):
            for section, key, attr in ac.given_fields():
                if (section, attr) not in reads and f"{section}.{key}" not in out:
                    out.append(f"{section}.{key}")
        return out


def _source(ac: Any, section: str, key: str) -> str:
    """The file's [sources] entry of a field: its physics set's own where that set gives the field."""
    src = ac.sources
    return src.get(f"physics.{ac.physics.name}.{section}.{key}") or src.get(f"{section}.{key}", "")


class reads_of:
    """``with reads_of() as r: ...``: the reads made inside (``r.reads``, a frozenset), recorded as
    usual too; a cache keeps them beside what it derived and :func:`replay`\\ s them when hit. The
    reads are taken whether or not a :class:`track_use` is open (an entry derived by an untracked
    run is hit by tracked ones after it), without counting for anything else when none is."""

    def __enter__(self) -> "reads_of":
        global _READS
        self._set: set[tuple[str, str]] = set()
        self._saved = _READS
        if _READS is None:
            _READS = set()
        _RECORDERS.append(self._set)
        return self

    def __exit__(self, *exc: Any) -> bool:
        global _READS
        _RECORDERS.remove(self._set)
        self.reads = frozenset(self._set)
        if self._saved is None:
            _READS = None
        return False


def replay(reads: Iterable[tuple[str, str]], owner: Any = None) -> None:
    """Count ``reads`` (from :class:`reads_of`) as made now, for ``owner``'s parameter set: a cache
    hit uses the fields its entry was derived from."""
    if _READS is None:
        return
    _READS.update(reads)
    for rec in _RECORDERS:
        rec.update(reads)
    if owner is not None and not any(owner is ac for ac in _LOADED):
        _LOADED.append(owner)


class unrecorded:
    """``with unrecorded(): ...``: reads inside do not count as uses (a field read only to see that
    it does not apply)."""

    def __enter__(self) -> "unrecorded":
        global _READS
        self._saved, _READS = _READS, None
        return self

    def __exit__(self, *exc: Any) -> bool:
        global _READS
        _READS = self._saved
        return False


class ignoring:
    """``with ignoring(("heat_stack", "n_brakes"), ...): ...``: reads of these (section,
    attribute) pairs inside do not count as uses (a quantity that cancels, a law that does not act
    in this computation); every other read counts as usual."""

    def __init__(self, *reads: tuple[str, str]) -> None:
        self._reads = reads

    def __enter__(self) -> "ignoring":
        _IGNORED.extend(self._reads)
        return self

    def __exit__(self, *exc: Any) -> bool:
        for r in self._reads:
            _IGNORED.remove(r)
        return False


def unused_unless(acted: bool, *reads: tuple[str, str]) -> None:
    """After a computation, the fields of a law that did not act in it are not uses: ``acted``
    False takes ``reads`` back (the fade coefficient of a stop whose stack stayed below the fade
    onset; the law read it and multiplied it by nothing)."""
    if acted or _READS is None:
        return
    for r in reads:
        _READS.discard(r)
        for rec in _RECORDERS:
            rec.discard(r)


def own(ac: Any, sections: Iterable[Any]) -> None:
    """Make ``ac`` the owner of its section objects: a read of one counts for ``ac``'s fields even
    when ``ac`` was loaded before the computation began."""
    for s in sections:
        if isinstance(s, Tracked):
            object.__setattr__(s, "_owner", ac)


def record_loaded(ac: Any) -> None:
    """Note a parameter set loaded while a computation is tracked (its fields are then reported)."""
    if _READS is not None and not any(ac is x for x in _LOADED):
        _LOADED.append(ac)
