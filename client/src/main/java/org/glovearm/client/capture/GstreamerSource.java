// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;

import java.io.IOException;
import org.glovearm.client.opencv.OpenCv;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Any GStreamer pipeline that ends in {@code appsink}, through OpenCV's GStreamer backend (Debian's
 * OpenCV is built with it), e.g. {@code libcamerasrc ! video/x-raw,width=640,height=480 !
 * videoconvert ! appsink} on a Pi. The pipeline says the size and format; a grey ({@code GRAY8})
 * appsink is taken as it is, colour is converted. Live: a pipeline that stops delivering is
 * retried while the arm holds.
 */
public final class GstreamerSource implements FrameSource {
    private static final Logger log = LoggerFactory.getLogger(GstreamerSource.class);
    private static final long RATE_WINDOW_MS = 5_000;

    private final VideoCapture capture;
    private final Mat colour = new Mat();
    private final String pipeline;
    private final double fps;
    private final FrameRateMonitor rate;
    private final Clock clock;
    private int widthPx;
    private int heightPx;

    public GstreamerSource(CameraSettings settings, Clock clock) throws IOException {
        OpenCv.load();
        this.pipeline = settings.gstreamerPipeline();
        this.clock = clock;
        capture = new VideoCapture(pipeline, Videoio.CAP_GSTREAMER);
        if (!capture.isOpened()) {
            capture.release();
            throw new IOException("GStreamer pipeline cannot be started (run it with gst-launch-1.0 to see why;"
                    + " it must end in appsink): " + pipeline);
        }
        widthPx = (int) capture.get(Videoio.CAP_PROP_FRAME_WIDTH);
        heightPx = (int) capture.get(Videoio.CAP_PROP_FRAME_HEIGHT);
        double reported = capture.get(Videoio.CAP_PROP_FPS);
        fps = reported > 0 ? reported : settings.fps();
        rate = new FrameRateMonitor(fps, RATE_WINDOW_MS);
    }

    @Override
    public boolean read(Mat gray) throws IOException {
        if (!capture.read(colour) || colour.empty()) {
            throw new IOException("GStreamer pipeline stopped delivering frames: " + pipeline);
        }
        Grey.of(colour, gray);
        widthPx = gray.cols();
        heightPx = gray.rows();
        rate.frameAt(clock.nowNs()).ifPresent(log::warn);
        return true;
    }

    @Override
    public int widthPx() {
        return widthPx;
    }

    @Override
    public int heightPx() {
        return heightPx;
    }

    @Override
    public double fps() {
        return fps;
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

    /** Starts the pipeline anew on every call. */
    public static FrameSourceFactory factory(CameraSettings settings, Clock clock) {
        return FrameSourceFactory.of("GStreamer pipeline " + settings.gstreamerPipeline(), true,
                () -> new GstreamerSource(settings, clock));
    }
}
