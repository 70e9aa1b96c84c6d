// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Who receives what: sources, arms following them, observers, late joiners, name changes.
 *
 * <p>Real time: the server runs on loopback sockets with its own threads on the real clock, so
 * the waits here poll for what those threads do; their bounds only catch a hang.
 */
@Timeout(30)
class RoutingTest {
    @TempDir
    Path dir;

    @Test
    void sourceReachesItsArmsAndEveryObserverButNotOtherArms() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm1 = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient arm2 = LineClient.hello(server, Role.ARM, "arm-2", "glove-1");
             LineClient other = LineClient.hello(server, Role.ARM, "arm-3", "glove-2");
             LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            glove.send("(10,20,30)");
            assertEquals("cmd glove-1 (10,20,30)", arm1.read());
            assertEquals("cmd glove-1 (10,20,30)", arm2.read());
            assertEquals("cmd glove-1 (10,20,30)", observer.read());
            assertNull(other.poll(200), "an arm following another source gets nothing");

            other.send("follow glove-1");
            assertEquals("ok follow glove-1", other.read());
            assertEquals("cmd glove-1 (10,20,30)", other.read(), "a new follower gets the source's latest at once");
            glove.send("(11,21,31)");
            assertEquals("cmd glove-1 (11,21,31)", other.read());
        }
    }

    /** The five-servo line is routed as it came, beside the paper's one, and refused as malformed like it. */
    @Test
    void fiveAngleLinesAreRoutedAsTheyCame() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            glove.send("(10,20,30,40,50)");
            assertEquals("cmd glove-1 (10,20,30,40,50)", arm.read());
            assertEquals("cmd glove-1 (10,20,30,40,50)", nextStreamLine(observer, "cmd "));
            assertEquals("arm arm-1 glove-1 (10,20,30,40,50)", nextStreamLine(observer, "arm "));
            glove.send("(11,20,30)");
            assertEquals("cmd glove-1 (11,20,30)", arm.read());
            assertEquals("cmd glove-1 (11,20,30)", nextStreamLine(observer, "cmd "));
            glove.send("(1,2,3,4)");
            assertTrue(glove.read().startsWith("error:1 "), "four angles is no line");
            glove.send("(1,2,3,4,181)");
            assertTrue(glove.read().startsWith("error:2 "), "the claw's angle is checked like the others");
            ctl.send("send arm-1 (180,180,180,180,180)");
            assertEquals("cmd panel (180,180,180,180,180)", arm.read());
            assertEquals("arm arm-1 panel (180,180,180,180,180)", nextStreamLine(observer, "arm arm-1 panel "));
            assertNull(arm.poll(200), "the refused lines reached nobody");
        }
    }

    /** The observer's next line starting with {@code prefix}; its other stream lines are skipped. */
    private static String nextStreamLine(LineClient observer, String prefix) throws Exception {
        for (String line = observer.read(); ; line = observer.read()) {
            assertTrue(line != null && (line.startsWith("cmd ") || line.startsWith("arm ")), "a stream line: " + line);
            if (line.startsWith(prefix)) {
                return line;
            }
        }
    }

    @Test
    void lateJoinersGetEachConnectedSourcesLatestCommandButNotAGoneSourcesOne() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            try (LineClient gone = LineClient.hello(server, Role.SOURCE, "glove-2", null)) {
                gone.send("(2,2,2)");
                gone.send("ping");
                assertEquals("pong", gone.read());
            }
            glove.send("(1,1,1)");
            glove.send("(3,3,3)");
            glove.send("ping");
            assertEquals("pong", glove.read());
            awaitGone(server, "glove-2");
            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
                 LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null)) {
                assertEquals("cmd glove-1 (3,3,3)", arm.read());
                assertEquals("cmd glove-1 (3,3,3)", observer.read());
                assertNull(observer.poll(200), "a disconnected source leaves no latest value");
            }
        }
    }

    static void awaitGone(GloveServer server, String name) throws InterruptedException {
        for (int i = 0; i < 500 && server.status().stream().anyMatch(r -> r.name().equals(name)); i++) {
            Thread.sleep(10);
        }
        assertTrue(server.status().stream().noneMatch(r -> r.name().equals(name)), name + " still listed");
    }

    @Test
    void controllerCommandsOneArmDirectlyAndUnknownArmsAreReported() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null);
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null)) {
            ctl.send("send arm-1 (0,90,180)");
            assertEquals("cmd panel (0,90,180)", arm.read());
            ctl.send("send arm-9 (0,90,180)");
            assertTrue(ctl.read().startsWith("error:15 "));
        }
    }

    @Test
    void rolesMayDoOnlyTheirOwnThings() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            observer.send("(1,2,3)");
            assertTrue(observer.read().startsWith("error:14 "));
            observer.send("send arm-1 (1,2,3)");
            assertTrue(observer.read().startsWith("error:14 "));
            arm.send("(1,2,3)");
            assertTrue(arm.read().startsWith("error:14 "));
            glove.send("follow x");
            assertTrue(glove.read().startsWith("error:14 "));
            glove.send("record start glove-1");
            assertTrue(glove.read().startsWith("error:14 "));
            assertNull(arm.poll(100), "nothing was routed from refused lines");
        }
    }

    @Test
    void statusListsClientsWithCounters() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1");
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            for (int i = 0; i < 5; i++) {
                glove.send("(" + i + ",0,0)");
                assertEquals("cmd glove-1 (" + i + ",0,0)", arm.read());
            }
            glove.send("ping");
            assertEquals("pong", glove.read());
            glove.send("status");
            assertEquals("begin status 2", glove.read());
            String armRow = glove.read();
            String gloveRow = glove.read();
            assertEquals("refused token=0 version=0 syntax=0 name=0 handshake=0 other=0", glove.read());
            assertEquals("end status", glove.read());
            assertTrue(armRow.startsWith("client name=arm-1 role=arm follow=glove-1 in=0 out=5 drops=0 "), armRow);
            assertTrue(gloveRow.startsWith("client name=glove-1 role=source follow=- in=7 out=0 drops=0 "), gloveRow);

            List<ClientStatus> rows = server.status();
            assertEquals(2, rows.size());
            assertEquals(5, rows.get(0).messagesOut());
        }
    }

    @Test
    void byeIsAnsweredAndTheConnectionEnds() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null)) {
            glove.send("bye");
            assertEquals("ok bye", glove.read());
            assertNull(glove.read());
        }
    }

    @Test
    void shutdownTellsClientsAndClosesThem() throws Exception {
        GloveServer server = ServerTestSupport.start(dir);
        try (LineClient observer = LineClient.hello(server, Role.OBSERVER, "phone", null)) {
            server.close();
            assertEquals("error:19 server shutting down", observer.read());
            assertNull(observer.read());
        }
        assertEquals(0, server.openConnections());
    }

    /**
     * The follower index holds an entry only for a source someone follows: an arm following one
     * new name after another, then leaving, leaves the index as it found it.
     */
    @Test
    void theFollowerIndexIsPrunedWhenNoArmFollowsASourceAnyMore() throws Exception {
        try (GloveServer server = ServerTestSupport.start(dir)) {
            int baseline = server.hub().followedSourceCount();
            try (LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "first")) {
                assertEquals(baseline + 1, server.hub().followedSourceCount());
                for (int i = 0; i < 2_000; i++) {
                    arm.send("follow random-" + i);
                    assertEquals("ok follow random-" + i, arm.read());
                }
                assertEquals(baseline + 1, server.hub().followedSourceCount(), "only the source followed now");
            }
            for (int i = 0; i < 500 && server.hub().followedSourceCount() != baseline; i++) {
                Thread.sleep(10);
            }
            assertEquals(baseline, server.hub().followedSourceCount(), "nothing is left once the arm is gone");
        }
    }
}
