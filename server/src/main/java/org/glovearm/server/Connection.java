package org.glovearm.server;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.LongSupplier;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.ServerMessage;

/**
 * One TCP (or TLS) connection: a reader thread that frames and decodes lines and hands them to
 * the {@link Hub}, and a writer thread that drains the connection's {@link Outbox}. The reader
 * enforces the handshake and idle deadlines on complete lines, so a peer that trickles bytes
 * without ever finishing a line is cut off like a silent one.
 */
final class Connection implements Peer {
    private static final int THREAD_STACK_BYTES = 256 * 1024;

    private final Socket socket;
    private final Hub hub;
    private final ServerConfig config;
    private final ScheduledExecutorService timer;
    private final Runnable onClosed;
    private final String label;
    private final LongSupplier nanoClock;
    private final Outbox outbox;
    private final AtomicBoolean closed = new AtomicBoolean();
    private volatile boolean finishing;
    private volatile Session session;
    private long lastLineNanos;

    Connection(Socket socket, long id, Hub hub, ServerConfig config, ScheduledExecutorService timer,
            Runnable onClosed) {
        this.socket = socket;
        this.hub = hub;
        this.config = config;
        this.timer = timer;
        this.onClosed = onClosed;
        this.label = "glovearm-conn-" + id;
        this.nanoClock = config.nanoClock;
        this.outbox = new Outbox(config.replyQueueCapacity);
    }

    void start() {
        new Thread(null, this::readLoop, label + "-read", THREAD_STACK_BYTES).start();
        new Thread(null, this::writeLoop, label + "-write", THREAD_STACK_BYTES).start();
    }

    @Override
    public void closeAfter(String lastLine) {
        finishing = true;
        outbox.finish(lastLine);
        try {
            timer.schedule(this::closeNow, config.closeGraceMs, TimeUnit.MILLISECONDS);
        } catch (RejectedExecutionException timerStopped) {
            closeNow();
        }
    }

    @Override
    public String remoteAddress() {
        return String.valueOf(socket.getRemoteSocketAddress());
    }

    /** Cuts the link at once; idempotent. */
    void closeNow() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        outbox.finish(null);
        try {
            socket.close();
        } catch (IOException ignored) {
            // Closing a socket that is already broken has nothing left to report.
        }
        onClosed.run();
    }

    private void readLoop() {
        LineFramer framer = new LineFramer(NetCodec.MAX_CLIENT_LINE_BYTES);
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                lastLineNanos = nanoClock.getAsLong();
                onClientLine(line);
            }

            @Override
            public void onOverflow(long droppedBytes) {
                onBadLine(NetError.LINE_TOO_LONG, droppedBytes + " bytes, at most " + NetCodec.MAX_CLIENT_LINE_BYTES);
            }
        };
        byte[] buffer = new byte[4096];
        lastLineNanos = nanoClock.getAsLong();
        try {
            socket.setSoTimeout((int) Math.min(config.handshakeTimeoutMs, config.idleTimeoutMs));
            InputStream in = socket.getInputStream();
            while (!finishing) {
                int n;
                try {
                    n = in.read(buffer);
                } catch (SocketTimeoutException quiet) {
                    n = 0;
                }
                if (n < 0) {
                    break;
                }
                framer.feed(buffer, 0, n, sink);
                checkDeadline();
            }
        } catch (IOException peerGone) {
            // A reset or a broken TLS record ends the connection like a close.
        } finally {
            Session s = session;
            if (s != null) {
                hub.leave(s);
            }
            if (!finishing) {
                // The peer may have half-closed after its last request: let the writer drain.
                closeAfter(null);
            }
        }
    }

    private void checkDeadline() {
        if (finishing) {
            return;
        }
        long limitMs = session == null ? config.handshakeTimeoutMs : config.idleTimeoutMs;
        if (nanoClock.getAsLong() - lastLineNanos > TimeUnit.MILLISECONDS.toNanos(limitMs)) {
            NetError e = session == null ? NetError.HANDSHAKE_REQUIRED : NetError.IDLE_TIMEOUT;
            kick(e, "no complete line for " + limitMs + " ms");
        }
    }

    private void onClientLine(String line) {
        if (finishing) {
            return;
        }
        Session s = session;
        ClientMessage message;
        try {
            message = NetCodec.parseClient(line);
        } catch (NetProtocolException e) {
            if (s == null) {
                kick(e.error(), e.getMessage());
            } else {
                hub.badLine(s, e.error(), e.getMessage());
            }
            return;
        }
        if (s != null) {
            hub.handle(s, message);
        } else if (message instanceof ClientMessage.Hello) {
            admit((ClientMessage.Hello) message);
        } else {
            kick(NetError.HANDSHAKE_REQUIRED, "first line must be 'hello v=" + NetCodec.VERSION + " role=R name=N token=T'");
        }
    }

    private void admit(ClientMessage.Hello hello) {
        try {
            session = hub.admit(hello, outbox, this);
            socket.setSoTimeout((int) Math.min(config.idleTimeoutMs, Integer.MAX_VALUE));
        } catch (NetProtocolException e) {
            kick(e.error(), e.getMessage());
        } catch (IOException e) {
            closeNow();
        }
    }

    private void onBadLine(NetError error, String detail) {
        Session s = session;
        if (s == null) {
            kick(error, detail);
        } else {
            hub.badLine(s, error, detail);
        }
    }

    private void kick(NetError error, String detail) {
        closeAfter(new ServerMessage.Error(error, detail).line() + "\n");
    }

    private void writeLoop() {
        try {
            OutputStream out = new BufferedOutputStream(socket.getOutputStream(), 8192);
            while (true) {
                List<Outbox.Item> items = outbox.take();
                if (items.isEmpty()) {
                    break;
                }
                for (Outbox.Item item : items) {
                    out.write(item.text().getBytes(StandardCharsets.ISO_8859_1));
                    if (item.stream()) {
                        countStream(item);
                    }
                }
                out.flush();
            }
        } catch (IOException | InterruptedException ended) {
            // The peer went away or the server is stopping: the connection ends either way.
        } finally {
            closeNow();
        }
    }

    private void countStream(Outbox.Item item) {
        Session s = session;
        if (s != null) {
            s.countOut(nanoClock.getAsLong() - item.queuedNanos());
        }
    }
}
