package org.glovearm.protocol.net;

import org.glovearm.protocol.ErrorCode;

/**
 * The error table of the TCP protocol, sent as {@code error:N detail}. Codes 1..4 mean what they
 * mean on the serial line (3 is the line cap: 13 characters there, 256 bytes here) ({@link ErrorCode}); codes from 10 on belong to the server. Numbers are
 * never reused.
 */
public enum NetError {
    BAD_SYNTAX(1, "line does not match the grammar"),
    ANGLE_OUT_OF_RANGE(2, "angle out of range"),
    LINE_TOO_LONG(3, "line too long"),
    UNKNOWN_COMMAND(4, "unknown command"),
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

    NetError(int code, String description) {
        this.code = code;
        this.description = description;
    }

    public int code() {
        return code;
    }

    public String description() {
        return description;
    }

    /** The serial code's TCP twin; both tables carry the same number. */
    public static NetError of(ErrorCode serial) {
        switch (serial) {
            case ANGLE_OUT_OF_RANGE:
                return ANGLE_OUT_OF_RANGE;
            case LINE_TOO_LONG:
                return LINE_TOO_LONG;
            case UNKNOWN_COMMAND:
                return UNKNOWN_COMMAND;
            default:
                return BAD_SYNTAX;
        }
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
