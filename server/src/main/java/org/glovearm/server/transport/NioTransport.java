// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.LongSupplier;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.hub.ClientProtocol;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;
import org.glovearm.server.hub.Peer;
import org.glovearm.server.hub.Session;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Plain TCP on one selector thread, {@code glovearm-nio}: it accepts, reads and frames every
 * client's lines into its {@link ClientProtocol}, and writes every outbox without blocking. A
 * producer on another thread (replay, MQTT, TLS clients) marks an outbox ready and wakes the
 * selector once; routing done on the loop itself needs no wake-up. A client whose socket is full
 * keeps its bytes in a pending buffer (bounded by its outbox) and is written when it drains.
 */
public final class NioTransport implements Transport {
    private static final Logger LOG = LoggerFactory.getLogger(NioTransport.class);
    private static final long SWEEP_NANOS = TimeUnit.MILLISECONDS.toNanos(50);

    private final TransportConfig config;
    private final Hub hub;
    private final LongSupplier nanoClock;
    private final ServerSocketChannel listener;
    private final Selector selector;
    private final Thread loop;
    private final ConcurrentLinkedQueue<Client> ready = new ConcurrentLinkedQueue<>();
    private final AtomicBoolean wakePending = new AtomicBoolean();
    private final Set<Client> clients = new HashSet<>();
    private final AtomicInteger open = new AtomicInteger();
    private final AtomicLong refused = new AtomicLong();
    private final ByteBuffer readBuffer = ByteBuffer.allocate(16 * 1024);
    private volatile boolean closing;

    public NioTransport(TransportConfig config, Hub hub) throws IOException {
        this.config = config;
        this.hub = hub;
        this.nanoClock = config.nanoClock();
        this.listener = ServerSocketChannel.open();
        try {
            listener.setOption(StandardSocketOptions.SO_REUSEADDR, true);
            listener.bind(new InetSocketAddress(config.bindAddress(), config.port()), 512);
            listener.configureBlocking(false);
            this.selector = Selector.open();
            listener.register(selector, SelectionKey.OP_ACCEPT);
        } catch (IOException e) {
            listener.close();
            throw new IOException("cannot listen on " + config.bindAddress().getHostAddress() + ":" + config.port()
                    + ": " + e.getMessage(), e);
        }
        this.loop = new Thread(this::run, "glovearm-nio");
        loop.start();
    }

    @Override
    public int port() {
        return listener.socket().getLocalPort();
    }

    @Override
    public int openConnections() {
        return open.get();
    }

    @Override
    public long refusedConnections() {
        return refused.get();
    }

    @Override
    public void close() {
        closing = true;
        selector.wakeup();
        try {
            loop.join(config.closeGraceMs() + 5_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void run() {
        long lastSweep = nanoClock.getAsLong();
        long closeDeadline = Long.MAX_VALUE;
        try {
            while (true) {
                wakePending.set(false);
                drainReady();
                selector.select(50);
                for (Iterator<SelectionKey> it = selector.selectedKeys().iterator(); it.hasNext(); ) {
                    SelectionKey key = it.next();
                    it.remove();
                    handle(key);
                }
                drainReady();
                long now = nanoClock.getAsLong();
                if (closing && closeDeadline == Long.MAX_VALUE) {
                    closeDeadline = now + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs());
                    startClosing();
                }
                if (closing && (clients.isEmpty() || now > closeDeadline)) {
                    break;
                }
                if (now - lastSweep > SWEEP_NANOS) {
                    lastSweep = now;
                    sweep(now);
                }
            }
        } catch (IOException | RuntimeException e) {
            LOG.error("selector loop failed; closing every plain TCP client", e);
        } finally {
            for (Client c : new ArrayList<>(clients)) {
                c.closeNow();
            }
            closeQuietly(listener);
            closeQuietly(selector);
        }
    }

    private void startClosing() {
        closeQuietly(listener);
        for (Client c : new ArrayList<>(clients)) {
            c.closeAfter(null);
        }
    }

    private void handle(SelectionKey key) {
        if (!key.isValid()) {
            return;
        }
        if (key.channel() == listener) {
            acceptAll();
            return;
        }
        Client c = (Client) key.attachment();
        if (key.isReadable()) {
            c.read();
        }
        if (key.isValid() && key.isWritable()) {
            c.flush();
        }
    }

    private void acceptAll() {
        while (!closing) {
            SocketChannel ch;
            try {
                ch = listener.accept();
            } catch (IOException e) {
                LOG.warn("accept failed: {}", e.toString());
                return;
            }
            if (ch == null) {
                return;
            }
            admit(ch);
        }
    }

    private void admit(SocketChannel ch) {
        try {
            ch.configureBlocking(false);
            ch.setOption(StandardSocketOptions.TCP_NODELAY, true);
            if (open.get() >= config.maxConnections()) {
                refused.incrementAndGet();
                // A fresh socket's send buffer is empty: this one line cannot block.
                ch.write(ByteBuffer.wrap((new ServerMessage.Error(NetError.SERVER_FULL, config.maxConnections()
                        + " connections open").line() + "\n").getBytes(StandardCharsets.US_ASCII)));
                ch.close();
                return;
            }
            Client c = new Client(ch);
            c.key = ch.register(selector, SelectionKey.OP_READ, c);
            clients.add(c);
            open.incrementAndGet();
        } catch (IOException e) {
            closeQuietly(ch);
        }
    }

    private void drainReady() {
        for (Client c = ready.poll(); c != null; c = ready.poll()) {
            c.flush();
        }
    }

    private void sweep(long now) {
        for (Client c : new ArrayList<>(clients)) {
            if (c.finishing && now > c.finishDeadlineNanos) {
                c.closeNow();
            } else {
                c.protocol.checkDeadline();
            }
        }
    }

    private static void closeQuietly(AutoCloseable c) {
        try {
            c.close();
        } catch (Exception ignored) {
            // Nothing useful to do when closing an already broken channel fails.
        }
    }

    /** One plain TCP client; every method but {@link #closeAfter} runs on the loop thread. */
    private final class Client implements Peer {
        final SocketChannel ch;
        final Outbox outbox;
        final ClientProtocol protocol;
        final LineFramer framer = new LineFramer(NetCodec.MAX_CLIENT_LINE_BYTES);
        final String remote;
        SelectionKey key;
        ByteBuffer pending;
        boolean closed;
        volatile boolean finishing;
        volatile long finishDeadlineNanos = Long.MAX_VALUE;

        Client(SocketChannel ch) {
            this.ch = ch;
            this.remote = String.valueOf(ch.socket().getRemoteSocketAddress());
            this.outbox = new Outbox(config.replyQueueCapacity(), 1, this::markReady);
            this.protocol = new ClientProtocol(hub, outbox, this, this::isClosing, config.hub());
        }

        /** Called under the outbox's lock: only enqueue, and wake the selector if another thread queued. */
        private void markReady() {
            ready.add(this);
            if (Thread.currentThread() != loop && wakePending.compareAndSet(false, true)) {
                selector.wakeup();
            }
        }

        @Override
        public void closeAfter(String lastLine) {
            finishDeadlineNanos = nanoClock.getAsLong() + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs());
            finishing = true;
            outbox.finish(lastLine);
        }

        boolean isClosing() {
            return finishing;
        }

        @Override
        public String remoteAddress() {
            return remote;
        }

        void read() {
            readBuffer.clear();
            int n;
            try {
                n = ch.read(readBuffer);
            } catch (IOException reset) {
                closeNow();
                return;
            }
            if (n < 0) {
                key.interestOps(key.interestOps() & ~SelectionKey.OP_READ);
                if (!finishing) {
                    // The peer may have half-closed after its last request: drain, then close.
                    closeAfter(null);
                }
                return;
            }
            if (!finishing) {
                framer.feed(readBuffer.array(), 0, n, protocol);
                protocol.checkDeadline();
            }
        }

        void flush() {
            if (closed) {
                return;
            }
            try {
                while (true) {
                    if (pending != null) {
                        ch.write(pending);
                        if (pending.hasRemaining()) {
                            key.interestOps(key.interestOps() | SelectionKey.OP_WRITE);
                            return;
                        }
                        pending = null;
                    }
                    List<Outbox.Item> items = outbox.poll();
                    if (items.isEmpty()) {
                        if (outbox.drained()) {
                            closeNow();
                        } else {
                            key.interestOps(key.interestOps() & ~SelectionKey.OP_WRITE);
                        }
                        return;
                    }
                    pending = join(items);
                }
            } catch (IOException gone) {
                closeNow();
            }
        }

        private ByteBuffer join(List<Outbox.Item> items) {
            int size = 0;
            for (Outbox.Item item : items) {
                size += item.bytes().length;
            }
            ByteBuffer buf = ByteBuffer.allocate(size);
            long now = nanoClock.getAsLong();
            Session s = protocol.session();
            for (Outbox.Item item : items) {
                buf.put(item.bytes());
                if (item.stream() && s != null) {
                    s.countOut(now - item.queuedNanos());
                }
            }
            buf.flip();
            return buf;
        }

        void closeNow() {
            if (closed) {
                return;
            }
            closed = true;
            finishing = true;
            outbox.finish(null);
            key.cancel();
            closeQuietly(ch);
            clients.remove(this);
            open.decrementAndGet();
            protocol.ended();
        }
    }
}
