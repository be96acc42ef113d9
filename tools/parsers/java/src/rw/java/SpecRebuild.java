// Read a MOTN file with the read-write Java code generated from motn.ksy (JVM compiler,
// --read-write) and write it back with the generated serializer alone.
//   java -cp ... SpecRebuild FILE OUT      (tools/spec-rebuild java FILE OUT runs this)
// The output buffer is the file length the header states (`file_header.len_file`), filled
// with 0xff first, so a byte that no field writes shows as a difference. Exit 0 when OUT was
// written, 1 when the generated code rejected FILE (message on stderr), 2 on a usage error.

import io.kaitai.struct.ByteBufferKaitaiStream;
import io.kaitai.struct.KaitaiStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

public final class SpecRebuild {
    private SpecRebuild() {}

    public static void main(String[] args) throws IOException {
        if (args.length != 2) {
            System.err.println("usage: SpecRebuild FILE OUT");
            System.exit(2);
        }
        byte[] data = Files.readAllBytes(Path.of(args[0]));
        byte[] out;
        try {
            Motn root = new Motn(new ByteBufferKaitaiStream(data));
            root._read();
            root._fetchInstances();
            out = new byte[(int) root.header().lenFile()];
            Arrays.fill(out, (byte) 0xff);
            KaitaiStream io = new ByteBufferKaitaiStream(out);
            root._check();
            root._write(io);
            out = io.toByteArray();
        } catch (RuntimeException err) {
            System.err.println("SpecRebuild: error: " + err);
            System.exit(1);
            return;
        }
        Files.write(Path.of(args[1]), out);
    }
}
