// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.base.Clock;
import org.glovearm.client.opencv.OpenCv;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.VideoWriter;
import org.opencv.videoio.Videoio;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A V4L2 webcam through OpenCV, opened by index or device path with its size, frame rate, pixel
 * format and (optionally) manual exposure set, then read back: what the camera did not honour is
 * logged in plain words ({@link #mismatches()}), and the rate frames really arrive at is watched
 * while it runs. A failed read means the camera is gone: {@link #read} throws and the state
 * machine retries while the arm holds.
 */
public final class WebcamSource implements FrameSource {
    private static final Logger log = LoggerFactory.getLogger(WebcamSource.class);
    /** V4L2's value of CAP_PROP_AUTO_EXPOSURE for manual exposure (3 is aperture priority). */
    private static final double V4L2_MANUAL_EXPOSURE = 1;
    private static final long RATE_WINDOW_MS = 5_000;

    private final VideoCapture capture;
    private final Mat colour = new Mat();
    private final CameraCheck.Reported reported;
    private final List<String> mismatches;
    private final FrameRateMonitor rate;
    private final Clock clock;

    public WebcamSource(CameraSettings settings, Clock clock) throws IOException {
        OpenCv.load();
        this.clock = clock;
        if (!settings.byIndex() && !Files.exists(Path.of(settings.device()))) {
            throw new IOException("camera " + settings.device() + " does not exist (is it plugged in? `ls /dev/video*`)");
        }
        // OpenCV's V4L2 backend finds index N at /dev/videoN; asked for one that is not there it
        // prints a native warning of its own before failing, which would bury this plain line.
        if (settings.byIndex() && !Files.exists(Path.of("/dev/video" + settings.device()))) {
            throw new IOException("camera " + settings.device() + " cannot be opened: there is no /dev/video"
                    + settings.device() + " (is it plugged in? `ls /dev/video*`)");
        }
        capture = settings.byIndex()
                ? new VideoCapture(Integer.parseInt(settings.device()), Videoio.CAP_V4L2)
                : new VideoCapture(settings.device(), Videoio.CAP_V4L2);
        if (!capture.isOpened()) {
            capture.release();
            throw new IOException("camera " + settings.device() + " cannot be opened: absent, busy, or this user"
                    + " is not in the video group");
        }
        apply(settings);
        reported = new CameraCheck.Reported((int) capture.get(Videoio.CAP_PROP_FRAME_WIDTH),
                (int) capture.get(Videoio.CAP_PROP_FRAME_HEIGHT), capture.get(Videoio.CAP_PROP_FPS),
                CameraCheck.fourccText(capture.get(Videoio.CAP_PROP_FOURCC)));
        mismatches = CameraCheck.mismatches(settings, reported);
        mismatches.forEach(log::warn);
        rate = new FrameRateMonitor(reported.fps() > 0 ? reported.fps() : settings.fps(), RATE_WINDOW_MS);
    }

    private void apply(CameraSettings s) {
        if (!s.fourcc().isEmpty()) {
            capture.set(Videoio.CAP_PROP_FOURCC, VideoWriter.fourcc(s.fourcc().charAt(0), s.fourcc().charAt(1),
                    s.fourcc().charAt(2), s.fourcc().charAt(3)));
        }
        capture.set(Videoio.CAP_PROP_FRAME_WIDTH, s.widthPx());
        capture.set(Videoio.CAP_PROP_FRAME_HEIGHT, s.heightPx());
        capture.set(Videoio.CAP_PROP_FPS, s.fps());
        // One buffered frame: the client wants the newest frame, not a queue of old ones.
        capture.set(Videoio.CAP_PROP_BUFFERSIZE, 1);
        if (s.manualExposure()) {
            capture.set(Videoio.CAP_PROP_AUTO_EXPOSURE, V4L2_MANUAL_EXPOSURE);
            capture.set(Videoio.CAP_PROP_EXPOSURE, s.exposure());
        }
        if (s.manualGain()) {
            capture.set(Videoio.CAP_PROP_GAIN, s.gain());
        }
    }

    /** What the camera did not honour, in plain words; empty when it took every setting. */
    public List<String> mismatches() {
        return mismatches;
    }

    public CameraCheck.Reported reported() {
        return reported;
    }

    @Override
    public boolean read(Mat gray) throws IOException {
        if (!capture.read(colour) || colour.empty()) {
            throw new IOException("camera stopped delivering frames (unplugged?)");
        }
        Grey.of(colour, gray);
        rate.frameAt(clock.nowNs()).ifPresent(log::warn);
        return true;
    }

    @Override
    public int widthPx() {
        return reported.widthPx();
    }

    @Override
    public int heightPx() {
        return reported.heightPx();
    }

    @Override
    public double fps() {
        return reported.fps() > 0 ? reported.fps() : rate.lastFps();
    }

    @Override
    public long frameCount() {
        return -1;
    }

    @Override
    public void close() {
        capture.release();
        colour.release();
    }

    /** Opens the camera anew on every call; the state machine's way back after an unplug. */
    public static FrameSourceFactory factory(CameraSettings settings, Clock clock) {
        return FrameSourceFactory.of("camera " + settings.device(), true, () -> new WebcamSource(settings, clock));
    }
}
