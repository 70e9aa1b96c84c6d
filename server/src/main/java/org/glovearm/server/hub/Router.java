// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.NetProtocolException;
import org.glovearm.protocol.net.Role;
import org.glovearm.protocol.net.ServerMessage;

/**
 * Where each command goes (Moquette's {@code PostOffice}): the arms following each source, the
 * observers, each source's latest command for whoever joins late, and the arms a controller
 * stopped. Never blocks and never touches the disk: it only queues into outboxes. Index changes
 * run under the registry's admission lock, which the router is given.
 */
final class Router {
    private static final String HALT_LINE = new ServerMessage.Halt(true).line() + "\n";
    private static final String RESUME_LINE = new ServerMessage.Halt(false).line() + "\n";

    /** A source's last command and its encoded {@code cmd} line. */
    private record Latest(ArmCommand command, byte[] line) {
    }

    private final Object admissionLock;
    /** The arms following each source; a source nobody follows has no entry. Changed under the admission lock. */
    private final Map<String, Set<Session>> followers = new ConcurrentHashMap<>();
    private final Set<Session> observers = ConcurrentHashMap.newKeySet();
    /** Each connected source's last routed line, so that an arm or observer joining late is current at once. */
    private final Map<String, Latest> latestBySource = new ConcurrentHashMap<>();
    /**
     * Arms a controller stopped, by name, connected or not: a stopped arm that reconnects (a
     * network blip, a restarted Pi) stays stopped instead of following its source again.
     */
    private final Set<String> stoppedArms = ConcurrentHashMap.newKeySet();
    private final List<Hub.StreamTap> taps = new CopyOnWriteArrayList<>();

    Router(Object admissionLock) {
        this.admissionLock = admissionLock;
    }

    void addTap(Hub.StreamTap tap) {
        taps.add(tap);
    }

    /**
     * A session was admitted and welcomed, under the admission lock: a stopped arm's outbox is
     * held again, then the session starts receiving (an observer gets every source's latest
     * command and the stopped arms, an arm its source's latest command).
     */
    void joined(Session s, long now) {
        if (s.role == Role.ARM && stoppedArms.contains(s.name)) {
            s.outbox.hold(HALT_LINE);
        }
        index(s, now);
    }

    /** A session left or was replaced, under the admission lock. */
    void left(Session s) {
        unindex(s);
    }

    /** A source disconnected for good (no newer connection took its name). */
    void sourceLeft(String source) {
        latestBySource.remove(source);
        for (Hub.StreamTap tap : taps) {
            tap.onSourceLeft(source);
        }
    }

    /** Routes a source's command to every observer, the arms following it and the taps. */
    void publish(Session source, ArmCommand command, long now) {
        byte[] line = deliverLine(source.name, command);
        latestBySource.put(source.name, new Latest(command, line));
        Set<Session> arms;
        synchronized (admissionLock) {
            // Taking the admission lock orders this read after every admission that has released
            // it: an arm or observer that has read its welcome is indexed and gets this line.
            arms = followers.get(source.name);
        }
        for (Session o : observers) {
            o.outbox.offerStream(source.name, line, now);
        }
        if (arms != null) {
            for (Session arm : arms) {
                offerToArm(arm, source.name, command, line, now);
            }
        }
        for (Hub.StreamTap tap : taps) {
            tap.onCommand(source.name, command);
        }
    }

    /** Switches the source an arm follows, under the admission lock; {@code current} when it still holds its name. */
    void follow(Session arm, String source, boolean current, long now) {
        unindex(arm);
        arm.follow(source);
        if (current) {
            index(arm, now);
        }
    }

    /** Queues a command for one arm as if from {@code from}; false when the arm is stopped or leaving. */
    boolean deliver(Session arm, String from, ArmCommand command, long now) {
        return offerToArm(arm, from, command, deliverLine(from, command), now);
    }

    /**
     * Stops an arm, under the admission lock: nothing is routed to it any more (its outbox holds
     * the stream, dropping what was queued) and it is told {@code stop}. Observers are told the
     * command it really got last when the hold dropped one they had been shown.
     */
    void stop(Session arm, long now) {
        stoppedArms.add(arm.name);
        Outbox.Held held = arm.outbox.hold(HALT_LINE);
        if (!held.replied()) {
            arm.kick(NetError.TOO_SLOW, "reply queue full");
        }
        if (held.droppedUnsent() && held.lastSent() != null) {
            tellLastSent(arm, held.lastSent(), now);
        }
    }

    /** Tells the observers an arm is stopped or running again. */
    void tellState(String arm, boolean stopped, long now) {
        byte[] line = armStateLine(arm, stopped);
        for (Session o : observers) {
            o.outbox.offerStream(Session.stateKey(arm), line, now);
        }
    }

    /**
     * Resumes an arm by name, under the admission lock; false when it was neither stopped nor
     * connected. Observers learn it runs before the catch-up line, so they read them in that order.
     */
    boolean resume(String name, Session arm, long now) {
        if (!stoppedArms.remove(name) && arm == null) {
            return false;
        }
        tellState(name, false, now);
        if (arm != null) {
            if (!arm.outbox.release(RESUME_LINE)) {
                arm.kick(NetError.TOO_SLOW, "reply queue full");
            }
            catchUp(arm, now);
        }
        return true;
    }

    /** Sources with at least one follower, for tests of the index's pruning. */
    int followedSourceCount() {
        return followers.size();
    }

    private void index(Session s, long now) {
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

    /**
     * Observers were told of a command the stop then dropped unsent: tell them again the one the
     * arm really got last, so a monitor shows where the arm holds.
     */
    private void tellLastSent(Session arm, byte[] cmdLine, long now) {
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
        for (Session o : observers) {
            o.outbox.offerStream(arm.commandKey, seen, now);
        }
    }

    private static byte[] armStateLine(String arm, boolean stopped) {
        return (new ServerMessage.ArmState(arm, stopped).line() + "\n").getBytes(StandardCharsets.US_ASCII);
    }

    /** Encoded once per routed command; every receiving outbox shares the array. */
    private static byte[] deliverLine(String from, ArmCommand command) {
        return ("cmd " + from + " " + ArmCommandCodec.format(command) + "\n").getBytes(StandardCharsets.US_ASCII);
    }
}
