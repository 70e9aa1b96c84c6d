// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.glovearm.client.link.server.ServerLinkInlineTest.await;
import static org.glovearm.client.link.server.ServerLinkInlineTest.listener;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.net.ServerSocket;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The arm client on its non-blocking channel against a scripted hostile server: overlong,
 * non-ASCII and malformed lines are counted and skipped, a line split over reads still arrives,
 * and a server vanishing mid-line delivers nothing of that line.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(30)
class ServerFeedHostileLinesTest {
    @Test
    void badLinesAreCountedSplitLinesArriveAndAHalfLineAtTheEndIsDropped() throws Exception {
        ServerLinkTest.CapturingArm arm = new ServerLinkTest.CapturingArm();
        try (ServerSocket l = listener(0);
             ServerFeed feed = ServerFeed.arm(ServerEndpoint.plain("127.0.0.1", l.getLocalPort(), "arm-1", "t"),
                     "glove-1", arm, new ClientTiming(2_000, 50, 200))) {
            try (ServerLinkInlineTest.Peer peer = new ServerLinkInlineTest.Peer(l)
                    .greet("hello v=1 role=arm name=arm-1 ", "welcome v=1 name=arm-1 role=arm idle_ms=60000\n")) {
                await(feed::isConnected, "feed connected");
                peer.write("cmd glove-1 (" + "9".repeat(4_000) + ")\n"); // overlong
                peer.write("cmd gl\u00f6ve-1 (1,1,1)\n");                 // a name that is no ASCII
                peer.write("cmd glove-1 (200,1,1)\n");                   // an angle out of range
                peer.write("cmd glove-1 (1,2,3)\n");
                peer.write("cmd glove-1 (4,");
                Thread.sleep(50);
                peer.write("5,6)\n");
                await(() -> arm.got.size() == 2, "the good commands");
                assertEquals(3, feed.errors(), "the bad lines were counted");
                peer.write("cmd glove-1 (7,8"); // the server dies mid-line
            }
            await(() -> !feed.isConnected(), "feed noticed the server left");
            assertEquals(List.of(new ArmCommand(1, 2, 3), new ArmCommand(4, 5, 6)), arm.got);
        }
    }
}
