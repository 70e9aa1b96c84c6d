package org.glovearm.server.transport;

import io.netty.buffer.Unpooled;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.channel.socket.SocketChannel;
import io.netty.handler.codec.http.DefaultFullHttpResponse;
import io.netty.handler.codec.http.FullHttpRequest;
import io.netty.handler.codec.http.FullHttpResponse;
import io.netty.handler.codec.http.HttpHeaderNames;
import io.netty.handler.codec.http.HttpHeaderValues;
import io.netty.handler.codec.http.HttpMethod;
import io.netty.handler.codec.http.HttpObjectAggregator;
import io.netty.handler.codec.http.HttpResponseStatus;
import io.netty.handler.codec.http.HttpServerCodec;
import io.netty.handler.codec.http.HttpUtil;
import io.netty.handler.codec.http.HttpVersion;
import io.netty.handler.codec.http.websocketx.WebSocketFrameAggregator;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolConfig;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolHandler;
import io.netty.handler.ssl.SslContext;
import io.netty.util.ReferenceCountUtil;
import java.io.IOException;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.glovearm.server.hub.Hub;

/**
 * The web app's port on the server's {@link EventLoops}: the page's files over HTTP/1.1 and the
 * WebSocket at {@code /ws} whose messages are the TCP protocol's lines ({@link WebClient}), over
 * TLS when the server has a key store. One pipeline a connection:
 * {@code [SslHandler] -> HttpServerCodec -> HttpObjectAggregator -> UpgradeCap ->
 * WebSocketServerProtocolHandler -> WebSocketFrameAggregator -> HttpConnection}, where the last is
 * replaced by a {@link WebClient} once the upgrade completes. Open WebSockets are capped exactly:
 * an upgrade takes a slot before it is answered, so racing upgrades cannot pass the cap.
 * An HTTP connection that completes no request within the hello deadline is cut, so idle or
 * trickling connections cannot pile up; TCP connections count against the server's cap too.
 */
public final class WebListener implements AutoCloseable {
    /** One of the page's files, and its content type. */
    public record Page(byte[] body, String contentType) {
    }

    /** The path the WebSocket is served on. */
    public static final String WS_PATH = "/ws";
    private static final int MAX_REQUEST_BYTES = 8192;

    private final Hub hub;
    private final TransportConfig config;
    private final Map<String, Page> pages;
    private final Map<String, String> pageHeaders;
    private final int maxWebSockets;
    private final WebSocketServerProtocolConfig wsConfig;
    private final SslContext tls;
    private final AtomicInteger webSockets = new AtomicInteger();
    private final Listener listener;

    /** See {@link TransportGate#serveWeb}. */
    WebListener(EventLoops loops, Hub hub, TransportConfig config, SslContext tls, InetAddress bind, int port,
            int maxWebSockets, int maxMessageBytes, Map<String, Page> pages, Map<String, String> pageHeaders)
            throws IOException {
        this.hub = hub;
        this.config = config;
        this.tls = tls;
        this.pages = Map.copyOf(pages);
        this.pageHeaders = Map.copyOf(pageHeaders);
        this.maxWebSockets = maxWebSockets;
        this.wsConfig = WebSocketServerProtocolConfig.newBuilder()
                .websocketPath(WS_PATH)
                .checkStartsWith(false)
                .handshakeTimeoutMillis(config.handshakeTimeoutMs())
                .handleCloseFrames(true)
                .dropPongFrames(true)
                .maxFramePayloadLength(maxMessageBytes)
                .expectMaskedFrames(true)
                .allowMaskMismatch(false)
                .allowExtensions(false)
                .closeOnProtocolViolation(true)
                .withUTF8Validator(true)
                .build();
        this.listener = new Listener(loops, bind, port, config.maxConnections(), config.nanoClock(),
                new Listener.Pipelines() {
                    @Override
                    public void admitted(SocketChannel ch, Listener l) {
                        pipeline(ch, l, maxMessageBytes);
                    }

                    @Override
                    public void refused(SocketChannel ch) {
                        ch.close();
                    }
                });
    }

    private void pipeline(SocketChannel ch, Listener l, int maxMessageBytes) {
        if (tls != null) {
            ch.pipeline().addLast(Tls.handler(tls, ch, config));
        }
        ch.pipeline().addLast(new HttpServerCodec(4096, MAX_REQUEST_BYTES, MAX_REQUEST_BYTES),
                new HttpObjectAggregator(MAX_REQUEST_BYTES),
                new UpgradeCap(),
                new WebSocketServerProtocolHandler(wsConfig),
                new WebSocketFrameAggregator(maxMessageBytes),
                new HttpConnection(ch, l));
    }

    public int port() {
        return listener.port();
    }

    /** True when served over TLS (https, wss). */
    public boolean secure() {
        return tls != null;
    }

    /** WebSockets open right now, upgrades under way included. */
    public int openWebSockets() {
        return webSockets.get();
    }

    /** Stops serving: open WebSockets are cut, their clients leave the hub. */
    @Override
    public void close() {
        listener.close();
    }

    private boolean takeSlot() {
        while (true) {
            int n = webSockets.get();
            if (n >= maxWebSockets) {
                return false;
            }
            if (webSockets.compareAndSet(n, n + 1)) {
                return true;
            }
        }
    }

    private static String path(String uri) {
        int q = uri.indexOf('?');
        return q < 0 ? uri : uri.substring(0, q);
    }

    private static boolean isUpgrade(FullHttpRequest request) {
        return path(request.uri()).equals(WS_PATH)
                && request.headers().containsValue(HttpHeaderNames.UPGRADE, HttpHeaderValues.WEBSOCKET, true);
    }

    private static void respond(ChannelHandlerContext ctx, FullHttpRequest request, FullHttpResponse response) {
        boolean keepAlive = HttpUtil.isKeepAlive(request) && response.status().code() < 500;
        if (!response.headers().contains(HttpHeaderNames.CONTENT_LENGTH)) {
            HttpUtil.setContentLength(response, response.content().readableBytes());
        }
        if (!keepAlive) {
            response.headers().set(HttpHeaderNames.CONNECTION, HttpHeaderValues.CLOSE);
            ctx.writeAndFlush(response).addListener(ChannelFutureListener.CLOSE);
        } else {
            ctx.writeAndFlush(response);
        }
    }

    private static FullHttpResponse status(HttpResponseStatus status) {
        return new DefaultFullHttpResponse(HttpVersion.HTTP_1_1, status,
                Unpooled.copiedBuffer(status + "\n", StandardCharsets.US_ASCII));
    }

    /** Takes a WebSocket slot for an upgrade before Netty answers it, or answers 503; one slot per connection. */
    private final class UpgradeCap extends ChannelInboundHandlerAdapter {
        private boolean holdsSlot;

        @Override
        public void channelRead(ChannelHandlerContext ctx, Object msg) {
            if (msg instanceof FullHttpRequest request && isUpgrade(request) && !holdsSlot) {
                if (!takeSlot()) {
                    FullHttpResponse full = status(HttpResponseStatus.SERVICE_UNAVAILABLE);
                    full.headers().set(HttpHeaderNames.CONNECTION, HttpHeaderValues.CLOSE);
                    HttpUtil.setContentLength(full, full.content().readableBytes());
                    ReferenceCountUtil.release(msg);
                    ctx.writeAndFlush(full).addListener(ChannelFutureListener.CLOSE);
                    return;
                }
                holdsSlot = true;
                ctx.channel().closeFuture().addListener(f -> webSockets.decrementAndGet());
            }
            ctx.fireChannelRead(msg);
        }
    }

    /**
     * An HTTP connection before its upgrade: serves the listed pages (GET and HEAD only, no
     * path resolution, so nothing else can be reached) and, on the upgrade, hands the
     * connection to a {@link WebClient}.
     */
    private final class HttpConnection extends ChannelInboundHandlerAdapter implements Listener.Swept {
        private final SocketChannel ch;
        private final Listener listener;
        private volatile long lastRequestNanos;

        HttpConnection(SocketChannel ch, Listener listener) {
            this.ch = ch;
            this.listener = listener;
            this.lastRequestNanos = config.nanoClock().getAsLong();
            listener.track(this);
        }

        @Override
        public void channelRead(ChannelHandlerContext ctx, Object msg) {
            if (!(msg instanceof FullHttpRequest request)) {
                ReferenceCountUtil.release(msg);
                return;
            }
            try {
                lastRequestNanos = config.nanoClock().getAsLong();
                serve(ctx, request);
            } finally {
                request.release();
            }
        }

        private void serve(ChannelHandlerContext ctx, FullHttpRequest request) {
            if (!request.decoderResult().isSuccess()) {
                respond(ctx, request, status(HttpResponseStatus.BAD_REQUEST));
                return;
            }
            Page page = pages.get(path(request.uri()));
            if (page == null) {
                respond(ctx, request, status(HttpResponseStatus.NOT_FOUND));
                return;
            }
            boolean head = HttpMethod.HEAD.equals(request.method());
            if (!head && !HttpMethod.GET.equals(request.method())) {
                FullHttpResponse r = status(HttpResponseStatus.METHOD_NOT_ALLOWED);
                r.headers().set(HttpHeaderNames.ALLOW, "GET, HEAD");
                respond(ctx, request, r);
                return;
            }
            FullHttpResponse r = new DefaultFullHttpResponse(HttpVersion.HTTP_1_1, HttpResponseStatus.OK,
                    head ? Unpooled.EMPTY_BUFFER : Unpooled.wrappedBuffer(page.body()));
            r.headers().set(HttpHeaderNames.CONTENT_TYPE, page.contentType());
            r.headers().set(HttpHeaderNames.CONTENT_LENGTH, page.body().length);
            pageHeaders.forEach(r.headers()::set);
            respond(ctx, request, r);
        }

        @Override
        public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
            if (evt instanceof WebSocketServerProtocolHandler.HandshakeComplete) {
                listener.untrack(this);
                ctx.pipeline().replace(this, "ws", new WebClient(ch, hub, config, listener));
                return;
            }
            ctx.fireUserEventTriggered(evt);
        }

        @Override
        public void channelInactive(ChannelHandlerContext ctx) {
            listener.untrack(this);
            ctx.fireChannelInactive();
        }

        @Override
        public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
            ctx.close();
        }

        @Override
        public void sweep(long nowNanos) {
            if (nowNanos - lastRequestNanos > TimeUnit.MILLISECONDS.toNanos(config.handshakeTimeoutMs())) {
                ch.close();
            }
        }

        @Override
        public void finish() {
            ch.close();
        }

        @Override
        public void cut() {
            ch.close();
        }
    }
}
