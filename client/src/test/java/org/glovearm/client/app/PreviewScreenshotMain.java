// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.LinearArmController;
import org.glovearm.client.vision.LedSpot;
import org.glovearm.client.vision.PaperDetector;

/**
 * Run by {@link PreviewWindowTest} in a JVM of its own whose DISPLAY is an Xvfb server: replays a
 * video up to one frame, shows the preview window, takes a screenshot of it with the X server's
 * framebuffer (java.awt.Robot) and writes it as PNG. Prints what the picture must show: one
 * {@code led X Y R} line per LED and {@code centre X Y}, in the window's pixels.
 * Arguments: video, frame, output PNG.
 */
public final class PreviewScreenshotMain {
    private PreviewScreenshotMain() {
    }

    public static void main(String[] args) throws Exception {
        OpenCv.load();
        Path video = Path.of(args[0]);
        long frame = Long.parseLong(args[1]);
        double fps;
        try (VideoFileSource source = new VideoFileSource(video)) {
            fps = source.fps();
        }
        try (PaperDetector detector = new PaperDetector();
             FigureWriter figures = new FigureWriter();
             Preview preview = new Preview(true, null, fps, figures)) {
            ClientPipeline pipeline = new ClientPipeline(detector, new LinearArmController(180), List.of());
            // Frames 0..frame through the client's own loop; the last one is shown.
            ClientStateMachine[] machine = {null};
            FrameResult[] shown = {null};
            int[] sizePx = new int[2];
            machine[0] = new ClientStateMachine(VideoFileSource.factory(video, false, Clock.SYSTEM), pipeline,
                    Clock.SYSTEM, new Backoff(10, 100), (from, to, why) -> { }, (gray, r, timing) -> {
                        figures.track(r);
                        if (r.frame() == frame) {
                            preview.show(gray, pipeline.lastBinary(), r);
                            shown[0] = r;
                            sizePx[0] = gray.cols();
                            sizePx[1] = gray.rows();
                            machine[0].requestStop();
                        }
                    });
            machine[0].run();
            PreviewWindow window = preview.window();
            long deadlineNs = System.nanoTime() + 10_000_000_000L;
            while (window.painted() == 0 && System.nanoTime() < deadlineNs) {
                Thread.sleep(20);
            }
            Thread.sleep(300); // let the X server finish drawing what Swing handed it
            Rectangle bounds = window.screenBounds();
            BufferedImage shot = new Robot().createScreenCapture(bounds);
            ImageIO.write(shot, "png", new File(args[2]));
            FrameResult r = shown[0];
            System.out.println("size " + sizePx[0] + " " + sizePx[1]);
            for (LedSpot led : r.detection().leds()) {
                System.out.printf(java.util.Locale.ROOT, "led %.2f %.2f %.2f%n", led.xPx(), led.yPx(), led.radiusPx());
            }
            System.out.printf(java.util.Locale.ROOT, "centre %.2f %.2f%n", r.detection().cxPx(), r.detection().cyPx());
        }
        System.exit(0);
    }
}
