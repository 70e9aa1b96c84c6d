// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.io.PrintStream;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.FrameSource;
import org.glovearm.client.capture.FrameSourceFactory;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.opencv.core.Mat;

/**
 * The {@code calibrate} loop: reads frames, prints what the detector sees and what to change (on
 * every change of advice, and otherwise every {@code reportMs}), until five LEDs are found
 * steadily, the time is up or a recording ends.
 */
public final class Calibrator {
    private final HandDetector detector;
    private final Clock clock;
    private final PrintStream out;
    private final int steadyFrames;
    private final long reportNs;

    public Calibrator(HandDetector detector, Clock clock, PrintStream out, int steadyFrames, long reportMs) {
        this.detector = detector;
        this.clock = clock;
        this.out = out;
        this.steadyFrames = steadyFrames;
        this.reportNs = reportMs * 1_000_000L;
    }

    /** Returns the steady observation, or empty when none was reached within {@code maxMs}. */
    public Optional<Calibration.Observation> run(FrameSourceFactory sources, long maxMs) throws IOException {
        Calibration calibration = new Calibration(steadyFrames);
        long startNs = clock.nowNs();
        long lastPrintNs = Long.MIN_VALUE;
        List<String> lastAdvice = List.of();
        Mat gray = new Mat();
        try (FrameSource source = sources.open(); CalibrationProbe probe = new CalibrationProbe()) {
            while (clock.nowNs() - startNs < maxMs * 1_000_000L && source.read(gray)) {
                HandDetection d = detector.detect(gray);
                Calibration.Report r = calibration.observe(probe.observe(gray, d, detector.lastBinary()));
                long nowNs = clock.nowNs();
                if (r.steady() || !r.advice().equals(lastAdvice) || nowNs - lastPrintNs >= reportNs) {
                    print(r, nowNs - startNs);
                    lastPrintNs = nowNs;
                    lastAdvice = r.advice();
                }
                if (r.steady()) {
                    return Optional.of(calibration.last());
                }
            }
        } finally {
            gray.release();
        }
        out.println("calibrate: five LEDs were not found steadily; follow the advice above and run it again");
        return Optional.empty();
    }

    private void print(Calibration.Report r, long elapsedNs) {
        out.printf(Locale.ROOT, "%6.1f s  %s%n", elapsedNs / 1e9, r.seen());
        r.advice().forEach(a -> out.println("          -> " + a));
    }

    /** A steady observation's numbers as the config's calibration keys, in the file's order. */
    public static Map<String, String> settings(Calibration.Observation o) {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("calibration.leds", Integer.toString(o.ledsFound()));
        m.put("calibration.led_radius_px", String.format(Locale.ROOT, "%.2f", Calibration.median(o.radiiPx())));
        m.put("calibration.led_brightness", String.format(Locale.ROOT, "%.0f", Calibration.median(o.brightness())));
        m.put("calibration.range", o.rangeMin() + ".." + o.rangeMax());
        return m;
    }
}
