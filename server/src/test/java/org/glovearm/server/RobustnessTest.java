// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.hub.Session;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Abuse on loopback: while hostile or broken clients do their worst, a watched source-to-observer
 * pair must keep receiving every command, and the server must end each test with no connection
 * left open and no thread left behind.
 *
 * <p>Real time: the plain transport's selector thread and its deadlines run on the real clock,
 * so the waits poll for what it does, bounded only to catch a hang (the hub's deadlines on a
 * stepped clock are in {@code ClientProtocolTest}).
 */
@Timeout(120)
class RobustnessTest {
    @TempDir
    Path dir;
    private GloveServer server;
    private LineClient glove;
    private LineClient watcher;
    private int sent;

    @BeforeEach
    void start() throws Exception {
        // A long idle timeout: the watched pair only pings between steps, which a loaded machine
        // may space by seconds. The idle deadline is tested on a server of its own.
        server = GloveServer.start(ServerTestSupport.config(dir)
                .handshakeTimeoutMs(500).idleTimeoutMs(60_000).maxConnections(400).strikes(5, 1.0).build());
        glove = LineClient.hello(server, Role.SOURCE, "glove-1", null);
        watcher = LineClient.hello(server, Role.OBSERVER, "watcher", null);
    }

    @AfterEach
    void stop() throws Exception {
        glove.close();
        watcher.close();
        server.close();
        assertEquals(0, server.openConnections(), "connections left open after close");
    }

    /** One command through the watched pair; fails if it does not arrive within the read timeout. */
    private void checkWatchedPairStillFlows() throws IOException {
        sent++;
        String cmd = "(" + (sent % 181) + ",1,2)";
        glove.send(cmd);
        assertEquals("cmd glove-1 " + cmd, watcherLine());
        glove.send("ping");
        watcher.send("ping");
        assertEquals("pong", glove.read());
        assertEquals("pong", watcherLine());
    }

    /** The watcher's next line that is not another source's command (the clients under test publish too). */
    private String watcherLine() throws IOException {
        String line = watcher.read();
        while (line != null && line.startsWith("cmd ") && !line.startsWith("cmd glove-1 ")) {
            line = watcher.read();
        }
        return line;
    }

    @Test
    void randomGarbageIsAnsweredOrCutOffAndOthersKeepReceiving() throws Exception {
        Random random = new Random(20261213);
        for (int i = 0; i < 50; i++) {
            try (LineClient bad = new LineClient(server.port())) {
                byte[] junk = new byte[1 + random.nextInt(2000)];
                random.nextBytes(junk);
                bad.sendRaw(junk);
                bad.sendRaw(new byte[] {'\n'});
                String reply = bad.readUntilClosed();
                assertTrue(reply == null || reply.startsWith("error:"), "reply to garbage: " + reply);
            } catch (IOException reset) {
                // The server may cut a garbage sender before it finished writing: that is allowed.
            }
            checkWatchedPairStillFlows();
        }
    }

    @Test
    void garbageAfterTheHandshakeGetsErrorsThenADisconnect() throws Exception {
        try (LineClient c = LineClient.hello(server, Role.SOURCE, "noisy", null)) {
            // One burst, written before any reply is read: the strikes leak at 1/s, and six
            // round trips on a stalled machine could take longer than that.
            c.sendRaw("(1,2,3\n(1,2,3\n(1,2,3\n(1,2,3\n(1,2,3\nnonsense\n".getBytes(StandardCharsets.US_ASCII));
            for (int i = 0; i < 5; i++) {
                assertTrue(c.read().startsWith("error:1 "));
            }
            assertTrue(c.read().startsWith("error:18 "), "the sixth bad line in a burst disconnects");
            assertNull(c.read());
        }
        checkWatchedPairStillFlows();
    }

    @Test
    void hugeLinesAreCappedBeforeAndAfterTheHandshake() throws Exception {
        byte[] mb = new byte[1 << 20];
        java.util.Arrays.fill(mb, (byte) 'x');
        try (LineClient c = LineClient.hello(server, Role.SOURCE, "big", null)) {
            for (int i = 0; i < 8; i++) {
                c.sendRaw(mb);
            }
            c.send("");
            assertTrue(c.read().startsWith("error:3 "));
            c.send("(9,9,9)");
            assertEquals("cmd big (9,9,9)", watcher.read(), "the connection goes on after a capped line");
        }
        try (LineClient c = new LineClient(server.port())) {
            c.sendRaw(mb);
            c.send("");
            String reply = c.readUntilClosed();
            assertTrue(reply.startsWith("error:3 "), reply);
        }
        checkWatchedPairStillFlows();
    }

    @Test
    void silentTricklingAndHalfOpenConnectionsAreCutOffOnDeadline() throws Exception {
        // Short deadlines on a second server, so that only the clients under test can miss them;
        // the watched pair on the main server keeps flowing meanwhile.
        try (GloveServer quick = GloveServer.start(ServerTestSupport.config(dir.resolve("quick"))
                .handshakeTimeoutMs(500).idleTimeoutMs(1_500).build())) {
            cutOffOnDeadline(quick);
            try (LineClient after = LineClient.hello(quick, Role.OBSERVER, "after", null)) {
                after.send("ping");
                assertEquals("pong", after.read(), "the server with short deadlines still serves");
            }
        }
        checkWatchedPairStillFlows();
    }

    private void cutOffOnDeadline(GloveServer quick) throws Exception {
        List<LineClient> silent = new ArrayList<>();
        for (int i = 0; i < 20; i++) {
            silent.add(new LineClient(quick.port()));
        }
        LineClient idle = LineClient.hello(quick, Role.OBSERVER, "idle", null);
        try (LineClient trickle = new LineClient(quick.port())) {
            // One byte every 50 ms of a hello that never ends: bytes flow but no line completes.
            byte[] hello = "hello v=1 role=observer name=slow token=".getBytes(StandardCharsets.US_ASCII);
            long t0 = System.nanoTime();
            boolean cut = false;
            for (int i = 0; !cut && System.nanoTime() - t0 < TimeUnit.SECONDS.toNanos(10); i++) {
                try {
                    trickle.sendRaw(new byte[] {hello[i % hello.length]});
                    Thread.sleep(50);
                    checkWatchedPairStillFlows();
                    cut = trickle.poll(1) != null;
                } catch (IOException e) {
                    cut = true;
                }
            }
            assertTrue(cut, "a trickling client is cut off");
        }
        for (LineClient c : silent) {
            assertTrue(c.readUntilClosed().startsWith("error:11 "));
            c.close();
        }
        String last = idle.readUntilClosed();
        assertEquals("error:17 no complete line for 1500 ms", last);
        idle.close();
    }

    @Test
    void aConsumerThatNeverReadsLosesOnlyStaleCommandsAndBlocksNobody() throws Exception {
        LineClient stuck = LineClient.hello(server, Role.OBSERVER, "stuck", null);
        stuck.socket.setReceiveBufferSize(4096);
        for (int i = 0; i < 20_000; i++) {
            glove.send("(" + (i % 181) + ",2,3)");
            if (i % 1000 == 0) {
                watcher.send("ping");
                glove.send("ping");
            }
        }
        glove.send("(180,180,180)");
        String line;
        do {
            line = watcher.read();
            assertNotNull(line);
        } while (!line.equals("cmd glove-1 (180,180,180)"));
        ClientStatus stuckRow = server.status().stream().filter(r -> r.name().equals("stuck")).findFirst().orElseThrow();
        assertTrue(stuckRow.drops() > 0, "drops counted for the slow consumer: " + stuckRow);
        stuck.close();
        // Drain the glove's pongs so that the pair check below reads its own.
        for (int i = 0; i < 20; i++) {
            assertEquals("pong", glove.read());
        }
        while (true) {
            String w = watcher.poll(200);
            if (w == null) {
                break;
            }
        }
        checkWatchedPairStillFlows();
    }

    @Test
    void aClientSpammingRequestsWithoutReadingIsDisconnected() throws Exception {
        try (LineClient spammer = LineClient.hello(server, Role.OBSERVER, "spammer", null)) {
            spammer.socket.setReceiveBufferSize(4096);
            // Pings: every one has its own answer (status requests fold, see the test below).
            byte[] statusBurst = "ping\n".repeat(1000).getBytes(StandardCharsets.US_ASCII);
            boolean cut = false;
            for (int i = 0; i < 200 && !cut; i++) {
                try {
                    spammer.sendRaw(statusBurst);
                } catch (IOException e) {
                    cut = true;
                }
            }
            String last = cut ? "error:21" : spammer.readUntilClosed();
            assertTrue(last != null && last.startsWith("error:21"), "last line: " + last);
        } catch (IOException reset) {
            // Reading after the cut may meet a reset instead of the error line: cut off either way.
        }
        checkWatchedPairStillFlows();
    }

    /**
     * A peer pipelining thousands of {@code status} lines gets one list per write, not one per
     * line: the server neither builds nor queues a list per request (a list of a thousand
     * clients is 150 KB), whether the peer reads its answers or not, and the pair keeps flowing.
     */
    @Test
    void pipelinedStatusRequestsFoldIntoTheUnsentListAndCostOthersNothing() throws Exception {
        int requests = 20_000;
        try (LineClient reader = LineClient.hello(server, Role.OBSERVER, "pipeliner", null)) {
            byte[] burst = ("status\n".repeat(requests) + "ping\n").getBytes(StandardCharsets.US_ASCII);
            Thread writer = new Thread(() -> {
                try {
                    reader.sendRaw(burst);
                } catch (IOException e) {
                    // The read side below reports what happened.
                }
            }, "pipeliner-write");
            writer.start();
            int lists = 0;
            for (String line = reader.read(); !"pong".equals(line); line = reader.read()) {
                assertNotNull(line, "the pipelining reader stays connected");
                assertTrue(line.startsWith("begin status "), line);
                int rows = Integer.parseInt(line.substring("begin status ".length()));
                for (int i = 0; i < rows; i++) {
                    assertTrue(reader.read().startsWith("client "));
                }
                assertTrue(reader.read().startsWith("refused "));
                assertEquals("end status", reader.read());
                lists++;
            }
            writer.join(5_000);
            assertTrue(lists >= 1 && lists < requests / 10, lists + " lists for " + requests + " requests");
            checkWatchedPairStillFlows();
        }
        // Default buffers: with a tiny receive buffer that is never read, loopback TCP stops
        // carrying the client's own bytes too, which would test the kernel, not the server.
        try (LineClient deaf = LineClient.hello(server, Role.OBSERVER, "deaf", null)) {
            byte[] burst = "status\n".repeat(1000).getBytes(StandardCharsets.US_ASCII);
            for (int i = 0; i < 100; i++) {
                deaf.sendRaw(burst);
                if (i % 10 == 0) {
                    checkWatchedPairStillFlows();
                }
            }
            deaf.send("ping");
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
            Session s = server.hub().session("deaf");
            while (s != null && s.status().messagesIn() < 100_001 && System.nanoTime() < deadline) {
                Thread.sleep(10);
            }
            assertNotNull(s, "a peer that pipelines status lines without reading is not cut for it");
            assertEquals(100_001, s.status().messagesIn(), "every line was read");
            assertTrue(s.outbox.queuedReplies() <= 2, "unsent replies: " + s.outbox.queuedReplies());
            checkWatchedPairStillFlows();
        }
    }

    @Test
    void abruptResetsMidStreamLeaveNoTrace() throws Exception {
        for (int i = 0; i < 200; i++) {
            LineClient c = LineClient.hello(server, i % 2 == 0 ? Role.SOURCE : Role.OBSERVER, "reset-" + i, null);
            c.send("(1,2,3)");
            c.socket.setSoLinger(true, 0);
            c.close();
            if (i % 20 == 0) {
                checkWatchedPairStillFlows();
            }
        }
        awaitOnly(2);
        checkWatchedPairStillFlows();
    }

    @Test
    void theConnectionCapRefusesTheExtraConnection() throws Exception {
        List<Socket> held = new ArrayList<>();
        try (GloveServer small = GloveServer.start(ServerTestSupport.config(dir.resolve("small")).maxConnections(20).build())) {
            for (int i = 0; i < 20; i++) {
                held.add(new Socket(InetAddress.getLoopbackAddress(), small.port()));
            }
            for (int i = 0; i < 500 && small.openConnections() < 20; i++) {
                Thread.sleep(10);
            }
            assertEquals(20, small.openConnections());
            try (LineClient extra = new LineClient(small.port())) {
                assertTrue(extra.read().startsWith("error:16 "));
                assertNull(extra.read());
            }
            assertEquals(1, small.refusedConnections());
            held.remove(0).close();
            for (int i = 0; i < 500 && small.openConnections() > 19; i++) {
                Thread.sleep(10);
            }
            try (LineClient again = LineClient.hello(small, Role.OBSERVER, "after", null)) {
                again.send("ping");
                assertEquals("pong", again.read(), "a freed slot is usable again");
            }
        } finally {
            for (Socket s : held) {
                s.close();
            }
        }
        checkWatchedPairStillFlows();
    }

    @Test
    void tenThousandConnectDisconnectCyclesKeepTheServerBounded() throws Exception {
        int threadsBefore = Thread.activeCount();
        long heapBefore = usedHeapAfterGc();
        ExecutorService pool = Executors.newFixedThreadPool(4, r -> new Thread(r, "cycle-client"));
        AtomicInteger done = new AtomicInteger();
        List<Future<?>> jobs = new ArrayList<>();
        for (int w = 0; w < 4; w++) {
            int worker = w;
            jobs.add(pool.submit(() -> {
                for (int i = 0; i < 2_500; i++) {
                    try {
                        cycle(worker, i);
                    } catch (IOException e) {
                        throw new IllegalStateException("cycle " + worker + "/" + i, e);
                    }
                    done.incrementAndGet();
                }
                return null;
            }));
        }
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(90);
        while (done.get() < 10_000 && System.nanoTime() < deadline) {
            Thread.sleep(100);
            checkWatchedPairStillFlows();
        }
        for (Future<?> j : jobs) {
            j.get(1, TimeUnit.SECONDS);
        }
        pool.shutdown();
        assertEquals(10_000, done.get());
        awaitOnly(2);
        awaitOpen(2);
        long deadlineThreads = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (Thread.activeCount() > threadsBefore + 8 && System.nanoTime() < deadlineThreads) {
            Thread.sleep(20);
        }
        assertTrue(Thread.activeCount() <= threadsBefore + 8,
                "threads before " + threadsBefore + ", after " + Thread.activeCount());
        long heapGrowth = usedHeapAfterGc() - heapBefore;
        assertTrue(heapGrowth < 64L << 20, "heap grew by " + (heapGrowth >> 20) + " MiB over 10,000 cycles");
        checkWatchedPairStillFlows();
    }

    private static long usedHeapAfterGc() throws InterruptedException {
        Runtime rt = Runtime.getRuntime();
        for (int i = 0; i < 3; i++) {
            System.gc();
            Thread.sleep(20);
        }
        return rt.totalMemory() - rt.freeMemory();
    }

    /** Half the cycles greet and leave politely, a quarter greet and vanish, a quarter never greet. */
    private void cycle(int worker, int i) throws IOException {
        try (LineClient c = new LineClient(server.port())) {
            switch (i % 4) {
                case 0:
                case 1:
                    c.send("hello v=1 role=observer name=cyc-" + worker + " token=" + server.tokens().of(Role.OBSERVER));
                    String w = c.read();
                    if (!w.startsWith("welcome")) {
                        throw new IOException("expected welcome, got " + w);
                    }
                    c.send("bye");
                    break;
                case 2:
                    c.send("hello v=1 role=source name=cyc-src-" + worker + " token=" + server.tokens().of(Role.SOURCE));
                    c.read();
                    c.socket.setSoLinger(true, 0);
                    break;
                default:
                    break;
            }
        }
    }

    private void awaitOnly(int clients) throws InterruptedException {
        for (int i = 0; i < 500 && server.status().size() != clients; i++) {
            Thread.sleep(10);
        }
        assertEquals(clients, server.status().size(), server.status().toString());
    }

    private void awaitOpen(int connections) throws InterruptedException {
        for (int i = 0; i < 500 && server.openConnections() != connections; i++) {
            Thread.sleep(10);
        }
        assertEquals(connections, server.openConnections());
    }
}
