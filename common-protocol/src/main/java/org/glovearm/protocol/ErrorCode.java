// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

/**
 * The one table of reply codes, {@code error:N} on the serial line.
 *
 * <p>The firmware's {@code firmware/codes.h} holds the same numbers; a test in
 * {@code common-protocol} reads that header and fails when the two drift apart. Numbers are
 * never reused: a retired code keeps its slot.
 */
public enum ErrorCode {
    /** The line does not match the grammar of any command (docs/protocol.md). */
    BAD_SYNTAX(1, "line does not match the grammar"),
    /** An angle lies outside 0..180 degrees, or outside the channel's configured limits. */
    ANGLE_OUT_OF_RANGE(2, "angle out of range"),
    /** The line is longer than the hard limit; it was discarded up to its newline. */
    LINE_TOO_LONG(3, "line too long"),
    /** A well-formed line names a command or setting that does not exist. */
    UNKNOWN_COMMAND(4, "unknown command or setting"),
    /** A setting's value is outside what the setting allows; nothing was stored. */
    BAD_SETTING_VALUE(5, "setting value rejected"),
    /** A motion line arrived after the real-time stop byte {@code !}; {@code ~} resumes. */
    STOPPED(6, "motion refused while stopped"),
    /** The device's receive buffer overflowed (the host sent too far ahead); the line was lost. */
    RX_OVERFLOW(7, "receive buffer overflowed");

    private final int code;
    private final String description;

    ErrorCode(int code, String description) {
        this.code = code;
        this.description = description;
    }

    /** The number sent on the wire after {@code error:}. */
    public int code() {
        return code;
    }

    public String description() {
        return description;
    }

    /** The reply line, without its terminator, e.g. {@code error:1}. */
    public String replyLine() {
        return "error:" + code;
    }

    /**
     * Looks a wire number up.
     *
     * @throws IllegalArgumentException when no code has that number
     */
    public static ErrorCode ofCode(int code) {
        for (ErrorCode c : values()) {
            if (c.code == code) {
                return c;
            }
        }
        throw new IllegalArgumentException("unknown error code " + code);
    }
}
