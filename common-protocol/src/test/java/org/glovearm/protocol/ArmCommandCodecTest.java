// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class ArmCommandCodecTest {

    @Test
    void encodesThePapersFormatWithOneLf() {
        byte[] bytes = ArmCommandCodec.encodeLine(new ArmCommand(90, 0, 180));
        assertArrayEquals("(90,0,180)\n".getBytes(StandardCharsets.US_ASCII), bytes);
    }

    @Test
    void encodesTheFiveAngleLineOnlyWhenWristAndClawAreSet() {
        assertArrayEquals("(90,0,180,45,7)\n".getBytes(StandardCharsets.US_ASCII),
                ArmCommandCodec.encodeLine(new ArmCommand(90, 0, 180, 45, 7)));
        assertEquals("(1,2,3)", new ArmCommand(1, 2, 3).toString());
        assertEquals(ArmCommandCodec.MAX_COMMAND_CHARS, new ArmCommand(180, 180, 180, 180, 180).toString().length());
    }

    @Test
    void fiveAngleCommandsRoundTrip() throws ProtocolException {
        for (int w = 0; w <= 180; w += 13) {
            for (int g : new int[] {0, 1, 9, 10, 99, 100, 179, 180}) {
                ArmCommand c = new ArmCommand(180 - w, 90, g, w, g);
                assertEquals(c, ArmCommandCodec.parse(ArmCommandCodec.format(c)));
            }
        }
    }

    @Test
    void everyCommandRoundTrips() throws ProtocolException {
        for (int x = 0; x <= 180; x += 7) {
            for (int y = 0; y <= 180; y += 11) {
                for (int z : new int[] {0, 1, 9, 10, 99, 100, 179, 180}) {
                    ArmCommand c = new ArmCommand(x, y, z);
                    assertEquals(c, ArmCommandCodec.parse(ArmCommandCodec.format(c)));
                }
            }
        }
    }

    @ParameterizedTest
    @CsvSource({"'(0,0,0)',0,0,0", "'(180,180,180)',180,180,180", "'(007,90,1)',7,90,1",
        "'(1,2,3)\r',1,2,3"})
    void parsesValidLines(String line, int x, int y, int z) throws ProtocolException {
        ArmCommand c = ArmCommandCodec.parse(line);
        assertEquals(new ArmCommand(x, y, z), c);
        assertEquals(3, c.servoCount());
    }

    @ParameterizedTest
    @CsvSource({"'(0,0,0,0,0)',0,0,0,0,0", "'(180,180,180,180,180)',180,180,180,180,180",
        "'(007,90,1,000,09)',7,90,1,0,9", "'(1,2,3,4,5)\r',1,2,3,4,5"})
    void parsesValidFiveAngleLines(String line, int x, int y, int z, int w, int g) throws ProtocolException {
        ArmCommand c = ArmCommandCodec.parse(line);
        assertEquals(new ArmCommand(x, y, z, w, g), c);
        assertEquals(5, c.servoCount());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "(", "()", "(1,2)", "(1,2,3", "1,2,3)", "(1,,3)", "( 1,2,3)",
        "(1,2,3) ", "(-1,2,3)", "(+1,2,3)", "(1.5,2,3)", "(a,2,3)", "[1,2,3]", "(1;2;3)",
        "(1,2,3,4)", "(1234,2,3)", "(1,2,3)x", "\u0000\u0000", "(1,2,\u00ff)", "(0x1,2,3)",
        "(1,2,3,4,)", "(1,2,3,,5)", "(1,2,3,4,5", "(1,2,3,4,5,6)", "(1,2,3,4,5))", "(1,2,3,4;5)",
        "(1,2,3,4,5) ", "(1,2,3,-4,5)", "(1,2,3,4,1800)", "(180,180,180,180,180,1)", "(1,2,3,)"})
    void rejectsMalformedLinesAsBadSyntaxOrTooLong(String line) {
        ProtocolException e = assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse(line));
        // Each malformed line is typed: syntax, or length when it cannot be a command at all.
        if (line.length() > ArmCommandCodec.MAX_COMMAND_CHARS) {
            assertEquals(ErrorCode.LINE_TOO_LONG, e.code());
        } else {
            assertEquals(ErrorCode.BAD_SYNTAX, e.code(), e.getMessage());
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"(181,0,0)", "(0,999,0)", "(0,0,200)", "(0,0,0,181,0)", "(0,0,0,0,999)",
        "(181,0,0,0,x)"})
    void rejectsAnglesAbove180(String line) {
        ProtocolException e = assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse(line));
        assertEquals(ErrorCode.ANGLE_OUT_OF_RANGE, e.code());
    }

    @Test
    void rejectsOverlongLinesBeforeLookingInside() {
        ProtocolException e = assertThrows(ProtocolException.class,
                () -> ArmCommandCodec.parse("(180,180,180,180,1800)"));
        assertEquals(ErrorCode.LINE_TOO_LONG, e.code());
        String huge = "(" + "9".repeat(100_000) + ",1,1)";
        assertEquals(ErrorCode.LINE_TOO_LONG,
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse(huge)).code());
    }

    @Test
    void errorMessagesNameTheColumn() {
        ProtocolException e = assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2;3)"));
        assertEquals("line does not match the grammar: expected ',' at column 5, found ';'", e.getMessage());
        e = assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2,3,4)"));
        assertEquals("line does not match the grammar: expected ',' at column 9, found ')'", e.getMessage());
        e = assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2,3,4,5,6)"));
        assertEquals("line does not match the grammar: expected ')' at column 11, found ','", e.getMessage());
    }

    @Test
    void everyErrorMessageNamesTheColumnWhereTheLineWentWrong() {
        // Columns count from 1, as an editor's do.
        assertEquals("line does not match the grammar: line ends where ',' was expected (column 3)",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1")).getMessage());
        assertEquals("line does not match the grammar: x angle expected at column 2, found ','",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(,2,3)")).getMessage());
        assertEquals("line does not match the grammar: z angle expected at column 6, found end of line",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2,")).getMessage());
        assertEquals("line does not match the grammar: y angle has more than 3 digits at column 4",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,0001,3)")).getMessage());
        // A space is a printable character and is shown as one; a control byte by its number.
        assertEquals("line does not match the grammar: unexpected ' ' at column 8",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2,3) ")).getMessage());
        assertEquals("line does not match the grammar: unexpected byte 0x7f at column 8",
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse("(1,2,3)\u007f")).getMessage());
    }

    @Test
    void everyAxisIsRangeChecked() {
        for (int axis = 0; axis < 3; axis++) {
            int[] angles = {90, 90, 90};
            angles[axis] = 181;
            IllegalArgumentException high = assertThrows(IllegalArgumentException.class,
                    () -> new ArmCommand(angles[0], angles[1], angles[2]));
            assertEquals("xyz".charAt(axis) + " angle 181 outside 0..180", high.getMessage());
            angles[axis] = -1;
            assertThrows(IllegalArgumentException.class, () -> new ArmCommand(angles[0], angles[1], angles[2]));
        }
    }

    @Test
    void aCommandPrintsAsItsWireText() {
        assertEquals("(90,45,180)", new ArmCommand(90, 45, 180).toString());
    }

    @Test
    void commandRefusesAnglesOutsideRangeAndClampedRounds() {
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(-1, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(0, 181, 0));
        assertEquals(new ArmCommand(0, 180, 91), ArmCommand.clamped(-20.2, 500, 90.5));
        assertThrows(IllegalArgumentException.class, () -> ArmCommand.clamped(Double.NaN, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(0, 0, 0, 181, 0));
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(0, 0, 0, 0, -2));
        // Wrist and claw come together: one unset and the other set is no line of the grammar.
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(0, 0, 0, ArmCommand.UNSET, 5));
        assertThrows(IllegalArgumentException.class, () -> new ArmCommand(0, 0, 0, 5, ArmCommand.UNSET));
        assertEquals(new ArmCommand(0, 180, 91, 0, 180), ArmCommand.clamped(-20.2, 500, 90.5, -1, 181));
    }

    @Test
    void aCommandGainsOrLosesItsWristAndClaw() {
        ArmCommand five = new ArmCommand(10, 20, 30, 40, 50);
        ArmCommand three = new ArmCommand(10, 20, 30);
        assertEquals(five, three.withWristAndClaw(40, 50));
        assertEquals(three, five.threeAngles());
        assertEquals(three, three.threeAngles());
        assertEquals(5, five.servoCount());
        assertThrows(IllegalArgumentException.class, () -> three.withWristAndClaw(181, 0));
    }

    @Test
    void errorCodesAreUniqueAndLookedUpByNumber() {
        for (ErrorCode c : ErrorCode.values()) {
            assertEquals(c, ErrorCode.ofCode(c.code()));
            assertEquals("error:" + c.code(), c.replyLine());
        }
        assertThrows(IllegalArgumentException.class, () -> ErrorCode.ofCode(0));
    }
}
