package org.glovearm.server;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.net.ssl.SSLContext;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.ServerMessage;

/**
 * The doorway for transports that live outside this package (the WebSocket endpoint in
 * {@code org.glovearm.server.web}): each of their clients gets a {@link Channel} that speaks the
 * TCP protocol's lines to the same {@link Hub}, so roles, tokens, routing, strikes and the status
 * table are the TCP server's own. The transport only frames messages into lines and writes what
 * {@link Channel#take} hands it. Mirrors {@link Connection}'s line handling, without a socket.
 */
public final class TransportGate {
    /** What the transport does for its channel. */
    public interface Link {
        /**
         * The channel is ending: its writer will find the last text in {@link Channel#take} and
         * then an empty list; the transport cuts the link after {@link #closeGraceMs} regardless.
         */
        void ending();

        /** Where the client connects from, for logs. */
        String remoteAddress();
    }

    private final Hub hub;
    private final ServerConfig config;

    private TransportGate(Hub hub, ServerConfig config) {
        this.hub = hub;
        this.config = config;
    }

    public static TransportGate of(GloveServer server) {
        return new TransportGate(server.hub(), server.config());
    }

    public Channel open(Link link) {
        return new Channel(link);
    }

    public long closeGraceMs() {
        return config.closeGraceMs;
    }

    public long idleTimeoutMs() {
        return config.idleTimeoutMs;
    }

    /** The TCP listener's TLS context, so that the web app is served over TLS too; null when plain. */
    public SSLContext tlsContext() throws IOException {
        return config.tls == null ? null : config.tls.serverContext();
    }

    /** One client of a foreign transport, from its first line to its end. Thread-safe. */
    public final class Channel implements Peer {
        private final Link link;
        private final Outbox outbox = new Outbox(config.replyQueueCapacity, 1);
        private volatile Session session;
        private volatile boolean finishing;
        private volatile long lastLineNanos = config.nanoClock.getAsLong();

        private Channel(Link link) {
            this.link = link;
        }

        /** One complete line from the client, without terminator. */
        public void onLine(String line) {
            if (finishing) {
                return;
            }
            lastLineNanos = config.nanoClock.getAsLong();
            Session s = session;
            ClientMessage message;
            try {
                message = NetCodec.parseClient(line);
            } catch (NetProtocolException e) {
                onBadInput(e.error(), e.getMessage());
                return;
            }
            if (s != null) {
                hub.handle(s, message);
            } else if (message instanceof ClientMessage.Hello) {
                admit((ClientMessage.Hello) message);
            } else {
                kick(NetError.HANDSHAKE_REQUIRED, "first line must be 'hello v=" + NetCodec.VERSION
                        + " role=R name=N token=T'");
            }
        }

        /**
         * Input the transport refused before it became a line (a binary message, a message with
         * a line break): answered like a bad line, so it counts as a strike once admitted.
         */
        public void onBadInput(NetError error, String detail) {
            if (finishing) {
                return;
            }
            Session s = session;
            if (s == null) {
                kick(error, detail);
            } else {
                hub.badLine(s, error, detail);
            }
        }

        /** Kicks a client that sent no complete line within the handshake or idle time; call it periodically. */
        public void checkDeadline() {
            if (finishing) {
                return;
            }
            long limitMs = session == null ? config.handshakeTimeoutMs : config.idleTimeoutMs;
            if (config.nanoClock.getAsLong() - lastLineNanos > TimeUnit.MILLISECONDS.toNanos(limitMs)) {
                NetError e = session == null ? NetError.HANDSHAKE_REQUIRED : NetError.IDLE_TIMEOUT;
                kick(e, "no complete line for " + limitMs + " ms");
            }
        }

        /**
         * For the transport's one writer: waits for what is queued and takes it, each text one
         * line or one list block without its final LF. An empty list means the channel ended.
         */
        public List<String> take() throws InterruptedException {
            List<Outbox.Item> items = outbox.take();
            List<String> texts = new ArrayList<>(items.size());
            long now = config.nanoClock.getAsLong();
            Session s = session;
            for (Outbox.Item item : items) {
                String text = item.text();
                texts.add(text.endsWith("\n") ? text.substring(0, text.length() - 1) : text);
                if (item.stream() && s != null) {
                    s.countOut(now - item.queuedNanos());
                }
            }
            return texts;
        }

        /** The transport ended (closed by either side or broken): the client leaves the hub. */
        public void ended() {
            Session s = session;
            if (s != null) {
                hub.leave(s);
            }
            finishing = true;
            outbox.finish(null);
        }

        /** True once the hello was accepted. */
        public boolean admitted() {
            return session != null;
        }

        @Override
        public void closeAfter(String lastLine) {
            finishing = true;
            outbox.finish(lastLine);
            link.ending();
        }

        @Override
        public String remoteAddress() {
            return link.remoteAddress();
        }

        private void admit(ClientMessage.Hello hello) {
            try {
                session = hub.admit(hello, outbox, this);
            } catch (NetProtocolException e) {
                kick(e.error(), e.getMessage());
            }
        }

        private void kick(NetError error, String detail) {
            closeAfter(new ServerMessage.Error(error, detail).line() + "\n");
        }
    }
}
