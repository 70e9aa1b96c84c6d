// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;

/**
 * Reads the lines of the TCP protocol (docs/protocol.md, "TCP (server)"). Works on one line
 * without its terminator, as a {@link org.glovearm.protocol.LineFramer} cuts it; throws nothing
 * but {@link NetProtocolException}. Fields are separated by exactly one space; keys of
 * {@code key=value} fields appear at most once, unknown keys are refused.
 */
public final class NetCodec {
    /** The protocol version this code speaks. */
    public static final int VERSION = 1;
    /** Longest line a client may send, terminator excluded; the server's hard cap. */
    public static final int MAX_CLIENT_LINE_BYTES = 256;
    /** Longest line the server sends, terminator excluded; clients frame with this cap. */
    public static final int MAX_SERVER_LINE_BYTES = 512;
    /** Longest client or recording name. */
    public static final int MAX_NAME_CHARS = 48;
    /** Longest token. */
    public static final int MAX_TOKEN_CHARS = 128;

    private static final Set<String> HELLO_KEYS = Set.of("v", "role", "name", "token", "follow");

    private NetCodec() {
    }

    /** True for 1..48 characters of {@code A-Z a-z 0-9 . _ -}, not starting with a dot. */
    public static boolean isValidName(String name) {
        return name != null && name.length() <= MAX_NAME_CHARS && !name.startsWith(".")
                && matches(name, true);
    }

    /** True for 1..128 characters of {@code A-Z a-z 0-9 _ -} (base64url). */
    public static boolean isValidToken(String token) {
        return token != null && token.length() <= MAX_TOKEN_CHARS && matches(token, false);
    }

    /** Decodes a line from a client. */
    public static ClientMessage parseClient(String line) throws NetProtocolException {
        checkLength(line, MAX_CLIENT_LINE_BYTES);
        if (line.startsWith("(")) {
            return new ClientMessage.Publish(command(line));
        }
        String[] f = fields(line);
        switch (f[0]) {
            case "hello":
                return hello(f);
            case "ping":
                arity(f, 1, 1);
                return new ClientMessage.Ping();
            case "status":
                arity(f, 1, 1);
                return new ClientMessage.Status();
            case "recordings":
                arity(f, 1, 1);
                return new ClientMessage.Recordings();
            case "bye":
                arity(f, 1, 1);
                return new ClientMessage.Bye();
            case "follow":
                arity(f, 2, 2);
                return new ClientMessage.Follow(name(f[1]));
            case "send":
                arity(f, 3, 3);
                return new ClientMessage.Send(name(f[1]), command(f[2]));
            case "record":
                return record(f);
            case "stop":
                arity(f, 2, 2);
                return new ClientMessage.Stop(name(f[1]));
            case "resume":
                arity(f, 2, 2);
                return new ClientMessage.Resume(name(f[1]));
            case "replay":
                arity(f, 3, 3);
                return new ClientMessage.Replay(name(f[1]), name(f[2]));
            default:
                throw new NetProtocolException(NetError.UNKNOWN_COMMAND, "unknown command '" + printable(f[0]) + "'");
        }
    }

    /** Decodes a line from the server. */
    public static ServerMessage parseServer(String line) throws NetProtocolException {
        checkLength(line, MAX_SERVER_LINE_BYTES);
        if (line.startsWith("error:")) {
            return error(line);
        }
        String[] f = fields(line);
        switch (f[0]) {
            case "welcome": {
                arity(f, 5, 5);
                Map<String, String> kv = keyValues(f, 1, Set.of("v", "name", "role", "idle_ms"));
                return new ServerMessage.Welcome(integer(required(kv, "v")), name(required(kv, "name")),
                        role(required(kv, "role")), number(required(kv, "idle_ms")));
            }
            case "cmd":
                arity(f, 3, 3);
                return new ServerMessage.Deliver(name(f[1]), command(f[2]));
            case "pong":
                arity(f, 1, 1);
                return new ServerMessage.Pong();
            case "stop":
                arity(f, 1, 1);
                return new ServerMessage.Halt(true);
            case "resume":
                arity(f, 1, 1);
                return new ServerMessage.Halt(false);
            case "arm":
                return armLine(f);
            case "ok":
                if (f.length < 2) {
                    throw new NetProtocolException(NetError.BAD_SYNTAX, "ok without verb");
                }
                int detailAt = 4 + f[1].length(); // "ok " + verb + " "
                return new ServerMessage.Ok(f[1], line.length() >= detailAt ? line.substring(detailAt) : "");
            case "begin":
                arity(f, 3, 3);
                return new ServerMessage.Begin(f[1], integer(f[2]));
            case "end":
                arity(f, 2, 2);
                return new ServerMessage.End(f[1]);
            case "client":
                return clientEntry(f);
            case "refused": {
                arity(f, 7, 7);
                Map<String, String> kv = keyValues(f, 1, Set.of("token", "version", "syntax", "name", "handshake", "other"));
                return new ServerMessage.Refused(number(required(kv, "token")), number(required(kv, "version")),
                        number(required(kv, "syntax")), number(required(kv, "name")), number(required(kv, "handshake")),
                        number(required(kv, "other")));
            }
            case "recording": {
                if (f.length != 7) {
                    arity(f, 4, 4); // three keys, or six for a damaged file
                }
                Map<String, String> kv = keyValues(f, 1,
                        Set.of("name", "lines", "duration_ms", "damaged", "first_bad", "problem"));
                String name = name(required(kv, "name"));
                long lines = number(required(kv, "lines"));
                long durationMs = number(required(kv, "duration_ms"));
                if (f.length == 4) {
                    return new ServerMessage.RecordingEntry(name, lines, durationMs);
                }
                return new ServerMessage.RecordingEntry(name, lines, durationMs, number(required(kv, "damaged")),
                        number(required(kv, "first_bad")), name(required(kv, "problem")));
            }
            default:
                throw new NetProtocolException(NetError.UNKNOWN_COMMAND, "unknown reply '" + printable(f[0]) + "'");
        }
    }

    private static ClientMessage hello(String[] f) throws NetProtocolException {
        Map<String, String> kv = keyValues(f, 1, HELLO_KEYS);
        int version = integer(required(kv, "v"));
        Role role = role(required(kv, "role"));
        String name = name(required(kv, "name"));
        String token = kv.get("token");
        if (token != null && !isValidToken(token)) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "token must be 1.." + MAX_TOKEN_CHARS
                    + " characters of A-Z a-z 0-9 _ -");
        }
        String follow = kv.containsKey("follow") ? name(kv.get("follow")) : null;
        if (follow != null && role != Role.ARM) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "only an arm follows a source");
        }
        return new ClientMessage.Hello(version, role, name, token, follow);
    }

    private static ClientMessage record(String[] f) throws NetProtocolException {
        if (f.length >= 3 && f[1].equals("start")) {
            arity(f, 3, 4);
            return new ClientMessage.RecordStart(name(f[2]), f.length == 4 ? name(f[3]) : null);
        }
        if (f.length == 3 && f[1].equals("stop")) {
            return new ClientMessage.RecordStop(name(f[2]));
        }
        throw new NetProtocolException(NetError.BAD_SYNTAX, "expected 'record start SOURCE [NAME]' or 'record stop SOURCE'");
    }

    private static ServerMessage armLine(String[] f) throws NetProtocolException {
        if (f.length == 4) {
            return new ServerMessage.ArmCommandSent(name(f[1]), name(f[2]), command(f[3]));
        }
        arity(f, 3, 3);
        if (!f[2].equals("stopped") && !f[2].equals("running")) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "expected 'arm ARM stopped|running', found '"
                    + printable(f[2]) + "'");
        }
        return new ServerMessage.ArmState(name(f[1]), f[2].equals("stopped"));
    }

    private static ServerMessage error(String line) throws NetProtocolException {
        int space = line.indexOf(' ');
        String number = space < 0 ? line.substring(6) : line.substring(6, space);
        return new ServerMessage.Error(integer(number), space < 0 ? "" : line.substring(space + 1));
    }

    private static ServerMessage clientEntry(String[] f) throws NetProtocolException {
        arity(f, 11, 11);
        Map<String, String> kv = keyValues(f, 1,
                Set.of("name", "role", "follow", "in", "out", "drops", "p50_us", "p99_us", "max_us", "stopped"));
        String stopped = required(kv, "stopped");
        if (!stopped.equals("0") && !stopped.equals("1")) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "stopped= takes 0 or 1, found '" + printable(stopped) + "'");
        }
        String follow = required(kv, "follow");
        if (!follow.equals("-")) {
            name(follow);
        }
        return new ServerMessage.ClientEntry(new ClientStatus(name(required(kv, "name")),
                role(required(kv, "role")), follow, number(required(kv, "in")), number(required(kv, "out")),
                number(required(kv, "drops")), number(required(kv, "p50_us")), number(required(kv, "p99_us")),
                number(required(kv, "max_us")), stopped.equals("1")));
    }

    /**
     * A command field. The framer has already removed the one CR the grammar allows, so a CR
     * left here is a second one; and on TCP error:3 means over the line cap, so a command too
     * long for the grammar but within the cap is a syntax error, not the serial codec's error:3.
     */
    private static ArmCommand command(String text) throws NetProtocolException {
        if (text.indexOf('\r') >= 0) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "a CR is allowed only right before the LF");
        }
        if (text.length() > ArmCommandCodec.MAX_COMMAND_CHARS) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "a command is at most "
                    + ArmCommandCodec.MAX_COMMAND_CHARS + " characters, found " + text.length());
        }
        try {
            return ArmCommandCodec.parse(text);
        } catch (ProtocolException e) {
            throw new NetProtocolException(NetError.of(e.code()), e.getMessage());
        }
    }

    private static void checkLength(String line, int max) throws NetProtocolException {
        if (line.length() > max) {
            throw new NetProtocolException(NetError.LINE_TOO_LONG, line.length() + " characters, at most " + max);
        }
    }

    private static String[] fields(String line) throws NetProtocolException {
        if (line.isEmpty()) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "empty line");
        }
        String[] f = line.split(" ", -1);
        for (int i = 0; i < f.length; i++) {
            if (f[i].isEmpty()) {
                throw new NetProtocolException(NetError.BAD_SYNTAX, "fields are separated by exactly one space");
            }
        }
        return f;
    }

    private static void arity(String[] f, int min, int max) throws NetProtocolException {
        if (f.length < min || f.length > max) {
            String wanted = min == max ? Integer.toString(min - 1) : (min - 1) + ".." + (max - 1);
            throw new NetProtocolException(NetError.BAD_SYNTAX,
                    "'" + printable(f[0]) + "' takes " + wanted + " arguments, got " + (f.length - 1));
        }
    }

    private static Map<String, String> keyValues(String[] f, int from, Set<String> allowed)
            throws NetProtocolException {
        Map<String, String> kv = new LinkedHashMap<>();
        for (int i = from; i < f.length; i++) {
            int eq = f[i].indexOf('=');
            if (eq <= 0 || eq == f[i].length() - 1) {
                throw new NetProtocolException(NetError.BAD_SYNTAX, "expected key=value, found '" + printable(f[i]) + "'");
            }
            String key = f[i].substring(0, eq);
            if (!allowed.contains(key)) {
                throw new NetProtocolException(NetError.BAD_SYNTAX, "unknown key '" + printable(key) + "'");
            }
            if (kv.put(key, f[i].substring(eq + 1)) != null) {
                throw new NetProtocolException(NetError.BAD_SYNTAX, "key '" + key + "' given twice");
            }
        }
        return kv;
    }

    private static String required(Map<String, String> kv, String key) throws NetProtocolException {
        String value = kv.get(key);
        if (value == null) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "missing " + key + "=");
        }
        return value;
    }

    private static String name(String text) throws NetProtocolException {
        if (!isValidName(text)) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "'" + printable(text) + "' is not a name: 1.."
                    + MAX_NAME_CHARS + " characters of A-Z a-z 0-9 . _ -, not starting with '.'");
        }
        return text;
    }

    private static Role role(String text) throws NetProtocolException {
        Role role = Role.ofWireName(text);
        if (role == null) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "unknown role '" + printable(text)
                    + "' (source, arm, observer, controller)");
        }
        return role;
    }

    private static int integer(String text) throws NetProtocolException {
        long value = number(text);
        if (value > Integer.MAX_VALUE) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "number too large: " + text);
        }
        return (int) value;
    }

    /** A non-negative decimal of at most 18 digits. */
    private static long number(String text) throws NetProtocolException {
        if (text.isEmpty() || text.length() > 18) {
            throw new NetProtocolException(NetError.BAD_SYNTAX, "expected a number, found '" + printable(text) + "'");
        }
        long value = 0;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c < '0' || c > '9') {
                throw new NetProtocolException(NetError.BAD_SYNTAX, "expected a number, found '" + printable(text) + "'");
            }
            value = value * 10 + (c - '0');
        }
        return value;
    }

    private static boolean matches(String s, boolean allowDot) {
        if (s.isEmpty()) {
            return false;
        }
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            boolean ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')
                    || c == '_' || c == '-' || (allowDot && c == '.');
            if (!ok) {
                return false;
            }
        }
        return true;
    }

    /** Echoes client text in an error safely: control bytes escaped, at most 40 characters. */
    static String printable(String s) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < s.length() && b.length() < 40; i++) {
            char c = s.charAt(i);
            if (c >= 0x20 && c < 0x7f) {
                b.append(c);
            } else {
                b.append(String.format("\\x%02x", (int) c & 0xff));
            }
        }
        return s.length() > 40 ? b + "..." : b.toString();
    }
}
