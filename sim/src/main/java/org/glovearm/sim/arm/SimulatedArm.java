// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.arm;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.LongSupplier;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.BoardReply;
import org.glovearm.protocol.ErrorCode;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.ProtocolException;

/**
 * A pure-Java twin of the arm's firmware ({@code firmware/}), seen from its serial line: the same
 * lines, replies, real-time bytes, banner, check mode, settings and command timeout as
 * docs/protocol.md, "Serial line (firmware)", so unit tests without the emulator stay faithful.
 * It records each motion command it accepted with the time it arrived. Malformed input never
 * changes the pose, as on the board.
 *
 * <p>Where it is simpler than the board: servos slew continuously rather than in 20 ms frames,
 * the receive buffer never overflows (no {@code error:7}), and settings live in memory for the
 * life of the object (they survive {@link #reset}, as EEPROM does). Time comes from the injected
 * clock; the command timeout is evaluated whenever bytes arrive and on {@link #advance}.
 *
 * <p>Used by unit tests (wired to a link through in-memory streams) and by the demo, where
 * {@link SimulatedArmMain} puts it behind a pseudo-terminal. Thread-safe: bytes may be fed from
 * one thread while another reads the record.
 */
public final class SimulatedArm {
    /** The firmware's hard line limit (LINE_MAX_CHARS in firmware/config.h), terminator excluded. */
    public static final int MAX_LINE_BYTES = ArmCommandCodec.MAX_COMMAND_CHARS;
    public static final String FIRMWARE_VERSION = "0.1.0";
    public static final int CHANNELS = 5;

    /** The firmware's motion states, as the status report names them. */
    public enum State { OFF, RUN, TIMEOUT, STOP }

    /** A command as the arm received it. */
    public record Received(long tMs, ArmCommand command) {
    }

    private static final Pattern SETTING = Pattern.compile("\\$(\\d{1,2})=(\\d{1,5})");
    private static final Pattern CHANNEL = Pattern.compile("\\$P(\\d)=(\\d{1,3})");
    private static final int TIMEOUT_ACTION_SAFE_POSE = 1;

    private final LongSupplier clockMs;
    private final LineFramer framer = new LineFramer(MAX_LINE_BYTES);
    private final List<Received> received = new ArrayList<>();
    private final Map<Integer, Integer> settings = defaults();
    private final double[] posDeg = new double[CHANNELS];
    private final int[] targetDeg = new int[CHANNELS];
    private State state = State.OFF;
    /** STOP came before the first command: still no pulses, and {@code ~} returns to OFF. */
    private boolean stoppedWhileOff;
    private boolean checkMode;
    private ArmCommand pose;
    private long errors;
    private long lastCommandMs;
    private long lastUpdateMs;

    /** @param clockMs the time stamped on received commands and driving slew and timeout */
    public SimulatedArm(LongSupplier clockMs) {
        this.clockMs = clockMs;
        this.lastUpdateMs = clockMs.getAsLong();
    }

    /** The factory settings of firmware/defaults.h, by setting number. */
    public static Map<Integer, Integer> defaults() {
        Map<Integer, Integer> s = new LinkedHashMap<>();
        s.put(0, 1000);
        s.put(1, TIMEOUT_ACTION_SAFE_POSE);
        s.put(2, 180);
        for (int base = 10; base <= 50; base += 10) {
            for (int ch = 0; ch < CHANNELS; ch++) {
                s.put(base + ch, switch (base) {
                    case 10 -> 544;
                    case 20 -> 2400;
                    case 30 -> 0;
                    case 40 -> 180;
                    default -> 90;
                });
            }
        }
        return s;
    }

    /** A reset (power, or ctrl-x): banner, no pulses, check mode off; settings are kept. */
    public synchronized void reset(String cause, OutputStream replies) throws IOException {
        state = State.OFF;
        stoppedWhileOff = false;
        checkMode = false;
        pose = null;
        framer.reset();
        write(replies, new BoardReply.Banner(FIRMWARE_VERSION, cause).line());
    }

    /**
     * Feeds bytes that arrived on the serial line; the replies are written to {@code replies}
     * before it returns. Real-time bytes act wherever they appear, as on the board.
     */
    public synchronized void receive(byte[] bytes, int offset, int count, OutputStream replies)
            throws IOException {
        update(replies);
        List<String> out = new ArrayList<>();
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                out.add(reply(handle(line, out)));
            }

            @Override
            public void onOverflow(long droppedBytes) {
                errors++;
                out.add(BoardReply.Rejected.of(ErrorCode.LINE_TOO_LONG).line());
            }
        };
        for (int i = offset; i < offset + count; i++) {
            byte b = bytes[i];
            if (b == 0x18) {
                flush(replies, out);
                reset("soft", replies);
            } else if (!realTime(b, out)) {
                framer.feed(bytes, i, 1, sink);
            }
        }
        flush(replies, out);
    }

    /** Lets time pass: slews the servos and runs the command timeout (which may report). */
    public synchronized void advance(OutputStream replies) throws IOException {
        update(replies);
    }

    /**
     * The last accepted {@code (x,y,z)} or {@code (x,y,z,w,g)} command, or null while no pulses
     * are sent (power-up, reset).
     */
    public synchronized ArmCommand pose() {
        return pose;
    }

    public synchronized State state() {
        return state;
    }

    public synchronized boolean checkMode() {
        return checkMode;
    }

    /** The pulse width channel {@code ch} sends now, in us; 0 while no pulses are sent. */
    public synchronized double pulseWidthUs(int ch) {
        if (!pulsing()) {
            return 0;
        }
        int lo = settings.get(10 + ch);
        int hi = settings.get(20 + ch);
        return lo + (hi - lo) * posDeg[ch] / 180.0;
    }

    public synchronized int setting(int id) {
        return settings.get(id);
    }

    /** Every accepted motion command, oldest first. */
    public synchronized List<Received> received() {
        return List.copyOf(received);
    }

    /** Lines answered with {@code error:N}. */
    public synchronized long errors() {
        return errors;
    }

    private boolean realTime(byte b, List<String> out) {
        switch (b) {
            case '?' -> out.add(status());
            case '!' -> stop();
            case '~' -> {
                if (state == State.STOP && stoppedWhileOff) {
                    state = State.OFF; // the next command is still the first one
                    stoppedWhileOff = false;
                } else if (state == State.STOP) {
                    state = State.RUN;
                    lastCommandMs = clockMs.getAsLong();
                }
            }
            default -> {
                return false;
            }
        }
        return true;
    }

    /** As firmware/motion.c: before the first command the stop holds too, with no pulses. */
    private void stop() {
        if (!pulsing()) {
            stoppedWhileOff = true;
            state = State.STOP;
            return;
        }
        for (int ch = 0; ch < CHANNELS; ch++) {
            targetDeg[ch] = (int) Math.round(posDeg[ch]);
            posDeg[ch] = targetDeg[ch];
        }
        state = State.STOP;
    }

    private String status() {
        List<Integer> anglesDeg = new ArrayList<>(CHANNELS);
        for (int ch = 0; ch < CHANNELS; ch++) {
            anglesDeg.add((int) Math.round(posDeg[ch]));
        }
        return BoardReply.Status.of(state.name().toLowerCase(), anglesDeg, checkMode).line();
    }

    private String reply(ErrorCode error) {
        if (error == null) {
            return BoardReply.Ok.INSTANCE.line();
        }
        errors++;
        return BoardReply.Rejected.of(error).line();
    }

    /** Runs one line; null means ok. Listing lines go to {@code out} before the reply. */
    private ErrorCode handle(String line, List<String> out) {
        if (line.startsWith("$")) {
            return system(line, out);
        }
        try {
            // The framer already dropped the one CR the board ignores; a CR left is part of the
            // line, which parse must not drop too (the board answers "(1,2,3)\r\r" error:1).
            ArmCommand command = ArmCommandCodec.parse(line + "\r");
            int[] deg = command.setsWristAndClaw()
                    ? new int[] {command.xDeg(), command.yDeg(), command.zDeg(), command.wDeg(), command.gDeg()}
                    : new int[] {command.xDeg(), command.yDeg(), command.zDeg()};
            ErrorCode refused = checkMotion(deg);
            if (refused != null || checkMode) {
                return refused;
            }
            move(deg);
            pose = command;
            received.add(new Received(clockMs.getAsLong(), command));
            return null;
        } catch (ProtocolException e) {
            return e.code();
        }
    }

    private ErrorCode system(String line, List<String> out) {
        switch (line) {
            case "$" -> {
                out.add("[HLP:(x,y,z) (x,y,z,w,g) $$ $N=V $C $Pc=deg $RST ? ! ~ ^X]");
                return null;
            }
            case "$$" -> {
                settings.forEach((id, value) -> out.add("$" + id + "=" + value));
                return null;
            }
            case "$C" -> {
                checkMode = !checkMode;
                return null;
            }
            case "$RST" -> {
                settings.putAll(defaults());
                clampTargets();
                return null;
            }
            default -> {
                return line.length() > 1 && Character.isDigit(line.charAt(1)) ? setSetting(line)
                        : line.startsWith("$P") ? setChannel(line) : ErrorCode.UNKNOWN_COMMAND;
            }
        }
    }

    private ErrorCode setSetting(String line) {
        Matcher m = SETTING.matcher(line);
        if (!m.matches()) {
            return ErrorCode.BAD_SYNTAX;
        }
        int id = Integer.parseInt(m.group(1));
        int value = Integer.parseInt(m.group(2));
        if (value > 0xffff) {
            return ErrorCode.BAD_SETTING_VALUE;
        }
        if (!settings.containsKey(id)) {
            return ErrorCode.UNKNOWN_COMMAND;
        }
        Map<Integer, Integer> candidate = new LinkedHashMap<>(settings);
        candidate.put(id, value);
        if (!valid(candidate)) {
            return ErrorCode.BAD_SETTING_VALUE;
        }
        settings.put(id, value);
        clampTargets();
        return null;
    }

    private ErrorCode setChannel(String line) {
        Matcher m = CHANNEL.matcher(line);
        if (!m.matches()) {
            return ErrorCode.BAD_SYNTAX;
        }
        int ch = Integer.parseInt(m.group(1));
        int deg = Integer.parseInt(m.group(2));
        if (deg > ArmCommand.MAX_DEG) {
            return ErrorCode.ANGLE_OUT_OF_RANGE;
        }
        if (ch >= CHANNELS) {
            return ErrorCode.UNKNOWN_COMMAND;
        }
        if (state == State.STOP) {
            return ErrorCode.STOPPED;
        }
        if (!allowed(ch, deg)) {
            return ErrorCode.ANGLE_OUT_OF_RANGE;
        }
        if (!checkMode) {
            switchOnIfOff();
            targetDeg[ch] = deg;
            accepted();
        }
        return null;
    }

    /** The firmware's rules (settings.c, settings_valid). */
    private static boolean valid(Map<Integer, Integer> s) {
        int timeoutMs = s.get(0);
        if (timeoutMs != 0 && (timeoutMs < 100 || timeoutMs > 60_000) || s.get(1) > 1
                || s.get(2) < 1 || s.get(2) > 1000) {
            return false;
        }
        for (int ch = 0; ch < CHANNELS; ch++) {
            int lo = s.get(10 + ch);
            int hi = s.get(20 + ch);
            int min = s.get(30 + ch);
            int max = s.get(40 + ch);
            int safe = s.get(50 + ch);
            boolean pulses = lo >= 400 && lo <= 2600 && hi >= 400 && hi <= 2600 && Math.abs(hi - lo) >= 100;
            if (!pulses || min > max || max > 180 || safe < min || safe > max) {
                return false;
            }
        }
        return true;
    }

    private boolean allowed(int ch, int deg) {
        return deg >= settings.get(30 + ch) && deg <= settings.get(40 + ch);
    }

    private ErrorCode checkMotion(int[] deg) {
        if (state == State.STOP) {
            return ErrorCode.STOPPED;
        }
        for (int ch = 0; ch < deg.length; ch++) {
            if (!allowed(ch, deg[ch])) {
                return ErrorCode.ANGLE_OUT_OF_RANGE;
            }
        }
        return null;
    }

    private void move(int[] deg) {
        switchOnIfOff();
        System.arraycopy(deg, 0, targetDeg, 0, deg.length);
        accepted();
    }

    /** The first command after power-up: servos start where they are told, no slew from a guess. */
    private void switchOnIfOff() {
        if (state == State.OFF) {
            for (int ch = 0; ch < CHANNELS; ch++) {
                targetDeg[ch] = settings.get(50 + ch);
            }
        }
    }

    private void accepted() {
        if (state == State.OFF) {
            for (int ch = 0; ch < CHANNELS; ch++) {
                posDeg[ch] = targetDeg[ch];
            }
        }
        state = State.RUN;
        lastCommandMs = clockMs.getAsLong();
    }

    private boolean pulsing() {
        return state != State.OFF && !stoppedWhileOff;
    }

    private void clampTargets() {
        for (int ch = 0; ch < CHANNELS; ch++) {
            targetDeg[ch] = Math.max(settings.get(30 + ch), Math.min(settings.get(40 + ch), targetDeg[ch]));
        }
    }

    private void update(OutputStream replies) throws IOException {
        long now = clockMs.getAsLong();
        double stepDeg = settings.get(2) * Math.max(0, now - lastUpdateMs) / 1000.0;
        lastUpdateMs = now;
        if (pulsing()) {
            for (int ch = 0; ch < CHANNELS; ch++) {
                double gap = targetDeg[ch] - posDeg[ch];
                posDeg[ch] += Math.max(-stepDeg, Math.min(stepDeg, gap));
            }
        }
        int timeoutMs = settings.get(0);
        if (state == State.RUN && timeoutMs > 0 && now - lastCommandMs >= timeoutMs) {
            state = State.TIMEOUT;
            boolean safe = settings.get(1) == TIMEOUT_ACTION_SAFE_POSE;
            if (safe) {
                for (int ch = 0; ch < CHANNELS; ch++) {
                    targetDeg[ch] = settings.get(50 + ch);
                }
            }
            write(replies, safe ? "[MSG:timeout: safe pose]" : "[MSG:timeout: hold]");
        }
    }

    private static void flush(OutputStream replies, List<String> out) throws IOException {
        for (String line : out) {
            write(replies, line);
        }
        out.clear();
    }

    private static void write(OutputStream replies, String line) throws IOException {
        replies.write((line + "\n").getBytes(StandardCharsets.US_ASCII));
        replies.flush();
    }
}
