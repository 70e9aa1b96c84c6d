// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The judgement behind {@code calibrate}: frame after frame, what the detector saw, and in plain
 * words what the user should change until all five LEDs are found steadily. Pure logic; the
 * numbers come from {@link CalibrationProbe}.
 */
public final class Calibration {
    /** Five LEDs, one a fingertip. */
    public static final int LEDS = 5;
    /** A raw grey level below this at an LED centre means a dim LED or an IR-cut filter. */
    static final int DIM_LED_LEVEL = 120;
    /** The darkest pixel above this means a bright background. */
    static final int BRIGHT_BACKGROUND_LEVEL = 80;
    /** Radii below this are too few pixels for a stable centre. */
    static final double TINY_RADIUS_PX = 2.0;

    /**
     * One frame as the detector saw it.
     *
     * @param ledsFound       LEDs the detector chose as the glove
     * @param brightSpots     separate spots in the binary image (Fig. 2); more than five means a stray light
     * @param radiiPx         radius of each chosen LED
     * @param brightness      raw grey level (0..255) at each chosen LED's centre, before stretching
     * @param rangeMin        darkest raw pixel of the frame (the stretch's low end)
     * @param rangeMax        brightest raw pixel (the stretch's high end)
     * @param heightPx        frame height
     */
    public record Observation(int ledsFound, int brightSpots, double[] radiiPx, double[] brightness, int rangeMin,
            int rangeMax, int heightPx) {
    }

    /** What to print after a frame, and whether the glove is now seen steadily. */
    public record Report(String seen, List<String> advice, boolean steady) {
    }

    private final int steadyFrames;
    private int steadyRun;
    private Observation last;

    /** {@code steadyFrames}: consecutive frames with exactly five LEDs and five spots that count as steady. */
    public Calibration(int steadyFrames) {
        this.steadyFrames = steadyFrames;
    }

    /** Judges one frame; a frame counts towards "steady" only when it has nothing to complain about. */
    public Report observe(Observation o) {
        last = o;
        List<String> problems = problems(o);
        steadyRun = problems.isEmpty() ? steadyRun + 1 : 0;
        if (steadyRun >= steadyFrames) {
            return new Report(seen(o), List.of("all five LEDs found steadily: calibration done"), true);
        }
        if (problems.isEmpty()) {
            problems.add("five LEDs found, hold the hand still (" + steadyRun + "/" + steadyFrames + " frames)");
        }
        return new Report(seen(o), problems, false);
    }

    /** The last observation, whose numbers {@code --save} writes to the config. */
    public Observation last() {
        return last;
    }

    private static String seen(Observation o) {
        return String.format(Locale.ROOT, "LEDs %d/%d, spots %d, radius %s px, brightness %s, range %d..%d",
                o.ledsFound(), LEDS, o.brightSpots(), span(o.radiiPx(), "%.1f"), span(o.brightness(), "%.0f"),
                o.rangeMin(), o.rangeMax());
    }

    private static String span(double[] values, String format) {
        if (values.length == 0) {
            return "-";
        }
        double min = Arrays.stream(values).min().orElseThrow();
        double max = Arrays.stream(values).max().orElseThrow();
        return String.format(Locale.ROOT, format + ".." + format, min, max);
    }

    /** What is wrong with a frame, in plain words with the fix; empty when nothing is. */
    private static List<String> problems(Observation o) {
        List<String> advice = new ArrayList<>();
        if (o.brightSpots() > LEDS) {
            advice.add(o.brightSpots() + " bright spots where 5 are expected: a stray light (lamp, window,"
                    + " reflection) is in view; remove it or lower the exposure (camera.exposure)");
        }
        if (o.ledsFound() == 0) {
            advice.add(o.rangeMax() < DIM_LED_LEVEL
                    ? "nothing bright in view: switch the glove on, check its coin cell, and use a camera"
                            + " without an IR-cut filter (850 nm LEDs are invisible behind one)"
                    : "no LED found: bring the gloved hand into view, palm towards the camera");
            return advice;
        }
        if (o.ledsFound() == LEDS && o.brightSpots() < LEDS) {
            advice.add("LEDs run together (" + o.brightSpots() + " spots for 5 LEDs): spread the fingers or"
                    + " move the hand closer");
        }
        if (o.ledsFound() < LEDS) {
            advice.add("only " + o.ledsFound() + " of 5 LEDs found: spread the fingers and face the palm to the"
                    + " camera; if one LED never shows, check it lights (a phone camera sees IR)");
        }
        double radiusPx = median(o.radiiPx());
        if (radiusPx < TINY_RADIUS_PX) {
            advice.add(String.format(Locale.ROOT, "the LEDs are tiny (radius %.1f px): move the hand closer",
                    radiusPx));
        } else if (radiusPx > o.heightPx() / 25.0) {
            advice.add(String.format(Locale.ROOT, "the LEDs look large (radius %.1f px): move the hand back or"
                    + " lower the exposure", radiusPx));
        }
        if (median(o.brightness()) < DIM_LED_LEVEL) {
            advice.add("the LEDs are dim: raise the exposure, bring the hand closer, or change the coin cell");
        }
        if (o.rangeMin() > BRIGHT_BACKGROUND_LEVEL) {
            advice.add("the background is bright (darkest pixel " + o.rangeMin() + "): lower the exposure or dim"
                    + " the room; the LEDs stand out best in the dark");
        }
        return advice;
    }

    static double median(double[] values) {
        if (values.length == 0) {
            return Double.NaN;
        }
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        int mid = sorted.length / 2;
        return sorted.length % 2 == 1 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
    }
}
