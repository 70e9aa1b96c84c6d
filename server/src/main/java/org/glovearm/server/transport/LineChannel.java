package org.glovearm.server.transport;

import io.netty.buffer.ByteBuf;
import io.netty.buffer.Unpooled;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandlerContext;
import io.netty.util.concurrent.FastThreadLocal;
import java.util.List;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;

/**
 * A client of the TCP line protocol, plain or under TLS (an {@code SslHandler} before it in the
 * pipeline): bytes are framed into lines by the protocol's own {@link LineFramer} (256-byte cap,
 * an over-long line reported once, not buffered), and each flush writes everything taken from
 * the outbox as one buffer, so one burst costs one write (one TLS record).
 */
final class LineChannel extends ClientChannel {
    /** Where a direct buffer's bytes are copied for the framer; one per event loop. */
    private static final FastThreadLocal<byte[]> SCRATCH = new FastThreadLocal<>() {
        @Override
        protected byte[] initialValue() {
            return new byte[16 * 1024];
        }
    };

    private final LineFramer framer = new LineFramer(NetCodec.MAX_CLIENT_LINE_BYTES);

    LineChannel(Channel channel, Hub hub, TransportConfig config, Listener listener, boolean secured) {
        super(channel, hub, config, listener, String.valueOf(channel.remoteAddress()), secured);
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        ByteBuf buf = (ByteBuf) msg;
        try {
            if (isClosing()) {
                return;
            }
            if (buf.hasArray()) {
                framer.feed(buf.array(), buf.arrayOffset() + buf.readerIndex(), buf.readableBytes(), protocol);
            } else {
                byte[] scratch = SCRATCH.get();
                while (buf.isReadable() && !isClosing()) {
                    int n = Math.min(scratch.length, buf.readableBytes());
                    buf.readBytes(scratch, 0, n);
                    framer.feed(scratch, 0, n, protocol);
                }
            }
            protocol.checkDeadline();
            noteWelcome();
        } finally {
            buf.release();
        }
    }

    @Override
    void write(List<Outbox.Item> items) {
        int size = 0;
        for (Outbox.Item item : items) {
            size += item.bytes().length;
        }
        ByteBuf out = channel.alloc().buffer(size);
        long now = now();
        for (Outbox.Item item : items) {
            out.writeBytes(item.bytes());
            countOut(item, now);
        }
        channel.write(out);
    }

    @Override
    void writeEndAndClose() {
        channel.writeAndFlush(Unpooled.EMPTY_BUFFER).addListener(ChannelFutureListener.CLOSE);
    }
}
