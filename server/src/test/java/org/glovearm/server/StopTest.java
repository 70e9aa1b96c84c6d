// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code stop ARM} / {@code resume ARM}: the arm is detached from every stream until resumed.
 *
 * <p>Real time: the server runs on loopback sockets with its own threads on the real clock, so
 * the waits here poll for what those threads do; their bounds only catch a hang.
 */
@Timeout(30)
class StopTest {
    @TempDir
    Path dir;

    private static void roundTrip(LineClient c) throws Exception {
        c.send("ping");
        assertEquals("pong", c.read());
    }

    private static ClientStatus row(GloveServer server, String name) {
        return server.status().stream().filter(r -> r.name().equals(name)).findFirst().orElseThrow();
    }

    @Test
    void stopDetachesTheArmFromItsSourceAndFromControllerSendsUntilResume() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient other = LineClient.hello(server, Role.ARM, "arm-2", "glove-1");
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            glove.send("(10,20,30)");
            assertEquals("cmd glove-1 (10,20,30)", arm.read());
            assertEquals("cmd glove-1 (10,20,30)", other.read());

            ctl.send("stop arm-1");
            assertEquals("ok stop arm-1", ctl.read());
            assertEquals("stop", arm.read());
            assertTrue(row(server, "arm-1").stopped(), "status shows the arm stopped");
            assertTrue(!row(server, "arm-2").stopped());

            for (int i = 0; i < 5; i++) {
                glove.send("(" + (40 + i) + ",50,60)");
            }
            roundTrip(glove);
            assertEquals("cmd glove-1 (44,50,60)", lastOf(other, "cmd glove-1 (44,50,60)"),
                    "the other arm keeps following");
            ctl.send("send arm-1 (1,2,3)");
            assertTrue(ctl.read().startsWith("error:22 arm-1 is stopped"), "a send to a stopped arm is refused");
            assertNull(arm.poll(300), "a stopped arm receives nothing");

            ctl.send("resume arm-1");
            assertEquals("ok resume arm-1", ctl.read());
            assertEquals("resume", arm.read());
            assertEquals("cmd glove-1 (44,50,60)", arm.read(), "resume gives the source's latest at once");
            assertTrue(!row(server, "arm-1").stopped());
            glove.send("(7,8,9)");
            assertEquals("cmd glove-1 (7,8,9)", arm.read());
            ctl.send("send arm-1 (1,2,3)");
            assertEquals("cmd panel (1,2,3)", arm.read());
        }
    }

    /** Reads lines until {@code want} (at most a few); returns the last read. */
    private static String lastOf(LineClient c, String want) throws Exception {
        String line = null;
        for (int i = 0; i < 10 && !want.equals(line); i++) {
            line = c.read();
        }
        return line;
    }

    @Test
    void stopCancelsARunningReplayMidWay() throws Exception {
        Path recordings = Files.createDirectories(dir.resolve("recordings"));
        StringBuilder rec = new StringBuilder("# glovearm recording v=1 source=glove-1\n");
        for (int i = 0; i < 40; i++) {
            rec.append(i * 50).append(" (").append(i).append(",90,90)\n");
        }
        Files.writeString(recordings.resolve("slow.rec"), rec, StandardCharsets.US_ASCII);
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null)) {
            ctl.send("replay slow arm-1");
            assertTrue(ctl.read().startsWith("ok replay slow arm-1 lines=40"));
            // The arm's outbox keeps the latest value: a starved machine may skip a step.
            int lastStep = step(arm.read());
            lastStep = Math.max(lastStep, step(arm.read())); // two steps: the replay is running
            ctl.send("stop arm-1");
            assertEquals("ok stop arm-1", ctl.read());
            for (String line = arm.read(); !line.equals("stop"); line = arm.read()) {
                lastStep = step(line); // a step already written before the stop took effect
            }
            assertTrue(lastStep < 39, "the stop cut the replay short: its last step was " + lastStep);
            assertNull(arm.poll(400), "no replay step after the stop");

            ctl.send("resume arm-1");
            assertEquals("ok resume arm-1", ctl.read());
            assertEquals("resume", arm.read());
            assertNull(arm.poll(300), "the cancelled replay does not come back on resume");
            ctl.send("stop arm-1");
            assertEquals("ok stop arm-1", ctl.read());
            ctl.send("replay slow arm-1");
            assertTrue(ctl.read().startsWith("error:22 "), "no replay to a stopped arm");
        }
    }

    @Test
    void aStoppedArmThatReconnectsStaysStopped() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1")) {
                ctl.send("stop arm-1");
                assertEquals("ok stop arm-1", ctl.read());
                assertEquals("stop", arm.read());
            }
            RoutingTest.awaitGone(server, "arm-1");
            glove.send("(5,5,5)");
            roundTrip(glove);
            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1")) {
                assertEquals("stop", arm.read(), "told at once that it is still stopped");
                glove.send("(6,6,6)");
                roundTrip(glove);
                assertNull(arm.poll(300));
                ctl.send("resume arm-1");
                assertEquals("ok resume arm-1", ctl.read());
                assertEquals("resume", arm.read());
                assertEquals("cmd glove-1 (6,6,6)", arm.read());
            }
            RoutingTest.awaitGone(server, "arm-1");
            ctl.send("resume arm-1");
            assertTrue(ctl.read().startsWith("error:15 "), "nothing to resume: neither connected nor stopped");
        }
    }

    @Test
    void observersSeeEveryCommandAnArmIsSentAndItsStopState() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            glove.send("(10,20,30)");
            assertEquals("cmd glove-1 (10,20,30)", observer.read());
            assertEquals("arm arm-1 glove-1 (10,20,30)", observer.read());
            ctl.send("send arm-1 (1,2,3)");
            assertEquals("arm arm-1 panel (1,2,3)", observer.read());
            ctl.send("stop arm-1");
            assertEquals("ok stop arm-1", ctl.read());
            assertEquals("arm arm-1 stopped", observer.read());
            glove.send("(11,21,31)");
            assertEquals("cmd glove-1 (11,21,31)", observer.read(), "the source line still reaches observers");
            assertNull(observer.poll(200), "but no arm line: the stopped arm was sent nothing");
            try (LineClient late = LineClient.hello(server, Role.OBSERVER, "tablet", null)) {
                List<String> first = List.of(late.read(), late.read());
                assertTrue(first.contains("arm arm-1 stopped") && first.contains("cmd glove-1 (11,21,31)"),
                        "a late observer learns the stop at once: " + first);
            }
            ctl.send("resume arm-1");
            assertEquals("ok resume arm-1", ctl.read());
            assertEquals("arm arm-1 running", observer.read());
            List<String> armGot = List.of(arm.read(), arm.read(), arm.read(), arm.read(), arm.read());
            assertEquals(List.of("cmd glove-1 (10,20,30)", "cmd panel (1,2,3)", "stop", "resume",
                    "cmd glove-1 (11,21,31)"), armGot, "what the observer saw is what the arm got");
            assertEquals("arm arm-1 glove-1 (11,21,31)", observer.read(), "the resume's catch-up line too");
        }
    }

    @Test
    void onlyAControllerStopsAndUnknownOrMalformedTargetsAreRefused() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null)) {
            for (LineClient notAllowed : List.of(arm, observer, glove)) {
                notAllowed.send("stop arm-1");
                assertTrue(notAllowed.read().startsWith("error:14 "));
                notAllowed.send("resume arm-1");
                assertTrue(notAllowed.read().startsWith("error:14 "));
            }
            assertTrue(!row(server, "arm-1").stopped());
            ctl.send("stop arm-9");
            assertTrue(ctl.read().startsWith("error:15 "));
            ctl.send("stop glove-1");
            assertTrue(ctl.read().startsWith("error:15 "), "a source is not an arm");
            ctl.send("resume arm-9");
            assertTrue(ctl.read().startsWith("error:15 "));
            for (String bad : List.of("stop", "stop arm-1 now", "stop  arm-1", "resume a/b", "stop " + "x".repeat(49))) {
                ctl.send(bad);
                assertTrue(ctl.read().startsWith("error:1 "), bad);
            }
            glove.send("(1,1,1)");
            assertEquals("cmd glove-1 (1,1,1)", arm.read(), "refused stops stopped nothing");
        }
    }

    /** The step number of a replayed line {@code cmd slow (N,90,90)}. */
    private static int step(String line) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("cmd slow \\(([0-9]+),90,90\\)").matcher(line);
        assertTrue(m.matches(), "a replay step: " + line);
        return Integer.parseInt(m.group(1));
    }
}
