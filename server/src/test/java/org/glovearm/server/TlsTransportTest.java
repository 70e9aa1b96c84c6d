package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import javax.net.ssl.SSLEngine;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * TLS on the event loops: handshake abuse by the thousand stays bounded in time, memory and
 * threads; a TLS reader that stops reading gets latest-value-wins like a plain one; the thread
 * count does not follow the number of TLS connections. A greeted TLS pair keeps flowing
 * throughout.
 */
@Timeout(value = 240, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class TlsTransportTest {
    private static final long HANDSHAKE_MS = 1_000;

    @TempDir
    Path dir;

    private TlsTestSupport.Keys keys;
    private GloveServer server;
    private LineClient glove;
    private LineClient watcher;

    /** A greeted TLS client; {@code receiveBufferBytes} > 0 shrinks its socket's receive buffer before it connects. */
    private LineClient tls(Role role, String name, int receiveBufferBytes) throws IOException {
        Socket s = keys.trusting().getSocketFactory().createSocket();
        if (receiveBufferBytes > 0) {
            s.setReceiveBufferSize(receiveBufferBytes);
        }
        s.connect(new InetSocketAddress(InetAddress.getLoopbackAddress(), server.port()), 5_000);
        return LineClient.hello(new LineClient(s), server, role, name, null);
    }

    @BeforeEach
    void start() throws Exception {
        keys = TlsTestSupport.keys(dir);
        server = GloveServer.start(TlsTestSupport.config(dir, keys)
                .handshakeTimeoutMs(HANDSHAKE_MS).idleTimeoutMs(120_000).maxConnections(1_100).build());
        glove = tls(Role.SOURCE, "glove-1", 0);
        watcher = tls(Role.OBSERVER, "watcher", 0);
    }

    @AfterEach
    void stop() throws Exception {
        glove.close();
        watcher.close();
        server.close();
    }

    private int pairRound;

    private void checkPairFlows() throws IOException {
        String cmd = "(" + (pairRound++ % 181) + ",4,5)";
        glove.send(cmd);
        String line;
        do {
            line = watcher.read();
            assertNotNull(line, "the watcher is still connected");
        } while (!line.equals("cmd glove-1 " + cmd));
    }

    /** The server's threads (all named glovearm-...), by name. */
    private static List<String> serverThreads() {
        List<String> names = new ArrayList<>();
        for (Thread t : Thread.getAllStackTraces().keySet()) {
            if (t.getName().startsWith("glovearm-")) {
                names.add(t.getName());
            }
        }
        return names;
    }

    private static long usedHeapAfterGc() throws InterruptedException {
        Runtime rt = Runtime.getRuntime();
        for (int i = 0; i < 3; i++) {
            System.gc();
            Thread.sleep(20);
        }
        return rt.totalMemory() - rt.freeMemory();
    }

    /** A real TLS 1.3 ClientHello for this server, from a client engine's first flight. */
    private byte[] clientHello() throws Exception {
        SSLEngine engine = keys.trusting().createSSLEngine("127.0.0.1", server.port());
        engine.setUseClientMode(true);
        ByteBuffer out = ByteBuffer.allocate(engine.getSession().getPacketBufferSize());
        engine.beginHandshake();
        engine.wrap(ByteBuffer.allocate(0), out);
        out.flip();
        byte[] hello = new byte[out.remaining()];
        out.get(hello);
        return hello;
    }

    private void awaitOpen(int connections, long withinMs) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(withinMs);
        while (server.openConnections() != connections && System.nanoTime() < deadline) {
            Thread.sleep(10);
        }
        assertEquals(connections, server.openConnections(), "open connections");
    }

    /**
     * 3,000 handshakes abandoned at every step (a reset before the ClientHello is complete, a
     * ClientHello then a reset, a ClientHello then a close once the server's flight arrives),
     * then 300 that send a ClientHello and stall and 300 that send nothing at all, held open
     * at once. The stalled ones are cut at the handshake deadline; afterwards only the pair is
     * left, the server has no more threads than before and its heap is back near where it was.
     */
    @Test
    void thousandsOfAbortedAndStalledHandshakesStayBounded() throws Exception {
        byte[] hello = clientHello();
        int threadsBefore = serverThreads().size();
        long heapBefore = usedHeapAfterGc();
        ExecutorService pool = Executors.newFixedThreadPool(4, r -> new Thread(r, "abuse-client"));
        List<Future<?>> jobs = new ArrayList<>();
        for (int w = 0; w < 4; w++) {
            jobs.add(pool.submit(() -> {
                for (int i = 0; i < 750; i++) {
                    abort(hello, i % 3);
                }
                return null;
            }));
        }
        for (int i = 0; !jobs.stream().allMatch(Future::isDone); i++) {
            Thread.sleep(100);
            checkPairFlows();
        }
        for (Future<?> j : jobs) {
            j.get();
        }
        pool.shutdown();
        awaitOpen(2, HANDSHAKE_MS + 5_000);

        List<Socket> stalled = new ArrayList<>();
        try {
            long t0 = System.nanoTime();
            for (int i = 0; i < 600; i++) {
                Socket s = new Socket(InetAddress.getLoopbackAddress(), server.port());
                if (i % 2 == 0) {
                    s.getOutputStream().write(hello);
                }
                stalled.add(s);
            }
            checkPairFlows();
            for (Socket s : stalled) {
                assertTrue(closedByServer(s, HANDSHAKE_MS + 5_000), "a stalled handshake is cut");
            }
            long elapsedMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
            // Opening 600 sockets takes a moment on a loaded machine; the cut itself comes at the deadline.
            assertTrue(elapsedMs < HANDSHAKE_MS + 10_000, "600 stalled handshakes cut after " + elapsedMs + " ms");
        } finally {
            for (Socket s : stalled) {
                s.close();
            }
        }
        awaitOpen(2, HANDSHAKE_MS + 5_000);
        checkPairFlows();

        List<String> threadsAfter = serverThreads();
        assertTrue(threadsAfter.size() <= threadsBefore, "threads before " + threadsBefore + ", after " + threadsAfter);
        long heapGrowth = usedHeapAfterGc() - heapBefore;
        assertTrue(heapGrowth < 64L << 20, "heap grew by " + (heapGrowth >> 20) + " MiB over 3,600 abandoned handshakes");
        assertEquals(2, server.status().size(), server.status().toString());
    }

    /** One abandoned handshake: 0 a reset mid-ClientHello, 1 a ClientHello then a reset, 2 a ClientHello then a close after the server's first bytes. */
    private void abort(byte[] hello, int how) throws IOException {
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
            s.setSoTimeout(5_000);
            OutputStream out = s.getOutputStream();
            switch (how) {
                case 0:
                    out.write(Arrays.copyOf(hello, hello.length / 2));
                    s.setSoLinger(true, 0);
                    break;
                case 1:
                    out.write(hello);
                    s.setSoLinger(true, 0);
                    break;
                default:
                    out.write(hello);
                    if (s.getInputStream().read() < 0) {
                        throw new IOException("the server closed instead of answering a ClientHello");
                    }
                    break;
            }
        }
    }

    /** Reads until the server closes or resets; true when it did so within {@code ms}. */
    private static boolean closedByServer(Socket s, long ms) throws IOException {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(ms);
        InputStream in = s.getInputStream();
        byte[] buf = new byte[4096];
        try {
            while (System.nanoTime() < deadline) {
                s.setSoTimeout((int) Math.max(1, TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime())));
                if (in.read(buf) < 0) {
                    return true;
                }
            }
            return false;
        } catch (SocketTimeoutException stillOpen) {
            return false;
        } catch (IOException reset) {
            return true;
        }
    }

    /**
     * A TLS observer with a tiny receive buffer that never reads: it loses stale commands
     * (counted as drops), while the pair gets every command and the newest last.
     */
    @Test
    void aTlsReaderThatNeverReadsGetsLatestValueWinsAndBlocksNobody() throws Exception {
        try (LineClient stuck = tls(Role.OBSERVER, "stuck", 4096)) {
            for (int i = 0; i < 20_000; i++) {
                glove.send("(" + (i % 181) + ",2,3)");
            }
            glove.send("(180,180,180)");
            String line;
            do {
                line = watcher.read();
                assertNotNull(line);
            } while (!line.equals("cmd glove-1 (180,180,180)"));
            ClientStatus row = server.status().stream().filter(r -> r.name().equals("stuck")).findFirst().orElseThrow();
            assertTrue(row.drops() > 0, "drops counted for the TLS reader that does not read: " + row);
            assertTrue(row.messagesOut() < 20_000, "most commands never left the server for it: " + row);
            checkPairFlows();
        }
    }

    /** 300 greeted TLS observers cost no thread: the server's threads are the same few with 2 clients and with 302. */
    @Test
    void theThreadCountDoesNotFollowTheNumberOfTlsConnections() throws Exception {
        int before = serverThreads().size();
        List<LineClient> many = new ArrayList<>();
        try {
            for (int i = 0; i < 300; i++) {
                many.add(tls(Role.OBSERVER, "o" + i, 0));
            }
            List<String> with302 = serverThreads();
            assertTrue(with302.size() <= before + 4, "threads with 2 clients " + before + ", with 302 " + with302);
            glove.send("(1,2,3)");
            for (LineClient o : many) {
                assertEquals("cmd glove-1 (1,2,3)", o.read());
            }
        } finally {
            for (LineClient o : many) {
                o.close();
            }
        }
        awaitOpen(2, 5_000);
        checkPairFlows();
    }
}
