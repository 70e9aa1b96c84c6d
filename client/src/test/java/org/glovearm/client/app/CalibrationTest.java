// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Map;
import java.util.Optional;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.vision.PaperDetector;
import org.junit.jupiter.api.Test;

class CalibrationTest {
    private static final double[] FIVE_RADII = {3, 3.2, 3.1, 3.3, 3};
    private static final double[] FIVE_BRIGHT = {250, 255, 255, 248, 252};

    private static Calibration.Observation good() {
        return new Calibration.Observation(5, 5, FIVE_RADII, FIVE_BRIGHT, 10, 255, 480);
    }

    @Test
    void fiveCleanFramesInARowAreSteadyAndABadFrameStartsTheCountAgain() {
        Calibration c = new Calibration(3);
        assertFalse(c.observe(good()).steady());
        assertFalse(c.observe(good()).steady());
        Calibration.Report r = c.observe(new Calibration.Observation(5, 6, FIVE_RADII, FIVE_BRIGHT, 10, 255, 480));
        assertFalse(r.steady());
        assertTrue(r.advice().get(0).startsWith("6 bright spots where 5 are expected: a stray light"), r.advice().toString());
        c.observe(good());
        c.observe(good());
        r = c.observe(good());
        assertTrue(r.steady());
        assertEquals("all five LEDs found steadily: calibration done", r.advice().get(0));
        assertEquals("LEDs 5/5, spots 5, radius 3.0..3.3 px, brightness 248..255, range 10..255", r.seen());
    }

    @Test
    void eachProblemGetsItsAdvice() {
        Calibration c = new Calibration(30);
        double[] none = {};
        assertTrue(c.observe(new Calibration.Observation(0, 0, none, none, 5, 60, 480)).advice().get(0)
                .contains("switch the glove on"));
        assertTrue(c.observe(new Calibration.Observation(0, 0, none, none, 5, 250, 480)).advice().get(0)
                .contains("bring the gloved hand into view"));
        assertTrue(c.observe(new Calibration.Observation(3, 3, new double[] {3, 3, 3}, new double[] {250, 250, 250},
                5, 250, 480)).advice().get(0).contains("only 3 of 5 LEDs"));
        assertTrue(c.observe(new Calibration.Observation(5, 5, new double[] {1, 1, 1.2, 1, 1}, FIVE_BRIGHT, 5, 250,
                480)).advice().get(0).contains("tiny (radius 1.0 px): move the hand closer"));
        assertTrue(c.observe(new Calibration.Observation(5, 5, new double[] {30, 30, 30, 30, 30}, FIVE_BRIGHT, 5,
                250, 480)).advice().get(0).contains("look large"));
        assertTrue(c.observe(new Calibration.Observation(5, 5, FIVE_RADII, new double[] {90, 90, 90, 90, 90}, 5,
                250, 480)).advice().get(0).contains("the LEDs are dim"));
        assertTrue(c.observe(new Calibration.Observation(5, 5, FIVE_RADII, FIVE_BRIGHT, 120, 255, 480)).advice()
                .get(0).contains("the background is bright (darkest pixel 120)"));
        assertTrue(c.observe(good()).advice().get(0).contains("hold the hand still (1/30 frames)"));
    }

    private static Path video(String name) {
        return Path.of(System.getProperty("glovearm.repo.root", "..")).resolve("test-videos").resolve(name);
    }

    private static Optional<Calibration.Observation> calibrate(String name, ByteArrayOutputStream text)
            throws Exception {
        OpenCv.load();
        FakeClock clock = new FakeClock();
        try (PaperDetector detector = new PaperDetector()) {
            Calibrator cal = new Calibrator(detector, clock, new PrintStream(text, true, StandardCharsets.UTF_8),
                    15, 500);
            return cal.run(VideoFileSource.factory(video(name), false, clock), 60_000);
        }
    }

    @Test
    void aRestingGloveOnVideoIsCalibratedAndTheResultGoesIntoTheConfig() throws Exception {
        ByteArrayOutputStream text = new ByteArrayOutputStream();
        Optional<Calibration.Observation> o = calibrate("rest_640x480.avi", text);
        String out = text.toString(StandardCharsets.UTF_8);
        assertTrue(o.isPresent(), out);
        assertTrue(out.contains("all five LEDs found steadily"), out);

        Map<String, String> saved = Calibrator.settings(o.get());
        assertEquals("5", saved.get("calibration.leds"));
        assertTrue(Double.parseDouble(saved.get("calibration.led_radius_px")) > 1, saved.toString());
        assertTrue(Double.parseDouble(saved.get("calibration.led_brightness")) >= 200, saved.toString());
        assertTrue(saved.get("calibration.range").matches("\\d+\\.\\.\\d+"), saved.toString());
    }

    @Test
    void aStrayLightOnVideoIsCalledOut() throws Exception {
        ByteArrayOutputStream text = new ByteArrayOutputStream();
        calibrate("circle_640x480_stray.avi", text);
        String out = text.toString(StandardCharsets.UTF_8);
        assertTrue(out.contains("a stray light"), out);
    }
}
