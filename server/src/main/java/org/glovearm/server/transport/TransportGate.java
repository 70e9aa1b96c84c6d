// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.transport;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import javax.net.ssl.SSLContext;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.hub.ClientProtocol;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.hub.Outbox;
import org.glovearm.server.hub.Peer;
import org.glovearm.server.hub.Session;

/**
 * The doorway for transports that live outside this package (the WebSocket endpoint in
 * {@code org.glovearm.server.web}): each of their clients gets a {@link Channel} that speaks the
 * TCP protocol's lines to the same {@link Hub}, so roles, tokens, routing, strikes and the status
 * table are the TCP server's own. The transport only frames messages into lines and writes what
 * {@link Channel#take} hands it.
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
    private final TransportConfig config;

    /** The server's wiring makes one, given its hub and its transports' limits and clocks. */
    public TransportGate(Hub hub, TransportConfig config) {
        this.hub = hub;
        this.config = config;
    }

    public Channel open(Link link) {
        return new Channel(link);
    }

    public long closeGraceMs() {
        return config.closeGraceMs();
    }

    public long idleTimeoutMs() {
        return config.idleTimeoutMs();
    }

    /** The TCP listener's TLS context, so that the web app is served over TLS too; null when plain. */
    public SSLContext tlsContext() throws IOException {
        return config.tls() == null ? null : config.tls().serverContext();
    }

    /**
     * One client of a foreign transport, from its first line to its end: {@link ClientProtocol}
     * (the TCP transports' own line handling and deadlines) over an {@link Outbox}. Thread-safe.
     */
    public final class Channel implements Peer {
        private final Link link;
        private final Outbox outbox = new Outbox(config.replyQueueCapacity(), 1);
        private final ClientProtocol protocol;
        private volatile boolean finishing;

        private Channel(Link link) {
            this.link = link;
            this.protocol = new ClientProtocol(hub, outbox, this, () -> finishing, config.hub());
        }

        /**
         * One complete line from the client, without terminator. Synchronized with
         * {@link #checkDeadline}: ClientProtocol expects one thread at a time, and here the
         * transport's threads and its timer take turns.
         */
        public synchronized void onLine(String line) {
            protocol.onLine(line);
        }

        /**
         * Input the transport refused before it became a line (a binary message, a message with
         * a line break): like a bad line, it ends the connection before the welcome and is
         * answered and counted as a strike after it.
         */
        public synchronized void onBadInput(NetError error, String detail) {
            if (finishing) {
                return;
            }
            Session s = protocol.session();
            if (s == null) {
                closeAfter(new ServerMessage.Error(error, detail).line() + "\n");
            } else {
                hub.badLine(s, error, detail);
            }
        }

        /** Kicks a client that sent no complete line within the handshake or idle time; call it periodically. */
        public synchronized void checkDeadline() {
            protocol.checkDeadline();
        }

        /**
         * For the transport's one writer: waits for what is queued and takes it, each text one
         * line or one list block without its final LF. An empty list means the channel ended.
         */
        public List<String> take() throws InterruptedException {
            List<Outbox.Item> items = outbox.take();
            List<String> texts = new ArrayList<>(items.size());
            long now = config.nanoClock().getAsLong();
            Session s = protocol.session();
            for (Outbox.Item item : items) {
                String text = item.text();
                texts.add(text.endsWith("\n") ? text.substring(0, text.length() - 1) : text);
                if (item.stream() && s != null) {
                    s.countOut(now - item.queuedNanos());
                }
            }
            return texts;
        }

        /** The transport ended (closed by either side or broken): the client leaves the hub. Idempotent. */
        public void ended() {
            protocol.ended();
            finishing = true;
            outbox.finish(null);
        }

        /** True once the hello was accepted. */
        public boolean admitted() {
            return protocol.session() != null;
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
    }
}
