package org.glovearm.server.recording;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;
import org.glovearm.protocol.net.NetCodec;

/**
 * Recordings of source streams, one text file each under {@code DATA/recordings/NAME.rec}:
 * a header line {@code # glovearm recording v=1 source=S}, then {@code OFFSET_MS (x,y,z)} per
 * command, offsets counted from the first command. Each line is written with one unbuffered
 * write, so a crash loses at most the line being written.
 */
public final class RecordingStore {
    static final String SUFFIX = ".rec";
    private static final String HEADER = "# glovearm recording v=1 source=";
    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss-SSS")
            .withZone(ZoneOffset.UTC);

    /** One recorded step: when, after the first, and what. */
    record Step(long offsetMs, ArmCommand command) {
    }

    /** A recording read back. */
    public record Recording(String name, String source, List<Step> steps) {
        public long durationMs() {
            return steps.isEmpty() ? 0 : steps.get(steps.size() - 1).offsetMs();
        }
    }

    private final Path dir;

    public RecordingStore(Path dataDir) throws IOException {
        this.dir = Files.createDirectories(dataDir.resolve("recordings"));
    }

    /** A name for a recording started now: {@code SOURCE-yyyyMMdd-HHmmss-SSS}, cut to a valid length. */
    public static String defaultName(String source, Instant now) {
        String stamp = "-" + STAMP.format(now);
        String head = source.length() + stamp.length() > NetCodec.MAX_NAME_CHARS
                ? source.substring(0, NetCodec.MAX_NAME_CHARS - stamp.length()) : source;
        return head + stamp;
    }

    /** Creates a new recording file; fails when the name is taken. */
    public Recorder create(String name, String source) throws IOException {
        Path file = dir.resolve(name + SUFFIX);
        OutputStream out = Files.newOutputStream(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
        Recorder recorder = new Recorder(name, out);
        recorder.writeLine(HEADER + source);
        return recorder;
    }

    /** Reads a recording; a malformed line fails with its line number. */
    public Recording read(String name) throws IOException {
        Path file = dir.resolve(name + SUFFIX);
        if (!Files.isRegularFile(file)) {
            throw new IOException("no recording named " + name);
        }
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.US_ASCII)) {
            String header = r.readLine();
            if (header == null || !header.startsWith(HEADER)) {
                throw new IOException(name + ": line 1 is not a glovearm recording header");
            }
            List<Step> steps = new ArrayList<>();
            int lineNo = 1;
            long lastMs = 0;
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                lineNo++;
                Step step = parseStep(name, lineNo, line);
                if (step.offsetMs() < lastMs) {
                    throw new IOException(name + ": line " + lineNo + " goes back in time");
                }
                lastMs = step.offsetMs();
                steps.add(step);
            }
            return new Recording(name, header.substring(HEADER.length()), steps);
        }
    }

    /** Names of all recordings, sorted. */
    public List<String> names() throws IOException {
        List<String> names = new ArrayList<>();
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir, "*" + SUFFIX)) {
            for (Path f : files) {
                String n = f.getFileName().toString();
                names.add(n.substring(0, n.length() - SUFFIX.length()));
            }
        }
        names.sort(null);
        return names;
    }

    private static Step parseStep(String name, int lineNo, String line) throws IOException {
        int space = line.indexOf(' ');
        if (space <= 0 || space > 12) {
            throw new IOException(name + ": line " + lineNo + " is not 'OFFSET_MS (x,y,z)'");
        }
        try {
            long offsetMs = Long.parseLong(line.substring(0, space));
            if (offsetMs < 0) {
                throw new NumberFormatException("negative");
            }
            return new Step(offsetMs, ArmCommandCodec.parse(line.substring(space + 1)));
        } catch (NumberFormatException | ProtocolException e) {
            throw new IOException(name + ": line " + lineNo + ": " + e.getMessage(), e);
        }
    }

    /** Appends one source's commands to its file; a source's reader thread calls it. */
    public static final class Recorder implements AutoCloseable {
        public final String name;
        private final OutputStream out;
        private long firstNanos;
        private long lines;
        private boolean closed;

        private Recorder(String name, OutputStream out) {
            this.name = name;
            this.out = out;
        }

        public synchronized void append(long nowNanos, ArmCommand command) throws IOException {
            if (closed) {
                return;
            }
            if (lines == 0) {
                firstNanos = nowNanos;
            }
            writeLine((nowNanos - firstNanos) / 1_000_000 + " " + ArmCommandCodec.format(command));
            lines++;
        }

        public synchronized long lines() {
            return lines;
        }

        private void writeLine(String text) throws IOException {
            out.write((text + "\n").getBytes(StandardCharsets.US_ASCII));
            out.flush();
        }

        @Override
        public synchronized void close() throws IOException {
            closed = true;
            out.close();
        }
    }
}
