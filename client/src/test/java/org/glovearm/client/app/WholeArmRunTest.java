// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.link.PtyPair;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 15 end to end, in-process: a replay of the committed pinch and roll videos with
 * {@code --servos 5} drives the wrist and the claw of a twin board on a real pty, and the trace
 * gains roll_deg, grip, w_deg, g_deg; {@code --mapping cartesian} runs; the default trace keeps
 * its columns.
 */
class WholeArmRunTest {
    private static final Path ROOT = Path.of(System.getProperty("glovearm.repo.root", ".."));

    @TempDir
    Path dir;

    private static String video(String name) {
        return ROOT.resolve("test-videos/" + name + ".avi").toString();
    }

    @Test
    void aPinchClosesTheClawAndOpensItAgainAndTheTraceSaysSo() throws Exception {
        Path trace = dir.resolve("pinch.csv");
        try (PtyPair pty = new PtyPair(dir)) {
            SimulatedArm board = new SimulatedArm(System::currentTimeMillis);
            pty.serve(board);
            // At the video's own rate, not --fast: the serial link keeps only the newest command, so
            // a replay faster than the board answers may supersede the pinch's few closed-claw
            // frames before one reaches the board (seen under load), which a camera never does.
            ClientMainTest.Outcome o = ClientMainTest.run("run", "--video", video("pinch_320x240"),
                    "--warmup-frames", "0", "--quiet", "--serial", pty.a.toString(), "--servos", "5", "--trace",
                    trace.toString());
            assertEquals(0, o.status(), o.err());
            assertEquals(0, board.errors());
            assertTrue(board.received().stream().anyMatch(r -> r.command().gDeg() == 30), "claw never closed");
        }
        List<String> rows = Files.readAllLines(trace);
        assertTrue(rows.get(0).endsWith(",roll_deg,grip,w_deg,g_deg"), rows.get(0));
        String claw = "";
        int measured = 0;
        for (String row : rows.subList(1, rows.size())) {
            String[] f = row.split(",", -1);
            int n = f.length;
            if (f[9].equals("ok")) {
                assertTrue(!f[n - 4].isEmpty() && !f[n - 3].isEmpty(), "an ok frame without roll and grip: " + row);
                measured++;
            }
            if (!f[n - 1].isEmpty() && !claw.endsWith(f[n - 1])) {
                claw += (claw.isEmpty() ? "" : ">") + f[n - 1];
            }
        }
        assertEquals(60, measured);
        // Open at the start, closed by the pinch, open again as the hand opens: once each.
        assertEquals("90>30>90", claw);
    }

    @Test
    void aRollTurnsTheWrist() throws IOException {
        Path trace = dir.resolve("roll.csv");
        ClientMainTest.Outcome o = ClientMainTest.run("run", "--video", video("roll_320x240"), "--fast",
                "--warmup-frames", "0", "--quiet", "--servos", "5", "--trace", trace.toString());
        assertEquals(0, o.status(), o.err());
        int minWrist = 180;
        int maxWrist = 0;
        for (String row : Files.readAllLines(trace).subList(1, 61)) {
            String[] f = row.split(",", -1);
            if (!f[f.length - 2].isEmpty()) {
                minWrist = Math.min(minWrist, Integer.parseInt(f[f.length - 2]));
                maxWrist = Math.max(maxWrist, Integer.parseInt(f[f.length - 2]));
            }
        }
        assertTrue(maxWrist - minWrist > 60, "wrist " + minWrist + ".." + maxWrist);
    }

    @Test
    void cartesianMappingRunsAndTheDefaultTraceKeepsItsColumns() throws IOException {
        Path trace = dir.resolve("cartesian.csv");
        ClientMainTest.Outcome o = ClientMainTest.run("run", "--video", video("circle_640x480_ambient"), "--fast",
                "--warmup-frames", "0", "--mapping", "cartesian", "--trace", trace.toString());
        assertEquals(0, o.status(), o.err());
        assertTrue(o.out().contains("(90,90,90)"), o.out());
        String header = Files.readAllLines(trace).get(0);
        assertTrue(header.startsWith(TraceWriter.HEADER) && !header.contains("roll_deg"), header);
        ClientMainTest.Outcome bad = ClientMainTest.run("run", "--video", video("rest_640x480"), "--fast",
                "--warmup-frames", "0", "--quiet", "--mapping", "polar");
        assertEquals(2, bad.status(), bad.err());
        assertTrue(bad.err().contains("control.mapping") && bad.err().contains("cartesian"), bad.err());
        Path rules = dir.resolve("r.fcl");
        Files.writeString(rules, "FUNCTION_BLOCK x END_FUNCTION_BLOCK");
        ClientMainTest.Outcome both = ClientMainTest.run("run", "--video", video("rest_640x480"), "--fast",
                "--warmup-frames", "0", "--quiet", "--mapping", "cartesian", "--rules", rules.toString());
        assertEquals(2, both.status(), both.err());
        assertTrue(both.err().contains("leave one of them out"), both.err());
    }
}
