// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/** The firmware's protocol as the twin speaks it: the same cases the emulator tests run on the board. */
class SimulatedArmProtocolTest {
    private final AtomicLong nowMs = new AtomicLong(1_000);
    private final SimulatedArm arm = new SimulatedArm(nowMs::get);
    private final ByteArrayOutputStream replies = new ByteArrayOutputStream();

    private String feed(String text) throws IOException {
        replies.reset();
        byte[] b = text.getBytes(StandardCharsets.ISO_8859_1);
        arm.receive(b, 0, b.length, replies);
        return replies.toString(StandardCharsets.US_ASCII);
    }

    private String advance(long ms) throws IOException {
        replies.reset();
        nowMs.addAndGet(ms);
        arm.advance(replies);
        return replies.toString(StandardCharsets.US_ASCII);
    }

    @Test
    void bannerOnResetAndNoPulsesUntilTheFirstCommand() throws IOException {
        arm.reset("power", replies);
        assertEquals("glovearm 0.1.0 reset:power\n", replies.toString(StandardCharsets.US_ASCII));
        assertEquals(0, arm.pulseWidthUs(0));
        assertEquals("ok\n", feed("(0,180,90)\n"));
        assertEquals(544, arm.pulseWidthUs(0), 1e-9);
        assertEquals(2400, arm.pulseWidthUs(1), 1e-9);
        assertEquals(1472, arm.pulseWidthUs(4), 1e-9); // claw at its safe angle
        assertEquals("glovearm 0.1.0 reset:soft\n", feed("\u0018"));
        assertNull(arm.pose());
        assertEquals(0, arm.pulseWidthUs(0));
    }

    @Test
    void statusByteIsAnsweredAtOnceEvenInsideALine() throws IOException {
        assertEquals("<off|A:0,0,0,0,0|C:0>\n", feed("?"));
        assertEquals("ok\n", feed("(10,20,30)\n"));
        assertEquals("<run|A:10,20,30,90,90|C:0>\n", feed("(1,?"));
        assertEquals("ok\n", feed("2,3)\n"));
    }

    @Test
    void slewRateLimitsTheMove() throws IOException {
        feed("(0,0,0)\n");
        feed("(180,0,0)\n");
        advance(500); // 180 deg/s
        assertEquals(544 + 1856 / 2.0, arm.pulseWidthUs(0), 1e-6);
        advance(600);
        assertEquals(2400, arm.pulseWidthUs(0), 1e-6);
    }

    @Test
    void checkModeAnswersWithoutMoving() throws IOException {
        feed("(10,20,30)\n");
        assertEquals("ok\n", feed("$C\n"));
        assertTrue(arm.checkMode());
        assertEquals("ok\nerror:2\n", feed("(100,100,100)\n(181,0,0)\n"));
        assertEquals(new ArmCommand(10, 20, 30), arm.pose());
        assertEquals("ok\n", feed("$C\n"));
        assertFalse(arm.checkMode());
    }

    @Test
    void stopRefusesMotionUntilResume() throws IOException {
        feed("(10,20,30)\n");
        assertEquals("error:6\n", feed("!(50,50,50)\n"));
        assertEquals(SimulatedArm.State.STOP, arm.state());
        assertEquals("ok\n", feed("~(50,50,50)\n"));
    }

    @Test
    void stopBeforeTheFirstCommandHoldsWithoutPulses() throws IOException {
        assertEquals("<stop|A:0,0,0,0,0|C:0>\n", feed("!?"));
        assertEquals("error:6\nerror:6\n", feed("(10,20,30)\n$P4=30\n"));
        assertEquals(0, arm.pulseWidthUs(0));
        assertNull(arm.pose());
        advance(100);
        assertEquals(0, arm.pulseWidthUs(0));
        assertEquals("<off|A:0,0,0,0,0|C:0>\n", feed("~?"));
        assertEquals("ok\n", feed("(10,20,30)\n"));
        assertEquals(544 + 1856 / 18.0, arm.pulseWidthUs(0), 1e-6); // the first command, no slew
    }

    @Test
    void settingsAreValidatedLikeTheFirmwares() throws IOException {
        assertEquals("error:5\n", feed("$10=300\n"));
        assertEquals("error:5\n", feed("$40=80\n"));
        assertEquals("error:5\n", feed("$0=70000\n"));
        assertEquals("error:4\n", feed("$99=1\n"));
        assertEquals("error:4\n", feed("$Q\n"));
        assertEquals("error:1\n", feed("$123=1\n"));
        assertEquals("error:4\n", feed("$P7=1\n"));
        assertEquals("error:2\n", feed("$P7=181\n"));
        assertEquals("error:1\n", feed("$P7=181x\n")); // the grammar before the angle
        assertEquals("ok\n", feed("$31=20\n"));
        assertEquals("error:2\n", feed("(90,10,90)\n"));
        String listing = feed("$$\n");
        assertTrue(listing.startsWith("$0=1000\n$1=1\n$2=180\n$10=544\n"), listing);
        assertTrue(listing.contains("$31=20\n") && listing.endsWith("$54=90\nok\n"), listing);
        feed("\u0018");
        assertEquals(20, arm.setting(31), "settings survive a reset");
        assertEquals("ok\n", feed("$RST\n"));
        assertEquals(0, arm.setting(31));
    }

    @Test
    void silenceTimesOutToTheSafePoseAndReportsOnce() throws IOException {
        feed("$50=45\n");
        feed("$2=1000\n");
        feed("(120,30,150)\n");
        assertEquals("", advance(999));
        assertEquals("[MSG:timeout: safe pose]\n", advance(1));
        assertEquals("", advance(500));
        assertEquals(544 + 1856 / 4.0, arm.pulseWidthUs(0), 1e-6);
        assertEquals(SimulatedArm.State.TIMEOUT, arm.state());
        assertEquals("ok\n", feed("(1,2,3)\n"));
        assertEquals(SimulatedArm.State.RUN, arm.state());
    }

    @Test
    void linesLongerThanTheFirmwaresLimitAreRefused() throws IOException {
        assertEquals("ok\n", feed("(180,180,180)\r\n"));
        assertEquals("ok\n", feed("(180,180,180,180,180)\r\n"));
        assertEquals("error:1\n", feed("(180,180,180)0\n"));
        assertEquals("error:3\n", feed("(180,180,180,180,180)0\n"));
        assertEquals("error:3\n", feed("$" + "1".repeat(21) + "\n"));
    }

    /** firmware/test/unit_tests.c, test_motion_five_angle_move: the same line on the twin. */
    @Test
    void theFiveAngleLineDrivesWristAndClawUnderTheSameSlewLimit() throws IOException {
        assertEquals("ok\n", feed("(10,20,30,0,180)\n"));
        assertEquals(new ArmCommand(10, 20, 30, 0, 180), arm.pose());
        assertEquals("<run|A:10,20,30,0,180|C:0>\n", feed("?")); // the first command: no slew
        assertEquals(544, arm.pulseWidthUs(3), 1e-9);
        assertEquals(2400, arm.pulseWidthUs(4), 1e-9);
        assertEquals("ok\n", feed("(10,20,30,180,0)\n"));
        advance(500); // 180 deg/s, as every channel
        assertEquals(544 + 1856 / 2.0, arm.pulseWidthUs(3), 1e-6);
        assertEquals(544 + 1856 / 2.0, arm.pulseWidthUs(4), 1e-6);
        assertEquals("ok\n", feed("(90,90,90)\n")); // leaves the wrist and the claw where they go
        advance(600);
        assertEquals("<run|A:90,90,90,180,0|C:0>\n", feed("?"));
        assertEquals("ok\n", feed("$44=100\n"));
        assertEquals("error:2\n", feed("(1,2,3,4,101)\n")); // the claw's limit refuses the whole line
        assertEquals("error:1\nerror:1\nerror:2\n", feed("(1,2,3,4)\n(1,2,3,4,5,6)\n(1,2,3,181,x)\n"));
        assertEquals(new ArmCommand(90, 90, 90), arm.pose());
        assertEquals("ok\n", feed("$C\n"));
        assertEquals("ok\n", feed("(1,2,3,4,5)\n")); // check mode: answered, not moved
        assertEquals("<run|A:90,90,90,180,0|C:1>\n", feed("?"));
    }

    /** firmware/test/unit_tests.c: one CR before the LF is dropped, a second one is part of the line. */
    @Test
    void onlyOneCarriageReturnBeforeTheLineFeedIsIgnored() throws IOException {
        assertEquals("ok\n", feed("(1,2,3)\r\n"));
        assertEquals("error:1\n", feed("(1,2,3)\r\r\n"));
        assertEquals("error:2\n", feed("(181,2,3)\r\r\n")); // left to right, as the board
        assertEquals("error:1\n", feed("(18,180,180)\r\r\n"));
        assertEquals(new ArmCommand(1, 2, 3), arm.pose());
    }
}
