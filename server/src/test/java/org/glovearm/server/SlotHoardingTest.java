package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.WebSocket;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import javax.net.SocketFactory;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.transport.TlsConfig;
import org.glovearm.server.web.WebConfig;
import org.glovearm.server.web.WebServer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * Tokenless sockets cannot lock others out (issue 16, item 1): three times as many silent
 * sockets as the server has slots, kept open and re-opened as fast as the server cuts them,
 * from one address (127.0.0.2) or spread over 300 (127.1.x.y), against the plain TCP port, the
 * TLS port and the web port. Meanwhile a source and an arm (and, on the web port, the page and
 * its WebSocket) connect from 127.0.0.1 and are welcomed, and the arm gets the source's command.
 * Each legitimate connection is timed; the bound asserted is generous for a loaded machine, the
 * times are printed.
 */
@Timeout(value = 240, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class SlotHoardingTest {
    private static final int SLOTS = 100;
    private static final int HOARDED = 300;
    private static final long BOUND_MS = 5_000;

    @TempDir
    Path dir;

    /** Silent sockets from the given addresses, re-opened whenever the server closes one. */
    static final class Hoarder implements AutoCloseable {
        private final Selector selector = Selector.open();
        private final InetSocketAddress target;
        private final Thread thread;
        private final AtomicLong opened = new AtomicLong();
        private volatile boolean stop;

        Hoarder(int port, List<InetAddress> from, int sockets) throws IOException {
            target = new InetSocketAddress(InetAddress.getLoopbackAddress(), port);
            for (int i = 0; i < sockets; i++) {
                open(from.get(i % from.size()));
            }
            thread = new Thread(this::run, "hoarder");
            thread.setDaemon(true);
            thread.start();
        }

        private void open(InetAddress from) throws IOException {
            SocketChannel ch = SocketChannel.open();
            ch.configureBlocking(false);
            ch.bind(new InetSocketAddress(from, 0));
            ch.connect(target);
            ch.register(selector, SelectionKey.OP_CONNECT, from);
            opened.incrementAndGet();
        }

        private void run() {
            ByteBuffer buf = ByteBuffer.allocate(4096);
            try {
                while (!stop) {
                    selector.select(50);
                    for (SelectionKey key : selector.selectedKeys()) {
                        SocketChannel ch = (SocketChannel) key.channel();
                        InetAddress from = (InetAddress) key.attachment();
                        try {
                            if (key.isConnectable()) {
                                ch.finishConnect();
                                key.interestOps(SelectionKey.OP_READ);
                            } else if (key.isReadable()) {
                                buf.clear();
                                if (ch.read(buf) < 0) {
                                    throw new IOException("cut");
                                }
                            }
                        } catch (IOException cut) {
                            key.cancel();
                            ch.close();
                            open(from);
                        }
                    }
                    selector.selectedKeys().clear();
                }
            } catch (IOException e) {
                throw new IllegalStateException(e);
            }
        }

        long opened() {
            return opened.get();
        }

        @Override
        public void close() throws Exception {
            stop = true;
            thread.join(5_000);
            for (SelectionKey k : selector.keys()) {
                k.channel().close();
            }
            selector.close();
        }
    }

    private static List<InetAddress> oneAddress() throws IOException {
        return List.of(InetAddress.getByName("127.0.0.2"));
    }

    private static List<InetAddress> manyAddresses() throws IOException {
        List<InetAddress> list = new ArrayList<>();
        for (int i = 0; i < HOARDED; i++) {
            list.add(InetAddress.getByAddress(new byte[] {127, 1, (byte) (i / 250), (byte) (1 + i % 250)}));
        }
        return list;
    }

    /** A line client over any socket factory (plain or TLS), from 127.0.0.1. */
    private static final class Client implements AutoCloseable {
        final Socket socket;
        final BufferedReader in;
        final OutputStream out;
        final long welcomedMs;

        Client(SocketFactory factory, GloveServer server, Role role, String name, String follow) throws IOException {
            long t0 = System.nanoTime();
            socket = factory.createSocket(InetAddress.getLoopbackAddress(), server.port());
            socket.setSoTimeout((int) BOUND_MS);
            in = new BufferedReader(new InputStreamReader(socket.getInputStream(), StandardCharsets.US_ASCII));
            out = socket.getOutputStream();
            send("hello v=1 role=" + role.wireName() + " name=" + name + " token=" + server.tokens().of(role)
                    + (follow == null ? "" : " follow=" + follow));
            String welcome = in.readLine();
            welcomedMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
            if (welcome == null || !welcome.startsWith("welcome")) {
                throw new IOException(name + " not welcomed: " + welcome);
            }
        }

        void send(String line) throws IOException {
            out.write((line + "\n").getBytes(StandardCharsets.US_ASCII));
            out.flush();
        }

        @Override
        public void close() throws IOException {
            socket.close();
        }
    }

    /** While the hoarder holds the port, a source and an arm are welcomed and the arm is fed. */
    private static List<Long> sourceAndArm(SocketFactory factory, GloveServer server) throws IOException {
        try (Client glove = new Client(factory, server, Role.SOURCE, "glove", null);
                Client arm = new Client(factory, server, Role.ARM, "arm1", "glove")) {
            glove.send("(1,2,3)");
            assertEquals("cmd glove (1,2,3)", arm.in.readLine());
            return List.of(glove.welcomedMs, arm.welcomedMs);
        }
    }

    private static void awaitHoarded(GloveServer server) throws InterruptedException {
        for (int i = 0; i < 500 && server.openConnections() < SLOTS; i++) {
            Thread.sleep(10);
        }
        assertEquals(SLOTS, server.openConnections(), "the hoarder holds every slot");
    }

    private GloveServer start(String name, TlsConfig tls) throws IOException {
        ServerConfig.Builder b = ServerTestSupport.config(dir.resolve(name)).maxConnections(SLOTS);
        return GloveServer.start((tls == null ? b : b.tls(tls)).build());
    }

    private void tcp(String name, TlsConfig tls, SocketFactory factory) throws Exception {
        for (List<InetAddress> from : List.of(oneAddress(), manyAddresses())) {
            try (GloveServer server = start(name + from.size(), tls); Hoarder h = new Hoarder(server.port(), from, HOARDED)) {
                awaitHoarded(server);
                List<Long> ms = sourceAndArm(factory, server);
                System.out.println(name + ", hoarded from " + from.size() + " address(es), " + h.opened()
                        + " sockets opened: source and arm welcomed after " + ms + " ms");
                for (long t : ms) {
                    assertTrue(t < BOUND_MS, "welcomed after " + t + " ms");
                }
            }
        }
    }

    @Test
    void plainTcp() throws Exception {
        tcp("plain", null, SocketFactory.getDefault());
    }

    @Test
    void tls() throws Exception {
        TlsTestSupport.Keys keys = TlsTestSupport.keys(dir);
        tcp("tls", keys.serverTls(), keys.trusting().getSocketFactory());
    }

    @Test
    void webSocket() throws Exception {
        for (List<InetAddress> from : List.of(oneAddress(), manyAddresses())) {
            try (GloveServer server = start("web" + from.size(), null);
                    WebServer web = WebServer.start(server, WebConfig.of(InetAddress.getLoopbackAddress(), 0));
                    Hoarder h = new Hoarder(web.port(), from, HOARDED)) {
                Thread.sleep(1_000);
                HttpClient http = HttpClient.newHttpClient();
                long t0 = System.nanoTime();
                HttpResponse<String> page = http.send(HttpRequest.newBuilder(web.pageUri()).build(),
                        HttpResponse.BodyHandlers.ofString());
                long pageMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0);
                assertEquals(200, page.statusCode());
                CompletableFuture<String> first = new CompletableFuture<>();
                long t1 = System.nanoTime();
                WebSocket ws = http.newWebSocketBuilder().buildAsync(URI.create("ws://127.0.0.1:" + web.port() + "/ws"),
                        new WebSocket.Listener() {
                            @Override
                            public CompletionStage<?> onText(WebSocket w, CharSequence data, boolean last) {
                                first.complete(data.toString());
                                return null;
                            }
                        }).get(BOUND_MS, TimeUnit.MILLISECONDS);
                ws.sendText("hello v=1 role=observer name=phone token=" + server.tokens().of(Role.OBSERVER), true);
                assertTrue(first.get(BOUND_MS, TimeUnit.MILLISECONDS).startsWith("welcome "));
                long wsMs = TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t1);
                ws.abort();
                System.out.println("web, hoarded from " + from.size() + " address(es), " + h.opened()
                        + " sockets opened: page after " + pageMs + " ms, WebSocket welcomed after " + wsMs + " ms");
                assertTrue(pageMs < BOUND_MS && wsMs < BOUND_MS, pageMs + " / " + wsMs + " ms");
                List<Long> ms = sourceAndArm(SocketFactory.getDefault(), server);
                assertTrue(ms.get(0) < BOUND_MS && ms.get(1) < BOUND_MS, ms.toString());
            }
        }
    }
}
