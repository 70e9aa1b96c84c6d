// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.vision.Detectors;
import org.glovearm.protocol.net.NetCodec;

/**
 * The client's settings: built-in defaults, overridden by a properties file, overridden by the
 * command line. Every key is listed in {@link #DEFAULTS} with its default; a file with an unknown
 * key is refused (a typo would otherwise be silently ignored). {@link #validate()} checks every
 * value at start, whatever the run uses (a bad camera width is as wrong in a replay as on the
 * camera), and a bad one is reported with its key and where it came from.
 */
public final class ClientConfig {
    /**
     * Where the Debian package installs the config; used when no --config is given and it exists.
     * The build's tests move it (environment GLOVEARM_SYSTEM_CONFIG, inherited by the clients they
     * start) so that `make test` on a Pi with the package installed never drives the real arm.
     */
    public static final Path SYSTEM_FILE = Path.of(
            System.getenv().getOrDefault("GLOVEARM_SYSTEM_CONFIG", "/etc/glovearm/client.properties"));

    /** Every key and its default; calibration.* record what calibrate last saw (nothing reads them back yet). */
    public static final Map<String, String> DEFAULTS = defaultTable();

    /**
     * The serial speeds the firmware can be built for (firmware/config.h refuses any other
     * BAUD_RATE): the board answers at no other rate, so any other is refused before a port opens.
     */
    public static final List<Integer> BOARD_BAUDS = List.of(9600, 115200);

    /** How each key's value is checked by {@link #validate()}; every key of DEFAULTS has one. */
    private static final Map<String, Check> CHECKS = checkTable();

    @FunctionalInterface
    private interface Check {
        /** Throws an IllegalArgumentException naming the key when {@code c}'s value is bad. */
        void apply(ClientConfig c, String key);
    }

    private final Map<String, String> values = new TreeMap<>();
    private final Map<String, String> origins = new TreeMap<>();

    private static Map<String, String> defaultTable() {
        Map<String, String> d = new LinkedHashMap<>();
        d.put("camera.device", "0");
        d.put("camera.width", "640");
        d.put("camera.height", "480");
        d.put("camera.fps", "30");
        d.put("camera.fourcc", "MJPG");
        d.put("camera.exposure", "");
        d.put("camera.gain", "");
        d.put("video", "");
        d.put("video.fast", "false");
        d.put("vision.detector", Detectors.DEFAULT);
        d.put("control.rules", "");
        d.put("control.mapping", "joint");
        d.put("serial.port", "");
        d.put("serial.baud", "9600");
        d.put("arm.servos", "3");
        d.put("server.host", "");
        d.put("server.port", "7077");
        d.put("server.name", "glove");
        d.put("server.token", "");
        d.put("follow.source", "glove");
        d.put("follow.name", "arm");
        d.put("trace", "");
        d.put("realtime.priority", "0");
        d.put("warmup.frames", "300");
        d.put("preview", "false");
        d.put("preview.record", "");
        d.put("calibration.leds", "");
        d.put("calibration.led_radius_px", "");
        d.put("calibration.led_brightness", "");
        d.put("calibration.range", "");
        return Collections.unmodifiableMap(d);
    }

    private static Map<String, Check> checkTable() {
        Check text = (c, k) -> { };
        Check device = (c, k) -> {
            try {
                new CameraSettings(c.string(k), 2, 2, 1, "", Double.NaN); // refuses a device of no kind it knows
            } catch (IllegalArgumentException e) {
                throw c.bad(k, "a camera index (0) or path (/dev/video0), rpicam (rpicam:N), or gst:PIPELINE ending"
                        + " in appsink");
            }
        };
        Check name = (c, k) -> {
            if (!NetCodec.isValidName(c.string(k))) {
                throw c.bad(k, "a client name: 1.." + NetCodec.MAX_NAME_CHARS
                        + " characters of A-Z a-z 0-9 . _ -, not starting with '.'");
            }
        };
        Check token = (c, k) -> {
            if (c.isSet(k) && !NetCodec.isValidToken(c.string(k))) {
                throw c.bad(k, "a token as the server makes them (letters, digits, _ and -): copy it from the"
                        + " server's tokens.properties");
            }
        };
        Check flag = ClientConfig::flag;
        Check positive = (c, k) -> c.wholeIn(k, 1, Integer.MAX_VALUE);
        Map<String, Check> m = new LinkedHashMap<>();
        m.put("camera.device", device);
        m.put("camera.width", positive);
        m.put("camera.height", positive);
        m.put("camera.fps", (c, k) -> {
            double fps = c.number(k);
            if (!(fps > 0) || Double.isInfinite(fps)) {
                throw c.bad(k, "a frame rate above 0");
            }
        });
        m.put("camera.fourcc", (c, k) -> {
            int n = c.string(k).length();
            if (n != 0 && n != 4) {
                throw c.bad(k, "four characters (e.g. MJPG or YUYV) or empty");
            }
        });
        m.put("camera.exposure", (c, k) -> {
            if (c.isSet(k)) {
                c.number(k);
            }
        });
        m.put("camera.gain", (c, k) -> {
            if (c.isSet(k) && !(c.number(k) > 0)) {
                throw c.bad(k, "an analogue gain above 0");
            }
        });
        m.put("video", text);
        m.put("video.fast", flag);
        m.put("vision.detector", (c, k) -> {
            if (!Detectors.NAMES.contains(c.string(k))) {
                throw c.bad(k, "one of " + String.join(", ", Detectors.NAMES));
            }
        });
        m.put("control.rules", text);
        m.put("control.mapping", (c, k) -> {
            if (!c.string(k).equals("joint") && !c.string(k).equals("cartesian")) {
                throw c.bad(k, "joint (the paper's: each hand axis turns one joint) or cartesian (the hand moves the claw)");
            }
        });
        m.put("serial.port", text);
        m.put("serial.baud", (c, k) -> {
            int baud;
            try {
                baud = Integer.parseInt(c.string(k));
            } catch (NumberFormatException e) {
                baud = -1;
            }
            if (!BOARD_BAUDS.contains(baud)) {
                throw c.bad(k, "a speed the firmware supports: " + BOARD_BAUDS.get(0) + " (its default) or "
                        + BOARD_BAUDS.get(1) + " (firmware built with BAUD_RATE=" + BOARD_BAUDS.get(1) + ")");
            }
        });
        m.put("arm.servos", (c, k) -> c.servos());
        m.put("server.host", text);
        m.put("server.port", (c, k) -> c.wholeIn(k, 1, 65_535));
        m.put("server.name", name);
        m.put("server.token", token);
        m.put("follow.source", name);
        m.put("follow.name", name);
        m.put("trace", text);
        m.put("realtime.priority", (c, k) -> c.wholeIn(k, 0, RealtimePriority.MAX));
        m.put("warmup.frames", (c, k) -> c.wholeIn(k, 0, Integer.MAX_VALUE));
        m.put("preview", flag);
        m.put("preview.record", text);
        m.put("calibration.leds", (c, k) -> {
            if (c.isSet(k)) {
                c.wholeIn(k, 0, 5);
            }
        });
        m.put("calibration.led_radius_px", (c, k) -> {
            if (c.isSet(k)) {
                c.number(k);
            }
        });
        m.put("calibration.led_brightness", (c, k) -> {
            if (c.isSet(k)) {
                c.number(k);
            }
        });
        m.put("calibration.range", (c, k) -> {
            if (c.isSet(k) && !c.string(k).matches("\\d{1,3}\\.\\.\\d{1,3}")) {
                throw c.bad(k, "a range MIN..MAX of grey levels, e.g. 12..250");
            }
        });
        return Collections.unmodifiableMap(m);
    }

    private ClientConfig() {
        DEFAULTS.forEach((k, v) -> set(k, v, "default"));
    }

    /** Defaults only. */
    public static ClientConfig defaults() {
        return new ClientConfig();
    }

    /** Defaults, then the file's values. */
    public static ClientConfig load(Path file) throws IOException {
        ClientConfig c = new ClientConfig();
        if (!Files.exists(file)) {
            throw new IOException("config file " + file + " does not exist");
        }
        if (!Files.isReadable(file)) {
            // The installed file holds the server token, so the package lets only root and the
            // group glovearm read it.
            throw new IOException("config file " + file + " is not readable by this user (it may hold the server"
                    + " token: the package gives it to root and the group glovearm; `sudo adduser $USER glovearm`,"
                    + " log in again, or pass --config FILE)");
        }
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(r);
        }
        for (String key : p.stringPropertyNames()) {
            if (!DEFAULTS.containsKey(key)) {
                throw new IOException("config file " + file + ": unknown key '" + key + "' (known keys: "
                        + String.join(", ", DEFAULTS.keySet()) + ")");
            }
            c.set(key, p.getProperty(key).trim(), file.toString());
        }
        return c;
    }

    /** Sets a value given on the command line; null means "not given" and changes nothing. */
    public ClientConfig override(String key, Object valueOrNull) {
        if (valueOrNull != null) {
            set(requireKnown(key), valueOrNull.toString(), "command line");
        }
        return this;
    }

    /** Sets a value from elsewhere than the command line or the file (a token file, the environment). */
    public ClientConfig override(String key, String value, String origin) {
        set(requireKnown(key), value, origin);
        return this;
    }

    private void set(String key, String value, String origin) {
        values.put(key, value);
        origins.put(key, origin);
    }

    private static String requireKnown(String key) {
        if (!DEFAULTS.containsKey(key)) {
            throw new IllegalArgumentException("unknown config key " + key);
        }
        return key;
    }

    public String string(String key) {
        return values.get(requireKnown(key));
    }

    /** Empty means "not set". */
    public boolean isSet(String key) {
        return !string(key).isEmpty();
    }

    public int integer(String key) {
        try {
            return Integer.parseInt(string(key));
        } catch (NumberFormatException e) {
            throw bad(key, "a whole number");
        }
    }

    public double number(String key) {
        try {
            return Double.parseDouble(string(key));
        } catch (NumberFormatException e) {
            throw bad(key, "a number");
        }
    }

    public boolean flag(String key) {
        String v = string(key);
        if (v.equals("true") || v.equals("false")) {
            return Boolean.parseBoolean(v);
        }
        throw bad(key, "true or false");
    }

    /** A path, or null when the key is empty. */
    public Path path(String key) {
        return isSet(key) ? Path.of(string(key)) : null;
    }

    private IllegalArgumentException bad(String key, String expected) {
        return new IllegalArgumentException("config " + key + " = '" + string(key) + "' (from " + origins.get(key)
                + ") is not " + expected);
    }

    public CameraSettings camera() {
        try {
            return new CameraSettings(string("camera.device"), integer("camera.width"), integer("camera.height"),
                    number("camera.fps"), string("camera.fourcc"),
                    isSet("camera.exposure") ? number("camera.exposure") : Double.NaN,
                    isSet("camera.gain") ? number("camera.gain") : Double.NaN);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("camera settings: " + e.getMessage(), e);
        }
    }

    /** How many servos the arm is sent ({@code arm.servos}): 3, the paper's (x,y,z), or 5 (ArmServos). */
    public int servos() {
        int servos = integer("arm.servos");
        if (servos != ArmServos.PAPER && servos != ArmServos.ALL) {
            throw bad("arm.servos", "3 (the paper's (x,y,z)) or 5 ((x,y,z,w,g))");
        }
        return servos;
    }

    /**
     * Checks every key's value, whether or not this run reads it, so a mistake in the file shows at
     * the first start and not on the day a setting comes into use; returns this.
     */
    public ClientConfig validate() {
        DEFAULTS.keySet().forEach(k -> CHECKS.get(k).apply(this, k));
        return this;
    }

    private void wholeIn(String key, int min, int max) {
        int v = integer(key);
        if (v < min || v > max) {
            throw bad(key, max == Integer.MAX_VALUE ? "a whole number of " + min + " or more"
                    : "a whole number from " + min + " to " + max);
        }
    }

    /** Where {@code key}'s value came from: default, a file name or command line. */
    public String origin(String key) {
        return origins.get(requireKnown(key));
    }
}
