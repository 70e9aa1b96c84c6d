// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import java.util.ArrayList;
import java.util.List;

/**
 * One line the board sends on the serial line (docs/protocol.md, "Serial line (firmware)"), parsed
 * once: the reply to a line ({@link Ok}, {@link Rejected}), the banner of a reset ({@link Banner}),
 * the answer to the status query {@code ?} ({@link Status}), a {@code [MSG:...]} notice
 * ({@link Message}), or anything else ({@link Other}). The host link, {@code doctor} and the
 * simulated arm read and write the board's lines through this type only, so the three speak one
 * grammar. Parsing never fails: a line the grammar does not know is {@link Other}.
 */
public sealed interface BoardReply {
    /** How every banner starts (firmware/report.c). */
    String BANNER_PREFIX = "glovearm ";

    /** The line as it goes on the wire, without its terminator. */
    String line();

    /** True for the two replies that answer a line: {@link Ok} and {@link Rejected}. */
    default boolean answersALine() {
        return this instanceof Ok || this instanceof Rejected;
    }

    /** Parses one line (without its terminator). */
    static BoardReply parse(String line) {
        if (line.equals(Ok.LINE)) {
            return Ok.INSTANCE;
        }
        if (line.startsWith(Rejected.PREFIX)) {
            return Rejected.parse(line);
        }
        if (line.startsWith(BANNER_PREFIX)) {
            return Banner.parse(line);
        }
        if (line.startsWith("<")) {
            return new Status(line.endsWith(">") ? line.substring(1, line.length() - 1) : line.substring(1));
        }
        if (line.startsWith(Message.PREFIX) && line.endsWith("]")) {
            return new Message(line.substring(Message.PREFIX.length(), line.length() - 1));
        }
        return new Other(line);
    }

    /** {@code ok}: the line was carried out (or, in check mode, checked). */
    final class Ok implements BoardReply {
        static final String LINE = "ok";
        public static final Ok INSTANCE = new Ok();

        private Ok() {
        }

        @Override
        public String line() {
            return LINE;
        }

        @Override
        public String toString() {
            return LINE;
        }
    }

    /**
     * {@code error:N}: the line was refused. {@code code} is the number on the wire, -1 when what
     * follows {@code error:} is no number (a board that talks nonsense still answers the line).
     */
    record Rejected(int code, String line) implements BoardReply {
        static final String PREFIX = "error:";

        /** The reply a board sends for {@code error}. */
        public static Rejected of(ErrorCode error) {
            return new Rejected(error.code(), error.replyLine());
        }

        static Rejected parse(String line) {
            String digits = line.substring(PREFIX.length());
            int code = -1;
            if (!digits.isEmpty() && digits.length() <= 9 && digits.chars().allMatch(c -> c >= '0' && c <= '9')) {
                code = Integer.parseInt(digits);
            }
            return new Rejected(code, line);
        }

        /** The code from the table, or null when the number is not in it (a newer firmware). */
        public ErrorCode known() {
            for (ErrorCode e : ErrorCode.values()) {
                if (e.code() == code) {
                    return e;
                }
            }
            return null;
        }

        @Override
        public String toString() {
            return line;
        }
    }

    /**
     * {@code glovearm <version> reset:<cause>}: the board reset and forgot its pose. A banner
     * without {@code reset:} (an older firmware) has an empty cause.
     */
    record Banner(String version, String cause) implements BoardReply {
        private static final String RESET = " reset:";

        static Banner parse(String line) {
            String rest = line.substring(BANNER_PREFIX.length());
            int at = rest.lastIndexOf(RESET);
            return at < 0 ? new Banner(rest, "") : new Banner(rest.substring(0, at), rest.substring(at + RESET.length()));
        }

        @Override
        public String line() {
            return BANNER_PREFIX + version + (cause.isEmpty() ? "" : RESET + cause);
        }

        @Override
        public String toString() {
            return line();
        }
    }

    /**
     * A status report, {@code <state|A:a,b,...|C:0 or 1>}; {@code text} is what stands between the
     * angle brackets. Any line that starts with {@code <} is one (the link takes it as the answer
     * to its query even when cut short); the fields are read from it when asked.
     */
    record Status(String text) implements BoardReply {
        /** The report of a board in {@code state} at {@code anglesDeg}, check mode on or off. */
        public static Status of(String state, List<Integer> anglesDeg, boolean checkMode) {
            StringBuilder b = new StringBuilder(state).append("|A:");
            for (int i = 0; i < anglesDeg.size(); i++) {
                b.append(i > 0 ? "," : "").append(anglesDeg.get(i));
            }
            return new Status(b.append("|C:").append(checkMode ? 1 : 0).toString());
        }

        /** The state word: off, run, timeout or stop. */
        public String state() {
            int bar = text.indexOf('|');
            return bar < 0 ? text : text.substring(0, bar);
        }

        /** The angles after {@code A:}, degrees; empty when the field is missing or unreadable. */
        public List<Integer> anglesDeg() {
            String field = field("A:");
            List<Integer> angles = new ArrayList<>();
            if (field == null || field.isEmpty()) {
                return angles;
            }
            for (String a : field.split(",", -1)) {
                if (a.isEmpty() || a.length() > 3 || !a.chars().allMatch(c -> c >= '0' && c <= '9')) {
                    return new ArrayList<>();
                }
                angles.add(Integer.parseInt(a));
            }
            return angles;
        }

        /** True when the report says {@code C:1}. */
        public boolean checkMode() {
            return "1".equals(field("C:"));
        }

        private String field(String key) {
            for (String f : text.split("\\|")) {
                if (f.startsWith(key)) {
                    return f.substring(key.length());
                }
            }
            return null;
        }

        @Override
        public String line() {
            return "<" + text + ">";
        }

        @Override
        public String toString() {
            return line();
        }
    }

    /** A notice, {@code [MSG:text]}, e.g. the command timeout's. */
    record Message(String text) implements BoardReply {
        static final String PREFIX = "[MSG:";

        @Override
        public String line() {
            return PREFIX + text + "]";
        }

        @Override
        public String toString() {
            return line();
        }
    }

    /** A line outside the grammar: another device's chatter, a listing line ({@code $$}), noise. */
    record Other(String line) implements BoardReply {
        @Override
        public String toString() {
            return line;
        }
    }
}
