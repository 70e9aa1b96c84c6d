// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.function.LongSupplier;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.recording.RecordingDesk;
import org.glovearm.server.recording.RecordingStore;
import org.glovearm.server.recording.Replayer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The server's logic, independent of the transport, as a thin dispatcher: each decoded line of
 * an admitted client is checked against {@link Permissions} and handed to the {@link Registry}
 * (names, admission), the {@link Router} (where commands go) or the {@link RecordingDesk} (all
 * recording I/O, on its own thread). Transports (plain TCP, TLS, the web app's WebSocket) call
 * {@link #admit}, {@link #handle} and {@link #leave} from their reader threads; the hub never
 * blocks on a client or the disk, it only queues into outboxes and onto the desk. The answers to
 * {@code record}, {@code replay} and {@code recordings} come when the desk has done the I/O.
 */
public final class Hub {
    /** Something that wants every source's stream too (the MQTT bridge). */
    public interface StreamTap {
        void onCommand(String source, ArmCommand command);

        /** The source disconnected (and no newer connection of that name replaced it). */
        default void onSourceLeft(String source) {
        }
    }

    private static final Logger LOG = LoggerFactory.getLogger(Hub.class);

    private final HubConfig config;
    private final LongSupplier nanoClock;
    private final Registry registry;
    private final Router router;
    private final RecordingDesk desk;
    private Replayer replayer;
    /** Hellos refused; at most 20 logged in a burst, then 1 a second. */
    private final Refusals refusals = new Refusals(20, 1);

    public Hub(HubConfig config, Tokens tokens, RecordingDesk desk) {
        this.config = config;
        this.nanoClock = config.nanoClock();
        this.registry = new Registry(config, tokens);
        this.router = new Router(registry.lock);
        this.desk = desk;
    }

    public void replayer(Replayer replayer) {
        this.replayer = replayer;
    }

    public void addTap(StreamTap tap) {
        router.addTap(tap);
    }

    /**
     * Admits a client: checks version and token, grants a role, takes the name (a new connection
     * with the same name and role replaces a stale one), queues the welcome and only then makes
     * the session visible to routing, so the welcome is always the first line a client reads.
     */
    Session admit(ClientMessage.Hello hello, Outbox outbox, Peer peer) throws NetProtocolException {
        Session session = registry.check(hello, outbox, peer);
        Session replaced;
        synchronized (registry.lock) {
            replaced = registry.register(session);
            outbox.streamDepth(session.role == Role.OBSERVER ? config.observerStreamDepth() : 1);
            session.reply(new ServerMessage.Welcome(NetCodec.VERSION, session.name, session.role, config.idleTimeoutMs()));
            if (replaced != null) {
                router.left(replaced);
            }
            router.joined(session, nanoClock.getAsLong());
        }
        if (replaced != null) {
            replaced.kick(NetError.NAME_IN_USE, "replaced by a new connection named " + session.name);
        }
        LOG.info("{} joined as {} from {}", session.name, session.role.wireName(), peer.remoteAddress());
        return session;
    }

    /** Handles one decoded line of an admitted client. */
    void handle(Session s, ClientMessage message) {
        s.countIn();
        if (message instanceof ClientMessage.Ping) {
            s.reply(new ServerMessage.Pong());
        } else if (message instanceof ClientMessage.Status) {
            if (!s.outbox.listIsNewestReply("status")) {
                s.replyList("status", statusBlock());
            }
        } else if (message instanceof ClientMessage.Bye) {
            s.peer.closeAfter(new ServerMessage.Ok("bye", "").line() + "\n");
        } else if (message instanceof ClientMessage.Publish m) {
            if (permitted(s, Permissions.PUBLISH)) {
                publish(s, m.command());
            }
        } else if (message instanceof ClientMessage.Follow m) {
            if (permitted(s, Permissions.FOLLOW)) {
                follow(s, m.source());
            }
        } else if (message instanceof ClientMessage.Send m) {
            if (permitted(s, Permissions.SEND)) {
                send(s, m);
            }
        } else if (message instanceof ClientMessage.Stop m) {
            if (permitted(s, Permissions.STOP)) {
                stop(s, m.arm());
            }
        } else if (message instanceof ClientMessage.Resume m) {
            if (permitted(s, Permissions.RESUME)) {
                resume(s, m.arm());
            }
        } else if (message instanceof ClientMessage.RecordStart m) {
            if (permitted(s, Permissions.RECORD)) {
                recordStart(s, m);
            }
        } else if (message instanceof ClientMessage.RecordStop m) {
            if (permitted(s, Permissions.RECORD)) {
                recordStop(s, m.source());
            }
        } else if (message instanceof ClientMessage.Replay m) {
            if (permitted(s, Permissions.REPLAY)) {
                replay(s, m);
            }
        } else if (message instanceof ClientMessage.Recordings) {
            if (permitted(s, Permissions.LIST_RECORDINGS)) {
                listRecordings(s);
            }
        } else {
            refuse(s, NetError.HANDSHAKE_REQUIRED, "already greeted");
        }
    }

    /**
     * Counts a connection refused before its welcome and logs it at WARN with where it came from,
     * rate-limited by {@link Refusals}; a line held back is counted in the next one logged.
     */
    void refused(Peer peer, NetError error, String detail) {
        long held = refusals.refuse(error, nanoClock.getAsLong());
        if (held >= 0) {
            LOG.warn("refused {}: error:{} {}{}", peer.remoteAddress(), error.code(), detail,
                    held == 0 ? "" : " (" + held + " more refusals not logged)");
        }
    }

    /** Answers a bad line with its error; a client that keeps sending them is disconnected. */
    public void badLine(Session s, NetError error, String detail) {
        if (s.strikes.strike(nanoClock.getAsLong())) {
            s.kick(NetError.TOO_MANY_ERRORS, "too many bad lines; last: " + detail);
        } else {
            s.reply(new ServerMessage.Error(error, detail));
        }
    }

    /** Forgets a session whose transport ended; a newer session of the same name stays. */
    void leave(Session s) {
        boolean removed;
        synchronized (registry.lock) {
            removed = registry.remove(s);
            router.left(s);
        }
        if (removed) {
            if (s.role == Role.SOURCE) {
                router.sourceLeft(s.name);
            }
            LOG.info("{} left", s.name);
        }
    }

    /**
     * Routes a command to one arm as if from {@code from} (a controller, a recording, the MQTT
     * bridge); false when no such arm is connected or it is stopped.
     */
    public boolean deliverToArm(String arm, String from, ArmCommand command) {
        Session target = registry.named(arm);
        return target != null && target.role == Role.ARM && router.deliver(target, from, command, nanoClock.getAsLong());
    }

    /** The session of that name, or null; for tests. */
    public Session session(String name) {
        return registry.named(name);
    }

    /** Sources with at least one follower, for tests of the index's pruning. */
    public int followedSourceCount() {
        return router.followedSourceCount();
    }

    public List<ClientStatus> status() {
        return registry.status();
    }

    /** Tells every client the server is going away and closes them after their last line. */
    public void shutdown() {
        String last = new ServerMessage.Error(NetError.SHUTTING_DOWN, "server shutting down").line() + "\n";
        for (Session s : registry.all()) {
            s.peer.closeAfter(last);
        }
    }

    private static boolean permitted(Session s, Permissions verb) {
        if (verb.allows(s.role)) {
            return true;
        }
        refuse(s, NetError.NOT_PERMITTED, verb.refusal());
        return false;
    }

    private void publish(Session s, ArmCommand command) {
        long now = nanoClock.getAsLong();
        // Queued for the recording before it is routed: a controller that saw an arm get the
        // command and then stops the recording finds it in the recording (the stop queues after).
        desk.append(s.name, now, command);
        router.publish(s, command, now);
    }

    private void follow(Session s, String source) {
        s.reply(new ServerMessage.Ok("follow", source));
        synchronized (registry.lock) {
            router.follow(s, source, registry.isCurrent(s), nanoClock.getAsLong());
        }
    }

    private void send(Session s, ClientMessage.Send m) {
        Session target = registry.named(m.arm());
        if (target == null || target.role != Role.ARM) {
            refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + m.arm() + " is connected");
        } else if (!router.deliver(target, s.name, m.command(), nanoClock.getAsLong())) {
            refuse(s, target.outbox.held() ? NetError.ARM_STOPPED : NetError.UNKNOWN_TARGET,
                    m.arm() + (target.outbox.held() ? " is stopped; send 'resume " + m.arm() + "'" : " is leaving"));
        }
    }

    /**
     * Stops an arm: from now on nothing is routed to it, a replay to it is cancelled, and the arm
     * is told {@code stop}. Done under the admission lock so an arm reconnecting at the same
     * moment is stopped too.
     */
    private void stop(Session s, String arm) {
        synchronized (registry.lock) {
            Session target = registry.armLocked(arm);
            if (target == null) {
                refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + arm + " is connected");
                return;
            }
            router.stop(target, nanoClock.getAsLong());
        }
        // After the hold: a replay step racing with this cancel is refused by the held outbox.
        replayer.cancel(arm);
        router.tellState(arm, true, nanoClock.getAsLong());
        s.reply(new ServerMessage.Ok("stop", arm));
        LOG.info("{} stopped {}", s.name, arm);
    }

    /** Lets a stopped arm follow its source again, giving it the source's latest command at once. */
    private void resume(Session s, String arm) {
        synchronized (registry.lock) {
            if (!router.resume(arm, registry.armLocked(arm), nanoClock.getAsLong())) {
                refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + arm + " is connected");
                return;
            }
        }
        s.reply(new ServerMessage.Ok("resume", arm));
        LOG.info("{} resumed {}", s.name, arm);
    }

    private void recordStart(Session s, ClientMessage.RecordStart m) {
        String name = m.recording() != null ? m.recording()
                : RecordingStore.defaultName(m.source(), config.wallClock().instant());
        desk.start(m.source(), name).whenComplete((started, failure) -> {
            if (failure == null) {
                s.reply(new ServerMessage.Ok("record", started));
            } else if (cause(failure) instanceof RecordingDesk.Refused refused) {
                refuse(s, NetError.RECORDING_FAILED, refused.getMessage());
            } else {
                refuse(s, NetError.RECORDING_FAILED, "cannot create " + name + ": " + cause(failure).getClass().getSimpleName());
            }
        });
    }

    private void recordStop(Session s, String source) {
        desk.stop(source).whenComplete((stopped, failure) -> {
            if (failure == null) {
                s.reply(new ServerMessage.Ok("record-stop", stopped.name() + " lines=" + stopped.lines()));
            } else {
                refuse(s, NetError.UNKNOWN_TARGET, cause(failure).getMessage());
            }
        });
    }

    private void replay(Session s, ClientMessage.Replay m) {
        if (!replayableArm(s, m.arm())) {
            return;
        }
        desk.read(m.recording()).whenComplete((rec, failure) -> {
            if (failure != null) {
                Throwable c = cause(failure);
                refuse(s, c instanceof RecordingDesk.Refused ? NetError.RECORDING_FAILED : NetError.UNKNOWN_TARGET,
                        c.getMessage());
                return;
            }
            // Checked again and started under the lock stop() holds the arm under: a stop either
            // comes first (refused here) or after the start (its cancel ends the run). Checked only
            // before reading the file, a stop in between would leave a run that plays after resume.
            synchronized (registry.lock) {
                if (!replayableArm(s, m.arm())) {
                    return;
                }
                replayer.start(rec, m.arm());
            }
            s.reply(new ServerMessage.Ok("replay", rec.name() + " " + m.arm() + " lines=" + rec.steps().size()
                    + " duration_ms=" + rec.durationMs()
                    + (rec.badLineCount() == 0 ? "" : " damaged=" + rec.badLineCount()
                            + " first_bad=" + rec.badLines().get(0).line() + " problem=" + rec.badLines().get(0).problem())));
        });
    }

    /** True when {@code name} is a connected arm that is not stopped; else refuses {@code s}'s replay. */
    private boolean replayableArm(Session s, String name) {
        Session arm = registry.named(name);
        if (arm == null || arm.role != Role.ARM) {
            refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + name + " is connected");
            return false;
        }
        if (arm.outbox.held()) {
            refuse(s, NetError.ARM_STOPPED, name + " is stopped; send 'resume " + name + "' first");
            return false;
        }
        return true;
    }

    /**
     * Lists the recordings. While a listing for this client is being read or its answer is still
     * unsent, a repeated request is answered by that one: no second reading of every file.
     */
    private void listRecordings(Session s) {
        if (s.outbox.listIsNewestReply("recordings") || !s.startListing()) {
            return;
        }
        desk.list().whenComplete((entries, failure) -> {
            try {
                if (failure != null) {
                    Throwable c = cause(failure);
                    refuse(s, NetError.RECORDING_FAILED, c instanceof RecordingDesk.Refused ? c.getMessage()
                            : "cannot list recordings: " + c.getClass().getSimpleName());
                    return;
                }
                StringBuilder block = new StringBuilder();
                for (RecordingDesk.Entry e : entries) {
                    block.append((e.firstBad() == null
                            ? new ServerMessage.RecordingEntry(e.name(), e.lines(), e.durationMs())
                            : new ServerMessage.RecordingEntry(e.name(), e.lines(), e.durationMs(), e.badLines(),
                                    e.firstBad().line(), e.firstBad().problem())).line()).append('\n');
                }
                s.replyList("recordings", block(new ServerMessage.Begin("recordings", entries.size()), block,
                        new ServerMessage.End("recordings")));
            } finally {
                s.endListing();
            }
        });
    }

    private String statusBlock() {
        List<ClientStatus> rows = status();
        StringBuilder body = new StringBuilder();
        for (ClientStatus row : rows) {
            body.append(new ServerMessage.ClientEntry(row).line()).append('\n');
        }
        body.append(refusals.status().line()).append('\n');
        return block(new ServerMessage.Begin("status", rows.size()), body, new ServerMessage.End("status"));
    }

    /** A list is queued as one reply so that no stream line lands inside it. */
    private static String block(ServerMessage.Begin begin, StringBuilder body, ServerMessage.End end) {
        return begin.line() + "\n" + body + end.line();
    }

    private static void refuse(Session s, NetError error, String detail) {
        s.reply(new ServerMessage.Error(error, detail));
    }

    private static Throwable cause(Throwable failure) {
        return failure instanceof CompletionException && failure.getCause() != null ? failure.getCause() : failure;
    }
}
