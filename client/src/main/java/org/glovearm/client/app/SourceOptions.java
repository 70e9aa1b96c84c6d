// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * Options every sub-command shares: the config file and where frames come from. Each option left
 * out keeps the config file's value (or the default); {@link #resolve()} merges them.
 */
public final class SourceOptions {
    @Mixin
    ConfigOptions file;

    @Option(names = "--camera", paramLabel = "DEVICE", description = "V4L2 camera: index (0) or path (/dev/video0);"
            + " rpicam for a Raspberry Pi camera module (through rpicam-vid; rpicam:N for camera N);"
            + " gst:PIPELINE for a GStreamer pipeline ending in appsink. [camera.device, default 0]")
    String camera;

    @Option(names = "--width", description = "Camera frame width, px. [camera.width, default 640]")
    Integer widthPx;

    @Option(names = "--height", description = "Camera frame height, px. [camera.height, default 480]")
    Integer heightPx;

    @Option(names = "--fps", description = "Camera frame rate, locked: tremor aliases at low or varying rates. [camera.fps, default 30]")
    Double fps;

    @Option(names = "--fourcc", description = "Camera pixel format, e.g. MJPG or YUYV; empty keeps the camera's. [camera.fourcc, default MJPG]")
    String fourcc;

    @Option(names = "--exposure", description = "Manual exposure: V4L2 driver's units, or shutter microseconds for rpicam;"
            + " unset keeps auto exposure. [camera.exposure]")
    Double exposure;

    @Option(names = "--gain", description = "Manual analogue gain (V4L2 gain, rpicam-vid --gain); unset keeps it automatic. [camera.gain]")
    Double gain;

    @Option(names = "--video", paramLabel = "FILE", description = "Replay a recorded glove video instead of the camera. [video]")
    Path video;

    @Option(names = "--detector", description = "Vision pipeline: robust, or paper (the paper's literal stages). [vision.detector, default robust]")
    String detector;

    @Option(names = "--fast", negatable = true, description = "Replay as fast as possible, not at the video's frame rate. [video.fast, default false]")
    Boolean fast;

    /** The config file this run reads (and {@code calibrate --save} writes), or null for none. */
    Path configFile() {
        return file.configFile();
    }

    /** Defaults, then the config file, then these options. */
    ClientConfig resolve() throws IOException {
        return withCamera(file.load()).override("video", video).override("video.fast", fast)
                .override("vision.detector", detector);
    }

    /**
     * The camera options given on this command line, as config keys: {@code calibrate --save}
     * writes them with its result (the settings it was found with). A replay ({@code --video},
     * {@code --fast}) or a trial detector is this session's choice, not a setting: saved, it would
     * make the service replay a recording instead of using the camera.
     */
    Map<String, String> cameraOptionsGiven() {
        Map<String, String> given = new LinkedHashMap<>();
        ClientConfig mine = withCamera(ClientConfig.defaults());
        for (String key : ClientConfig.DEFAULTS.keySet()) {
            if (key.startsWith("camera.") && mine.origin(key).equals("command line")) {
                String v = mine.string(key); // --fps 25 is read as a Double: written back as the user wrote it
                given.put(key, v.endsWith(".0") ? v.substring(0, v.length() - 2) : v);
            }
        }
        return given;
    }

    private ClientConfig withCamera(ClientConfig c) {
        return c.override("camera.device", camera).override("camera.width", widthPx).override("camera.height", heightPx)
                .override("camera.fps", fps).override("camera.fourcc", fourcc).override("camera.exposure", exposure)
                .override("camera.gain", gain);
    }
}
