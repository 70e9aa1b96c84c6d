// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;

/**
 * A line a client sends to the server. {@link NetCodec#parseClient} reads one; {@link #line()}
 * writes one (without its LF). The grammar of each is in docs/protocol.md, "TCP (server)".
 */
public sealed interface ClientMessage {
    /** The wire text without terminator. */
    String line();

    /** The first line of every connection: {@code hello v=1 role=R name=N [token=T] [follow=S]}. */
    record Hello(int version, Role role, String name, String token, String follow) implements ClientMessage {
        @Override
        public String line() {
            StringBuilder b = new StringBuilder("hello v=").append(version)
                    .append(" role=").append(role.wireName()).append(" name=").append(name);
            if (token != null) {
                b.append(" token=").append(token);
            }
            if (follow != null) {
                b.append(" follow=").append(follow);
            }
            return b.toString();
        }
    }

    /** A source's newest command, the bare paper format {@code (x,y,z)}. */
    record Publish(ArmCommand command) implements ClientMessage {
        @Override
        public String line() {
            return ArmCommandCodec.format(command);
        }
    }

    /** A controller commands one arm directly: {@code send ARM (x,y,z)}. */
    record Send(String arm, ArmCommand command) implements ClientMessage {
        @Override
        public String line() {
            return "send " + arm + " " + ArmCommandCodec.format(command);
        }
    }

    /** An arm switches to another source: {@code follow SOURCE}. */
    record Follow(String source) implements ClientMessage {
        @Override
        public String line() {
            return "follow " + source;
        }
    }

    /** Starts recording a source: {@code record start SOURCE [NAME]}. */
    record RecordStart(String source, String recording) implements ClientMessage {
        @Override
        public String line() {
            return "record start " + source + (recording == null ? "" : " " + recording);
        }
    }

    /** Stops recording a source: {@code record stop SOURCE}. */
    record RecordStop(String source) implements ClientMessage {
        @Override
        public String line() {
            return "record stop " + source;
        }
    }

    /** Plays a recording to an arm at its original timing: {@code replay NAME ARM}. */
    record Replay(String recording, String arm) implements ClientMessage {
        @Override
        public String line() {
            return "replay " + recording + " " + arm;
        }
    }

    /**
     * A controller halts one arm: {@code stop ARM}. The server cancels any replay to it and routes
     * nothing to it until {@link Resume}; the arm client freezes its servos.
     */
    record Stop(String arm) implements ClientMessage {
        @Override
        public String line() {
            return "stop " + arm;
        }
    }

    /** A controller lets a stopped arm follow its source again: {@code resume ARM}. */
    record Resume(String arm) implements ClientMessage {
        @Override
        public String line() {
            return "resume " + arm;
        }
    }

    /** A keep-alive; answered {@code pong}. */
    record Ping() implements ClientMessage {
        @Override
        public String line() {
            return "ping";
        }
    }

    /** Asks for the client table. */
    record Status() implements ClientMessage {
        @Override
        public String line() {
            return "status";
        }
    }

    /** Asks for the list of recordings. */
    record Recordings() implements ClientMessage {
        @Override
        public String line() {
            return "recordings";
        }
    }

    /** Ends the session politely. */
    record Bye() implements ClientMessage {
        @Override
        public String line() {
            return "bye";
        }
    }
}
