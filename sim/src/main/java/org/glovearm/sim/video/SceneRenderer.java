// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import java.util.SplittableRandom;

/**
 * Renders the frames of a {@link SceneSpec}: ambient light with its gradient and flicker, the five
 * LEDs (a saturating disc with a soft edge, as an over-exposed 850 nm LED looks through a webcam),
 * an optional stray reflection, motion blur by averaging sub-exposures, then camera noise and
 * clipping to 8 bits. Deterministic: frame {@code k} of a spec is always the same bytes.
 */
public final class SceneRenderer {
    /** Sub-exposures averaged for motion blur. */
    private static final int BLUR_SAMPLES = 8;
    /** Peak LED brightness before clipping: LEDs over-expose, so their core is flat at 255. */
    private static final double LED_PEAK_DN = 420;
    /** Width of the LED's soft edge, pixels. */
    private static final double LED_EDGE_PX = 0.45;

    private final SceneSpec spec;
    private final float[] light;
    private final double[] xs = new double[GloveModel.LEDS];
    private final double[] ys = new double[GloveModel.LEDS];

    public SceneRenderer(SceneSpec spec) {
        this.spec = spec;
        this.light = new float[spec.widthPx() * spec.heightPx()];
    }

    /** Renders frame {@code k} into {@code gray} (row-major, width x height) and returns its truth. */
    public FrameTruth render(int k, byte[] gray) {
        int w = spec.widthPx();
        int h = spec.heightPx();
        double framePeriodS = 1.0 / spec.fps();
        double tS = k * framePeriodS;
        java.util.Arrays.fill(light, 0f);

        int samples = spec.exposureFraction() > 0 ? BLUR_SAMPLES : 1;
        double[] meanX = new double[GloveModel.LEDS];
        double[] meanY = new double[GloveModel.LEDS];
        boolean[] visible = new boolean[GloveModel.LEDS];
        HandPose midPose = spec.trajectory().pose(tS, w, h);
        for (int s = 0; s < samples; s++) {
            // Sub-exposures centred on the frame time, so the truth is the pose at mid-exposure.
            double offset = samples == 1 ? 0 : ((s + 0.5) / samples - 0.5) * spec.exposureFraction() * framePeriodS;
            HandPose pose = spec.trajectory().pose(tS + offset, w, h);
            GloveModel.ledCentres(pose, xs, ys);
            double radius = spec.ledRadiusOfHeight() * h * pose.spanPx() / (Trajectory.SPAN_OF_HEIGHT * h);
            for (int i = 0; i < GloveModel.LEDS; i++) {
                meanX[i] += xs[i] / samples;
                meanY[i] += ys[i] / samples;
                visible[i] = !spec.hidden(i, k);
                if (visible[i]) {
                    addDisc(xs[i], ys[i], radius * GloveModel.radiusScale(pose, i), LED_PEAK_DN / samples);
                }
            }
            if (spec.straySpot()) {
                double sx = w * (0.18 + 0.04 * StrictMath.sin(tS * 0.7));
                double sy = h * 0.2;
                addDisc(sx, sy, spec.ledRadiusOfHeight() * h * 1.35, LED_PEAK_DN / samples);
            }
        }

        double flicker = 1 + spec.flickerFraction() * StrictMath.sin(2 * Math.PI * 100 * tS + 0.3);
        SplittableRandom noise = new SplittableRandom(spec.seed() * 1_000_003L + k);
        for (int row = 0; row < h; row++) {
            for (int col = 0; col < w; col++) {
                double ambient = (spec.ambientDn() + spec.gradientDn() * col / (w - 1.0)) * flicker;
                double v = ambient + light[row * w + col] + spec.noiseSigmaDn() * noise.nextGaussian();
                gray[row * w + col] = (byte) Math.max(0, Math.min(255, (int) Math.round(v)));
            }
        }
        return FrameTruth.of(k, tS * 1000, meanX, meanY, visible, midPose);
    }

    /** Adds a soft-edged disc centred at (x, y), sampled at 2x2 points per pixel (area-like). */
    private void addDisc(double x, double y, double radius, double peakDn) {
        int w = spec.widthPx();
        int h = spec.heightPx();
        double reach = radius + 6 * LED_EDGE_PX + 1;
        int c0 = Math.max(0, (int) Math.floor(x - reach));
        int c1 = Math.min(w - 1, (int) Math.ceil(x + reach));
        int r0 = Math.max(0, (int) Math.floor(y - reach));
        int r1 = Math.min(h - 1, (int) Math.ceil(y + reach));
        for (int row = r0; row <= r1; row++) {
            for (int col = c0; col <= c1; col++) {
                double sum = 0;
                for (int sy = 0; sy < 2; sy++) {
                    for (int sx = 0; sx < 2; sx++) {
                        double dx = col - 0.25 + 0.5 * sx - x;
                        double dy = row - 0.25 + 0.5 * sy - y;
                        double r = Math.sqrt(dx * dx + dy * dy);
                        sum += 1 / (1 + StrictMath.exp((r - radius) / LED_EDGE_PX));
                    }
                }
                light[row * w + col] += (float) (peakDn * sum / 4);
            }
        }
    }
}
