package org.glovearm.server.transport;

import io.netty.bootstrap.ServerBootstrap;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFuture;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelOption;
import io.netty.channel.WriteBufferWaterMark;
import io.netty.channel.socket.SocketChannel;
import io.netty.channel.socket.nio.NioServerSocketChannel;
import io.netty.util.concurrent.ScheduledFuture;
import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.LongSupplier;

/**
 * One listening port on the {@link EventLoops}: gives each connection a slot under the cap
 * ({@link Admission}: one that has not said hello yet may give way to a newcomer) and its pipeline, and sweeps the deadlines of everything it serves every 50 ms (a
 * deadline is counted on complete lines, so a peer trickling bytes is cut like a silent one).
 */
final class Listener implements Transport {
    /** What differs between the listeners: the pipeline of an admitted connection and the refusal of one over the cap. */
    interface Pipelines {
        void admitted(SocketChannel ch, Listener listener);

        void refused(SocketChannel ch);
    }

    /** Something with a deadline that the sweep checks: a client, or an HTTP connection before its upgrade. */
    interface Swept {
        void sweep(long nowNanos);

        /** The server is stopping: end after what is queued (a client) or at once (an idle HTTP connection). */
        void finish();

        /** Cuts at once (the server is stopping and the grace period is over). */
        void cut();
    }

    static final long SWEEP_MS = 50;
    /**
     * Bytes the event loop may hold for one client beyond what its socket took: above the high
     * mark the client counts as not reading and further lines wait in its latest-value-wins
     * outbox instead, so a slow reader costs a bounded, small amount of memory.
     */
    static final WriteBufferWaterMark WATER_MARK = new WriteBufferWaterMark(8 * 1024, 32 * 1024);

    private final EventLoops loops;
    private final Channel server;
    private final LongSupplier nanoClock;
    private final Set<Swept> swept = ConcurrentHashMap.newKeySet();
    private final Admission admission;
    private final AtomicLong refused = new AtomicLong();
    private final AtomicLong displaced = new AtomicLong();
    private final ScheduledFuture<?> sweeper;

    Listener(EventLoops loops, InetAddress bind, int port, int maxConnections, LongSupplier nanoClock,
            Pipelines pipelines) throws IOException {
        this.loops = loops;
        this.nanoClock = nanoClock;
        this.admission = new Admission(maxConnections);
        ServerBootstrap b = new ServerBootstrap()
                .group(loops.group())
                .channel(NioServerSocketChannel.class)
                .option(ChannelOption.SO_BACKLOG, 512)
                .option(ChannelOption.SO_REUSEADDR, true)
                .childOption(ChannelOption.TCP_NODELAY, true)
                .childOption(ChannelOption.ALLOW_HALF_CLOSURE, true)
                .childOption(ChannelOption.WRITE_BUFFER_WATER_MARK, WATER_MARK)
                .childHandler(new ChannelInitializer<SocketChannel>() {
                    @Override
                    protected void initChannel(SocketChannel ch) {
                        admit(ch, pipelines);
                    }
                });
        ChannelFuture bound = b.bind(new InetSocketAddress(bind, port)).awaitUninterruptibly();
        if (!bound.isSuccess()) {
            throw new IOException("cannot listen on " + bind.getHostAddress() + ":" + port + ": "
                    + bound.cause().getMessage(), bound.cause());
        }
        this.server = bound.channel();
        this.sweeper = server.eventLoop().scheduleWithFixedDelay(this::sweep, SWEEP_MS, SWEEP_MS, TimeUnit.MILLISECONDS);
        loops.add(this);
    }

    /** Gives the connection a slot (perhaps another's, see {@link Admission}) and its pipeline, or refuses it. */
    private void admit(SocketChannel ch, Pipelines pipelines) {
        InetSocketAddress remote = ch.remoteAddress();
        if (remote == null) {
            ch.close(); // reset before it reached the pipeline
            return;
        }
        Admission.Entry entry = admission.enter(remote.getAddress(), ch);
        Admission.Ticket ticket = entry.ticket();
        if (ticket == null) {
            refused.incrementAndGet();
            pipelines.refused(ch);
            return;
        }
        if (entry.displaced() != null) {
            displaced.incrementAndGet();
            Admission.Ticket d = entry.displaced();
            Runnable tell = d.onDisplaced;
            d.channel.eventLoop().execute(tell != null ? tell : d.channel::close);
        }
        ch.attr(Admission.TICKET).set(ticket);
        ch.closeFuture().addListener(f -> admission.release(ticket));
        ch.pipeline().addLast("heard", new ChannelInboundHandlerAdapter() {
            @Override
            public void channelRead(ChannelHandlerContext ctx, Object msg) {
                ticket.heard = true;
                ctx.pipeline().remove(this);
                ctx.fireChannelRead(msg);
            }
        });
        pipelines.admitted(ch, this);
    }

    /** The connection finished its hello: its slot can no longer be taken by a newcomer. */
    void welcomed(Channel ch) {
        Admission.Ticket t = ch.attr(Admission.TICKET).get();
        if (t != null) {
            admission.welcomed(t);
        }
    }

    /** Unwelcomed connections that gave their slot to a newcomer from another address. */
    long displacedConnections() {
        return displaced.get();
    }

    void track(Swept s) {
        swept.add(s);
    }

    void untrack(Swept s) {
        swept.remove(s);
    }

    private void sweep() {
        long now = nanoClock.getAsLong();
        for (Swept s : swept) {
            s.sweep(now);
        }
    }

    @Override
    public int port() {
        return ((InetSocketAddress) server.localAddress()).getPort();
    }

    @Override
    public int openConnections() {
        return admission.used();
    }

    @Override
    public long refusedConnections() {
        return refused.get();
    }

    void stopAccepting() {
        server.close().awaitUninterruptibly();
        for (Swept s : swept) {
            s.finish();
        }
    }

    /**
     * Waits until every connection is gone or the deadline passes (the sweep keeps cutting those
     * past their own close grace meanwhile), then cuts what is left.
     */
    void drainUntil(long deadlineNanos) {
        while (admission.used() > 0 && System.nanoTime() < deadlineNanos) {
            try {
                Thread.sleep(5);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
        sweeper.cancel(false);
        List<Swept> left = new ArrayList<>(swept);
        for (Swept s : left) {
            s.cut();
        }
    }

    /** Stops accepting and cuts every connection at once; the event loops themselves stay up. */
    void close() {
        loops.remove(this);
        stopAccepting();
        drainUntil(System.nanoTime());
    }
}
