package org.glovearm.server.hub;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.LongSupplier;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.ClientStatus;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.recording.RecordingStore;
import org.glovearm.server.recording.Replayer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The server's logic, independent of the transport: admission (version, token, name), who may
 * do what, and routing of each source's commands to the arms that follow it and to every
 * observer. Transports (plain TCP, TLS, the web app's WebSocket) call {@link #admit},
 * {@link #handle} and {@link #leave} from their reader threads; the hub never blocks on a client,
 * it only queues into outboxes.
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
    private static final String HALT_LINE = new ServerMessage.Halt(true).line() + "\n";
    private static final String RESUME_LINE = new ServerMessage.Halt(false).line() + "\n";

    private final HubConfig config;
    private final Tokens tokens;
    private final LongSupplier nanoClock;
    private final RecordingStore recordings;
    private Replayer replayer;
    private final Map<String, Session> byName = new ConcurrentHashMap<>();
    /** The arms following each source; a source nobody follows has no entry. Changed under the admission lock. */
    private final Map<String, Set<Session>> followers = new ConcurrentHashMap<>();
    private final Set<Session> observers = ConcurrentHashMap.newKeySet();
    /** Each connected source's last routed line, so that an arm or observer joining late is current at once. */
    private final Map<String, Latest> latestBySource = new ConcurrentHashMap<>();

    /** A source's last command and its encoded {@code cmd} line. */
    private record Latest(ArmCommand command, byte[] line) {
    }
    private final Map<String, RecordingStore.Recorder> recorders = new ConcurrentHashMap<>();
    /**
     * Arms a controller stopped, by name, connected or not: a stopped arm that reconnects (a
     * network blip, a restarted Pi) stays stopped instead of following its source again.
     */
    private final Set<String> stoppedArms = ConcurrentHashMap.newKeySet();
    private final List<StreamTap> taps = new CopyOnWriteArrayList<>();

    public Hub(HubConfig config, Tokens tokens, RecordingStore recordings) {
        this.config = config;
        this.tokens = tokens;
        this.nanoClock = config.nanoClock();
        this.recordings = recordings;
    }

    public void replayer(Replayer replayer) {
        this.replayer = replayer;
    }

    public void addTap(StreamTap tap) {
        taps.add(tap);
    }

    /**
     * Admits a client: checks version and token, grants a role, takes the name (a new connection
     * with the same name and role replaces a stale one), queues the welcome and only then makes
     * the session visible to routing, so the welcome is always the first line a client reads.
     */
    Session admit(ClientMessage.Hello hello, Outbox outbox, Peer peer) throws NetProtocolException {
        if (hello.version() != NetCodec.VERSION) {
            throw new NetProtocolException(NetError.UNSUPPORTED_VERSION,
                    "client speaks v=" + hello.version() + ", server speaks v=" + NetCodec.VERSION);
        }
        Role granted = grant(hello.role(), hello.token());
        Session session = new Session(hello.name(), granted, granted == Role.ARM ? hello.follow() : null,
                outbox, peer, new StrikeBucket(config.strikeBurst(), config.strikesLeakPerSecond()));
        Session replaced;
        synchronized (byName) {
            Session existing = byName.get(hello.name());
            if (existing != null && existing.role != granted) {
                throw new NetProtocolException(NetError.NAME_IN_USE,
                        "'" + hello.name() + "' is connected as " + existing.role.wireName());
            }
            outbox.streamDepth(granted == Role.OBSERVER ? config.observerStreamDepth() : 1);
            session.reply(new ServerMessage.Welcome(NetCodec.VERSION, session.name, granted, config.idleTimeoutMs()));
            if (granted == Role.ARM && stoppedArms.contains(session.name)) {
                session.outbox.hold(HALT_LINE);
            }
            replaced = byName.put(session.name, session);
            if (replaced != null) {
                unindex(replaced);
            }
            index(session);
        }
        if (replaced != null) {
            replaced.kick(NetError.NAME_IN_USE, "replaced by a new connection named " + session.name);
        }
        LOG.info("{} joined as {} from {}", session.name, granted.wireName(), peer.remoteAddress());
        return session;
    }

    /** Handles one decoded line of an admitted client. */
    void handle(Session s, ClientMessage message) {
        s.countIn();
        if (message instanceof ClientMessage.Publish) {
            publish(s, ((ClientMessage.Publish) message).command());
        } else if (message instanceof ClientMessage.Ping) {
            s.reply(new ServerMessage.Pong());
        } else if (message instanceof ClientMessage.Status) {
            if (!s.outbox.listIsNewestReply("status")) {
                s.replyList("status", statusBlock());
            }
        } else if (message instanceof ClientMessage.Bye) {
            s.peer.closeAfter(new ServerMessage.Ok("bye", "").line() + "\n");
        } else if (message instanceof ClientMessage.Follow) {
            follow(s, ((ClientMessage.Follow) message).source());
        } else if (message instanceof ClientMessage.Send) {
            send(s, (ClientMessage.Send) message);
        } else if (message instanceof ClientMessage.RecordStart) {
            recordStart(s, (ClientMessage.RecordStart) message);
        } else if (message instanceof ClientMessage.RecordStop) {
            recordStop(s, ((ClientMessage.RecordStop) message).source());
        } else if (message instanceof ClientMessage.Stop) {
            stop(s, ((ClientMessage.Stop) message).arm());
        } else if (message instanceof ClientMessage.Resume) {
            resume(s, ((ClientMessage.Resume) message).arm());
        } else if (message instanceof ClientMessage.Replay) {
            replay(s, (ClientMessage.Replay) message);
        } else if (message instanceof ClientMessage.Recordings) {
            listRecordings(s);
        } else {
            refuse(s, NetError.HANDSHAKE_REQUIRED, "already greeted");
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
        synchronized (byName) {
            removed = byName.remove(s.name, s);
            unindex(s);
        }
        if (removed) {
            if (s.role == Role.SOURCE) {
                latestBySource.remove(s.name);
                for (StreamTap tap : taps) {
                    tap.onSourceLeft(s.name);
                }
            }
            LOG.info("{} left", s.name);
        }
    }

    /**
     * Routes a command to one arm as if from {@code from} (a controller, a recording, the MQTT
     * bridge); false when no such arm is connected or it is stopped.
     */
    public boolean deliverToArm(String arm, String from, ArmCommand command) {
        Session target = named(arm);
        return target != null && target.role == Role.ARM && offerToArm(target, from, command, deliverLine(from, command),
                nanoClock.getAsLong());
    }

    /** The session of that name, or null; for tests. */
    public Session session(String name) {
        return named(name);
    }

    /** Sources with at least one follower, for tests of the index's pruning. */
    public int followedSourceCount() {
        return followers.size();
    }

    public List<ClientStatus> status() {
        List<ClientStatus> rows = new ArrayList<>();
        for (Session s : byName.values()) {
            rows.add(s.status());
        }
        rows.sort((a, b) -> a.name().compareTo(b.name()));
        return rows;
    }

    /** Tells every client the server is going away and closes them after their last line. */
    public void shutdown() {
        String last = new ServerMessage.Error(NetError.SHUTTING_DOWN, "server shutting down").line() + "\n";
        List<Session> everyone;
        synchronized (byName) { // includes a client welcomed a moment ago (see admit)
            everyone = new ArrayList<>(byName.values());
        }
        for (Session s : everyone) {
            s.peer.closeAfter(last);
        }
        for (String source : new ArrayList<>(recorders.keySet())) {
            stopRecordingQuietly(source);
        }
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

    /**
     * Looks a client up under the admission lock. admit() queues the welcome before it indexes the
     * session (so the welcome is the first line a client reads); a plain read could then miss a
     * client that has already read its welcome and made another client act on it.
     */
    private Session named(String name) {
        synchronized (byName) {
            return byName.get(name);
        }
    }

    private void index(Session s) {
        long now = nanoClock.getAsLong();
        if (s.role == Role.OBSERVER) {
            observers.add(s);
            latestBySource.forEach((source, latest) -> s.outbox.offerStream(source, latest.line, now));
            for (String arm : stoppedArms) {
                s.outbox.offerStream(Session.stateKey(arm), armStateLine(arm, true), now);
            }
        } else if (s.role == Role.ARM && s.follow() != null) {
            followers.computeIfAbsent(s.follow(), k -> ConcurrentHashMap.newKeySet()).add(s);
            catchUp(s, now);
        }
    }

    /** Gives an arm that starts following (joins, switches, resumes) its source's latest command. */
    private void catchUp(Session arm, long now) {
        String source = arm.follow();
        Latest latest = source == null ? null : latestBySource.get(source);
        if (latest != null) {
            offerToArm(arm, source, latest.command, latest.line, now);
        }
    }

    private void unindex(Session s) {
        observers.remove(s);
        String f = s.follow();
        if (f != null) {
            // Under the admission lock like index(), so no arm is added to a set being dropped here.
            Set<Session> set = followers.get(f);
            if (set != null && set.remove(s) && set.isEmpty()) {
                followers.remove(f, set);
            }
        }
    }

    private void publish(Session s, ArmCommand command) {
        if (s.role != Role.SOURCE) {
            refuse(s, NetError.NOT_PERMITTED, "only a source publishes; a controller uses 'send ARM (x,y,z)'");
            return;
        }
        long now = nanoClock.getAsLong();
        byte[] line = deliverLine(s.name, command);
        latestBySource.put(s.name, new Latest(command, line));
        Set<Session> arms;
        synchronized (byName) {
            // Taking the admission lock orders this read after every admit() that has released
            // it: an arm or observer that has read its welcome is indexed and gets this line.
            arms = followers.get(s.name);
        }
        for (Session o : observers) {
            o.outbox.offerStream(s.name, line, now);
        }
        if (arms != null) {
            for (Session arm : arms) {
                offerToArm(arm, s.name, command, line, now);
            }
        }
        record(s.name, now, command);
        for (StreamTap tap : taps) {
            tap.onCommand(s.name, command);
        }
    }

    private void record(String source, long now, ArmCommand command) {
        RecordingStore.Recorder r = recorders.get(source);
        if (r == null) {
            return;
        }
        try {
            r.append(now, command);
        } catch (IOException e) {
            LOG.warn("recording {} of {} stopped: {}", r.name, source, e.toString());
            stopRecordingQuietly(source);
        }
    }

    private void follow(Session s, String source) {
        if (s.role != Role.ARM) {
            refuse(s, NetError.NOT_PERMITTED, "only an arm follows a source");
            return;
        }
        s.reply(new ServerMessage.Ok("follow", source));
        synchronized (byName) {
            unindex(s);
            s.follow(source);
            if (byName.get(s.name) == s) {
                index(s);
            }
        }
    }

    /**
     * Queues a routed line for an arm and, when it was taken (the arm is not stopped), tells the
     * observers what the arm was sent. The observer line is only built when someone watches.
     */
    private boolean offerToArm(Session arm, String from, ArmCommand command, byte[] line, long now) {
        if (!arm.outbox.offerStream(from, line, now)) {
            return false;
        }
        if (!observers.isEmpty()) {
            byte[] seen = (new ServerMessage.ArmCommandSent(arm.name, from, command).line() + "\n")
                    .getBytes(StandardCharsets.US_ASCII);
            for (Session o : observers) {
                o.outbox.offerStream(arm.commandKey, seen, now);
            }
        }
        return true;
    }

    private void send(Session s, ClientMessage.Send m) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller commands an arm directly");
            return;
        }
        Session target = named(m.arm());
        if (target == null || target.role != Role.ARM) {
            refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + m.arm() + " is connected");
        } else if (!offerToArm(target, s.name, m.command(), deliverLine(s.name, m.command()), nanoClock.getAsLong())) {
            refuse(s, target.outbox.held() ? NetError.ARM_STOPPED : NetError.UNKNOWN_TARGET,
                    m.arm() + (target.outbox.held() ? " is stopped; send 'resume " + m.arm() + "'" : " is leaving"));
        }
    }

    /**
     * Stops an arm: from now on nothing is routed to it (its outbox holds the stream, dropping
     * what was queued), a replay to it is cancelled, and the arm is told {@code stop}. Done
     * under the admission lock so an arm reconnecting at the same moment is stopped too.
     */
    private void stop(Session s, String arm) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller stops an arm");
            return;
        }
        synchronized (byName) {
            Session target = byName.get(arm);
            if (target == null || target.role != Role.ARM) {
                refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + arm + " is connected");
                return;
            }
            stoppedArms.add(arm);
            Outbox.Held held = target.outbox.hold(HALT_LINE);
            if (!held.replied()) {
                target.kick(NetError.TOO_SLOW, "reply queue full");
            }
            if (held.droppedUnsent() && held.lastSent() != null) {
                tellLastSent(target, held.lastSent());
            }
        }
        // After the hold: a replay step racing with this cancel is refused by the held outbox.
        replayer.cancel(arm);
        tellState(arm, true);
        s.reply(new ServerMessage.Ok("stop", arm));
        LOG.info("{} stopped {}", s.name, arm);
    }

    /** Lets a stopped arm follow its source again, giving it the source's latest command at once. */
    private void resume(Session s, String arm) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller resumes an arm");
            return;
        }
        synchronized (byName) {
            Session target = byName.get(arm);
            boolean connected = target != null && target.role == Role.ARM;
            if (!stoppedArms.remove(arm) && !connected) {
                refuse(s, NetError.UNKNOWN_TARGET, "no arm named " + arm + " is connected");
                return;
            }
            tellState(arm, false); // before the catch-up line, so an observer reads them in that order
            if (connected) {
                if (!target.outbox.release(RESUME_LINE)) {
                    target.kick(NetError.TOO_SLOW, "reply queue full");
                }
                catchUp(target, nanoClock.getAsLong());
            }
        }
        s.reply(new ServerMessage.Ok("resume", arm));
        LOG.info("{} resumed {}", s.name, arm);
    }

    /**
     * Observers were told of a command the stop then dropped unsent: tell them again the one the
     * arm really got last, so a monitor shows where the arm holds.
     */
    private void tellLastSent(Session arm, byte[] cmdLine) {
        ServerMessage m;
        try {
            m = NetCodec.parseServer(new String(cmdLine, 0, cmdLine.length - 1, StandardCharsets.US_ASCII));
        } catch (NetProtocolException e) {
            throw new IllegalStateException("an arm's stream holds only cmd lines", e);
        }
        if (!(m instanceof ServerMessage.Deliver last)) {
            throw new IllegalStateException("an arm's stream holds only cmd lines: " + m.line());
        }
        byte[] seen = (new ServerMessage.ArmCommandSent(arm.name, last.from(), last.command()).line() + "\n")
                .getBytes(StandardCharsets.US_ASCII);
        long now = nanoClock.getAsLong();
        for (Session o : observers) {
            o.outbox.offerStream(arm.commandKey, seen, now);
        }
    }

    private void tellState(String arm, boolean stopped) {
        byte[] line = armStateLine(arm, stopped);
        long now = nanoClock.getAsLong();
        for (Session o : observers) {
            o.outbox.offerStream(Session.stateKey(arm), line, now);
        }
    }

    private static byte[] armStateLine(String arm, boolean stopped) {
        return (new ServerMessage.ArmState(arm, stopped).line() + "\n").getBytes(StandardCharsets.US_ASCII);
    }

    private void recordStart(Session s, ClientMessage.RecordStart m) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller records");
            return;
        }
        String name = m.recording() != null ? m.recording()
                : RecordingStore.defaultName(m.source(), config.wallClock().instant());
        synchronized (recorders) {
            if (recorders.containsKey(m.source())) {
                refuse(s, NetError.RECORDING_FAILED, m.source() + " is already being recorded");
                return;
            }
            try {
                recorders.put(m.source(), recordings.create(name, m.source()));
            } catch (IOException e) {
                refuse(s, NetError.RECORDING_FAILED, "cannot create " + name + ": " + e.getClass().getSimpleName());
                return;
            }
        }
        s.reply(new ServerMessage.Ok("record", name));
    }

    private void recordStop(Session s, String source) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller records");
            return;
        }
        RecordingStore.Recorder r = recorders.get(source);
        if (r == null) {
            refuse(s, NetError.UNKNOWN_TARGET, source + " is not being recorded");
            return;
        }
        long lines = r.lines();
        stopRecordingQuietly(source);
        s.reply(new ServerMessage.Ok("record-stop", r.name + " lines=" + lines));
    }

    private void stopRecordingQuietly(String source) {
        RecordingStore.Recorder r = recorders.remove(source);
        if (r != null) {
            try {
                r.close();
            } catch (IOException e) {
                LOG.warn("closing recording {}: {}", r.name, e.toString());
            }
        }
    }

    private void replay(Session s, ClientMessage.Replay m) {
        if (s.role != Role.CONTROLLER) {
            refuse(s, NetError.NOT_PERMITTED, "only a controller replays");
            return;
        }
        if (!replayableArm(s, m.arm())) {
            return;
        }
        RecordingStore.Recording rec;
        try {
            rec = recordings.read(m.recording());
        } catch (IOException e) {
            refuse(s, NetError.UNKNOWN_TARGET, e.getMessage());
            return;
        }
        // Checked again and started under the lock stop() holds the arm under: a stop either
        // comes first (refused here) or after the start (its cancel ends the run). Checked only
        // before reading the file, a stop in between would leave a run that plays after resume.
        synchronized (byName) {
            if (replayableArm(s, m.arm())) {
                replayer.start(rec, m.arm());
            }
        }
        s.reply(new ServerMessage.Ok("replay", rec.name() + " " + m.arm() + " lines=" + rec.steps().size()
                + " duration_ms=" + rec.durationMs()));
    }

    /** True when {@code name} is a connected arm that is not stopped; else refuses {@code s}'s replay. */
    private boolean replayableArm(Session s, String name) {
        Session arm = named(name);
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

    private void listRecordings(Session s) {
        if (s.role == Role.SOURCE || s.role == Role.ARM) {
            refuse(s, NetError.NOT_PERMITTED, "recordings are listed to observers and controllers");
            return;
        }
        if (s.outbox.listIsNewestReply("recordings")) {
            return; // the unsent list answers this request too: no second reading of every file
        }
        StringBuilder block = new StringBuilder();
        int count = 0;
        try {
            for (String name : recordings.names()) {
                try {
                    RecordingStore.Recording r = recordings.read(name);
                    block.append(new ServerMessage.RecordingEntry(name, r.steps().size(), r.durationMs()).line()).append('\n');
                    count++;
                } catch (IOException unreadable) {
                    LOG.warn("skipping unreadable recording: {}", unreadable.getMessage());
                }
            }
        } catch (IOException e) {
            refuse(s, NetError.RECORDING_FAILED, "cannot list recordings: " + e.getClass().getSimpleName());
            return;
        }
        s.replyList("recordings", block(new ServerMessage.Begin("recordings", count), block, new ServerMessage.End("recordings")));
    }

    private String statusBlock() {
        List<ClientStatus> rows = status();
        StringBuilder body = new StringBuilder();
        for (ClientStatus row : rows) {
            body.append(new ServerMessage.ClientEntry(row).line()).append('\n');
        }
        return block(new ServerMessage.Begin("status", rows.size()), body, new ServerMessage.End("status"));
    }

    /** A list is queued as one reply so that no stream line lands inside it. */
    private static String block(ServerMessage.Begin begin, StringBuilder body, ServerMessage.End end) {
        return begin.line() + "\n" + body + end.line();
    }

    private static void refuse(Session s, NetError error, String detail) {
        s.reply(new ServerMessage.Error(error, detail));
    }

    /** Encoded once per routed command; every receiving outbox shares the array. */
    private static byte[] deliverLine(String from, ArmCommand command) {
        return ("cmd " + from + " " + ArmCommandCodec.format(command) + "\n").getBytes(StandardCharsets.US_ASCII);
    }
}
