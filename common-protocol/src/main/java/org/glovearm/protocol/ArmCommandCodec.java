// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import java.nio.charset.StandardCharsets;

/**
 * Encodes and decodes the {@code (x,y,z)} line and its five-servo extension {@code (x,y,z,w,g)}.
 * The grammar (docs/protocol.md):
 *
 * <pre>
 * command = "(" angle "," angle "," angle [ "," angle "," angle ] ")"   ; then LF, or CR LF
 * angle   = 1*3DIGIT                                                  ; value 0..180
 * </pre>
 *
 * No spaces, no signs, nothing after {@code ")"}. The longest command is 21 characters,
 * {@code (180,180,180,180,180)}. The decoder works on one line with its terminator already
 * removed, as a {@link LineFramer} delivers it; it never throws anything but
 * {@link ProtocolException}.
 */
public final class ArmCommandCodec {
    /** Characters in the longest valid command, without its terminator. */
    public static final int MAX_COMMAND_CHARS = 21;

    private ArmCommandCodec() {
    }

    /** The text of a command without terminator. */
    public static String format(ArmCommand command) {
        String xyz = "(" + command.xDeg() + "," + command.yDeg() + "," + command.zDeg();
        return command.setsWristAndClaw() ? xyz + "," + command.wDeg() + "," + command.gDeg() + ")" : xyz + ")";
    }

    /** The bytes sent on a link: the text and a single LF. */
    public static byte[] encodeLine(ArmCommand command) {
        return (format(command) + "\n").getBytes(StandardCharsets.US_ASCII);
    }

    /**
     * Decodes one line (without its LF; a trailing CR is tolerated).
     *
     * @throws ProtocolException {@link ErrorCode#LINE_TOO_LONG} for more than 21 characters,
     *     {@link ErrorCode#ANGLE_OUT_OF_RANGE} for an angle above 180, otherwise
     *     {@link ErrorCode#BAD_SYNTAX}
     */
    public static ArmCommand parse(CharSequence line) throws ProtocolException {
        int end = line.length();
        if (end > 0 && line.charAt(end - 1) == '\r') {
            end--;
        }
        if (end > MAX_COMMAND_CHARS) {
            throw new ProtocolException(ErrorCode.LINE_TOO_LONG,
                    end + " characters, at most " + MAX_COMMAND_CHARS);
        }
        Cursor cursor = new Cursor(line, end);
        cursor.expect('(');
        int x = cursor.angle("x");
        cursor.expect(',');
        int y = cursor.angle("y");
        cursor.expect(',');
        int z = cursor.angle("z");
        int w = ArmCommand.UNSET;
        int g = ArmCommand.UNSET;
        // The first failing element decides the code, left to right, as in firmware/parser.c.
        if (cursor.pos < end && line.charAt(cursor.pos) == ',') {
            cursor.pos++;
            w = cursor.angle("w");
            cursor.expect(',');
            g = cursor.angle("g");
        }
        cursor.expect(')');
        if (cursor.pos != end) {
            throw new ProtocolException(ErrorCode.BAD_SYNTAX,
                    "unexpected " + describe(line.charAt(cursor.pos)) + " at column " + (cursor.pos + 1));
        }
        return new ArmCommand(x, y, z, w, g);
    }

    private static String describe(char c) {
        return c >= 0x20 && c < 0x7f ? "'" + c + "'" : String.format("byte 0x%02x", (int) c);
    }

    /** A read position over the line; columns in messages count from 1. */
    private static final class Cursor {
        private final CharSequence text;
        private final int end;
        private int pos;

        Cursor(CharSequence text, int end) {
            this.text = text;
            this.end = end;
        }

        void expect(char wanted) throws ProtocolException {
            if (pos >= end) {
                throw new ProtocolException(ErrorCode.BAD_SYNTAX,
                        "line ends where '" + wanted + "' was expected (column " + (pos + 1) + ")");
            }
            char c = text.charAt(pos);
            if (c != wanted) {
                throw new ProtocolException(ErrorCode.BAD_SYNTAX,
                        "expected '" + wanted + "' at column " + (pos + 1) + ", found " + describe(c));
            }
            pos++;
        }

        int angle(String axis) throws ProtocolException {
            int start = pos;
            int value = 0;
            while (pos < end && pos - start < 4) {
                char c = text.charAt(pos);
                if (c < '0' || c > '9') {
                    break;
                }
                value = value * 10 + (c - '0');
                pos++;
            }
            int digits = pos - start;
            if (digits == 0) {
                String found = pos < end ? describe(text.charAt(pos)) : "end of line";
                throw new ProtocolException(ErrorCode.BAD_SYNTAX,
                        axis + " angle expected at column " + (start + 1) + ", found " + found);
            }
            if (digits > 3) {
                throw new ProtocolException(ErrorCode.BAD_SYNTAX,
                        axis + " angle has more than 3 digits at column " + (start + 1));
            }
            if (value > ArmCommand.MAX_DEG) {
                throw new ProtocolException(ErrorCode.ANGLE_OUT_OF_RANGE,
                        axis + " angle " + value + " above " + ArmCommand.MAX_DEG);
            }
            return value;
        }
    }
}
