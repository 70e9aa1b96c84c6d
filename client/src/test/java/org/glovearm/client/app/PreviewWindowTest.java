// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.opencv.OpenCv;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Mat;

/**
 * Opens the preview window on a real X server (Xvfb, Debian package xvfb), takes a screenshot and
 * checks what it shows: white LED spots in Fig. 2 on the left, blue circles around the same LEDs
 * and the red hand centre in Fig. 3 on the right. Also records a preview headless and reads it back.
 */
class PreviewWindowTest {
    private static final Path ROOT = Path.of(System.getProperty("glovearm.repo.root", ".."));
    private static final Path VIDEO = ROOT.resolve("test-videos/circle_640x480_ambient.avi");

    @TempDir
    Path dir;

    @Test
    void theWindowShowsFig2AndFig3WithBlueLedsAndARedCentre() throws Exception {
        try (Xvfb x = new Xvfb(dir)) {
            Path png = dir.resolve("shot.png");
            Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
            ProcessBuilder pb = new ProcessBuilder(javaBin.toString(), "-Djava.library.path=/usr/lib/jni",
                    "-cp", System.getProperty("java.class.path"), PreviewScreenshotMain.class.getName(),
                    VIDEO.toString(), "20", png.toString());
            pb.environment().put("DISPLAY", x.display);
            pb.redirectErrorStream(true);
            Process child = pb.start();
            String output;
            try {
                assertTrue(child.waitFor(60, TimeUnit.SECONDS), "preview child did not finish");
                output = new String(child.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            } finally {
                child.destroyForcibly();
            }
            assertEquals(0, child.exitValue(), output);
            checkScreenshot(ImageIO.read(png.toFile()), output);
        }
    }

    private static void checkScreenshot(BufferedImage shot, String output) {
        int width = 0;
        int height = 0;
        List<double[]> leds = new ArrayList<>();
        double[] centre = null;
        for (String line : output.split("\n")) {
            String[] f = line.trim().split(" ");
            switch (f[0]) {
                case "size" -> {
                    width = Integer.parseInt(f[1]);
                    height = Integer.parseInt(f[2]);
                }
                case "led" -> leds.add(new double[] {Double.parseDouble(f[1]), Double.parseDouble(f[2]),
                    Double.parseDouble(f[3])});
                case "centre" -> centre = new double[] {Double.parseDouble(f[1]), Double.parseDouble(f[2])};
                default -> { }
            }
        }
        assertEquals(5, leds.size(), output);
        assertEquals(2 * width, shot.getWidth(), "Fig. 2 and Fig. 3 side by side");
        assertEquals(height, shot.getHeight());
        for (double[] led : leds) {
            int x = (int) Math.round(led[0]);
            int y = (int) Math.round(led[1]);
            assertTrue(isWhite(shot.getRGB(x, y)), "Fig. 2 shows the LED at " + x + "," + y + " white");
            int ringX = width + (int) Math.round(led[0] + Math.ceil(led[2] + 3));
            assertTrue(anyNear(shot, ringX, y, 2, PreviewWindowTest::isBlue),
                    "Fig. 3 circles the LED at " + x + "," + y + " in blue");
        }
        int cx = width + (int) Math.round(centre[0]);
        int cy = (int) Math.round(centre[1]);
        assertTrue(isRed(shot.getRGB(cx, cy)), "Fig. 3 marks the hand centre red");
        assertTrue(!anyNear(shot, width / 2, 20, 2, PreviewWindowTest::isBlue), "no blue where there is no LED");
    }

    private static boolean anyNear(BufferedImage img, int x, int y, int r, java.util.function.IntPredicate colour) {
        for (int dy = -r; dy <= r; dy++) {
            for (int dx = -r; dx <= r; dx++) {
                if (colour.test(img.getRGB(x + dx, y + dy))) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean isWhite(int rgb) {
        return red(rgb) > 200 && green(rgb) > 200 && blue(rgb) > 200;
    }

    private static boolean isBlue(int rgb) {
        return blue(rgb) > 180 && red(rgb) < 80 && green(rgb) < 80;
    }

    private static boolean isRed(int rgb) {
        return red(rgb) > 180 && green(rgb) < 80 && blue(rgb) < 80;
    }

    private static int red(int rgb) {
        return (rgb >> 16) & 0xff;
    }

    private static int green(int rgb) {
        return (rgb >> 8) & 0xff;
    }

    private static int blue(int rgb) {
        return rgb & 0xff;
    }

    @Test
    void aHeadlessPreviewRecordingHoldsEveryFrameSideBySide() throws Exception {
        OpenCv.load();
        Path avi = dir.resolve("preview.avi");
        double fps;
        try (VideoFileSource source = new VideoFileSource(VIDEO)) {
            fps = source.fps();
        }
        int[] frames = {0};
        try (org.glovearm.client.vision.PaperDetector detector = new org.glovearm.client.vision.PaperDetector();
             FigureWriter figures = new FigureWriter();
             Preview preview = new Preview(false, avi, fps, figures)) {
            ClientPipeline pipeline = new ClientPipeline(detector,
                    new org.glovearm.client.testing.LinearArmController(180), List.of());
            // The frames go through the client's own loop, the state machine, as in a run.
            ClientStateMachine[] machine = {null};
            machine[0] = new ClientStateMachine(VideoFileSource.factory(VIDEO, false, Clock.SYSTEM), pipeline,
                    Clock.SYSTEM, new Backoff(10, 100), (from, to, why) -> { }, (gray, r, timing) -> {
                        figures.track(r);
                        preview.show(gray, pipeline.lastBinary(), r);
                        if (++frames[0] == 10) {
                            machine[0].requestStop();
                        }
                    });
            assertTrue(machine[0].run(), machine[0].failure());
            assertEquals(10, frames[0]);
            assertEquals(null, preview.window(), "headless: no window");
        }
        try (VideoFileSource back = new VideoFileSource(avi)) {
            assertEquals(10, back.frameCount());
            assertEquals(1280, back.widthPx());
            assertEquals(480, back.heightPx());
        }
    }

    @Test
    void aWindowWithoutADisplayIsRefusedWithWhatToDoInstead() throws IOException {
        // The test JVM has no DISPLAY (the window test gives its child one); where it has, there is nothing to refuse.
        org.junit.jupiter.api.Assumptions.assumeTrue(java.awt.GraphicsEnvironment.isHeadless());
        OpenCv.load();
        Mat gray = Mat.zeros(48, 64, org.opencv.core.CvType.CV_8UC1);
        try (FigureWriter figures = new FigureWriter(); Preview preview = new Preview(true, null, 30, figures)) {
            FrameResult r = new FrameResult(0, 0, org.glovearm.client.vision.HandDetection.lost(), null);
            IllegalStateException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalStateException.class,
                    () -> preview.show(gray, new Mat(), r));
            assertTrue(e.getMessage().contains("--record-preview FILE records the pictures without one"), e.getMessage());
        } finally {
            gray.release();
        }
    }

    /** An Xvfb server on a free display number, stopped on close. */
    private static final class Xvfb implements AutoCloseable {
        final String display;
        private final Process process;

        Xvfb(Path dir) throws IOException, InterruptedException {
            int n = 90;
            while (Files.exists(Path.of("/tmp/.X11-unix/X" + n)) || Files.exists(Path.of("/tmp/.X" + n + "-lock"))) {
                n++;
            }
            display = ":" + n;
            process = new ProcessBuilder("Xvfb", display, "-screen", "0", "1400x600x24", "-nolisten", "tcp")
                    .redirectErrorStream(true).redirectOutput(dir.resolve("xvfb.log").toFile()).start();
            long deadlineNs = System.nanoTime() + 10_000_000_000L;
            while (!Files.exists(Path.of("/tmp/.X11-unix/X" + n))) {
                if (!process.isAlive() || System.nanoTime() > deadlineNs) {
                    process.destroyForcibly();
                    throw new IOException("Xvfb did not start (Debian package xvfb): "
                            + Files.readString(dir.resolve("xvfb.log")));
                }
                Thread.sleep(20);
            }
        }

        @Override
        public void close() throws InterruptedException {
            process.destroy();
            if (!process.waitFor(5, TimeUnit.SECONDS)) {
                process.destroyForcibly();
            }
        }
    }
}
