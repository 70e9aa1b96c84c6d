// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.concurrent.atomic.AtomicLongArray;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;

/**
 * Counts the connections refused before their welcome (wrong token, unknown role, wrong version,
 * a name taken, no hello in time) and decides which refusals are logged: a token bucket of
 * {@code burst} lines that refills at {@code perSecond}, so a flood of bad hellos costs the log a
 * few lines a second, never the disk. What the bucket holds back is counted and told with the
 * next line that is logged. Time is passed in, so tests step it.
 */
final class Refusals {
    /** The kinds counted in {@code status}. */
    enum Kind {
        TOKEN, VERSION, SYNTAX, NAME, HANDSHAKE, OTHER;

        static Kind of(NetError error) {
            return switch (error) {
                case AUTH_FAILED -> TOKEN;
                case UNSUPPORTED_VERSION -> VERSION;
                case BAD_SYNTAX, UNKNOWN_COMMAND, LINE_TOO_LONG, ANGLE_OUT_OF_RANGE -> SYNTAX;
                case NAME_IN_USE -> NAME;
                case HANDSHAKE_REQUIRED -> HANDSHAKE;
                default -> OTHER;
            };
        }
    }

    private final AtomicLongArray counts = new AtomicLongArray(Kind.values().length);
    private final double burst;
    private final double perNano;
    private double tokens;
    private long lastNanos;
    private boolean started;
    private long suppressed;

    Refusals(int burst, double perSecond) {
        this.burst = burst;
        this.perNano = perSecond / 1e9;
        this.tokens = burst;
    }

    /**
     * Counts a refusal at {@code nowNanos}; returns -1 when it is not to be logged, else how many
     * refusals were held back since the last one logged (0 usually).
     */
    long refuse(NetError error, long nowNanos) {
        counts.incrementAndGet(Kind.of(error).ordinal());
        synchronized (this) {
            if (started) {
                tokens = Math.min(burst, tokens + (nowNanos - lastNanos) * perNano);
            }
            started = true;
            lastNanos = nowNanos;
            if (tokens < 1) {
                suppressed++;
                return -1;
            }
            tokens -= 1;
            long held = suppressed;
            suppressed = 0;
            return held;
        }
    }

    long count(Kind kind) {
        return counts.get(kind.ordinal());
    }

    /** The {@code refused} line of {@code status}. */
    ServerMessage.Refused status() {
        return new ServerMessage.Refused(count(Kind.TOKEN), count(Kind.VERSION), count(Kind.SYNTAX), count(Kind.NAME),
                count(Kind.HANDSHAKE), count(Kind.OTHER));
    }
}
