// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoWriter;

/**
 * The live pictures: Fig. 2 (the binary image) beside Fig. 3 (the frame annotated by
 * {@link FigureWriter}: LED circles in blue, the hand centre in red, its trace in yellow, the
 * angles sent), shown in a window and/or recorded to an MJPEG AVI. Off by default: the client runs
 * headless. The window needs a display; the recording does not.
 */
public final class Preview implements AutoCloseable {
    private final boolean window;
    private final Path recordTo;
    private final double fps;
    private final FigureWriter figures;
    private final Mat binaryBgr = new Mat();
    private final Mat both = new Mat();
    private PreviewWindow shown;
    private VideoWriter recorder;

    /** {@code recordToOrNull}: an .avi file; {@code figures} draws Fig. 3 and keeps the trace. */
    public Preview(boolean window, Path recordToOrNull, double fps, FigureWriter figures) {
        this.window = window;
        this.recordTo = recordToOrNull;
        this.fps = fps;
        this.figures = figures;
    }

    public boolean enabled() {
        return window || recordTo != null;
    }

    /** Draws one frame's pictures; {@link FigureWriter#track} must already have seen {@code r}. */
    public void show(Mat gray, Mat binary, FrameResult r) throws IOException {
        if (!enabled()) {
            return;
        }
        Mat annotated = figures.annotate(gray, r);
        if (binary.empty() || !binary.size().equals(annotated.size())) {
            // A frame the detector skipped has no binary image: show it black.
            binaryBgr.create(annotated.size(), annotated.type());
            binaryBgr.setTo(Scalar.all(0));
        } else {
            Imgproc.cvtColor(binary, binaryBgr, Imgproc.COLOR_GRAY2BGR);
        }
        Core.hconcat(List.of(binaryBgr, annotated), both);
        if (window) {
            if (shown == null) {
                shown = openWindow(both.cols(), both.rows());
            }
            shown.show(both);
        }
        if (recordTo != null) {
            record(both);
        }
    }

    private static PreviewWindow openWindow(int widthPx, int heightPx) {
        if (GraphicsEnvironment.isHeadless()) {
            throw new IllegalStateException("--preview needs a display (DISPLAY is not set, or the JRE is headless:"
                    + " install openjdk-17-jre); --record-preview FILE records the pictures without one");
        }
        return new PreviewWindow("glovearm: Fig. 2 (binary) and Fig. 3 (annotated)", widthPx, heightPx);
    }

    /** The window, once the first frame opened it; null when headless. */
    public PreviewWindow window() {
        return shown;
    }

    private void record(Mat image) throws IOException {
        if (recorder == null) {
            recorder = new VideoWriter(recordTo.toString(), VideoWriter.fourcc('M', 'J', 'P', 'G'), fps,
                    new Size(image.cols(), image.rows()), true);
            if (!recorder.isOpened()) {
                recorder.release();
                recorder = null;
                throw new IOException("cannot record the preview to " + recordTo + " (OpenCV's MJPEG writer refused it)");
            }
        }
        recorder.write(image);
    }

    @Override
    public void close() {
        if (shown != null) {
            shown.close();
        }
        if (recorder != null) {
            recorder.release();
        }
        binaryBgr.release();
        both.release();
    }
}
