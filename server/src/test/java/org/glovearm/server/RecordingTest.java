package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.recording.RecordingStore;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

@Timeout(30)
class RecordingTest {
    @TempDir
    Path dir;

    private static void roundTrip(LineClient c) throws Exception {
        c.send("ping");
        assertEquals("pong", c.read());
    }

    @Test
    void recordsAsItGoesListsAndReplaysToAnArmAtTheOriginalTiming() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            ctl.send("record start glove-1 wave");
            assertEquals("ok record wave", ctl.read());
            ctl.send("record start glove-1 again");
            assertTrue(ctl.read().startsWith("error:20 "), "one recording per source");
            for (int i = 0; i < 5; i++) {
                glove.send("(" + (i * 10) + ",90,90)");
                // The pong says the server has stamped the line; the next one is sent 60 ms
                // later, so consecutive arrival stamps are at least 60 ms apart however the
                // machine is loaded.
                roundTrip(glove);
                Thread.sleep(60);
            }
            Path file = dir.resolve("recordings/wave.rec");
            List<String> whileRecording = Files.readAllLines(file, StandardCharsets.US_ASCII);
            assertEquals(6, whileRecording.size(), "every line is on disk before the recording stops");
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

    @Test
    void replayAndRecordRefuseWhatDoesNotExistOrIsMalformed() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
            ctl.send("replay nothing arm-1");
            assertTrue(ctl.read().startsWith("error:15 no recording named nothing"));
            Files.writeString(dir.resolve("recordings/bad.rec"),
                    "# glovearm recording v=1 source=g\n0 (1,2,3)\n10 (1,2,\n");
            ctl.send("replay bad arm-1");
            String reply = ctl.read();
            assertTrue(reply.startsWith("error:15 bad: line 3"), reply);
            Files.writeString(dir.resolve("recordings/back.rec"),
                    "# glovearm recording v=1 source=g\n50 (1,2,3)\n10 (1,2,3)\n");
            ctl.send("replay back arm-1");
            assertTrue(ctl.read().contains("goes back in time"));
            ctl.send("replay bad arm-9");
            assertTrue(ctl.read().startsWith("error:15 no arm named arm-9"));
            ctl.send("record stop glove-1");
            assertTrue(ctl.read().startsWith("error:15 "));
            ctl.send("recordings");
            assertEquals("begin recordings 0", ctl.read(), "unreadable recordings are not listed");
            assertEquals("end recordings", ctl.read());
            assertEquals(null, arm.poll(100), "nothing reached the arm");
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
