// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.eclipse.jetty.websocket.api.Callback;
import org.eclipse.jetty.websocket.api.Session;
import org.eclipse.jetty.websocket.api.StatusCode;
import org.glovearm.protocol.net.NetError;
import org.glovearm.server.transport.TransportGate;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One browser's WebSocket. Each text message is one line of the TCP protocol (no CR or LF inside)
 * and goes to its {@link TransportGate.Channel}; each line or list block the hub queues for it
 * goes back as one text message, written by this endpoint's own writer thread so that a slow
 * phone never holds up Jetty's threads or the hub. Binary messages and messages with line breaks
 * are answered with an error line and count as bad lines. Public only because Jetty calls the
 * listener methods through method handles; nothing outside this package creates one.
 */
public final class WebSocketEndpoint implements Session.Listener.AutoDemanding, TransportGate.Link {
    private static final Logger LOG = LoggerFactory.getLogger(WebSocketEndpoint.class);
    private static final int THREAD_STACK_BYTES = 256 * 1024;

    private final TransportGate gate;
    private final ScheduledExecutorService timer;
    private final String label;
    private final Set<WebSocketEndpoint> open;
    private volatile Session session;
    private volatile TransportGate.Channel channel;

    /** {@code open} holds the endpoints whose WebSocket is open: this one joins it on open and leaves on end. */
    WebSocketEndpoint(TransportGate gate, ScheduledExecutorService timer, long id, Set<WebSocketEndpoint> open) {
        this.gate = gate;
        this.timer = timer;
        this.label = "glovearm-web-" + id;
        this.open = open;
    }

    @Override
    public void onWebSocketOpen(Session session) {
        this.session = session;
        this.channel = gate.open(this);
        open.add(this);
        new Thread(null, this::writeLoop, label + "-write", THREAD_STACK_BYTES).start();
    }

    @Override
    public void onWebSocketText(String message) {
        if (message.indexOf('\n') >= 0 || message.indexOf('\r') >= 0) {
            channel.onBadInput(NetError.BAD_SYNTAX, "one line per message, without CR or LF");
        } else {
            channel.onLine(message);
        }
    }

    @Override
    public void onWebSocketBinary(ByteBuffer payload, Callback callback) {
        callback.succeed();
        channel.onBadInput(NetError.BAD_SYNTAX, "binary messages are not part of the protocol; send text lines");
    }

    @Override
    public void onWebSocketClose(int statusCode, String reason, Callback callback) {
        end();
        callback.succeed(); // Jetty 12.1's form; the one without a callback is deprecated for removal
    }

    @Override
    public void onWebSocketError(Throwable cause) {
        LOG.debug("{}: {}", label, cause.toString());
        end();
    }

    /** Called by the web timer: applies the protocol's handshake and idle deadlines. */
    void checkDeadline() {
        TransportGate.Channel c = channel;
        if (c != null) {
            c.checkDeadline();
        }
    }

    @Override
    public void ending() {
        try {
            timer.schedule(this::cut, gate.closeGraceMs(), TimeUnit.MILLISECONDS);
        } catch (RejectedExecutionException timerStopped) {
            cut();
        }
    }

    @Override
    public String remoteAddress() {
        Session s = session;
        return s == null ? "?" : "ws:" + s.getRemoteSocketAddress();
    }

    private void end() {
        TransportGate.Channel c = channel;
        if (c != null) {
            c.ended();
        }
        open.remove(this);
    }

    private void writeLoop() {
        try {
            while (true) {
                List<String> texts = channel.take();
                if (texts.isEmpty()) {
                    break;
                }
                for (String text : texts) {
                    send(text);
                }
            }
            session.close(StatusCode.NORMAL, "closed by server", Callback.NOOP);
        } catch (InterruptedException | ExecutionException | TimeoutException ended) {
            // Interrupted at shutdown, the peer gone, or it stopped reading: the link ends either way.
            cut();
        }
    }

    /**
     * Sends one message and waits until Jetty has written it: one message in flight per browser,
     * so what waits stays in the latest-value-wins outbox and memory stays bounded.
     */
    private void send(String text) throws InterruptedException, ExecutionException, TimeoutException {
        CompletableFuture<Void> done = new CompletableFuture<>();
        session.sendText(text, Callback.from(() -> done.complete(null), done::completeExceptionally));
        done.get(gate.idleTimeoutMs(), TimeUnit.MILLISECONDS);
    }

    private void cut() {
        Session s = session;
        if (s != null && s.isOpen()) {
            s.disconnect();
        }
        end();
    }
}
