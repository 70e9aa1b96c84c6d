// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real firmware in simavr, driven line by line over its pty: replies, pulse widths measured in
 * emulated time, check mode, stop, settings and the command timeout. The emulator runs ten times
 * faster than real time, so a second of board time costs 0.1 s here.
 *
 * <p>Real time on purpose: the firmware runs in simavr, a process of its own, behind a real pty.
 */
class EmulatedFirmwareTest {
    static final double TOLERANCE_US = 3.0;
    static final double SPEED = 10;
    static final Duration WAIT = Duration.ofSeconds(5);

    @TempDir
    Path dir;
    private EmulatedBoard board;
    private BoardConsole console;

    /** The width the default settings give an angle: 544..2400 us over 0..180 degrees. */
    static double expectedUs(int deg) {
        return 544 + (2400 - 544) * deg / 180.0;
    }

    @BeforeEach
    void start() throws Exception {
        board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), SPEED);
        console = new BoardConsole(board.link());
        // Slow tests must not trip the 1 s command timeout (0.1 s of wall time at this speed).
        assertEquals("ok", console.command("$0=0"));
    }

    @AfterEach
    void stop() throws Exception {
        console.close();
        board.close();
    }

    /** Waits until all five channels pulse at {@code deg}; channels not given at 90 (wrist, claw). */
    private void awaitPose(int... deg) throws InterruptedException {
        for (int ch = 0; ch < 5; ch++) {
            board.awaitWidth(ch, expectedUs(ch < deg.length ? deg[ch] : 90), TOLERANCE_US, WAIT);
        }
    }

    private static String randomCommandLine(Random random) {
        ArmCommand c = new ArmCommand(random.nextInt(181), random.nextInt(181), random.nextInt(181));
        return (random.nextBoolean() ? c.withWristAndClaw(random.nextInt(181), random.nextInt(181)) : c).toString();
    }

    @Test
    void noPulsesUntilTheFirstCommandThenMeasuredWidthsMatch() throws Exception {
        assertEquals("ok", console.command("$2=1000")); // fast slew: each step settles in 0.2 s
        Thread.sleep(100); // 1 s of board time with no command
        assertEquals(List.of(), board.pulsesSince(0), "no pulse before the first command");
        int[][] poses = {{90, 45, 180}, {0, 180, 0}, {180, 0, 90}, {33, 127, 61}, {1, 179, 2}};
        for (int[] pose : poses) {
            assertEquals("ok", console.command("(" + pose[0] + "," + pose[1] + "," + pose[2] + ")"));
            awaitPose(pose[0], pose[1], pose[2]); // wrist and claw at their safe angle
        }
        assertEquals("ok", console.command("$P4=10")); // the claw alone
        board.awaitWidth(4, expectedUs(10), TOLERANCE_US, WAIT);
        board.awaitWidth(0, expectedUs(1), TOLERANCE_US, WAIT);
    }

    /** The five-angle line on the board: every pin measured, and (x,y,z) after it leaves w and g. */
    @Test
    void theFiveAngleLineDrivesAllFivePinsAndTheThreeAngleLineLeavesWristAndClaw() throws Exception {
        assertEquals("ok", console.command("$2=1000"));
        int[][] poses = {{90, 45, 180, 0, 180}, {0, 180, 0, 180, 0}, {33, 127, 61, 17, 151}, {1, 179, 2, 178, 3}};
        for (int[] pose : poses) {
            ArmCommand command = new ArmCommand(pose[0], pose[1], pose[2], pose[3], pose[4]);
            assertEquals("ok", console.command(command.toString()));
            awaitPose(pose);
        }
        assertEquals("ok", console.command("(180,180,180,180,180)")); // the longest line, 21 characters
        awaitPose(180, 180, 180, 180, 180);
        assertEquals("ok", console.command("(10,20,30)"));
        awaitPose(10, 20, 30, 180, 180);
        console.send("?");
        assertEquals("<run|A:10,20,30,180,180|C:0>", console.awaitLineStartingWith("<", 2_000));
        // Same slew limit on the wrist as on the base: 180 degrees at 1000 deg/s in about 0.18 s.
        long mark = board.mark();
        assertEquals("ok", console.command("(10,20,30,0,180)"));
        awaitPose(10, 20, 30, 0, 180);
        List<EmulatedBoard.Pulse> ramp = board.pulsesSince(mark).stream().filter(p -> p.channel() == 3).toList();
        long tookUs = ramp.get(ramp.size() - 1).tUs() - ramp.get(0).tUs();
        assertTrue(ramp.size() >= 8 && tookUs > 140_000 && tookUs < 220_000,
                ramp.size() + " wrist widths over " + tookUs + " us of board time");
        assertEquals("ok", console.command("$43=150")); // the wrist's upper limit
        assertEquals("error:2", console.command("(10,20,30,151,180)"));
        assertEquals("error:1", console.command("(10,20,30,40)"));
        awaitPose(10, 20, 30, 0, 180);
    }

    /** Timer1 ticks per microsecond: the firmware counts CPU cycles (16 MHz, clk/1). */
    static final int TICKS_PER_US = 16;

    /**
     * The width the firmware computes for a channel at {@code posCdeg} hundredths of a degree with
     * the default 544..2400 us, in us: motion_pulse_ticks, rounded to the nearest timer tick.
     */
    static double exactWidthUs(int posCdeg) {
        long span = (2400 - 544) * (long) TICKS_PER_US;
        return (544 * TICKS_PER_US + (span * posCdeg + 9_000) / 18_000) / (double) TICKS_PER_US;
    }

    /**
     * docs/protocol.md promises widths exact to the timer tick (each edge timed by the timer, not
     * by when an interrupt ran). All five channels ramp over 0..180 degrees at the default slew,
     * 3.6 degrees a frame, so every pulse of the ramp has a new width and is measured: each one
     * must be, to the CPU cycle, the width the firmware computed for one of the ramp's 51 steps.
     */
    @Test
    void everyMeasuredWidthIsExactToTheTimerTick() throws Exception {
        assertEquals("ok", console.command("(0,0,0,0,0)"));
        awaitPose(0, 0, 0, 0, 0);
        List<Double> steps = new ArrayList<>();
        for (int k = 0; k <= 50; k++) {
            steps.add(exactWidthUs(k * 360));
        }
        long mark = board.mark();
        assertEquals("ok", console.command("(180,180,180,180,180)"));
        awaitPose(180, 180, 180, 180, 180);
        List<EmulatedBoard.Pulse> ramp = board.pulsesSince(mark);
        assertTrue(ramp.size() >= 5 * 40, "every channel ramped in many measured steps: " + ramp.size());
        List<EmulatedBoard.Pulse> off = ramp.stream()
                .filter(p -> steps.stream().noneMatch(w -> Math.abs(w - p.widthUs()) < 0.001)).toList();
        assertEquals(List.of(), off, "widths off the exact tick (exact: 544.000, " + steps.get(1) + ", ...)");
        assertEquals(544.0, exactWidthUs(0));
        assertEquals(2400.0, exactWidthUs(18_000));
    }

    @Test
    void slewRateLimitsHowFastTheWidthChanges() throws Exception {
        assertEquals("ok", console.command("(0,90,90)"));
        awaitPose(0, 90, 90);
        long mark = board.mark();
        assertEquals("ok", console.command("(180,90,90)")); // 180 deg at the default 180 deg/s
        awaitPose(180, 90, 90);
        List<EmulatedBoard.Pulse> ramp = board.pulsesSince(mark).stream().filter(p -> p.channel() == 0).toList();
        long tookUs = ramp.get(ramp.size() - 1).tUs() - ramp.get(0).tUs();
        assertTrue(ramp.size() >= 40, "a ramp of many frames, not a jump: " + ramp.size());
        assertTrue(tookUs > 900_000 && tookUs < 1_100_000, "180 degrees took " + tookUs + " us of board time");
    }

    @Test
    void malformedLinesGetTheCodecsErrorAndLeaveThePulsesUnchanged() throws Exception {
        assertEquals("ok", console.command("(10,20,30)"));
        awaitPose(10, 20, 30);
        long mark = board.mark();
        String[] bad = {"", "(1,2)", "(1,2,3", "(181,0,0)", "(0,999,0)", "( 1,2,3)", "(1,2,3)x",
            "(1234,1,1)", "(-1,2,3)", "(1,2,3)\r\r", "(180,180,180)0", "x".repeat(200), "\u0000\u00ff",
            "(1,2,3);(4,5,6)", "(1,2,3,4)", "(1,2,3,4,5,6)", "(1,2,3,181,5)", "(1,2,3,4,999)", "(1,2,3,,5)",
            "(180,180,180,180,180)0", "(1,2,3,4,5)\r\r"};
        for (String line : bad) {
            assertEquals(codecVerdict(line), console.command(line), "reply to " + printable(line));
        }
        assertEquals("ok", console.command("$C")); // check mode: answered, never moved
        assertEquals("ok", console.command("(170,170,170)"));
        assertEquals("ok", console.command("(170,170,170,170,170)"));
        assertEquals("error:2", console.command("(170,170,171)x".substring(0, 13).replace("(170", "(190")));
        console.send("?");
        assertEquals("<run|A:10,20,30,90,90|C:1>", console.awaitLineStartingWith("<", 2_000));
        assertEquals("ok", console.command("$C"));
        Thread.sleep(100); // 1 s of board time: any change would have been measured
        // Any rejected or checked line applied would move a channel by 9 degrees (93 us) or more.
        double[] poseUs = {expectedUs(10), expectedUs(20), expectedUs(30), expectedUs(90), expectedUs(90)};
        List<EmulatedBoard.Pulse> moved = board.pulsesAwayFrom(mark, poseUs, TOLERANCE_US);
        assertEquals(List.of(), moved, "pulses moved after rejected or checked lines");
        awaitPose(10, 20, 30);
    }

    @Test
    void everyLineGetsTheSameVerdictAsTheHostCodec() throws Exception {
        Random random = new Random(5);
        String alphabet = "0123456789(),(),,0189\r x-";
        for (int i = 0; i < 300; i++) {
            String line = random.nextInt(3) == 0 ? randomCommandLine(random)
                    : mutate(random.nextBoolean()
                            ? "(" + random.nextInt(200) + "," + random.nextInt(200) + "," + random.nextInt(1000) + ")"
                            : "(" + random.nextInt(200) + "," + random.nextInt(200) + "," + random.nextInt(200) + ","
                                    + random.nextInt(200) + "," + random.nextInt(1000) + ")",
                            alphabet, random);
            assertEquals(codecVerdict(line), console.command(line), "reply to " + printable(line));
        }
    }

    @Test
    void stopFreezesAndRefusesMotionUntilResume() throws Exception {
        assertEquals("ok", console.command("$2=30")); // slow: 6 s of board time for 180 degrees
        assertEquals("ok", console.command("(0,0,0)"));
        awaitPose(0, 0, 0);
        assertEquals("ok", console.command("(180,180,180)"));
        board.awaitWidth(0, expectedUs(90), expectedUs(80) - expectedUs(0), WAIT); // under way, 10..170
        console.send("!");
        assertEquals("error:6", console.command("(90,90,90)"));
        console.send("?");
        String status = console.awaitLineStartingWith("<", 2_000);
        assertTrue(status.startsWith("<stop|A:"), status);
        double frozenUs = board.widthUs(0);
        assertTrue(frozenUs > expectedUs(10) && frozenUs < expectedUs(170), "froze mid-way: " + frozenUs);
        Thread.sleep(100);
        assertEquals(frozenUs, board.widthUs(0), 1.0);
        console.send("~");
        assertEquals("ok", console.command("(90,90,90)"));
        awaitPose(90, 90, 90);
    }

    @Test
    void settingsAreValidatedAndSurviveAResetAndARestart() throws Exception {
        assertEquals("error:5", console.command("$10=300"));
        assertEquals("error:5", console.command("$40=80")); // below the safe angle
        assertEquals("error:4", console.command("$99=1"));
        assertEquals("error:4", console.command("$Q"));
        assertEquals("ok", console.command("$21=2000"));
        assertEquals("ok", console.command("$31=20"));
        console.send("\u0018"); // soft reset through the hardware watchdog
        assertEquals("glovearm 0.1.0 reset:soft", console.awaitLineStartingWith("glovearm", 2_000));
        List<String> listing = new ArrayList<>();
        assertEquals("ok", console.command("$$", listing));
        assertTrue(listing.contains("$21=2000") && listing.contains("$31=20") && listing.contains("$0=0"),
                listing.toString());
        assertEquals(28, listing.size());
        assertEquals("error:2", console.command("(90,10,90)")); // below the new shoulder limit
        assertEquals("ok", console.command("$RST"));
        listing.clear();
        assertEquals("ok", console.command("$$", listing)); // no watchdog reset while storing
        assertEquals(SimulatedArmDefaults.listing(), listing);
        assertEquals("ok", console.command("$21=2000"));
        console.close();
        board.stop();
        board = new EmulatedBoard(dir.resolve("arm"), dir.resolve("eeprom.bin"), SPEED);
        console = new BoardConsole(board.link());
        listing.clear();
        assertEquals("ok", console.command("$$", listing));
        assertTrue(listing.contains("$21=2000"), listing.toString());
        assertEquals("ok", console.command("(90,90,90)"));
        board.awaitWidth(1, 544 + (2000 - 544) / 2.0, TOLERANCE_US, WAIT);
    }

    @Test
    void aHostThatSendsTooFarAheadGetsErrorSevenAndTheBoardCarriesOn() throws Exception {
        // The 28-line listing blocks the main loop for about 250 ms on its transmit buffer while
        // 30 more lines (330 bytes) arrive: the 128-byte receive buffer overflows.
        console.send("$$\n" + "(10,20,30)\n".repeat(30));
        console.send("?"); // answered at once: its report marks where the burst was taken in
        List<String> replies = new ArrayList<>();
        String line;
        while (!(line = console.nextLine(3_000)).startsWith("<")) {
            if (!line.startsWith("$")) {
                replies.add(line);
            }
        }
        Thread.sleep(200);
        console.send("?");
        console.awaitLineStartingWith("<run|A:10,20,30,", 2_000);
        assertTrue(replies.contains("error:7"), replies.toString());
        assertTrue(replies.stream().allMatch(r -> r.equals("ok") || r.equals("error:7")), replies.toString());
        assertEquals("ok", console.command("(40,50,60)"));
        awaitPose(40, 50, 60);
    }

    @Test
    void silenceMovesTheArmToTheSafePoseAndSaysSo() throws Exception {
        assertEquals("ok", console.command("$0=300"));
        assertEquals("ok", console.command("$50=45"));
        assertEquals("ok", console.command("$2=1000"));
        assertEquals("ok", console.command("(120,30,150)"));
        awaitPose(120, 30, 150);
        long mark = board.mark();
        long commandUs = board.lastEventUs();
        assertEquals("[MSG:timeout: safe pose]", console.awaitLineStartingWith("[MSG:", 2_000));
        awaitPose(45, 90, 90);
        long firstMoveUs = board.pulsesSince(mark).get(0).tUs();
        assertTrue(firstMoveUs - commandUs >= 250_000, "moved after " + (firstMoveUs - commandUs) + " us");
        console.send("?");
        assertTrue(console.awaitLineStartingWith("<", 2_000).startsWith("<timeout|A:45,90,90"));
        assertEquals("ok", console.command("(60,60,60)")); // a valid command takes over again
        awaitPose(60, 60, 60);
    }

    @Test
    void holdModeKeepsThePoseAfterSilence() throws Exception {
        assertEquals("ok", console.command("$0=200"));
        assertEquals("ok", console.command("$1=0"));
        assertEquals("ok", console.command("(20,40,60)"));
        awaitPose(20, 40, 60);
        long mark = board.mark();
        assertEquals("[MSG:timeout: hold]", console.awaitLineStartingWith("[MSG:", 2_000));
        Thread.sleep(50);
        assertEquals(List.of(), board.pulsesSince(mark));
    }

    static String codecVerdict(String line) {
        try {
            ArmCommandCodec.parse(line);
            return "ok";
        } catch (ProtocolException e) {
            return e.code().replyLine();
        }
    }

    private static String mutate(String line, String alphabet, Random random) {
        StringBuilder b = new StringBuilder(line);
        for (int m = random.nextInt(3); m >= 0; m--) {
            int at = random.nextInt(b.length() + 1);
            char c = alphabet.charAt(random.nextInt(alphabet.length()));
            switch (random.nextInt(3)) {
                case 0 -> b.insert(at, c);
                case 1 -> { if (at < b.length()) b.setCharAt(at, c); }
                default -> { if (at < b.length()) b.deleteCharAt(at); }
            }
        }
        return b.toString();
    }

    private static String printable(String line) {
        return line.chars().mapToObj(c -> c >= 0x20 && c < 0x7f ? String.valueOf((char) c) : String.format("\\x%02x", c))
                .reduce("", String::concat);
    }
}
