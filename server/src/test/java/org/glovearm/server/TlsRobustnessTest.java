// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import javax.net.ssl.SSLSocket;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The TLS transport (threads per connection) under the same kinds of abuse as plain TCP.
 *
 * <p>Real time: the deadlines are the transport's own, enforced by its sweep thread on the real
 * clock (the hub's deadlines on a stepped clock are in {@code ClientProtocolTest}).
 */
@Timeout(value = 90, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class TlsRobustnessTest {
    @TempDir
    Path dir;

    /** The watched clients ping, so that only the client under test goes idle. */
    private static void keepAlive(LineClient c) throws IOException {
        c.send("ping");
        assertEquals("pong", c.read());
    }

    /**
     * Reads until the peer closes or resets; true when it did so before the read timeout. The
     * deadlines are real time because the TLS transport's sweep runs on it; the handshake
     * deadline is 3 s, not 1 s, so that a client's own TLS handshake and hello fit in it on a
     * machine loaded to a load average of 30 (seen: 1 s did not), and the idle deadline 6 s, so
     * that the watched clients outlast the wait for the silent connection's cut.
     */
    private static boolean closedByServer(Socket s) throws IOException {
        s.setSoTimeout(15_000); // only bounds a server that never cuts; well above the 3 s deadline
        InputStream in = s.getInputStream();
        byte[] buf = new byte[512];
        try {
            while (in.read(buf) >= 0) {
                // Whatever the server says (a TLS alert), it must end.
            }
            return true;
        } catch (java.net.SocketTimeoutException stillOpen) {
            return false;
        } catch (IOException reset) {
            return true;
        }
    }

    @Test
    void garbageSilenceIdleAndTheCapAreHandledWhileTlsClientsKeepReceiving() throws Exception {
        TlsTestSupport.Keys keys = TlsTestSupport.keys(dir);
        try (GloveServer server = GloveServer.start(TlsTestSupport.config(dir, keys)
                .handshakeTimeoutMs(3_000).idleTimeoutMs(6_000).maxConnections(8).build());
             LineClient glove = TlsTestSupport.hello(keys, server, Role.SOURCE, "glove-1");
             LineClient watcher = TlsTestSupport.hello(keys, server, Role.OBSERVER, "watcher")) {
            Random random = new Random(7);
            for (int i = 0; i < 10; i++) {
                try (Socket raw = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
                    byte[] junk = new byte[1 + random.nextInt(3000)];
                    random.nextBytes(junk);
                    try {
                        raw.getOutputStream().write(junk);
                    } catch (IOException cutEarly) {
                        // The TLS layer may reset a garbage sender mid-write.
                    }
                    assertTrue(closedByServer(raw), "garbage on the TLS port is cut off");
                }
                glove.send("(" + i + ",1,1)");
                assertEquals("cmd glove-1 (" + i + ",1,1)", watcher.read());
            }
            try (Socket silent = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
                assertTrue(closedByServer(silent), "a connection that never starts TLS is cut at the deadline");
            }
            try (LineClient idle = TlsTestSupport.hello(keys, server, Role.OBSERVER, "idle")) {
                idle.socket.setSoTimeout(300);
                String last = null;
                for (int i = 0; i < 80; i++) {
                    try {
                        String line = idle.read();
                        if (line == null) {
                            break;
                        }
                        last = line;
                    } catch (java.net.SocketTimeoutException quiet) {
                        keepAlive(glove);
                        keepAlive(watcher);
                    }
                }
                assertEquals("error:17 no complete line for 6000 ms", last);
            }
            keepAlive(glove);
            keepAlive(watcher);
            List<Socket> held = new ArrayList<>();
            try {
                for (int i = 0; i < 6; i++) {
                    held.add(new Socket(InetAddress.getLoopbackAddress(), server.port()));
                }
                for (int i = 0; i < 200 && server.openConnections() < 8; i++) {
                    Thread.sleep(10);
                }
                try (Socket extra = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
                    int openBefore = server.openConnections();
                    assertTrue(closedByServer(extra), "over the cap a TLS connection is closed at once; open "
                            + openBefore + ", refused " + server.refusedConnections());
                }
                assertTrue(server.refusedConnections() >= 1);
            } finally {
                for (Socket s : held) {
                    s.close();
                }
            }
            glove.send("ping");
            assertEquals("pong", glove.read());
            watcher.send("ping");
            glove.send("(99,99,99)");
            String line = watcher.read();
            assertTrue(line.equals("pong") || line.equals("cmd glove-1 (99,99,99)"), line);
        }
    }

    /**
     * An SSLSocket's read returns only a whole TLS record, and its socket timeout applies to each
     * read of the TCP stream below: a peer that announces a 16 KB record and then sends a byte
     * every 200 ms would keep the reader blocked forever. The transport's sweep cuts it at the
     * handshake deadline whatever the reader is doing, and greeted clients keep working.
     */
    @Test
    void aPeerTricklingATlsRecordIsCutAtTheHandshakeDeadline() throws Exception {
        TlsTestSupport.Keys keys = TlsTestSupport.keys(dir);
        long deadlineMs = 1_000;
        try (GloveServer server = GloveServer.start(TlsTestSupport.config(dir, keys)
                .handshakeTimeoutMs(deadlineMs).idleTimeoutMs(30_000).build());
             LineClient glove = TlsTestSupport.hello(keys, server, Role.SOURCE, "glove-1");
             LineClient watcher = TlsTestSupport.hello(keys, server, Role.OBSERVER, "watcher")) {
            for (int round = 0; round < 2; round++) {
                try (Socket raw = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
                    raw.setTcpNoDelay(true);
                    long t0 = System.nanoTime();
                    OutputStream out = raw.getOutputStream();
                    InputStream in = raw.getInputStream();
                    // A handshake record header (type 22, TLS 1.0) announcing 16384 bytes of body.
                    out.write(new byte[] {0x16, 0x03, 0x01, 0x40, 0x00});
                    out.flush();
                    raw.setSoTimeout(200);
                    boolean cut = false;
                    while (!cut && System.nanoTime() - t0 < TimeUnit.SECONDS.toNanos(10)) {
                        try {
                            out.write(0);
                            out.flush();
                            cut = in.read() < 0;
                        } catch (java.net.SocketTimeoutException stillOpen) {
                            // The 200 ms read is the trickle's pace.
                        } catch (IOException reset) {
                            cut = true;
                        }
                    }
                    long elapsedMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
                    assertTrue(cut, "a peer trickling a TLS record is cut off");
                    // The deadline plus the sweep period, with room for a slow machine; far less
                    // than the 10 s the trickle would otherwise last.
                    assertTrue(elapsedMs < deadlineMs + 2_000, "cut after " + elapsedMs + " ms");
                }
                glove.send("(" + round + ",2,3)");
                assertEquals("cmd glove-1 (" + round + ",2,3)", watcher.read());
            }
            keepAlive(glove);
            keepAlive(watcher);
            assertEquals(2, server.openConnections(), "only the greeted clients are left");
        }
    }
}
