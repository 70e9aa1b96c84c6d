// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.io.BufferedInputStream;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;

/**
 * Recordings of source streams, one text file each under {@code DATA/recordings/NAME.rec}:
 * a header line {@code # glovearm recording v=1 source=S}, then {@code OFFSET_MS (x,y,z)} or
 * {@code OFFSET_MS (x,y,z,w,g)} per command, as the source sent it, offsets counted from the
 * first command. A damaged line (cut short by a crash, not ASCII, malformed, going back in time)
 * is skipped and counted, so the rest of the recording still plays. The five-angle line needs no new version: a v=1 file of three-angle lines from
 * before it is read as it always was. Lines are buffered and put on disk when the
 * {@link RecordingDesk} flushes (whenever its queue runs empty), so a crash loses at most the
 * lines still queued.
 */
public final class FileRecordingStore implements RecordingStore {
    static final String SUFFIX = ".rec";
    private static final String HEADER = "# glovearm recording v=1 source=";
    /** A written line is under 60 bytes; one far longer is damage, not a command. */
    static final int MAX_LINE_BYTES = 512;
    private static final Set<PosixFilePermission> OWNER_DIR = PosixFilePermissions.fromString("rwx------");
    private static final Set<PosixFilePermission> OWNER_FILE = PosixFilePermissions.fromString("rw-------");

    private final Path dir;

    /**
     * Opens {@code DATA/recordings}, creating it owner-only (rwx------) if new: the mode is given
     * at creation, which a umask can only narrow, so even umask 000 leaves no one else a way in.
     * An existing folder others may write is refused, as {@code tokens.properties} is: anyone who
     * can plant a file there chooses what a controller's replay sends to an arm.
     */
    public FileRecordingStore(Path dataDir) throws IOException {
        Path d = dataDir.resolve("recordings");
        if (!Files.isDirectory(d, LinkOption.NOFOLLOW_LINKS)) {
            Files.createDirectories(dataDir);
            try {
                Files.createDirectory(d, PosixFilePermissions.asFileAttribute(OWNER_DIR));
            } catch (FileAlreadyExistsException raced) {
                // Checked below like any existing folder.
            }
        }
        this.dir = d;
        checkNotWritableByOthers();
    }

    private void checkNotWritableByOthers() throws IOException {
        if (Files.isSymbolicLink(dir) || !Files.isDirectory(dir)) {
            throw new IOException(dir + " is not a folder (a link or a file is in its place)");
        }
        Set<PosixFilePermission> perms = Files.getPosixFilePermissions(dir);
        if (perms.contains(PosixFilePermission.GROUP_WRITE) || perms.contains(PosixFilePermission.OTHERS_WRITE)) {
            throw new IOException(dir + " may be written by others (" + PosixFilePermissions.toString(perms)
                    + "), who could plant a recording to replay to an arm; run: chmod go-w " + dir);
        }
    }

    @Override
    public Recorder create(String name, String source) throws IOException {
        Path file = dir.resolve(name + SUFFIX);
        OutputStream out = new BufferedOutputStream(
                Files.newOutputStream(Files.createFile(file, PosixFilePermissions.asFileAttribute(OWNER_FILE)),
                        StandardOpenOption.WRITE));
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
        // Again at each read: a folder opened up after the start is no safer.
        checkNotWritableByOthers();
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file))) {
            LineReader lines = new LineReader(in);
            String header = lines.next();
            if (header == null || !lines.ascii || lines.tooLong || !header.startsWith(HEADER)) {
                throw new IOException(name + ": line 1 is not a glovearm recording header");
            }
            List<Step> steps = new ArrayList<>();
            List<BadLine> bad = new ArrayList<>();
            int badCount = 0;
            int lineNo = 1;
            long lastMs = 0;
            for (String line = lines.next(); line != null; line = lines.next()) {
                lineNo++;
                BadLine problem;
                if (lines.tooLong) {
                    problem = new BadLine(lineNo, "too_long", "longer than " + MAX_LINE_BYTES + " bytes");
                } else if (!lines.ascii) {
                    problem = new BadLine(lineNo, "not_ascii", "holds bytes that are not ASCII text");
                } else {
                    try {
                        Step step = parseStep(line);
                        if (step.offsetMs() < lastMs) {
                            problem = new BadLine(lineNo, "back_in_time", "goes back in time");
                        } else {
                            lastMs = step.offsetMs();
                            steps.add(step);
                            continue;
                        }
                    } catch (IOException e) {
                        // A last line cut short by a crash or a full disk is the common case: say so.
                        problem = lines.endedWithoutNewline
                                ? new BadLine(lineNo, "torn", "is cut short (the file ends inside it)")
                                : new BadLine(lineNo, "malformed", e.getMessage());
                    }
                }
                badCount++;
                if (bad.size() < Recording.KEPT_BAD_LINES) {
                    bad.add(problem);
                }
            }
            return new Recording(name, header.substring(HEADER.length()), steps, badCount, List.copyOf(bad));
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

    private static Step parseStep(String line) throws IOException {
        int space = line.indexOf(' ');
        if (space <= 0 || space > 12) {
            throw new IOException("is not 'OFFSET_MS (x,y,z)' or 'OFFSET_MS (x,y,z,w,g)'");
        }
        try {
            long offsetMs = Long.parseLong(line.substring(0, space));
            if (offsetMs < 0) {
                throw new NumberFormatException("negative offset");
            }
            return new Step(offsetMs, ArmCommandCodec.parse(line.substring(space + 1)));
        } catch (NumberFormatException | ProtocolException e) {
            throw new IOException(e.getMessage(), e);
        }
    }

    /**
     * Splits a file into lines at {@code \n} without decoding it as a whole, so one bad byte
     * damages only its line, and no line is held past {@link #MAX_LINE_BYTES}.
     */
    private static final class LineReader {
        private final InputStream in;
        private final byte[] buf = new byte[MAX_LINE_BYTES];
        /** Facts about the line {@link #next} returned last. */
        boolean ascii;
        boolean tooLong;
        boolean endedWithoutNewline;

        LineReader(InputStream in) {
            this.in = in;
        }

        /** The next line without its end, or null at the end of the file. */
        String next() throws IOException {
            int length = 0;
            ascii = true;
            tooLong = false;
            endedWithoutNewline = false;
            int b = in.read();
            if (b < 0) {
                return null;
            }
            for (; b >= 0 && b != '\n'; b = in.read()) {
                if (length == buf.length) {
                    tooLong = true;
                } else {
                    buf[length++] = (byte) b;
                }
                ascii &= b >= 0x20 && b < 0x7f || b == '\r' || b == '\t';
            }
            endedWithoutNewline = b < 0;
            String line = new String(buf, 0, length, StandardCharsets.ISO_8859_1);
            return line.endsWith("\r") ? line.substring(0, line.length() - 1) : line;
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
