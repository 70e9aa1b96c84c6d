// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.glovearm.client.link.server.ServerFeedStopTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The arm client's reading of {@code stop} / {@code resume} from a scripted server on loopback:
 * malformed halt lines move nothing and are counted, and a server vanishing right after a stop
 * leaves the arm stopped (a lost connection is no resume).
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(30)
class ServerFeedHaltLinesTest {
    @Test
    void haltLinesBecomeLinkCallsMalformedOnesAreCountedAndAVanishedServerResumesNothing() throws Exception {
        ServerLinkTest.CapturingArm arm = new ServerLinkTest.CapturingArm();
        try (ServerSocket listener = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             ServerFeed feed = ServerFeed.arm(ServerEndpoint.plain("127.0.0.1", listener.getLocalPort(), "arm-1", "t"),
                     "glove-1", arm, new ClientTiming(2_000, 50, 200))) {
            listener.setSoTimeout(10_000);
            try (Socket s = listener.accept()) {
                BufferedReader in = new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII));
                assertTrue(in.readLine().startsWith("hello v=1 role=arm name=arm-1 "));
                OutputStream out = s.getOutputStream();
                out.write(("welcome v=1 name=arm-1 role=arm idle_ms=60000\n"
                        + "cmd glove-1 (1,2,3)\n"
                        + "stop now\n"          // one field too many
                        + "STOP\n"              // verbs are lower case
                        + "stop\n"
                        + "cmd glove-1 (4,5,6)\n" // a line a server in a hurry still had in flight
                        + "resume\n"
                        + "stop\n").getBytes(StandardCharsets.US_ASCII));
                out.flush();
                await(() -> arm.halts.size() == 3, "three halt lines handled");
                assertEquals(2, feed.errors(), "the malformed lines were counted");
            }
            // The server is gone right after its last stop: the arm is not resumed by the loss.
            await(() -> !feed.isConnected(), "feed noticed the server left");
            assertEquals(List.of(true, false, true), arm.halts);
            assertEquals(List.of(new ArmCommand(1, 2, 3), new ArmCommand(4, 5, 6)), arm.got,
                    "commands reach the link in order; dropping them while stopped is the link's job");
        }
    }
}
