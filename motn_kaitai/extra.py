"""Extra-data blocks (commands and events) decoded, and encoded back exactly.

A block is a 12-byte header (three u32: ``flags``, ``unknown_04``,
``unknown_08``), fixed-size commands up to opcode 0 (end) or opcode 8 (an
event list follows), then for opcode 8 the events ``{u16 frame, u8 type,
u8 param, argument}`` up to a zero word; motn.ksy (``extra_block``) is the
byte-level description, and this module follows the same size tables.
Where a command or event of unknown size occurs, the rest of the block is
kept as opaque ``tail`` bytes (5 blocks of the retail file), so
``encode_extra(decode_extra(b)) == b`` for every block.

    from motn_kaitai import load
    seq = load("motion.bin")["A_WALK_L_02"]
    [(e.frame, e.event_type, e.param, e.args) for e in seq.events]

What the events mean is mostly unknown; docs/SEMANTICS.md lists what the
file shows (e.g. type 4 falls where a foot is planted in walk cycles; types
5/6 and 0x1d/0x1e carry complementary bit masks).
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field

from .errors import MotnError
from .layout import EXTRA_COMMAND_SIZES, EXTRA_HEADER_SIZE
from .layout import event_arg_size as layout_event_arg_size

__all__ = ["ExtraBlock", "ExtraCommand", "ExtraEvent", "decode_extra", "encode_extra",
           "COMMAND_SIZES", "event_arg_size", "EVENT_LIST_OPCODE", "END_OPCODE"]

#: Command size in bytes by ``opcode & 0x1f`` (ShenmueDKPy's ``count_lut_1``); 0 = unknown.
COMMAND_SIZES = EXTRA_COMMAND_SIZES
END_OPCODE = 0
EVENT_LIST_OPCODE = 8


def event_arg_size(event_type: int) -> int | None:
    """Argument bytes of an event type (as motn.ksy's ``extra_event``), None if unknown."""
    n = layout_event_arg_size(event_type)
    return None if n < 0 else n


def command_size(opcode: int) -> int:
    """Bytes of a command with this opcode (0 = unknown); opcodes 0 and 8 are one word."""
    if opcode in (END_OPCODE, EVENT_LIST_OPCODE):
        return 4
    return COMMAND_SIZES[opcode & 0x1F]


@dataclass
class ExtraCommand:
    """One command: its opcode and the bytes after it (the size is the opcode's)."""

    opcode: int
    operands: bytes

    def to_dict(self) -> dict:
        return {"opcode": self.opcode, "operands": list(self.operands)}


@dataclass
class ExtraEvent:
    """One event: the frame it fires at, its type, a parameter byte and an argument.

    ``arg`` holds the raw argument bytes (their count is the type's, see
    :func:`event_arg_size`); ``args`` gives them as little-endian u16 numbers
    and ``arg_u32`` as u32 numbers (types 5/6 and 0x1d/0x1e hold bit masks)."""

    frame: int
    event_type: int
    param: int
    arg: bytes = b""

    @property
    def args(self) -> list[int]:
        return list(struct.unpack(f"<{len(self.arg) // 2}H", self.arg))

    @property
    def arg_u32(self) -> list[int]:
        return list(struct.unpack(f"<{len(self.arg) // 4}I", self.arg[:len(self.arg) // 4 * 4]))

    def to_dict(self) -> dict:
        return {"frame": self.frame, "type": self.event_type, "param": self.param,
                "args": self.args}


@dataclass
class ExtraBlock:
    """A decoded extra-data block.

    Attributes:
        flags, unknown_04, unknown_08: the three header words (meaning unknown).
        commands: the commands, the last one being the end (opcode 0) or
                  event-list (opcode 8) command when the block is complete.
        events:   the events (no terminator) when the block has an event list, else None.
        tail:     opaque bytes from the first command or event of unknown size to
                  the end of the block (empty when the block ends before an end
                  command), or None when every size is known.
        trailing: bytes after the end of a complete block (empty in the retail file).
    """

    flags: int = 0
    unknown_04: int = 0
    unknown_08: int = 0
    commands: list[ExtraCommand] = field(default_factory=lambda: [ExtraCommand(0, bytes(3))])
    events: list[ExtraEvent] | None = None
    tail: bytes | None = None
    trailing: bytes = b""

    @property
    def is_complete(self) -> bool:
        """Every command and event has a known size (no opaque tail)."""
        return self.tail is None

    def to_dict(self) -> dict:
        """JSON-ready: header words, commands, events; the opaque tail as a byte list."""
        return {"flags": self.flags, "unknown_04": self.unknown_04, "unknown_08": self.unknown_08,
                "commands": [c.to_dict() for c in self.commands],
                "events": None if self.events is None else [e.to_dict() for e in self.events],
                "tail": None if self.tail is None else list(self.tail)}


def decode_extra(data: bytes, *, base: int = 0) -> ExtraBlock:
    """Decode one block (its bytes up to the next block); ``base`` is its absolute
    offset, for errors. Raises MotnError naming the offset and field."""
    data = bytes(data)
    if len(data) < EXTRA_HEADER_SIZE:
        raise MotnError(f"an extra-data block needs a {EXTRA_HEADER_SIZE}-byte header, got "
                        f"{len(data)} bytes", offset=base, field="extra_block.flags")
    flags, u04, u08 = struct.unpack_from("<3I", data)
    pos = EXTRA_HEADER_SIZE
    commands: list[ExtraCommand] = []
    events: list[ExtraEvent] | None = None
    tail = None
    while True:
        if pos >= len(data):  # no end command before the next block: nothing more to decode
            tail = b""
            break
        op = data[pos]
        size = command_size(op)
        if size == 0:
            tail = data[pos:]
            break
        if pos + size > len(data):
            raise MotnError(f"command 0x{op:02x} ({size} bytes) runs past the end of the block",
                            offset=base + pos, field="extra_command.operands")
        commands.append(ExtraCommand(op, data[pos + 1:pos + size]))
        pos += size
        if op == END_OPCODE:
            break
        if op == EVENT_LIST_OPCODE:
            events = []
            while True:
                if pos + 4 > len(data):
                    raise MotnError("the events run past the end of the block",
                                    offset=base + pos, field="extra_block.events")
                frame, etype, param = struct.unpack_from("<HBB", data, pos)
                if frame == 0 and etype == 0 and param == 0:
                    pos += 4
                    break
                n = event_arg_size(etype)
                if n is None:
                    tail = data[pos:]
                    break
                if pos + 4 + n > len(data):
                    raise MotnError(f"event type 0x{etype:02x} ({n}-byte argument) runs past the "
                                    f"end of the block", offset=base + pos, field="extra_event.arg")
                events.append(ExtraEvent(frame, etype, param, data[pos + 4:pos + 4 + n]))
                pos += 4 + n
            break
    if tail is not None:
        return ExtraBlock(flags, u04, u08, commands, events, tail)
    return ExtraBlock(flags, u04, u08, commands, events, None, data[pos:])


def _check_uint(value: object, bits: int, what: str, field: str) -> None:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{what} must be an int, not {type(value).__name__}")
    if not 0 <= value < 1 << bits:
        raise MotnError(f"{what} {value} does not fit {bits} bits", field=field)


def _check_fields(block: ExtraBlock) -> None:
    """The header words and each event's fields are ints of their widths (before
    ``struct`` sees them: its errors name nothing)."""
    for name in ("flags", "unknown_04", "unknown_08"):
        _check_uint(getattr(block, name), 32, f"extra block {name}", "extra_block.flags")
    for i, e in enumerate(block.events or []):
        _check_uint(e.frame, 16, f"event #{i} frame", "extra_event.frame")
        _check_uint(e.event_type, 8, f"event #{i} type", "extra_event.event_type")
        _check_uint(e.param, 8, f"event #{i} param", "extra_event.param")
        if not isinstance(e.arg, (bytes, bytearray)):
            raise TypeError(f"event #{i} arg must be bytes, not {type(e.arg).__name__}")


def encode_extra(block: ExtraBlock) -> bytes:
    """The bytes of a block (the inverse of :func:`decode_extra`). A complete block
    must end with the end command, or with the event-list command and its events.
    A field that is not an int is TypeError; one out of its range MotnError (a ValueError)
    naming it."""
    _check_fields(block)
    out = bytearray(struct.pack("<3I", block.flags, block.unknown_04, block.unknown_08))
    cmds = list(block.commands)
    for i, c in enumerate(cmds):
        size = command_size(c.opcode)
        if size == 0 or len(c.operands) != size - 1:
            raise MotnError(f"command #{i} (opcode 0x{c.opcode:02x}) needs {max(size - 1, 0)} operand "
                            f"bytes, has {len(c.operands)}", field="extra_command.operands")
        if c.opcode in (END_OPCODE, EVENT_LIST_OPCODE) and i != len(cmds) - 1:
            raise MotnError(f"command #{i} (opcode {c.opcode}) must be the last command",
                            field="extra_block.commands")
        out.append(c.opcode)
        out += c.operands
    last = cmds[-1].opcode if cmds else None
    if block.events is not None:
        if last != EVENT_LIST_OPCODE:
            raise MotnError("a block with events must end its commands with opcode 8",
                            field="extra_block.commands")
        for i, e in enumerate(block.events):
            n = event_arg_size(e.event_type)
            if n is None or len(e.arg) != n:
                raise MotnError(f"event #{i}: type 0x{e.event_type:02x} takes "
                                f"{'an unknown number of' if n is None else n} argument bytes, "
                                f"got {len(e.arg)}", field="extra_event.arg")
            if not 0 <= e.frame <= 0xFFFF or not 0 <= e.param <= 0xFF:
                raise MotnError(f"event #{i}: frame or param out of range", field="extra_event.frame")
            if e.frame == 0 and e.event_type == 0 and e.param == 0:
                raise MotnError(f"event #{i} would read as the terminator (frame 0, type 0, "
                                f"param 0)", field="extra_event.frame")
            out += struct.pack("<HBB", e.frame, e.event_type, e.param) + bytes(e.arg)
    if block.tail is not None:
        out += block.tail
    else:
        if last not in (END_OPCODE, EVENT_LIST_OPCODE):
            raise MotnError("a complete block ends with opcode 0 or 8", field="extra_block.commands")
        if block.events is not None:
            out += bytes(4)
        out += block.trailing
    return bytes(out)
