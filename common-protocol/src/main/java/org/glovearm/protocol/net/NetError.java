// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import org.glovearm.protocol.ErrorCode;

/**
 * The error table of the TCP protocol, sent as {@code error:N detail}. Codes 1..4 are the serial
 * line's ({@link ErrorCode}): they take their number and words from it, the one source of both
 * (3 is the line cap: 21 characters there, 256 bytes here). Codes from 10 on belong to the
 * server. Numbers are never reused.
 */
public enum NetError {
    BAD_SYNTAX(ErrorCode.BAD_SYNTAX),
    ANGLE_OUT_OF_RANGE(ErrorCode.ANGLE_OUT_OF_RANGE),
    LINE_TOO_LONG(ErrorCode.LINE_TOO_LONG),
    UNKNOWN_COMMAND(ErrorCode.UNKNOWN_COMMAND),
    UNSUPPORTED_VERSION(10, "protocol version not supported"),
    HANDSHAKE_REQUIRED(11, "hello expected first"),
    AUTH_FAILED(12, "token refused"),
    NAME_IN_USE(13, "client name in use"),
    NOT_PERMITTED(14, "not permitted for this role"),
    UNKNOWN_TARGET(15, "no such client or recording"),
    SERVER_FULL(16, "connection limit reached"),
    IDLE_TIMEOUT(17, "idle timeout"),
    TOO_MANY_ERRORS(18, "too many bad lines"),
    SHUTTING_DOWN(19, "server shutting down"),
    RECORDING_FAILED(20, "recording or replay failed"),
    TOO_SLOW(21, "client does not read its replies"),
    ARM_STOPPED(22, "arm is stopped; a controller sends 'resume ARM'");

    private final int code;
    private final String description;
    /** The serial line's code this one is, or null for the server's own. */
    private final ErrorCode serial;

    NetError(ErrorCode serial) {
        this.code = serial.code();
        this.description = serial.description();
        this.serial = serial;
    }

    NetError(int code, String description) {
        this.code = code;
        this.description = description;
        this.serial = null;
    }

    public int code() {
        return code;
    }

    public String description() {
        return description;
    }

    /**
     * The serial code's TCP twin, the same number and words; a serial code with no twin (a
     * setting's value, stop, the receive ring: the board's own) is a {@link #BAD_SYNTAX} here.
     */
    public static NetError of(ErrorCode serial) {
        for (NetError e : values()) {
            if (e.serial == serial) {
                return e;
            }
        }
        return BAD_SYNTAX;
    }

    /** Looks a wire number up; {@code null} when no code has it. */
    public static NetError ofCode(int code) {
        for (NetError e : values()) {
            if (e.code == code) {
                return e;
            }
        }
        return null;
    }
}
