// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

class SimulatedArmTest {
    private final SimulatedArm arm = new SimulatedArm(() -> 42);
    private final ByteArrayOutputStream replies = new ByteArrayOutputStream();

    private String feed(String text) throws IOException {
        replies.reset();
        byte[] b = text.getBytes(StandardCharsets.ISO_8859_1);
        arm.receive(b, 0, b.length, replies);
        return replies.toString(StandardCharsets.US_ASCII);
    }

    @Test
    void noPoseBeforeTheFirstValidCommand() throws IOException {
        assertNull(arm.pose());
        assertEquals("error:1\n", feed("hello\n"));
        assertNull(arm.pose());
    }

    @Test
    void answersEveryLineAndMovesOnlyOnValidOnes() throws IOException {
        assertEquals("ok\n", feed("(10,20,30)\n"));
        assertEquals("error:2\n", feed("(181,20,30)\n"));
        assertEquals("error:1\n", feed("(1,2)\n"));
        assertEquals("error:3\n", feed("(" + "1".repeat(100) + "\n"));
        assertEquals(new ArmCommand(10, 20, 30), arm.pose());
        assertEquals(1, arm.received().size());
        assertEquals(42, arm.received().get(0).tMs());
        assertEquals(3, arm.errors());
    }

    @Test
    void splitAndJoinedWritesAreAnsweredLineByLine() throws IOException {
        assertEquals("", feed("(1,"));
        assertEquals("ok\n", feed("2,3)\n(4,"));
        assertEquals("ok\nok\n", feed("5,6)\r\n(7,8,9)\n"));
        assertEquals(new ArmCommand(7, 8, 9), arm.pose());
    }

    @Test
    void hostileBytesNeverMoveTheArm() throws IOException {
        feed("(90,90,90)\n");
        byte[] junk = new byte[100_000];
        new java.util.Random(3).nextBytes(junk);
        arm.receive(junk, 0, junk.length, replies);
        feed("\n");
        ArmCommand pose = arm.pose();
        // Random bytes can contain a valid line only by a vanishingly small chance; the arm then
        // holds a valid command. A ctrl-x among them resets the board, which then has no pose.
        // Either way nothing outside the grammar is ever applied.
        if (pose != null) {
            assertEquals(pose, arm.received().get(arm.received().size() - 1).command());
        }
    }
}
