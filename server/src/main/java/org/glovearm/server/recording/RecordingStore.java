// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.recording;

import java.io.IOException;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.NetCodec;

/**
 * Where recordings are kept: {@link FileRecordingStore} on disk; tests put a slow or failing
 * store in its place. Every method may block on I/O, so only the {@link RecordingDesk}'s own
 * thread calls them, never a transport thread.
 */
public interface RecordingStore {
    /** One recorded step: when, after the first, and what. */
    record Step(long offsetMs, ArmCommand command) {
    }

    /**
     * A line of a recording file that was skipped: its number, what is wrong in one word
     * ({@code torn}, {@code not_ascii}, {@code too_long}, {@code malformed}, {@code back_in_time},
     * {@code no_header}) and in words.
     */
    record BadLine(int line, String problem, String detail) {
    }

    /**
     * A recording read back: its good steps, how many lines were skipped as damaged, and the first
     * {@link #KEPT_BAD_LINES} of those (a file of garbage must not make the server hold a million).
     */
    record Recording(String name, String source, List<Step> steps, int badLineCount, List<BadLine> badLines) {
        public static final int KEPT_BAD_LINES = 16;

        public Recording(String name, String source, List<Step> steps) {
            this(name, source, steps, 0, List.of());
        }

        public long durationMs() {
            return steps.isEmpty() ? 0 : steps.get(steps.size() - 1).offsetMs();
        }
    }

    /** An open recording being written; written and closed by the desk's thread only. */
    interface Recorder extends AutoCloseable {
        /** Appends one step; it may stay buffered until {@link #flush}. */
        void write(Step step) throws IOException;

        /** Puts what was written on disk. */
        void flush() throws IOException;

        /** Flushes and closes. */
        @Override
        void close() throws IOException;
    }

    /** Creates a new recording; fails when the name is taken. */
    Recorder create(String name, String source) throws IOException;

    /**
     * Reads a recording, skipping damaged lines (counted in the result); fails only when there is
     * no such file or its first line is not a recording header.
     */
    Recording read(String name) throws IOException;

    /** Names of all recordings, sorted. */
    List<String> names() throws IOException;

    /** A name for a recording started now: {@code SOURCE-yyyyMMdd-HHmmss-SSS}, cut to a valid length. */
    static String defaultName(String source, Instant now) {
        String stamp = "-" + DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss-SSS").withZone(ZoneOffset.UTC).format(now);
        String head = source.length() + stamp.length() > NetCodec.MAX_NAME_CHARS
                ? source.substring(0, NetCodec.MAX_NAME_CHARS - stamp.length()) : source;
        return head + stamp;
    }
}
