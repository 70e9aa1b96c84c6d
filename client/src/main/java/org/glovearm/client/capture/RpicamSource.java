// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;

import java.io.BufferedReader;
import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.opencv.OpenCv;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The Raspberry Pi's camera module through libcamera: {@code rpicam-vid} (called
 * {@code libcamera-vid} on images before late 2023) is started with raw YUV420 on its standard
 * output, and each frame's Y plane is the grey frame, without any colour conversion
 * ({@link RpicamLayout} has the byte layout). The tool's stderr goes to the log at debug; its last
 * lines name the reason when it ends. A short read means the tool died: {@link #read} throws, the
 * state machine holds the arm and starts it again. {@link #close} ends the tool and reaps it.
 */
public final class RpicamSource implements FrameSource {
    private static final Logger log = LoggerFactory.getLogger(RpicamSource.class);
    /** The tool's name today, then before Raspberry Pi OS renamed it (late 2023). */
    public static final List<String> TOOLS = List.of("rpicam-vid", "libcamera-vid");
    private static final int STDERR_LINES_KEPT = 5;
    private static final long END_WAIT_MS = 2_000;
    private static final long RATE_WINDOW_MS = 5_000;

    private final RpicamLayout layout;
    private final double fps;
    private final Process process;
    private final InputStream frames;
    private final byte[] frame;
    private final Mat padded;
    private final Mat paddedView;
    private final Deque<String> lastErrLines = new ArrayDeque<>();
    private final Thread errPump;
    private final FrameRateMonitor rate;
    private final Clock clock;

    public RpicamSource(CameraSettings settings, Clock clock) throws IOException {
        this(settings, clock, findTool(System.getenv("PATH")).orElseThrow(() -> new IOException(
                "neither rpicam-vid nor libcamera-vid is on PATH: install Raspberry Pi OS's rpicam-apps"
                        + " (apt install rpicam-apps), or use a V4L2 camera (--camera 0)")), Map.of());
    }

    /** With {@code tool} as the camera program and {@code env} added to its environment (tests' stand-in). */
    RpicamSource(CameraSettings settings, Clock clock, Path tool, Map<String, String> env) throws IOException {
        OpenCv.load();
        this.layout = new RpicamLayout(settings.widthPx(), settings.heightPx());
        this.fps = settings.fps();
        this.clock = clock;
        List<String> cmd = command(tool, settings);
        log.debug("starting {}", String.join(" ", cmd));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectInput(ProcessBuilder.Redirect.from(new File("/dev/null")));
        pb.environment().putAll(env);
        process = pb.start();
        frames = process.getInputStream();
        frame = new byte[layout.frameBytes()];
        padded = layout.padded() ? new Mat(layout.heightPx(), layout.yStrideBytes(), CvType.CV_8UC1) : null;
        paddedView = padded != null ? padded.colRange(0, layout.widthPx()) : null;
        errPump = new Thread(() -> pumpStderr(process.getErrorStream()), "rpicam-vid-stderr");
        errPump.setDaemon(true);
        errPump.start();
        rate = new FrameRateMonitor(fps, RATE_WINDOW_MS);
    }

    /**
     * The command line: raw YUV420 to standard output at the asked size and rate, no preview, no
     * time limit, each frame flushed at once; shutter and gain only when set.
     */
    static List<String> command(Path tool, CameraSettings s) {
        List<String> cmd = new ArrayList<>(List.of(tool.toString(), "--codec", "yuv420", "--output", "-",
                "--timeout", "0", "--nopreview", "--flush",
                "--camera", Integer.toString(s.rpicamIndex()),
                "--width", Integer.toString(s.widthPx()), "--height", Integer.toString(s.heightPx()),
                "--framerate", number(s.fps())));
        if (s.manualExposure()) {
            cmd.addAll(List.of("--shutter", Long.toString(Math.round(s.exposure()))));
        }
        if (s.manualGain()) {
            cmd.addAll(List.of("--gain", number(s.gain())));
        }
        return cmd;
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    /** The first of {@link #TOOLS} found executable on {@code pathEnv} (a PATH value), if any. */
    public static Optional<Path> findTool(String pathEnv) {
        if (pathEnv == null) {
            return Optional.empty();
        }
        for (String name : TOOLS) {
            for (String dir : pathEnv.split(File.pathSeparator)) {
                if (dir.isEmpty()) {
                    continue;
                }
                Path p = Path.of(dir, name);
                if (Files.isRegularFile(p) && Files.isExecutable(p)) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    private void pumpStderr(InputStream err) {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(err, StandardCharsets.UTF_8))) {
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                log.debug("rpicam-vid: {}", line);
                synchronized (lastErrLines) {
                    if (lastErrLines.size() == STDERR_LINES_KEPT) {
                        lastErrLines.removeFirst();
                    }
                    lastErrLines.addLast(line);
                }
            }
        } catch (IOException closed) {
            // The tool was ended by close(): nothing more to log.
        }
    }

    @Override
    public boolean read(Mat gray) throws IOException {
        int n = frames.readNBytes(frame, 0, frame.length);
        if (n < frame.length) {
            throw new IOException(ended(n));
        }
        if (padded == null) {
            gray.create(layout.heightPx(), layout.widthPx(), CvType.CV_8UC1);
            gray.put(0, 0, frame, 0, layout.yPlaneBytes());
        } else {
            padded.put(0, 0, frame, 0, layout.yPlaneBytes());
            paddedView.copyTo(gray);
        }
        rate.frameAt(clock.nowNs()).ifPresent(log::warn);
        return true;
    }

    /** Why the stream stopped: the tool's exit status and its last words. */
    private String ended(int partialBytes) throws IOException {
        String status;
        try {
            status = process.waitFor(END_WAIT_MS, TimeUnit.MILLISECONDS) ? "exit status " + process.exitValue()
                    : "still running";
            errPump.join(END_WAIT_MS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while rpicam-vid ended", e);
        }
        String words;
        synchronized (lastErrLines) {
            words = lastErrLines.isEmpty() ? "" : ": " + String.join(" | ", lastErrLines);
        }
        String partial = partialBytes > 0 ? ", " + partialBytes + " of a frame's " + frame.length + " bytes read" : "";
        return "rpicam-vid stopped delivering frames (" + status + partial + ")" + words;
    }

    @Override
    public int widthPx() {
        return layout.widthPx();
    }

    @Override
    public int heightPx() {
        return layout.heightPx();
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public long frameCount() {
        return -1;
    }

    /** Ends the tool (SIGTERM, then SIGKILL after 2 s) and reaps it. */
    @Override
    public void close() {
        process.destroy();
        try {
            if (!process.waitFor(END_WAIT_MS, TimeUnit.MILLISECONDS)) {
                process.destroyForcibly();
                process.waitFor();
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
        try {
            frames.close();
        } catch (IOException alreadyGone) {
            // The pipe of a reaped process: nothing left to release.
        }
        if (padded != null) {
            paddedView.release();
            padded.release();
        }
    }

    /** Starts the tool anew on every call; the state machine's way back after it died. */
    public static FrameSourceFactory factory(CameraSettings settings, Clock clock) {
        return FrameSourceFactory.of("Pi camera " + settings.rpicamIndex() + " (rpicam-vid)", true,
                () -> new RpicamSource(settings, clock));
    }
}
