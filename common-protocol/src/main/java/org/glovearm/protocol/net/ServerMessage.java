// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;

/**
 * A line the server sends. {@link NetCodec#parseServer} reads one; {@link #line()} writes one
 * (without its LF). Lists come as a block: {@code begin KIND N}, N entries, {@code end KIND}.
 */
public sealed interface ServerMessage {
    /** The wire text without terminator. */
    String line();

    /**
     * The answer to a good hello: {@code welcome v=1 name=N role=R idle_ms=T}. The role is the one
     * granted (an observer admitted without a token reads {@code observer}); a client that sends
     * nothing for {@code idleMs} is disconnected, so it pings well within that.
     */
    record Welcome(int version, String name, Role role, long idleMs) implements ServerMessage {
        @Override
        public String line() {
            return "welcome v=" + version + " name=" + name + " role=" + role.wireName() + " idle_ms=" + idleMs;
        }
    }

    /** A command routed to an arm or observer: {@code cmd FROM (x,y,z)}; FROM is a source or controller. */
    record Deliver(String from, ArmCommand command) implements ServerMessage {
        @Override
        public String line() {
            return "cmd " + from + " " + ArmCommandCodec.format(command);
        }
    }

    /**
     * To an arm: a controller stopped it ({@code stop}) or let it go again ({@code resume}). Between
     * the two the server routes it nothing; the arm client holds its servos where they are.
     */
    record Halt(boolean stopped) implements ServerMessage {
        @Override
        public String line() {
            return stopped ? "stop" : "resume";
        }
    }

    /**
     * To observers: a command the server queued for arm {@code arm}, from a source, controller,
     * recording or the MQTT bridge: {@code arm ARM FROM (x,y,z)}.
     */
    record ArmCommandSent(String arm, String from, ArmCommand command) implements ServerMessage {
        @Override
        public String line() {
            return "arm " + arm + " " + from + " " + ArmCommandCodec.format(command);
        }
    }

    /** To observers: whether an arm is stopped: {@code arm ARM stopped} or {@code arm ARM running}. */
    record ArmState(String arm, boolean stopped) implements ServerMessage {
        @Override
        public String line() {
            return "arm " + arm + (stopped ? " stopped" : " running");
        }
    }

    /** The answer to {@code ping}. */
    record Pong() implements ServerMessage {
        @Override
        public String line() {
            return "pong";
        }
    }

    /** A request succeeded: {@code ok VERB [DETAIL]}. */
    record Ok(String verb, String detail) implements ServerMessage {
        @Override
        public String line() {
            return "ok " + verb + (detail == null || detail.isEmpty() ? "" : " " + detail);
        }
    }

    /**
     * A line was refused: {@code error:N DETAIL}. The code is kept as a number so that a client
     * reads codes newer than itself; {@link #error()} resolves known ones.
     */
    record Error(int code, String detail) implements ServerMessage {
        public Error(NetError error, String detail) {
            this(error.code(), detail);
        }

        /** The known code, or {@code null} for a code this side does not know. */
        public NetError error() {
            return NetError.ofCode(code);
        }

        @Override
        public String line() {
            return "error:" + code + (detail == null || detail.isEmpty() ? "" : " " + detail);
        }
    }

    /** Opens a list of {@code count} entries: {@code begin status 3}. */
    record Begin(String kind, int count) implements ServerMessage {
        @Override
        public String line() {
            return "begin " + kind + " " + count;
        }
    }

    /** Closes a list: {@code end status}. */
    record End(String kind) implements ServerMessage {
        @Override
        public String line() {
            return "end " + kind;
        }
    }

    /** A row of the status list. */
    record ClientEntry(ClientStatus status) implements ServerMessage {
        @Override
        public String line() {
            ClientStatus s = status;
            return "client name=" + s.name() + " role=" + s.role().wireName() + " follow=" + s.follow()
                    + " in=" + s.messagesIn() + " out=" + s.messagesOut() + " drops=" + s.drops()
                    + " p50_us=" + s.latencyP50Us() + " p99_us=" + s.latencyP99Us()
                    + " max_us=" + s.latencyMaxUs() + " stopped=" + (s.stopped() ? 1 : 0);
        }
    }

    /** A row of the recordings list. */
    /**
     * A recording: its good lines and length; a damaged file adds how many lines are skipped, the
     * number of the first and what is wrong with it in one word ({@code problem} null when none).
     */
    record RecordingEntry(String name, long lines, long durationMs, long damaged, long firstBad, String problem)
            implements ServerMessage {
        public RecordingEntry(String name, long lines, long durationMs) {
            this(name, lines, durationMs, 0, 0, null);
        }

        @Override
        public String line() {
            return "recording name=" + name + " lines=" + lines + " duration_ms=" + durationMs
                    + (problem == null ? "" : " damaged=" + damaged + " first_bad=" + firstBad + " problem=" + problem);
        }
    }

    /**
     * The last line of a {@code status} list, not counted in its {@code begin}: connections the
     * server refused before their welcome since it started, by reason.
     */
    record Refused(long token, long version, long syntax, long name, long handshake, long other) implements ServerMessage {
        @Override
        public String line() {
            return "refused token=" + token + " version=" + version + " syntax=" + syntax + " name=" + name
                    + " handshake=" + handshake + " other=" + other;
        }
    }
}
