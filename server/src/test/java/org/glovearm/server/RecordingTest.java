// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.recording.RecordingStore;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Recording, listing and replay end to end on loopback sockets. The replay is checked on real
 * time because the server's replay thread runs on it; waits for the recording thread poll.
 */
@Timeout(30)
class RecordingTest {
    @TempDir
    Path dir;

    private static List<String> lines(Path file) {
        try {
            return Files.readAllLines(file, StandardCharsets.US_ASCII);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private static void roundTrip(LineClient c) throws Exception {
        c.send("ping");
        assertEquals("pong", c.read());
    }

    @Test
    void recordsAsItGoesListsAndReplaysToAnArmAtTheOriginalTiming() throws Exception {
        // The server's clock runs with the wall's but the test moves it on 60 ms between the
        // glove's lines instead of sleeping; the replay below then runs on real time.
        AtomicLong aheadNanos = new AtomicLong();
        ServerConfig config = ServerTestSupport.config(dir)
                .clocks(() -> System.nanoTime() + aheadNanos.get(), java.time.Clock.systemUTC()).build();
        try (GloveServer server = GloveServer.start(config);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            ctl.send("record start glove-1 wave");
            assertEquals("ok record wave", ctl.read());
            ctl.send("record start glove-1 again");
            assertTrue(ctl.read().startsWith("error:20 "), "one recording per source");
            for (int i = 0; i < 5; i++) {
                glove.send("(" + (i * 10) + ",90,90)");
                // The pong says the server has stamped the line; the next one is stamped after
                // the clock moved on 60 ms, so consecutive stamps are at least 60 ms apart
                // however the machine is loaded.
                roundTrip(glove);
                aheadNanos.addAndGet(TimeUnit.MILLISECONDS.toNanos(60));
            }
            Path file = dir.resolve("recordings/wave.rec");
            // The recording thread writes behind the routing and flushes when it has caught up:
            // every line is on disk soon after it was routed, before the recording stops.
            ServerTestSupport.await(() -> lines(file).size() == 6, "every line on disk while recording");
            List<String> whileRecording = lines(file);
            assertEquals("# glovearm recording v=1 source=glove-1", whileRecording.get(0));
            assertEquals("0 (0,90,90)", whileRecording.get(1));

            ctl.send("record stop glove-1");
            assertEquals("ok record-stop wave lines=5", ctl.read());
            glove.send("(99,99,99)");
            roundTrip(glove);
            assertEquals(6, Files.readAllLines(file).size(), "nothing recorded after stop");

            long durationMs = Long.parseLong(whileRecording.get(5).split(" ")[0]);
            // Offsets are arrival times at the server, each stamped before its pong and 60 ms
            // before the next line was sent: four steps of at least 60 ms, no slack needed.
            assertTrue(durationMs >= 4 * 60, "offsets follow the sending: " + whileRecording);
            ctl.send("recordings");
            assertEquals("begin recordings 1", ctl.read());
            assertEquals("recording name=wave lines=5 duration_ms=" + durationMs, ctl.read());
            assertEquals("end recordings", ctl.read());

            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
                long t0 = System.nanoTime();
                ctl.send("replay wave arm-1");
                assertEquals("ok replay wave arm-1 lines=5 duration_ms=" + durationMs, ctl.read());
                // Each arm's outbox keeps the latest value: on a starved machine a step may be
                // replaced by the next before it is written, but the order holds and the last
                // step always arrives.
                List<String> steps = new java.util.ArrayList<>();
                for (int i = 0; i < 5; i++) {
                    steps.add("cmd wave (" + (i * 10) + ",90,90)");
                }
                int next = 0;
                for (String line = arm.read(); ; line = arm.read()) {
                    int at = steps.subList(next, 5).indexOf(line);
                    assertTrue(at >= 0, line + " is not a later step of " + steps);
                    next += at + 1;
                    if (next == 5) {
                        break;
                    }
                }
                long elapsedMs = (System.nanoTime() - t0) / 1_000_000;
                assertTrue(elapsedMs >= durationMs, "a replay never runs ahead of the recording: " + elapsedMs);
            }
        }
    }

    /**
     * A recording keeps what it got, three or five angles, line by line; and a recording made
     * before the five-servo line (three angles only, the same v=1 header) still replays.
     */
    @Test
    void aRecordingKeepsThreeAndFiveAngleLinesAndAnOldOneStillReplays() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            ctl.send("record start glove-1 mixed");
            assertEquals("ok record mixed", ctl.read());
            List<String> sent = List.of("(10,20,30)", "(10,20,30,40,50)", "(11,20,30)", "(12,20,30,0,180)");
            for (String line : sent) {
                glove.send(line);
                roundTrip(glove);
                Thread.sleep(30);
            }
            ctl.send("record stop glove-1");
            assertEquals("ok record-stop mixed lines=4", ctl.read());
            List<String> file = Files.readAllLines(dir.resolve("recordings/mixed.rec"), StandardCharsets.US_ASCII);
            assertEquals(sent, file.subList(1, 5).stream().map(l -> l.substring(l.indexOf(' ') + 1)).toList());

            Files.writeString(dir.resolve("recordings/old.rec"),
                    "# glovearm recording v=1 source=glove-0\n0 (1,2,3)\n40 (4,5,6)\n80 (7,8,9)\n");
            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
                ctl.send("replay old arm-1");
                assertEquals("ok replay old arm-1 lines=3 duration_ms=80", ctl.read());
                assertEquals("cmd old (7,8,9)", lastStep(arm, "cmd old (7,8,9)"));
                ctl.send("replay mixed arm-1");
                assertTrue(ctl.read().startsWith("ok replay mixed arm-1 lines=4 "));
                assertEquals("cmd mixed (12,20,30,0,180)", lastStep(arm, "cmd mixed (12,20,30,0,180)"));
                // With the arm still connected: the arm is checked before the file is read, and
                // an arm that had just left would race the refusal this checks.
                Files.writeString(dir.resolve("recordings/four.rec"),
                        "# glovearm recording v=1 source=g\n0 (1,2,3,4,5)\n10 (1,2,3,4)\n");
                ctl.send("replay four arm-1");
                assertEquals("ok replay four arm-1 lines=1 duration_ms=0 damaged=1 first_bad=3 problem=malformed",
                        ctl.read(), "the malformed line is skipped, the good one plays");
                assertEquals("cmd four (1,2,3,4,5)", lastStep(arm, "cmd four (1,2,3,4,5)"));
            }
        }
    }

    /** Reads the arm's lines up to {@code last}; a replay's earlier steps may be superseded. */
    private static String lastStep(LineClient arm, String last) throws Exception {
        for (String line = arm.read(); ; line = arm.read()) {
            assertTrue(line != null && line.startsWith("cmd "), "a replayed step: " + line);
            if (line.equals(last)) {
                return line;
            }
        }
    }

    @Test
    void replayAndRecordRefuseWhatDoesNotExist() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
            ctl.send("replay nothing arm-1");
            assertTrue(ctl.read().startsWith("error:15 no recording named nothing"));
            Files.writeString(dir.resolve("recordings/junk.rec"), "not a recording\n0 (1,2,3)\n");
            ctl.send("replay junk arm-1");
            assertEquals("error:15 junk: line 1 is not a glovearm recording header", ctl.read());
            ctl.send("replay junk arm-9");
            assertTrue(ctl.read().startsWith("error:15 no arm named arm-9"));
            ctl.send("record stop glove-1");
            assertTrue(ctl.read().startsWith("error:15 "));
            assertEquals(null, arm.poll(100), "nothing reached the arm");
        }
    }

    /**
     * A torn last line (power lost mid-write), a byte that is not ASCII, a malformed line and one
     * going back in time each cost only their line: the rest replays, and the listing shows every
     * file, the damaged ones with their good lines and the first problem.
     */
    @Test
    void aDamagedLineIsSkippedAndTheRestReplaysAndIsListed() throws Exception {
        String header = "# glovearm recording v=1 source=g\n";
        Files.createDirectories(dir.resolve("recordings"));
        Files.writeString(dir.resolve("recordings/torn.rec"), header + "0 (1,2,3)\n10 (4,5,6)\n20 (7,8,");
        byte[] notAscii = (header + "0 (1,2,3)\n10 (4,5,6)\n20 (7,8,9)\n").getBytes(StandardCharsets.US_ASCII);
        notAscii[header.length() + "0 (1,2,3)\n10 (4".length()] = (byte) 0xC3;
        Files.write(dir.resolve("recordings/bytes.rec"), notAscii);
        Files.writeString(dir.resolve("recordings/back.rec"), header + "50 (1,2,3)\n10 (1,2,3)\n60 (3,2,1)\n");
        Files.writeString(dir.resolve("recordings/fine.rec"), header + "0 (1,2,3)\n");
        Files.writeString(dir.resolve("recordings/junk.rec"), "\u0000\u0001 not a recording");
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
            ctl.send("replay torn arm-1");
            assertEquals("ok replay torn arm-1 lines=2 duration_ms=10 damaged=1 first_bad=4 problem=torn", ctl.read());
            assertEquals("cmd torn (4,5,6)", lastStep(arm, "cmd torn (4,5,6)"));
            ctl.send("replay bytes arm-1");
            assertEquals("ok replay bytes arm-1 lines=2 duration_ms=20 damaged=1 first_bad=3 problem=not_ascii",
                    ctl.read());
            assertEquals("cmd bytes (7,8,9)", lastStep(arm, "cmd bytes (7,8,9)"));
            ctl.send("replay back arm-1");
            assertEquals("ok replay back arm-1 lines=2 duration_ms=60 damaged=1 first_bad=3 problem=back_in_time",
                    ctl.read());
            assertEquals("cmd back (3,2,1)", lastStep(arm, "cmd back (3,2,1)"));
            ctl.send("recordings");
            assertEquals("begin recordings 5", ctl.read(), "every file is listed");
            assertEquals("recording name=back lines=2 duration_ms=60 damaged=1 first_bad=3 problem=back_in_time",
                    ctl.read());
            assertEquals("recording name=bytes lines=2 duration_ms=20 damaged=1 first_bad=3 problem=not_ascii",
                    ctl.read());
            assertEquals("recording name=fine lines=1 duration_ms=0", ctl.read());
            assertEquals("recording name=junk lines=0 duration_ms=0 damaged=1 first_bad=1 problem=no_header", ctl.read());
            assertEquals("recording name=torn lines=2 duration_ms=10 damaged=1 first_bad=4 problem=torn", ctl.read());
            assertEquals("end recordings", ctl.read());
        }
    }

    @Test
    void aDefaultNameCarriesTheSourceAndTheStartTime() throws Exception {
        assertEquals("glove-1-20261213-081500-250",
                RecordingStore.defaultName("glove-1", java.time.Instant.parse("2026-12-13T08:15:00.250Z")));
        String longSource = "s".repeat(48);
        String name = RecordingStore.defaultName(longSource, java.time.Instant.EPOCH);
        assertEquals(48, name.length());
        assertTrue(org.glovearm.protocol.net.NetCodec.isValidName(name));
    }
}
