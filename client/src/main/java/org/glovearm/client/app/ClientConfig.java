package org.glovearm.client.app;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.vision.Detectors;

/**
 * The client's settings: built-in defaults, overridden by a properties file, overridden by the
 * command line. Every key is listed in {@link #DEFAULTS} with its default; a file with an unknown
 * key is refused (a typo would otherwise be silently ignored). Values are checked when read, and
 * a bad one is reported with its key and where it came from.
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
        d.put("serial.port", "");
        d.put("serial.baud", "9600");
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

    /** Sets a value found by a command (e.g. calibrate), to be saved. */
    public ClientConfig put(String key, String value) {
        set(requireKnown(key), value, "calibrate");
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

    /** Where {@code key}'s value came from: default, a file name, command line or calibrate. */
    public String origin(String key) {
        return origins.get(requireKnown(key));
    }

    /**
     * Writes every key that is not at its default into {@code file}. Comments of an earlier file
     * are not kept (java.util.Properties drops them); the header says where to read about keys.
     */
    public void save(Path file) throws IOException {
        Properties p = new Properties();
        values.forEach((k, v) -> {
            if (!v.equals(DEFAULTS.get(k))) {
                p.setProperty(k, v);
            }
        });
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            p.store(w, "glovearm client settings; keys left out are at their defaults (glovearm-client --help)");
        }
    }
}
