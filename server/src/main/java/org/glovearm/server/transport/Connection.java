// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.util.List;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.LongSupplier;
import javax.net.ssl.SSLSocket;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.server.hub.ClientProtocol;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;
import org.glovearm.server.hub.Peer;
import org.glovearm.server.hub.Session;

/**
 * One blocking (TLS) connection of the {@link ThreadedTransport}: a reader thread that frames
 * lines into a {@link ClientProtocol}, and a writer thread that drains the connection's
 * {@link Outbox}. The deadlines are checked by the reader after every read and, since a read on
 * an {@code SSLSocket} returns only after a whole TLS record (a peer trickling a record's bytes
 * keeps it blocked), by the transport's sweep through {@link #sweep}.
 */
final class Connection implements Peer {
    private static final int THREAD_STACK_BYTES = 256 * 1024;

    private final Socket socket;
    private final TransportConfig config;
    private final ScheduledExecutorService timer;
    private final Runnable onClosed;
    private final String label;
    private final LongSupplier nanoClock;
    private final Outbox outbox;
    private final ClientProtocol protocol;
    private final AtomicBoolean closed = new AtomicBoolean();
    private volatile boolean finishing;
    /** True once the TLS handshake completed (always for a plain socket): a line can then be written. */
    private volatile boolean handshaken;

    Connection(Socket socket, long id, Hub hub, TransportConfig config, ScheduledExecutorService timer,
            Runnable onClosed) {
        this.socket = socket;
        this.config = config;
        this.timer = timer;
        this.onClosed = onClosed;
        this.label = "glovearm-conn-" + id;
        this.nanoClock = config.nanoClock();
        this.outbox = new Outbox(config.replyQueueCapacity(), 1);
        this.protocol = new ClientProtocol(hub, outbox, this, this::isClosing, config.hub());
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
            timer.schedule(this::closeNow, config.closeGraceMs(), TimeUnit.MILLISECONDS);
        } catch (RejectedExecutionException timerStopped) {
            closeNow();
        }
    }

    boolean isClosing() {
        return finishing;
    }

    @Override
    public String remoteAddress() {
        return String.valueOf(socket.getRemoteSocketAddress());
    }

    /**
     * Run by the transport's timer: kicks a client past its deadline. One that has not even
     * completed the TLS handshake is cut at once, since no error line can reach it.
     */
    void sweep() {
        if (finishing || closed.get() || !protocol.isLate()) {
            return;
        }
        if (handshaken) {
            protocol.checkDeadline();
        } else {
            closeNow();
        }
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
        byte[] buffer = new byte[4096];
        try {
            if (socket instanceof SSLSocket tlsSocket) {
                // A peer silent for the whole deadline is gone (a timed-out handshake cannot go on);
                // one that trickles bytes is cut by the sweep.
                socket.setSoTimeout((int) config.handshakeTimeoutMs());
                tlsSocket.startHandshake();
            }
            handshaken = true;
            socket.setSoTimeout((int) Math.min(config.handshakeTimeoutMs(), config.idleTimeoutMs()));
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
                framer.feed(buffer, 0, n, protocol);
                protocol.checkDeadline();
            }
        } catch (IOException peerGone) {
            // A reset or a broken TLS record ends the connection like a close.
        } finally {
            protocol.ended();
            if (!finishing) {
                // The peer may have half-closed after its last request: let the writer drain.
                closeAfter(null);
            }
        }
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
                    out.write(item.bytes());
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
        Session s = protocol.session();
        if (s != null) {
            s.countOut(nanoClock.getAsLong() - item.queuedNanos());
        }
    }
}
