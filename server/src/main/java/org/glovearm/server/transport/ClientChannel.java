package org.glovearm.server.transport;

import io.netty.channel.Channel;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.channel.socket.ChannelInputShutdownEvent;
import io.netty.handler.ssl.SslCloseCompletionEvent;
import io.netty.handler.ssl.SslHandshakeCompletionEvent;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;
import org.glovearm.server.hub.ClientProtocol;
import org.glovearm.server.hub.Session;
import org.glovearm.server.hub.Peer;

/**
 * One client on an event loop, whatever its framing (TCP lines, TLS, WebSocket messages): its
 * {@link Outbox} and {@link ClientProtocol}, the writer that drains the outbox, and the close.
 * An outbox that turns non-empty queues one flush on the client's loop per burst; the flush
 * writes while the channel is writable (below {@link Listener#WATER_MARK}), so a slow reader's
 * lines stay in its latest-value-wins outbox and not in the event loop's buffers. The handshake
 * and idle deadlines and the close grace are the {@link Listener}'s sweep's, on another thread,
 * which {@link ClientProtocol#checkDeadline} allows; every other method runs on the loop.
 */
abstract class ClientChannel extends ChannelInboundHandlerAdapter implements Peer, Listener.Swept {
    private static final Logger LOG = LoggerFactory.getLogger(ClientChannel.class);

    final Channel channel;
    final Outbox outbox;
    final ClientProtocol protocol;
    private final TransportConfig config;
    private final Listener listener;
    private final String remote;
    private final AtomicBoolean flushQueued = new AtomicBoolean();
    private volatile boolean finishing;
    private volatile long finishDeadlineNanos = Long.MAX_VALUE;
    /** False while a TLS handshake is under way: no line can reach the client, so a late one is cut without one. */
    private volatile boolean secured;
    private boolean lastWriteQueued;
    private boolean welcomeNoted;
    private boolean ended;

    /** @param secured false when TLS still has to complete its handshake */
    ClientChannel(Channel channel, Hub hub, TransportConfig config, Listener listener, String remote, boolean secured) {
        this.channel = channel;
        this.config = config;
        this.listener = listener;
        this.remote = remote;
        this.secured = secured;
        this.outbox = new Outbox(config.replyQueueCapacity(), 1, this::markReady);
        this.protocol = new ClientProtocol(hub, outbox, this, this::isClosing, config.hub());
        listener.track(this);
        Admission.Ticket ticket = channel.attr(Admission.TICKET).get();
        if (ticket != null) {
            ticket.onDisplaced = this::displaced;
        }
    }

    /** Called after each line: once the hello is accepted the connection's slot is its own. */
    final void noteWelcome() {
        if (!welcomeNoted && protocol.session() != null) {
            welcomeNoted = true;
            listener.welcomed(channel);
        }
    }

    /** Its slot went to a newcomer before it said hello: it is told so, if a line can reach it. */
    private void displaced() {
        if (secured) {
            closeAfter(new ServerMessage.Error(NetError.SERVER_FULL,
                    "server full; a connection that has not said hello gives way to other addresses").line() + "\n");
        } else {
            cut();
        }
    }

    /** Writes the taken items, unflushed; counts the stream lines' time in the server. */
    abstract void write(List<Outbox.Item> items);

    /** Everything was written: end the link the way its framing ends (a TLS close_notify, a WebSocket close). */
    abstract void writeEndAndClose();

    final boolean isClosing() {
        return finishing;
    }

    /** Records how long a stream line waited in the server, for the status table. */
    final void countOut(Outbox.Item item, long nowNanos) {
        Session s = protocol.session();
        if (item.stream() && s != null) {
            s.countOut(nowNanos - item.queuedNanos());
        }
    }

    final long now() {
        return config.nanoClock().getAsLong();
    }

    /** Called under the outbox's lock: only queues the flush, once per burst. */
    private void markReady() {
        if (flushQueued.compareAndSet(false, true)) {
            channel.eventLoop().execute(this::flush);
        }
    }

    private void flush() {
        flushQueued.set(false);
        if (ended || lastWriteQueued) {
            return;
        }
        boolean wrote = false;
        while (channel.isWritable()) {
            List<Outbox.Item> items = outbox.poll();
            if (items.isEmpty()) {
                if (outbox.drained()) {
                    lastWriteQueued = true;
                    writeEndAndClose();
                    return;
                }
                break;
            }
            write(items);
            wrote = true;
        }
        if (wrote) {
            channel.flush();
        }
    }

    @Override
    public void channelWritabilityChanged(ChannelHandlerContext ctx) {
        if (channel.isWritable()) {
            flush();
        }
        ctx.fireChannelWritabilityChanged();
    }

    @Override
    public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
        if (evt instanceof SslHandshakeCompletionEvent handshake) {
            if (handshake.isSuccess()) {
                secured = true;
            } else {
                cut();
            }
        } else if (evt instanceof ChannelInputShutdownEvent || evt instanceof SslCloseCompletionEvent) {
            // The peer may have half-closed after its last request: send what is queued, then close.
            if (!finishing) {
                closeAfter(null);
            }
        }
        ctx.fireUserEventTriggered(evt);
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        // A reset, a broken TLS record or a bad frame ends the connection like a close.
        LOG.debug("{}: {}", remote, cause.toString());
        cut();
    }

    @Override
    public void channelInactive(ChannelHandlerContext ctx) {
        if (!ended) {
            ended = true;
            finishing = true;
            outbox.finish(null);
            listener.untrack(this);
            protocol.ended();
        }
        ctx.fireChannelInactive();
    }

    @Override
    public void closeAfter(String lastLine) {
        if (!finishing) {
            finishDeadlineNanos = now() + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs());
            finishing = true;
        }
        outbox.finish(lastLine);
    }

    @Override
    public String remoteAddress() {
        return remote;
    }

    @Override
    public void sweep(long nowNanos) {
        if (finishing) {
            if (nowNanos > finishDeadlineNanos) {
                cut();
            }
        } else if (!secured) {
            if (protocol.isLate()) {
                cut();
            }
        } else {
            protocol.checkDeadline();
        }
    }

    /**
     * Stops every further write from the outbox: the caller writes the link's last frame and
     * closes after it (the sweep cuts the link if that does not happen within the close grace).
     */
    final void abandonOutbox() {
        if (!finishing) {
            finishDeadlineNanos = now() + TimeUnit.MILLISECONDS.toNanos(config.closeGraceMs());
            finishing = true;
        }
        lastWriteQueued = true;
        outbox.finish(null);
    }

    @Override
    public void finish() {
        closeAfter(null);
    }

    @Override
    public void cut() {
        finishing = true;
        outbox.finish(null);
        channel.close();
    }
}
