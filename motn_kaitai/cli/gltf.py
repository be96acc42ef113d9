"""``motn export``: sequences as glTF 2.0 (flat, or an armature with ``--rig``); docs/EXPORT.md."""
from __future__ import annotations

import argparse
from pathlib import Path

from ..layout import HALF_RULES
from ..output import write_chunks_atomic
from .args import (
    CliError, EXIT_DAMAGED, EXIT_OK, PROG, add_command, add_selection, find_sequence, grep_sequences,
    load_input, out_arg, shown, split_file, warn, wrote,
)

FORMATS = ("gltf", "glb")


def _format(args: argparse.Namespace) -> str:
    """--format, else the output's suffix."""
    if args.format:
        return args.format
    suffix = Path(args.output).suffix.lower().lstrip(".")
    if suffix in FORMATS:
        return suffix
    raise CliError("export: give --format gltf or glb (or an OUT ending in .gltf or .glb)")


#: ``--rig human``: the synthetic human rig the package ships (tools/make-rig makes it).
BUNDLED_RIGS = {"human": "human-rig.json"}


def _rig_path(arg: str) -> Path:
    """A rig file's path: ``arg``, or a bundled rig's when ``arg`` names one and no such file exists."""
    path = Path(arg)
    if arg in BUNDLED_RIGS and not path.exists():
        return Path(__file__).resolve().parent.parent / "data" / BUNDLED_RIGS[arg]
    return path


def _note(message: str) -> None:
    import sys
    print(f"{PROG}: note: {message}", file=sys.stderr)


def _fitting(rig, label: str, motions: list, named: bool) -> list:
    """The motions to export on ``rig``. Named sequences must fit it (RigError -> exit 2);
    of all sequences, those the rig is not made for (its ``motn_rigs``, props, bones it
    lacks) are left out with a note."""
    from ..export.rig import RigError, check_fits
    made_for = sorted(rig.motn_rigs) if rig.motn_rigs is not None else None
    if named:
        for motion in motions:
            try:
                check_fits(rig, motion)
            except RigError as exc:
                raise CliError(f"rig file {label}: {exc}") from None
            if made_for is not None and motion.rig not in made_for:
                _note(f"{shown(motion.name)} is of MOTN rig {motion.rig}; {label} is made for "
                      f"rigs {', '.join(map(str, made_for))}")
        return motions
    fitting = []
    for motion in motions:
        try:
            check_fits(rig, motion)
        except RigError:
            continue
        if made_for is None or motion.rig in made_for:
            fitting.append(motion)
    if not fitting:
        raise CliError(f"no sequence fits the rig {label}; name the sequences to export")
    if len(fitting) < len(motions):
        rigs_text = f" (made for MOTN rigs {', '.join(map(str, made_for))})" if made_for else ""
        _note(f"{len(motions) - len(fitting)} sequence(s) left out: not for the rig {label}{rigs_text}")
    return fitting


def cmd_export(args: argparse.Namespace) -> int:
    from ..export import gltf
    from ..export.rig import RigError, load_rig
    fmt = _format(args)
    file, keys = split_file(list(args.items))
    if args.output == "-":
        raise CliError("export: -o must name a file (a glTF file is not written to stdout)")
    out_arg(args, file)  # checked writable before any work
    try:
        rig = load_rig(_rig_path(args.rig)) if args.rig else None
    except RigError as exc:
        raise CliError(str(exc)) from None
    inp = load_input(file)
    seqs = [find_sequence(inp, k) for k in keys] if keys else list(inp.motn.sequences)
    seqs = grep_sequences(args.grep, seqs, inp)
    gltf.check_size(seqs)
    errors: list[str] = []
    motions = gltf.sequence_motions(seqs, errors, half=args.half)
    if not motions:  # one line: the (first) damage
        more = f" (and {len(errors) - 1} more damaged)" if len(errors) > 1 else ""
        raise CliError(f"{inp.label}: nothing to export: {errors[0]}{more}")
    for message in errors:
        warn(message)
    if rig is not None:
        motions = _fitting(rig, args.rig, motions, named=bool(keys))
    reports: dict[str, dict[int, int]] = {}
    try:
        doc = gltf.build_rigged(rig, motions, reports) if rig is not None else gltf.build_flat(motions)
    except RigError as exc:
        raise CliError(f"rig file {args.rig}: {exc}") from None
    if not doc.json.get("animations"):
        name, reason = doc.left_out[0]
        raise CliError(f"{inp.label}: nothing to export: {shown(name)}: {reason}")
    for name, reason in doc.left_out:
        warn(f"{shown(name)}: left out: {reason}")
    for name, missed in reports.items():
        for target, frames in missed.items():
            bone = rig.bones[target].name if rig is not None else str(target)
            _note(f"{shown(name)}: IK target {target} ({bone}) out of reach in {frames} frame(s); "
                  "the limb points at it at full stretch")
    write_chunks_atomic(args.output, gltf.gltf_chunks(doc, fmt))
    count = len(doc.json["animations"])
    wrote(args.output, f"{count} animation{'s' if count != 1 else ''}, {fmt}, "
               + (f"rig {rig.name}" if rig is not None else "flat"))
    if errors:
        warn(f"{len(errors)} damaged sequence(s) left out")
    return EXIT_DAMAGED if errors or doc.left_out else EXIT_OK


def add_parser(sub) -> None:
    """Add ``export`` to the ``motn`` subcommands."""
    p = add_command(
        sub, "export", cmd_export, "export sequences as glTF 2.0 (for Blender, three.js, engines)",
        "Export sequences (all, or the SEQs given) as glTF 2.0: one animation per sequence,\n"
        "a key at every frame (30 fps) equal to `motn sample`. Without --rig: one node per\n"
        "animated bone, channels as stored (IK targets are not solved). With --rig RIG.json:\n"
        "an armature, the knee and elbow chains solved so hands and feet reach their IK\n"
        "targets (an unreachable target is noted per sequence). docs/EXPORT.md; the rig file's\n"
        "schema: motn schema --rig. A damaged sequence is left out with a warning (exit 1).",
        "  motn export motion.bin A_WALK_L_02 -o walk.glb\n"
        "  motn export motion.bin --grep '^A_WALK' --format gltf -o walks.gltf\n"
        "  motn export motion.bin A_WALK_L_02 --rig human -o walk-rig.glb\n",
        usage="motn export [-h] [FILE] [SEQ...] [--grep PATTERN] [--format {gltf,glb}] -o OUT "
              "[--rig RIG.json] [--half {ieee,game}]")
    add_selection(p)
    p.add_argument("--format", choices=FORMATS,
                   help="gltf (JSON, buffer embedded) or glb (binary); default: from OUT's suffix")
    p.add_argument("-o", "--output", metavar="OUT", required=True, help="the file to write (atomically)")
    p.add_argument("--half", choices=HALF_RULES, default="ieee",
                   help="binary16 decoding: IEEE 754 (default) or the game's bit shift, which "
                        "differs on subnormal words only (docs/SEMANTICS.md)")
    p.add_argument("--rig", metavar="RIG.json",
                   help="a rig file (motn schema --rig): export an armature and solve the IK chains; "
                        "'human' is the synthetic human rig the package ships")
