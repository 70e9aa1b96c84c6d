// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.io.BufferedOutputStream;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;

/**
 * Recordings of source streams, one text file each under {@code DATA/recordings/NAME.rec}:
 * a header line {@code # glovearm recording v=1 source=S}, then {@code OFFSET_MS (x,y,z)} or
 * {@code OFFSET_MS (x,y,z,w,g)} per command, as the source sent it, offsets counted from the
 * first command. The five-angle line needs no new version: a v=1 file of three-angle lines from
 * before it is read as it always was. Lines are buffered and put on disk when the
 * {@link RecordingDesk} flushes (whenever its queue runs empty), so a crash loses at most the
 * lines still queued.
 */
public final class FileRecordingStore implements RecordingStore {
    static final String SUFFIX = ".rec";
    private static final String HEADER = "# glovearm recording v=1 source=";

    private final Path dir;

    public FileRecordingStore(Path dataDir) throws IOException {
        this.dir = Files.createDirectories(dataDir.resolve("recordings"));
    }

    @Override
    public Recorder create(String name, String source) throws IOException {
        Path file = dir.resolve(name + SUFFIX);
        OutputStream out = new BufferedOutputStream(
                Files.newOutputStream(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE));
        FileRecorder recorder = new FileRecorder(out);
        recorder.writeLine(HEADER + source);
        recorder.flush();
        return recorder;
    }

    @Override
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

    @Override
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
            throw new IOException(name + ": line " + lineNo
                    + " is not 'OFFSET_MS (x,y,z)' or 'OFFSET_MS (x,y,z,w,g)'");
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

    /** One open file; the desk's thread alone writes it. */
    private static final class FileRecorder implements Recorder {
        private final OutputStream out;

        private FileRecorder(OutputStream out) {
            this.out = out;
        }

        @Override
        public void write(Step step) throws IOException {
            writeLine(step.offsetMs() + " " + ArmCommandCodec.format(step.command()));
        }

        @Override
        public void flush() throws IOException {
            out.flush();
        }

        @Override
        public void close() throws IOException {
            out.close();
        }

        private void writeLine(String text) throws IOException {
            out.write((text + "\n").getBytes(StandardCharsets.US_ASCII));
        }
    }
}
