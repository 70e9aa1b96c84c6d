// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.auth.Tokens;

/**
 * The admitted clients by name (Moquette's {@code SessionRegistry}): admission checks (version,
 * token, name) and the admission lock. Whatever must not interleave with a client being admitted
 * or leaving (indexing it for routing, a stop, a replay start) runs under {@link #lock}.
 */
final class Registry {
    private final HubConfig config;
    private final Tokens tokens;
    private final Map<String, Session> byName = new ConcurrentHashMap<>();
    /** The admission lock. */
    final Object lock = new Object();

    Registry(HubConfig config, Tokens tokens) {
        this.config = config;
        this.tokens = tokens;
    }

    /**
     * A session for a hello that passes the version and token checks, not yet registered;
     * the role granted may be observer for an anonymous client, when the server allows it.
     */
    Session check(ClientMessage.Hello hello, Outbox outbox, Peer peer) throws NetProtocolException {
        if (hello.version() != NetCodec.VERSION) {
            throw new NetProtocolException(NetError.UNSUPPORTED_VERSION,
                    "client speaks v=" + hello.version() + ", server speaks v=" + NetCodec.VERSION);
        }
        Role granted = grant(hello.role(), hello.token());
        return new Session(hello.name(), granted, granted == Role.ARM ? hello.follow() : null,
                outbox, peer, new StrikeBucket(config.strikeBurst(), config.strikesLeakPerSecond()));
    }

    /**
     * Takes the session's name, under {@link #lock}: a connection of the same name and role is
     * replaced (returned, for the caller to unindex and kick); one of another role refuses.
     */
    Session register(Session session) throws NetProtocolException {
        Session existing = byName.get(session.name);
        if (existing != null && existing.role != session.role) {
            throw new NetProtocolException(NetError.NAME_IN_USE,
                    "'" + session.name + "' is connected as " + existing.role.wireName());
        }
        return byName.put(session.name, session);
    }

    /** Forgets the session, under {@link #lock}, unless a newer one took its name; true if it was registered. */
    boolean remove(Session s) {
        return byName.remove(s.name, s);
    }

    /**
     * Looks a client up under the admission lock. Admission queues the welcome before it indexes
     * the session (so the welcome is the first line a client reads); a plain read could then miss
     * a client that has already read its welcome and made another client act on it.
     */
    Session named(String name) {
        synchronized (lock) {
            return byName.get(name);
        }
    }

    /** The connected arm of that name, or null; the caller holds {@link #lock}. */
    Session armLocked(String name) {
        Session s = byName.get(name);
        return s != null && s.role == Role.ARM ? s : null;
    }

    /** Everyone, including a client welcomed a moment ago. */
    List<Session> all() {
        synchronized (lock) {
            return new ArrayList<>(byName.values());
        }
    }

    List<ClientStatus> status() {
        List<ClientStatus> rows = new ArrayList<>();
        for (Session s : byName.values()) {
            rows.add(s.status());
        }
        rows.sort((a, b) -> a.name().compareTo(b.name()));
        return rows;
    }

    /** True while {@code s} holds its name; the caller holds {@link #lock}. */
    boolean isCurrent(Session s) {
        return byName.get(s.name) == s;
    }

    private Role grant(Role wanted, String token) throws NetProtocolException {
        if (tokens.accepts(wanted, token)) {
            return wanted;
        }
        if (config.allowAnonymousObservers()) {
            return Role.OBSERVER;
        }
        throw new NetProtocolException(NetError.AUTH_FAILED,
                (token == null ? "no token" : "wrong token") + " for role " + wanted.wireName());
    }
}
