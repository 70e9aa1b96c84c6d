// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * Every number of the temporal stages around the fuzzy map, with its unit in its name. The
 * defaults are the values docs/benchmarks.md measured; {@link #defaults()} says what they assume.
 *
 * @param framePeriodMs        the camera's locked frame period (the FIR counts frames)
 * @param firTaps              length of the tremor filter
 * @param firDelayFrames       ramp delay the tremor filter is designed for
 * @param tremorLowHz          tremor band assumed by the design, low edge
 * @param tremorHighHz         tremor band, high edge
 * @param tremorToSensorRatio  tremor RMS over sensor-noise RMS assumed by the design
 * @param minCutoffHz          One Euro stage: cutoff at rest
 * @param betaHzPerNormPerS    One Euro stage: cutoff added per unit of normalised speed (1/s)
 * @param dCutoffHz            One Euro stage: cutoff of its speed estimate
 * @param rateLimitDegPerS     fastest servo motion commanded while tracking
 * @param recentreRateDegPerS  speed of the ramp after the reference is taken again
 * @param hysteresisDeg        the quantiser's band around the last whole-degree command
 * @param zGainDegPerNorm      z: degrees per unit of zNorm, about 90 deg at zNorm 0
 * @param gapResetMs           a frame later than this after the previous one restarts the filters
 */
public record ControllerTuning(
        double framePeriodMs,
        int firTaps,
        double firDelayFrames,
        double tremorLowHz,
        double tremorHighHz,
        double tremorToSensorRatio,
        double minCutoffHz,
        double betaHzPerNormPerS,
        double dCutoffHz,
        double rateLimitDegPerS,
        double recentreRateDegPerS,
        double hysteresisDeg,
        double zGainDegPerNorm,
        double gapResetMs) {

    public ControllerTuning {
        positive("framePeriodMs", framePeriodMs);
        positive("rateLimitDegPerS", rateLimitDegPerS);
        positive("recentreRateDegPerS", recentreRateDegPerS);
        positive("gapResetMs", gapResetMs);
        if (!Double.isFinite(zGainDegPerNorm)) {
            throw new IllegalArgumentException("zGainDegPerNorm must be finite");
        }
        if (!(gapResetMs > framePeriodMs)) {
            throw new IllegalArgumentException("gapResetMs must exceed one frame period");
        }
    }

    private static void positive(String name, double value) {
        if (!(value > 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be a positive number, got " + value);
        }
    }

    /** Tuned for 30 fps and the benchmark's typical noise (0.5 px sensor, 2 px tremor at 480 px). */
    public static ControllerTuning defaults() {
        return new ControllerTuning(1000.0 / 30, 6, 0.6, 8, 12, 4, 0.5, 70, 0.5, 300, 90, 1.0, 225, 250);
    }
}
