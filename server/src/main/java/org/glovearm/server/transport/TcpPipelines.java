package org.glovearm.server.transport;

import io.netty.buffer.Unpooled;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.socket.SocketChannel;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslHandler;
import java.nio.charset.StandardCharsets;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.hub.Hub;

/**
 * The TCP listener's pipeline: {@code [SslHandler] -> LineChannel}. Over the cap, a plain client
 * gets {@code error:16} (a fresh socket's send buffer takes the one line) and a TLS one is
 * closed at once, with no TLS work spent on it.
 */
final class TcpPipelines implements Listener.Pipelines {
    private final Hub hub;
    private final TransportConfig config;
    private final SslContext tls;

    /** @param tls null for plain TCP */
    TcpPipelines(Hub hub, TransportConfig config, SslContext tls) {
        this.hub = hub;
        this.config = config;
        this.tls = tls;
    }

    @Override
    public void admitted(SocketChannel ch, Listener listener) {
        if (tls != null) {
            ch.pipeline().addLast("tls", Tls.handler(tls, ch, config));
        }
        ch.pipeline().addLast("lines", new LineChannel(ch, hub, config, listener, tls == null));
    }

    @Override
    public void refused(SocketChannel ch) {
        if (tls != null) {
            ch.close();
            return;
        }
        byte[] line = (new ServerMessage.Error(NetError.SERVER_FULL, config.maxConnections() + " connections open").line()
                + "\n").getBytes(StandardCharsets.US_ASCII);
        ch.writeAndFlush(Unpooled.wrappedBuffer(line)).addListener(ChannelFutureListener.CLOSE);
    }
}
