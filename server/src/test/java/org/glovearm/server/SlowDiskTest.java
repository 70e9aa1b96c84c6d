// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.recording.StalledStore;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A recording disk that hangs must not delay a single delivery: the hub hands recording I/O to
 * its own thread. The disk here stalls until the test has seen every delivery, so a server that
 * wrote on a routing thread would not deliver at all (the old Hub wrote each recorded line on
 * the selector thread); the delays are measured on the real clock because the server runs on it.
 */
@Timeout(60)
class SlowDiskTest {
    /** Far above a loaded loopback round trip, far below the stall, which lasts until released. */
    private static final long MAX_DELAY_MS = 2_000;

    @TempDir
    Path dir;

    @Test
    void deliveriesToArmsStayOnTimeWhileTheRecordingDiskIsStalled() throws Exception {
        StalledStore disk = new StalledStore(dir);
        try (GloveServer server = GloveServer.start(ServerTestSupport.config(dir).recordings(disk).build());
             LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1")) {
            ctl.send("record start glove-1 stalled");
            assertEquals("ok record stalled", ctl.read());
            ctl.send("recordings"); // a listing waits for the stalled disk too, and holds up nobody
            ServerTestSupport.await(() -> disk.stalledCalls() > 0, "the recording thread stuck on the disk");

            int commands = 50;
            long maxDelayNanos = 0;
            for (int i = 0; i < commands; i++) {
                long sent = System.nanoTime();
                glove.send("(" + i + ",90,90)");
                assertEquals("cmd glove-1 (" + i + ",90,90)", arm.read(), "delivered while the disk is stalled");
                maxDelayNanos = Math.max(maxDelayNanos, System.nanoTime() - sent);
            }
            ctl.send("ping");
            assertEquals("pong", ctl.read(), "the controller's other requests are answered meanwhile");
            long maxDelayMs = TimeUnit.NANOSECONDS.toMillis(maxDelayNanos);
            assertTrue(maxDelayMs < MAX_DELAY_MS, "slowest delivery " + maxDelayMs + " ms");

            disk.release();
            // The listing was queued before the recorded lines, so it finds the file still empty.
            assertEquals("begin recordings 1", ctl.read(), "the listing is answered once the disk is back");
            assertEquals("recording name=stalled lines=0 duration_ms=0", ctl.read());
            assertEquals("end recordings", ctl.read());
            ctl.send("record stop glove-1");
            assertEquals("ok record-stop stalled lines=" + commands, ctl.read(), "no recorded line was lost");
            assertEquals(commands + 1, Files.readAllLines(dir.resolve("recordings/stalled.rec")).size());
        }
    }
}
