package org.glovearm.client.app;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.testing.LinearArmController;
import org.glovearm.client.vision.LedSpot;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.vision.PaperDetector;
import org.opencv.core.Mat;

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
        Mat gray = new Mat();
        try (VideoFileSource source = new VideoFileSource(video); PaperDetector detector = new PaperDetector();
             FigureWriter figures = new FigureWriter();
             Preview preview = new Preview(true, null, source.fps(), figures)) {
            ClientPipeline pipeline = new ClientPipeline(detector, new LinearArmController(180), List.of());
            FrameResult r = null;
            for (long k = 0; k <= frame && source.read(gray); k++) {
                r = pipeline.process(gray, k * 33);
                figures.track(r);
            }
            preview.show(gray, pipeline.lastBinary(), r);
            PreviewWindow window = preview.window();
            long deadlineNs = System.nanoTime() + 10_000_000_000L;
            while (window.painted() == 0 && System.nanoTime() < deadlineNs) {
                Thread.sleep(20);
            }
            Thread.sleep(300); // let the X server finish drawing what Swing handed it
            Rectangle bounds = window.screenBounds();
            BufferedImage shot = new Robot().createScreenCapture(bounds);
            ImageIO.write(shot, "png", new File(args[2]));
            System.out.println("size " + gray.cols() + " " + gray.rows());
            for (LedSpot led : r.detection().leds()) {
                System.out.printf(java.util.Locale.ROOT, "led %.2f %.2f %.2f%n", led.xPx(), led.yPx(), led.radiusPx());
            }
            System.out.printf(java.util.Locale.ROOT, "centre %.2f %.2f%n", r.detection().cxPx(), r.detection().cyPx());
        } finally {
            gray.release();
        }
        System.exit(0);
    }
}
