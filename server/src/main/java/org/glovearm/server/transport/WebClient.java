package org.glovearm.server.transport;

import io.netty.buffer.Unpooled;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.TooLongFrameException;
import io.netty.handler.codec.http.websocketx.BinaryWebSocketFrame;
import io.netty.handler.codec.http.websocketx.CloseWebSocketFrame;
import io.netty.handler.codec.http.websocketx.CorruptedWebSocketFrameException;
import io.netty.handler.codec.http.websocketx.TextWebSocketFrame;
import io.netty.handler.codec.http.websocketx.WebSocketCloseStatus;
import io.netty.util.ReferenceCountUtil;
import java.util.List;
import org.glovearm.protocol.net.NetError;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;

/**
 * One browser's WebSocket, after the upgrade: each text message is one line of the TCP protocol
 * (no CR or LF inside), each line or list block queued for it goes out as one text message.
 * Binary messages and messages with line breaks are bad lines. A message over the size cap
 * ends the socket with 1009, and broken framing (unmasked, invalid UTF-8) with Netty's own
 * close status (1002, 1007), sent by its decoder before the error reaches here.
 */
final class WebClient extends ClientChannel {
    WebClient(Channel channel, Hub hub, TransportConfig config, Listener listener) {
        super(channel, hub, config, listener, "ws:" + channel.remoteAddress(), true);
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        try {
            if (isClosing()) {
                return;
            }
            if (msg instanceof TextWebSocketFrame text) {
                String line = text.text();
                if (line.indexOf('\n') >= 0 || line.indexOf('\r') >= 0) {
                    protocol.bad(NetError.BAD_SYNTAX, "one line per message, without CR or LF");
                } else {
                    protocol.onLine(line);
                    noteWelcome();
                }
            } else if (msg instanceof BinaryWebSocketFrame) {
                protocol.bad(NetError.BAD_SYNTAX, "binary messages are not part of the protocol; send text lines");
            }
        } finally {
            ReferenceCountUtil.release(msg);
        }
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        if (cause instanceof CorruptedWebSocketFrameException) {
            // The decoder has written its close frame (1002, 1007, 1009) and closes after it.
            abandonOutbox();
        } else if (cause instanceof TooLongFrameException) {
            // A fragmented message over the cap, from the aggregator: closed as the decoder closes a big frame.
            abandonOutbox();
            channel.writeAndFlush(new CloseWebSocketFrame(WebSocketCloseStatus.MESSAGE_TOO_BIG))
                    .addListener(ChannelFutureListener.CLOSE);
        } else {
            super.exceptionCaught(ctx, cause);
        }
    }

    @Override
    void write(List<Outbox.Item> items) {
        long now = now();
        for (Outbox.Item item : items) {
            byte[] b = item.bytes();
            int length = b.length > 0 && b[b.length - 1] == '\n' ? b.length - 1 : b.length;
            channel.write(new TextWebSocketFrame(Unpooled.wrappedBuffer(b, 0, length)));
            countOut(item, now);
        }
    }

    @Override
    void writeEndAndClose() {
        channel.writeAndFlush(new CloseWebSocketFrame(WebSocketCloseStatus.NORMAL_CLOSURE.code(), "closed by server"))
                .addListener(ChannelFutureListener.CLOSE);
    }
}
