// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import javax.net.SocketFactory;
import org.glovearm.client.link.LinkStats;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The plain-TCP server link against scripted servers on 127.0.0.1 (a {@link ServerSocket} the
 * test controls): writing on the caller's thread, a server that stops reading, partial lines,
 * a server vanishing mid-stream and hostile server lines; and, on the blocking socket TLS uses,
 * when the link counts as idle.
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class ServerLinkInlineTest {
    private static final ClientTiming FAST = new ClientTiming(2_000, 20, 200);
    /** A welcome whose idle limit outlasts every test, so no ping or half-open check interferes. */
    private static final String WELCOME = "welcome v=1 name=glove-1 role=source idle_ms=600000\n";
    private static final long SECOND_NS = 1_000_000_000L;

    /** One accepted client of a scripted server, read line by line (ISO-8859-1, like the framer). */
    static final class Peer implements AutoCloseable {
        final Socket socket;
        final BufferedReader in;
        final OutputStream out;

        Peer(ServerSocket listener) throws IOException {
            listener.setSoTimeout(10_000);
            socket = listener.accept();
            socket.setSoTimeout(10_000);
            in = new BufferedReader(new InputStreamReader(socket.getInputStream(), StandardCharsets.ISO_8859_1));
            out = socket.getOutputStream();
        }

        /** Reads the hello and welcomes the client. */
        Peer greet(String helloStart, String welcome) throws IOException {
            String hello = in.readLine();
            assertTrue(hello != null && hello.startsWith(helloStart), "hello: " + hello);
            write(welcome);
            return this;
        }

        void write(String text) throws IOException {
            out.write(text.getBytes(StandardCharsets.ISO_8859_1));
            out.flush();
        }

        /** The next line that is not a ping. */
        String readCommandLine() throws IOException {
            String l;
            do {
                l = in.readLine();
            } while ("ping".equals(l));
            return l;
        }

        @Override
        public void close() throws IOException {
            socket.close();
        }
    }

    /** A listener on loopback; a small receive buffer (set before bind, so accepted sockets get it) fills fast. */
    static ServerSocket listener(int receiveBufferBytes) throws IOException {
        ServerSocket s = new ServerSocket();
        if (receiveBufferBytes > 0) {
            s.setReceiveBufferSize(receiveBufferBytes);
        }
        s.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 4);
        return s;
    }

    static ServerEndpoint endpoint(ServerSocket listener) {
        return ServerEndpoint.plain("127.0.0.1", listener.getLocalPort(), "glove-1", null);
    }

    static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + 10 * SECOND_NS;
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(5);
        }
    }

    private static ArmCommand parse(String line) {
        try {
            return ArmCommandCodec.parse(line);
        } catch (ProtocolException e) {
            throw new AssertionError("the server got a line that is no command: '" + line + "'", e);
        }
    }

    @Test
    void submitOnAConnectedIdleLinkWritesOnTheCallersThreadBeforeItReturns() throws Exception {
        List<String> writes = new CopyOnWriteArrayList<>();
        WriteListener byThread = new WriteListener() {
            @Override
            public long nowNs() {
                return System.nanoTime();
            }

            @Override
            public void written(byte[] line, int offset, int length, long atNs) {
                writes.add(Thread.currentThread().getName() + " " + new String(line, offset, length,
                        StandardCharsets.ISO_8859_1));
            }
        };
        try (ServerSocket listener = listener(0);
             ServerLink link = new ServerLink(endpoint(listener).withWrites(byThread), FAST);
             Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
            await(link::isConnected, "connected");
            String me = Thread.currentThread().getName();
            for (int i = 0; i < 20; i++) {
                ArmCommand c = new ArmCommand(i, 20, 30);
                link.submit(c);
                // No waiting: the write happened inside submit, on this thread.
                assertEquals(me + " " + ArmCommandCodec.format(c) + "\n", writes.get(writes.size() - 1));
                assertEquals(i + 1, link.stats().sent());
                assertTrue(link.isIdle());
                assertEquals(ArmCommandCodec.format(c), peer.readCommandLine());
            }
            assertTrue(writes.get(0).startsWith("server-link-glove-1 hello "), "the greeting is the link thread's: " + writes);
            assertEquals(0, link.stats().superseded());
        }
    }

    @Test
    void aServerThatStopsReadingNeverBlocksSubmitAndGetsTheNewestWhenItReadsAgain() throws Exception {
        try (ServerSocket listener = listener(4096);
             ServerLink link = new ServerLink(endpoint(listener), FAST);
             Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
            await(link::isConnected, "connected");
            // The peer reads nothing from here on: the kernel's buffers fill, then commands queue up.
            long submits = 0;
            long maxBacklog = 0;
            while (link.stats().superseded() < 5_000) {
                assertTrue(submits < 3_000_000, "the buffers never filled: " + link.stats());
                long t0 = System.nanoTime();
                link.submit(new ArmCommand((int) (submits % 181), 1, 2));
                long tookNs = System.nanoTime() - t0;
                assertTrue(tookNs < SECOND_NS, "submit " + submits + " blocked for " + tookNs / 1_000_000 + " ms");
                maxBacklog = Math.max(maxBacklog, link.backlogBytes());
                submits++;
            }
            assertTrue(maxBacklog <= "(180,180,180)\n".length(), "at most the rest of one line is held: " + maxBacklog);
            assertTrue(link.isConnected(), "a server that is slow to read is not dropped");
            assertFalse(link.isIdle());
            ArmCommand newest = new ArmCommand(7, 7, 7);
            link.submit(newest);
            submits++;

            // The peer reads again: every line is whole, and the newest command comes last.
            ArmCommand last = null;
            int lines = 0;
            while (!newest.equals(last)) {
                last = parse(peer.readCommandLine());
                lines++;
            }
            await(link::isIdle, "the link handed everything over");
            LinkStats s = link.stats();
            assertEquals(submits, s.submitted());
            assertEquals(s.submitted(), s.sent() + s.superseded(), s.toString());
            assertEquals(lines, s.sent(), "every command written reached the server once");
            assertEquals(0, s.reconnects());
        }
    }

    /**
     * On the connection itself: a line far larger than the kernel can buffer (4 MiB send buffer
     * at most here, 4 KiB at the stalled peer) is bound to be taken in part.
     */
    @Test
    void theRestOfAPartialLineGoesOutBeforeAnyOtherLine() throws Exception {
        String huge = "x".repeat(16 << 20);
        try (ServerSocket listener = listener(4096)) {
            List<String> got = new CopyOnWriteArrayList<>();
            Thread peerThread = new Thread(() -> {
                try (Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                    Thread.sleep(300); // stalled while the client writes
                    for (String l = peer.in.readLine(); l != null; l = peer.in.readLine()) {
                        got.add(l);
                    }
                } catch (IOException | InterruptedException e) {
                    got.add("peer failed: " + e);
                }
            }, "test-peer");
            peerThread.start();
            List<String> sent = new ArrayList<>();
            try (ServerConnection c = ServerConnection.open(endpoint(listener), org.glovearm.protocol.net.Role.SOURCE,
                    null, 2_000)) {
                assertTrue(c.canTrySend());
                assertTrue(c.trySend(huge), "the kernel took the start of the line");
                sent.add(huge);
                int rest = c.backlogBytes();
                assertTrue(rest > 0 && rest < huge.length() + 1, "part of the line is left: " + rest);
                assertFalse(c.trySend("(1,2,3)"), "no line goes in while another is half written");
                assertEquals(rest, c.backlogBytes(), "and the refused line left the backlog alone");

                long deadline = System.nanoTime() + 10 * SECOND_NS;
                while (!c.flushBacklog()) {
                    assertTrue(System.nanoTime() < deadline, "the backlog drained once the peer read");
                    c.awaitWritable(100);
                }
                for (int i = 0; i < 10; i++) {
                    String line = ArmCommandCodec.format(new ArmCommand(i, i, i));
                    c.send(line);
                    sent.add(line);
                }
            }
            peerThread.join(10_000);
            assertEquals(sent.size(), got.size(), () -> "lines: " + got.subList(1, got.size()));
            assertEquals(sent, got);
        }
    }

    @Test
    void aServerVanishingMidStreamGetsTheLastCommandAgainAfterTheReconnectOrANewerOne() throws Exception {
        try (ServerSocket listener = listener(0); ServerLink link = new ServerLink(endpoint(listener), FAST)) {
            try (Peer first = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                await(link::isConnected, "first connection");
                link.submit(new ArmCommand(1, 1, 1));
                link.submit(new ArmCommand(2, 2, 2));
                assertEquals("(1,1,1)", first.readCommandLine());
                assertEquals("(2,2,2)", first.readCommandLine());
                first.write("cmd glove-1 (1,2"); // half a line, then the server is gone (reset)
                first.socket.setSoLinger(true, 0);
            }
            await(() -> !link.isConnected(), "the link saw the server vanish");
            try (Peer second = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                assertEquals("(2,2,2)", second.readCommandLine(), "the last command is sent again at once");
                second.socket.setSoLinger(true, 0);
            }
            await(() -> !link.isConnected(), "the link saw the second server vanish");
            long t0 = System.nanoTime();
            link.submit(new ArmCommand(3, 3, 3)); // while no server is there
            assertTrue(System.nanoTime() - t0 < SECOND_NS, "submit returned while the server was away");
            try (Peer third = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                assertEquals("(3,3,3)", third.readCommandLine(), "a newer command replaces the resend");
                await(link::isConnected, "third connection");
                link.submit(new ArmCommand(4, 4, 4));
                assertEquals("(4,4,4)", third.readCommandLine());
            }
            assertEquals(2, link.stats().reconnects());
            assertEquals(0, link.stats().rejected());
        }
    }

    @Test
    void hostileServerLinesCountAsRejectedAndTheLinkGoesOn() throws Exception {
        try (ServerSocket listener = listener(0);
             ServerLink link = new ServerLink(endpoint(listener), FAST);
             Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
            await(link::isConnected, "connected");
            peer.write("x".repeat(5_000) + "\n");        // overlong: dropped by the framer, reported once
            peer.write("\u00ff\u00fe\u0000 \u00e9t\u00e9\n"); // bytes that are no ASCII
            peer.write("welcome v=1\n");                  // a known verb, malformed
            peer.write("cmd glove-1 (1,");                // a reply split over two writes,
            Thread.sleep(50);
            peer.write("2,3) extra\n");                   // and malformed once whole
            peer.write("error:2 angle out of range\n");   // a real rejection
            await(() -> link.stats().rejected() == 5, "five bad or refusing lines counted: " + link.stats());
            link.submit(new ArmCommand(5, 5, 5));
            assertEquals("(5,5,5)", peer.readCommandLine());
            assertTrue(link.isConnected());
            assertEquals(0, link.stats().reconnects());
        }
    }

    private static ArmCommand numbered(int n) {
        return new ArmCommand(n / (181 * 181) % 181, n / 181 % 181, n % 181);
    }

    private static int number(ArmCommand c) {
        return c.xDeg() * 181 * 181 + c.yDeg() * 181 + c.zDeg();
    }

    /**
     * A server that stalls until commands pile up, then reads a burst, five times over, while the
     * capture thread submits flat out: the link's thread (after a stall) and the caller's thread
     * (once the kernel takes bytes again) both write, and the server must still see the commands
     * in submit order (many skipped, none older after a newer one), ending with the newest.
     */
    @Test
    void aStopAndGoServerSeesCommandsOnlyInSubmitOrderAndEndsWithTheNewest() throws Exception {
        AtomicInteger lastSubmitted = new AtomicInteger(-1);
        AtomicBoolean stop = new AtomicBoolean();
        try (ServerSocket listener = listener(4096); ServerLink link = new ServerLink(endpoint(listener), FAST);
             Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
            await(link::isConnected, "connected");
            Thread capture = new Thread(() -> {
                for (int n = 0; n < 5_000_000 && !stop.get(); n++) {
                    link.submit(numbered(n));
                    lastSubmitted.set(n);
                }
            }, "test-capture");
            capture.start();
            int previous = -1;
            for (int round = 0; round < 5; round++) {
                long stalledAt = link.stats().superseded();
                await(() -> link.stats().superseded() > stalledAt + 100, "commands piling up in round " + round);
                for (int k = 0; k < 20_000; k++) {
                    previous = readAfter(peer, previous);
                }
            }
            stop.set(true);
            capture.join(10_000);
            int newest = lastSubmitted.get();
            while (previous != newest) {
                previous = readAfter(peer, previous);
            }
            await(link::isIdle, "idle");
            LinkStats s = link.stats();
            assertEquals(newest + 1, s.submitted());
            assertEquals(s.submitted(), s.sent() + s.superseded(), s.toString());
        }
    }

    /**
     * On a blocking socket (any factory but the default one: TLS, here a plain one so the scripted
     * server can read it) the link's own thread takes the command from the mailbox and writes it.
     * While that write is under way the mailbox is empty, yet the command has not reached the
     * kernel: the link must not count as idle, or the client's shutdown drain would close it under
     * the write. The test holds the thread inside the write through the write listener, which the
     * connection calls just before the bytes go down.
     */
    @Test
    void aCommandTheLinksThreadIsStillWritingKeepsTheLinkBusy() throws Exception {
        AtomicBoolean armed = new AtomicBoolean();
        CountDownLatch inWrite = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        WriteListener holdTheNextWrite = new WriteListener() {
            @Override
            public long nowNs() {
                if (armed.compareAndSet(true, false)) {
                    inWrite.countDown();
                    try {
                        release.await(20, TimeUnit.SECONDS);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                }
                return System.nanoTime();
            }

            @Override
            public void written(byte[] line, int offset, int length, long atNs) {
            }
        };
        SocketFactory blocking = new SocketFactory() {
            @Override
            public Socket createSocket() {
                return new Socket();
            }

            @Override
            public Socket createSocket(String host, int port) {
                throw new UnsupportedOperationException("the connection creates unconnected sockets");
            }

            @Override
            public Socket createSocket(String host, int port, InetAddress local, int localPort) {
                throw new UnsupportedOperationException("the connection creates unconnected sockets");
            }

            @Override
            public Socket createSocket(InetAddress host, int port) {
                throw new UnsupportedOperationException("the connection creates unconnected sockets");
            }

            @Override
            public Socket createSocket(InetAddress address, int port, InetAddress local, int localPort) {
                throw new UnsupportedOperationException("the connection creates unconnected sockets");
            }
        };
        try (ServerSocket listener = listener(0);
             ServerLink link = new ServerLink(new ServerEndpoint("127.0.0.1", listener.getLocalPort(), "glove-1",
                     null, blocking, holdTheNextWrite), FAST);
             Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
            await(link::isConnected, "connected");
            assertTrue(link.isIdle(), "nothing submitted yet");
            armed.set(true);
            link.submit(new ArmCommand(4, 5, 6));
            try {
                assertTrue(inWrite.await(10, TimeUnit.SECONDS), "the link's thread never wrote the command");
                assertFalse(link.isIdle(), "idle while its thread is still writing the command");
            } finally {
                release.countDown();
            }
            assertEquals(new ArmCommand(4, 5, 6), parse(peer.readCommandLine()));
            await(link::isIdle, "idle once the command is written");
        }
    }

    /** A server that closes after an error line (its shutdown, a full outbox) is logged with that line. */
    @Test
    void aServerThatClosesAfterAnErrorLineIsLoggedWithIt() throws Exception {
        try (org.glovearm.client.link.LogCapture log = new org.glovearm.client.link.LogCapture();
             ServerSocket listener = listener(0);
             ServerLink link = new ServerLink(endpoint(listener), FAST)) {
            try (Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                await(link::isConnected, "connected");
                peer.write("error:2 an old refusal, not the reason\n");
                peer.write("pong\n");
                peer.write("error:19 server shutting down\n");
            }
            await(() -> !log.linesContaining("connection lost").isEmpty(), "the loss logged");
            List<String> lost = log.linesContaining("connection lost");
            assertEquals(1, lost.size(), lost.toString());
            assertTrue(lost.get(0).contains("connection lost: the server closed the connection after error:19 server"
                    + " shutting down"), lost.get(0));

            // Back, then closed after an error that other lines followed: that error is no reason.
            try (Peer peer = new Peer(listener).greet("hello v=1 role=source name=glove-1", WELCOME)) {
                await(() -> !log.linesContaining("connected again").isEmpty(), "connected again");
                peer.write("error:2 an old refusal\n");
                peer.write("pong\n");
            }
            await(() -> log.linesContaining("connection lost").size() == 2, "the second loss logged");
            String second = log.linesContaining("connection lost").get(1);
            assertTrue(second.contains("connection lost: the server closed the connection; retrying"), second);
        }
    }

    /** Reads the next command and checks it is newer than {@code previous}; returns its number. */
    private static int readAfter(Peer peer, int previous) throws IOException {
        int n = number(parse(peer.readCommandLine()));
        assertTrue(n > previous, n + " came after " + previous);
        return n;
    }
}
