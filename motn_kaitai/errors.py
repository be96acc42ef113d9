"""The one error type for malformed MOTN data.

:class:`MotnError` means the bytes of a file (or a model about to be written)
are not a valid MOTN file, and names where. Misusing the API is a different
thing and raises the usual Python errors: ``TypeError`` for an argument of the
wrong type, ``ValueError`` for a wrong option or a sequence of the wrong kind,
``KeyError`` for a name that is not there.
"""
from __future__ import annotations


class MotnError(ValueError):
    """Malformed or inconsistent MOTN data.

    Attributes (each ``None`` where unknown):
        offset:   absolute byte offset in the file where the problem is.
        field:    the structure/field, e.g. ``"keyframed_body.check_block2_end"``.
        sequence: the sequence name, or its table index when the name is unknown.
        reason:   the bare message without the context prefix.
    """

    def __init__(self, reason: str, *, offset: int | None = None, field: str | None = None,
                 sequence: str | int | None = None) -> None:
        self.reason = reason
        self.offset = offset
        self.field = field
        self.sequence = sequence
        super().__init__(self._describe())

    def _describe(self) -> str:
        where = []
        if self.sequence is not None:
            where.append(f"sequence {self.sequence!r}" if isinstance(self.sequence, str)
                         else f"sequence #{self.sequence}")
        if self.field is not None:
            where.append(f"field {self.field}")
        if self.offset is not None:
            where.append(f"offset 0x{self.offset:x}")
        return (", ".join(where) + ": " if where else "") + self.reason

    def with_context(self, *, sequence: str | int | None = None, offset: int | None = None,
                     field: str | None = None) -> MotnError:
        """A copy with missing context filled in (existing context wins)."""
        return MotnError(self.reason,
                         offset=self.offset if self.offset is not None else offset,
                         field=self.field if self.field is not None else field,
                         sequence=self.sequence if self.sequence is not None else sequence)
