// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.LedSpot;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;

/**
 * Draws the paper's two pictures: Fig. 2, the binary image after the 240..255 pass, and Fig. 3,
 * the frame with the LED circles in blue, the hand centre as a red dot, its trace in yellow and
 * the angles sent. Keeps the trace of every frame so Fig. 3 shows the path up to the chosen one.
 */
public final class FigureWriter implements AutoCloseable {
    private static final Scalar BLUE = new Scalar(255, 0, 0);
    private static final Scalar RED = new Scalar(0, 0, 255);
    private static final Scalar YELLOW = new Scalar(0, 255, 255);
    private static final Scalar WHITE = new Scalar(255, 255, 255);
    /** Trace length kept, frames: a few seconds at 30 fps. */
    private static final int TRACE_FRAMES = 300;

    private final List<Point> trace = new ArrayList<>();
    private final Mat annotated = new Mat();

    /** Adds the frame's hand centre to the trace. */
    public void track(FrameResult r) {
        HandDetection d = r.detection();
        if (!Double.isNaN(d.cxPx())) {
            trace.add(new Point(d.cxPx(), d.cyPx()));
            if (trace.size() > TRACE_FRAMES) {
                trace.remove(0);
            }
        }
    }

    /** Writes {@code fig2-binary.png} and {@code fig3-annotated.png} into {@code dir}; returns their paths. */
    public List<Path> write(Path dir, Mat gray, Mat binary, FrameResult r) throws IOException {
        Files.createDirectories(dir);
        Path fig2 = dir.resolve("fig2-binary.png");
        Path fig3 = dir.resolve("fig3-annotated.png");
        imwrite(fig2, binary);
        annotate(gray, r);
        imwrite(fig3, annotated);
        return List.of(fig2, fig3);
    }

    /** The annotated frame (Fig. 3) for {@code gray}, into a buffer valid until the next call. */
    public Mat annotate(Mat gray, FrameResult r) {
        Imgproc.cvtColor(gray, annotated, Imgproc.COLOR_GRAY2BGR);
        int thickness = Math.max(1, gray.rows() / 240);
        if (trace.size() >= 2) {
            MatOfPoint path = new MatOfPoint(trace.toArray(new Point[0]));
            Imgproc.polylines(annotated, List.of(path), false, YELLOW, thickness);
            path.release();
        }
        for (LedSpot led : r.detection().leds()) {
            Imgproc.circle(annotated, new Point(led.xPx(), led.yPx()), (int) Math.ceil(led.radiusPx() + 3), BLUE, thickness);
        }
        HandDetection d = r.detection();
        if (!Double.isNaN(d.cxPx())) {
            Imgproc.circle(annotated, new Point(d.cxPx(), d.cyPx()), 2 + 2 * thickness, RED, -1);
        }
        String label = "frame " + r.frame() + "  " + d.status().word() + "  "
                + (r.command() == null ? "hold" : r.command().toString());
        double scale = 0.45 * thickness;
        Imgproc.putText(annotated, label, new Point(8, 8 + 16 * thickness), Imgproc.FONT_HERSHEY_SIMPLEX, scale,
                WHITE, thickness);
        return annotated;
    }

    private static void imwrite(Path path, Mat image) throws IOException {
        if (!Imgcodecs.imwrite(path.toString(), image)) {
            throw new IOException("could not write " + path);
        }
    }

    @Override
    public void close() {
        annotated.release();
    }
}
