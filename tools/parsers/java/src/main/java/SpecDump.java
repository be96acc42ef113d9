// The spec-level dump (docs/CONFORMANCE.md) with the Java parser generated from motn.ksy.
//   java -cp ... SpecDump FIELDS.tsv FILE      (tools/parse java FILE runs this)
//   java -cp ... SpecDump --walk N FILE   parse FILE and walk every entry's keys N times (tools/bench);
//        prints {"keys": K, "seconds": least process CPU seconds of a walk}
// FIELDS.tsv maps the generated code's spec paths ("/types/keyframed_body/seq/7") to field
// names ("keyframed_body.check_block3_end"); tools/parsers/build.py writes it from motn.ksy.
// One JSON line for the header, then one per entry; exit 0 when the dump was printed, 2 when
// FILE cannot be read.

import io.kaitai.struct.ByteBufferKaitaiStream;
import io.kaitai.struct.KaitaiStream;
import java.io.BufferedWriter;
import java.io.EOFException;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.lang.reflect.Field;
import java.nio.BufferUnderflowException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

public final class SpecDump {
    private static final String[] KINDS = {"keyframed", "sampled", "prop"};
    private static final Map<String, String> FIELDS = new HashMap<>();

    private SpecDump() {}

    /** A minimal JSON writer whose output is byte-identical to Python's json.dumps(ensure_ascii). */
    static final class Json {
        final StringBuilder out = new StringBuilder(1 << 16);
        private boolean first = true;

        Json key(String k) {
            if (!first) out.append(',');
            first = false;
            str(k);
            out.append(':');
            return this;
        }
        Json open() { out.append('{'); first = true; return this; }
        Json close() { out.append('}'); first = false; return this; }
        Json openArr() { out.append('['); first = true; return this; }
        Json closeArr() { out.append(']'); first = false; return this; }
        Json item() { if (!first) out.append(','); first = false; return this; }
        Json num(long v) { out.append(v); return this; }
        Json bool(boolean v) { out.append(v); return this; }
        Json nul() { out.append("null"); return this; }
        Json nums(List<? extends Number> vs) {
            openArr();
            for (Number v : vs) item().num(v.longValue());
            return closeArr();
        }
        Json hex(byte[] b) {
            if (b == null) return nul();
            out.append('"');
            for (byte x : b) out.append(Character.forDigit((x >> 4) & 0xf, 16)).append(Character.forDigit(x & 0xf, 16));
            out.append('"');
            return this;
        }
        Json str(String s) {
            if (s == null) return nul();
            out.append('"');
            for (int i = 0; i < s.length(); i++) {
                char c = s.charAt(i);
                switch (c) {
                    case '"': out.append("\\\""); break;
                    case '\\': out.append("\\\\"); break;
                    case '\n': out.append("\\n"); break;
                    case '\r': out.append("\\r"); break;
                    case '\t': out.append("\\t"); break;
                    case '\b': out.append("\\b"); break;
                    case '\f': out.append("\\f"); break;
                    default:
                        if (c < 0x20 || c > 0x7f) out.append(String.format("\\u%04x", (int) c));
                        else out.append(c);
                }
            }
            out.append('"');
            return this;
        }
    }

    static String errorName(Throwable err) {
        if (err instanceof KaitaiStream.KaitaiStructError) {
            String srcPath = srcPathOf((KaitaiStream.KaitaiStructError) err);
            if (srcPath != null) return FIELDS.getOrDefault(srcPath, srcPath);
        }
        if (err instanceof BufferUnderflowException || err instanceof EOFException
                || err.getCause() instanceof EOFException) return "(end of stream)";
        return "(" + err.getClass().getSimpleName() + ")";
    }

    // The runtime keeps the spec path in a protected field, with no getter.
    static String srcPathOf(KaitaiStream.KaitaiStructError err) {
        try {
            Field f = KaitaiStream.KaitaiStructError.class.getDeclaredField("srcPath");
            f.setAccessible(true);
            return (String) f.get(err);
        } catch (ReflectiveOperationException e) {
            String msg = String.valueOf(err.getMessage());
            int at = msg.indexOf(": ");
            return at > 0 ? msg.substring(0, at) : null;
        }
    }

    static void recordHead(Json j, int frameInfo, int rigInfo) {
        int kind = rigInfo == 0xffff ? 2 : (rigInfo & 0x8000) != 0 ? 1 : 0;
        j.key("kind").str(KINDS[kind]).key("frame_info").num(frameInfo).key("rig_info").num(rigInfo)
            .key("frame_count").num(frameInfo & 0x7fff).key("rig").num(rigInfo & 0x7fff);
    }

    static void keyframed(Json j, Motn.KeyframedBody body) {
        j.key("ofs_blocks").openArr().item().num(body.ofsBlock2()).item().num(body.ofsBlock3())
            .item().num(body.ofsBlock4()).item().num(body.ofsBlock5()).closeArr();
        j.key("tracks").openArr();
        for (Motn.ChannelSet set : body.block1().channelSets()) {
            if (set.isTerminator()) continue;
            for (Motn.Channel ch : set.channels()) {
                j.item().open().key("bone_id").num(ch.boneId())
                    .key("channel").str(ch.channel().name().toLowerCase())
                    .key("axis").str(ch.axis().name().toLowerCase()).key("keyframes").openArr();
                for (Motn.Key k : ch.keys()) {
                    j.item().open().key("frame").num(k.frame()).key("flags").num(k.code())
                        .key("words").nums(k.words()).close();
                }
                j.closeArr().close();
            }
        }
        j.closeArr();
    }

    static void sampled(Json j, Motn.SampledBody body) {
        j.key("len_frame").num(body.lenFrame()).key("mask_bones_0_31").num(body.maskBones031())
            .key("mask_bones_32_47").num(body.maskBones3247()).key("unknown_0c").num(body.unknown0c());
        j.key("frames").openArr();
        for (Motn.SampledFrame f : body.frames()) {
            j.item().open().key("root_position").nums(f.rootPosition())
                .key("root_rotation").nums(f.rootRotation()).key("bones").openArr();
            for (Motn.SampledBone s : f.bones()) {
                if (!s.mask().isPresent()) continue;
                j.item().open().key("bone_id").num(s.boneId()).key("angles").nums(s.angles()).close();
            }
            j.closeArr().close();
        }
        j.closeArr();
    }

    static void prop(Json j, Motn.PropBody body) {
        j.key("unknown_04").num(body.unknown04()).key("unknown_06").num(body.unknown06())
            .key("num_nodes").num(body.numNodes()).key("unknown_0a").num(body.unknown0a());
        j.key("nodes").openArr();
        for (int k = 0; k < body.nodes().size(); k++) {
            Motn.PropNode node = body.nodes().get(k);
            Motn.PropNodeArrays arrays = body.arrays().get(k);
            j.item().open().key("ofs_scales").num(node.ofsScales()).key("scale").nums(node.scale());
            j.key("rotation").openArr();
            for (Motn.PropAngleAxis r : node.rotation()) {
                j.item().open().key("ofs_angles").num(r.ofsAngles()).key("angle").num(r.angle()).close();
            }
            j.closeArr().key("position").openArr();
            for (Motn.PropPositionAxis p : node.position()) {
                j.item().open().key("ofs_positions").num(p.ofsPositions()).key("position").num(p.position()).close();
            }
            j.closeArr().key("scales");
            if (node.ofsScales() != 0) j.nums(arrays.scales()); else j.nul();
            j.key("angles").openArr();
            for (Motn.PropAngleArray a : arrays.angles()) {
                j.item();
                if (a.ofsAngles() != 0) j.nums(a.samples()); else j.nul();
            }
            j.closeArr().close();
        }
        j.closeArr();
    }

    static void record(Json j, Motn.Entry entry, byte[] bytes) {
        // Built apart, so that a record failing half-way leaves nothing of it in the line.
        Json r = new Json();
        r.open();
        try {
            Motn.Record rec = entry.record();
            recordHead(r, rec.frameInfo(), rec.rigInfo());
            switch (rec.kind()) {
                case KEYFRAMED: keyframed(r, (Motn.KeyframedBody) rec.body()); break;
                case SAMPLED: sampled(r, (Motn.SampledBody) rec.body()); break;
                default: prop(r, (Motn.PropBody) rec.body());
            }
        } catch (RuntimeException err) {
            r = new Json();
            r.open();
            long ofs = entry.ofsRecord();
            if (ofs >= 0 && ofs <= bytes.length - 4) {
                int p = (int) ofs;
                recordHead(r, (bytes[p] & 0xff) | (bytes[p + 1] & 0xff) << 8,
                        (bytes[p + 2] & 0xff) | (bytes[p + 3] & 0xff) << 8);
            } else {
                r.key("kind").nul().key("frame_info").nul().key("rig_info").nul().key("frame_count").nul().key("rig").nul();
            }
            r.key("error").str(errorName(err));
        }
        r.close();
        j.out.append(r.out);
    }

    static void extra(Json j, Motn.Entry entry) {
        Json x = new Json();
        x.open();
        try {
            Motn.ExtraBlock block = entry.extra();
            x.key("flags").num(block.flags()).key("unknown_04").num(block.unknown04())
                .key("unknown_08").num(block.unknown08()).key("commands").openArr();
            for (Motn.ExtraCommand c : block.commands()) {
                x.item().open().key("opcode").num(c.opcode()).key("operands").hex(c.isKnown() ? c.operands() : null).close();
            }
            x.closeArr().key("events");
            List<Motn.ExtraCommand> cmds = block.commands();
            if (cmds.get(cmds.size() - 1).isEventList()) {
                x.openArr();
                for (Motn.ExtraEvent e : block.events()) {
                    x.item().open().key("frame").num(e.frame()).key("event_type").num(e.eventType())
                        .key("param").num(e.param())
                        .key("arg").hex(!e.isTerminator() && e.isKnownType() ? e.arg() : null).close();
                }
                x.closeArr();
            } else {
                x.nul();
            }
            x.key("tail").hex(block.hasTail() ? block.tail() : null);
        } catch (RuntimeException err) {
            x = new Json();
            x.open().key("error").str(errorName(err));
        }
        x.close();
        j.out.append(x.out);
    }

    static String entryLine(Motn.Entry entry, byte[] bytes) {
        Json j = new Json();
        j.open().key("index").num(entry.index());
        try {
            String name = entry.name();
            j.key("name").str(name);
        } catch (RuntimeException err) {
            j.key("name").nul().key("name_error").str(errorName(err));
        }
        j.key("ofs_record_rel").num(entry.ofsRecordRel()).key("ofs_extra").num(entry.ofsExtra());
        j.key("record");
        record(j, entry, bytes);
        j.key("extra");
        extra(j, entry);
        return j.close().out.toString();
    }

    /** Touch every entry's keys (frame, code, words), or the per-frame words of sampled and prop records. */
    static long walk(byte[] bytes) {
        long n = 0;
        long sink = 0;
        for (Motn.Entry entry : new Motn(new ByteBufferKaitaiStream(bytes)).entries()) {
            Motn.Record rec = entry.record();
            switch (rec.kind()) {
                case KEYFRAMED:
                    for (Motn.ChannelSet set : ((Motn.KeyframedBody) rec.body()).block1().channelSets()) {
                        for (Motn.Channel ch : set.channels()) {
                            for (Motn.Key k : ch.keys()) {
                                sink += k.frame() + k.code() + k.words().size();
                                n++;
                            }
                        }
                    }
                    break;
                case SAMPLED:
                    for (Motn.SampledFrame f : ((Motn.SampledBody) rec.body()).frames()) {
                        for (Motn.SampledBone b : f.bones()) if (b.mask().isPresent()) sink += b.angles().size();
                    }
                    break;
                default:
                    for (Motn.PropNodeArrays a : ((Motn.PropBody) rec.body()).arrays()) {
                        for (Motn.PropAngleArray x : a.angles()) if (x.ofsAngles() != 0) sink += x.samples().size();
                    }
            }
        }
        return sink == Long.MIN_VALUE ? -1 : n;
    }

    static void timedWalks(byte[] bytes, int repeat) {
        com.sun.management.OperatingSystemMXBean os =
            (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        double best = Double.MAX_VALUE;
        long keys = 0;
        for (int i = 0; i < repeat; i++) {
            long t = os.getProcessCpuTime();
            keys = walk(bytes);
            best = Math.min(best, (os.getProcessCpuTime() - t) / 1e9);
        }
        System.out.println("{\"keys\": " + keys + ", \"seconds\": " + best + "}");
    }

    public static void main(String[] args) throws IOException {
        if (args.length == 4 && args[1].equals("--walk")) {
            timedWalks(Files.readAllBytes(Path.of(args[3])), Integer.parseInt(args[2]));
            return;
        }
        if (args.length != 2) {
            System.err.println("usage: SpecDump FIELDS.tsv FILE");
            System.exit(2);
        }
        for (String line : Files.readAllLines(Path.of(args[0]), StandardCharsets.UTF_8)) {
            int tab = line.indexOf('\t');
            if (tab > 0) FIELDS.put(line.substring(0, tab), line.substring(tab + 1));
        }
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(Path.of(args[1]));
        } catch (IOException err) {
            System.err.println("SpecDump: error: cannot read " + args[1] + ": " + err);
            System.exit(2);
            return;
        }
        BufferedWriter out = new BufferedWriter(new OutputStreamWriter(System.out, StandardCharsets.US_ASCII), 1 << 20);
        Json head = new Json();
        head.open().key("format").str("motn-spec-dump").key("version").num(1).key("size").num(bytes.length);
        List<Motn.Entry> entries;
        try {
            Motn root = new Motn(new ByteBufferKaitaiStream(bytes));
            Motn.FileHeader h = root.header();
            Json hj = new Json();
            hj.open().key("ofs_sequence_table").num(h.ofsSequenceTable()).key("ofs_name_table").num(h.ofsNameTable())
                .key("ofs_data").num(h.ofsData()).key("attributes").num(h.attributes()).key("len_file").num(h.lenFile()).close();
            entries = root.entries();
            head.key("header");
            head.out.append(hj.out);
            head.key("num_entries").num(h.numEntries());
        } catch (RuntimeException err) {
            head.key("error").str(errorName(err));
            out.write(head.close().out.toString());
            out.write('\n');
            out.flush();
            return;
        }
        out.write(head.close().out.toString());
        out.write('\n');
        for (Motn.Entry entry : entries) {
            out.write(entryLine(entry, bytes));
            out.write('\n');
        }
        out.flush();
    }
}
