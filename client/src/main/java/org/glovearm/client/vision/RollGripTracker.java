// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.List;
import org.glovearm.client.base.TrackingStatus;

/**
 * Roll and grip frame by frame ({@link RollAndGrip}). The fingers are named by the arc rule in the
 * reference frame (the first with five LEDs) and the names are carried from frame to frame
 * ({@link FingerNaming}); when they cannot be carried (a LED moved too far, after a lost hand) a
 * frame with five LEDs is named by the arc again. Pure state, no I/O; one pipeline thread.
 */
public final class RollGripTracker {
    private static final int LEDS = FingerNaming.LEDS;

    private final double[] lastX = new double[LEDS];
    private final double[] lastY = new double[LEDS];
    private double lastCxPx;
    private double lastCyPx;
    /** True when {@link #lastX} holds named fingers of the last frame with a hand. */
    private boolean named;
    private double referenceAngleRad = Double.NaN;
    private double referenceRatio = Double.NaN;
    private final double[] xs5 = new double[LEDS];
    private final double[] ys5 = new double[LEDS];
    private final double[] xs4 = new double[LEDS - 1];
    private final double[] ys4 = new double[LEDS - 1];

    /** True once the reference frame's fingers are named. */
    public boolean hasReference() {
        return !Double.isNaN(referenceRatio);
    }

    /** Forgets the reference: the next frame with five LEDs becomes it. */
    public void recentre() {
        referenceAngleRad = Double.NaN;
        referenceRatio = Double.NaN;
        named = false;
    }

    /** This frame's roll and grip; {@link RollAndGrip#UNKNOWN} when it cannot give them. */
    public RollAndGrip measure(HandDetection d) {
        List<LedSpot> leds = d.leds();
        if (d.status() == TrackingStatus.LOST || (leds.size() != LEDS && leds.size() != LEDS - 1)) {
            named = false;
            return RollAndGrip.UNKNOWN;
        }
        double[] xs = leds.size() == LEDS ? xs5 : xs4;
        double[] ys = leds.size() == LEDS ? ys5 : ys4;
        for (int i = 0; i < xs.length; i++) {
            xs[i] = leds.get(i).xPx();
            ys[i] = leds.get(i).yPx();
        }
        int[] led = named ? FingerNaming.byTracking(lastX, lastY, lastCxPx, lastCyPx, xs, ys, d.cxPx(), d.cyPx())
                : null;
        if (led == null && xs.length == LEDS) {
            led = FingerNaming.byArc(xs, ys);
        }
        if (led == null) {
            named = false;
            return RollAndGrip.UNKNOWN;
        }
        remember(led, xs, ys, d);
        if (led[FingerNaming.THUMB] < 0 || led[FingerNaming.INDEX] < 0 || led[FingerNaming.LITTLE] < 0) {
            return RollAndGrip.UNKNOWN;
        }
        double angleRad = angleRad(xs, ys, led);
        double ratio = ratio(xs, ys, led);
        if (!hasReference()) {
            if (xs.length != LEDS) {
                return RollAndGrip.UNKNOWN;
            }
            referenceAngleRad = angleRad;
            referenceRatio = ratio;
        }
        return new RollAndGrip(wrapDeg(Math.toDegrees(angleRad - referenceAngleRad)), ratio / referenceRatio);
    }

    /**
     * Keeps this frame's named fingers for the next; a hidden finger keeps its last place moved
     * with the hand centre, so the next frame can name it when it shows again.
     */
    private void remember(int[] led, double[] xs, double[] ys, HandDetection d) {
        for (int finger = 0; finger < LEDS; finger++) {
            if (led[finger] >= 0) {
                lastX[finger] = xs[led[finger]];
                lastY[finger] = ys[led[finger]];
            } else {
                lastX[finger] += d.cxPx() - lastCxPx;
                lastY[finger] += d.cyPx() - lastCyPx;
            }
        }
        lastCxPx = d.cxPx();
        lastCyPx = d.cyPx();
        named = true;
    }

    private static double angleRad(double[] xs, double[] ys, int[] led) {
        int i = led[FingerNaming.INDEX];
        int l = led[FingerNaming.LITTLE];
        return Math.atan2(ys[l] - ys[i], xs[l] - xs[i]);
    }

    private static double ratio(double[] xs, double[] ys, int[] led) {
        int t = led[FingerNaming.THUMB];
        int i = led[FingerNaming.INDEX];
        int l = led[FingerNaming.LITTLE];
        return Math.hypot(xs[t] - xs[i], ys[t] - ys[i]) / Math.hypot(xs[l] - xs[i], ys[l] - ys[i]);
    }

    /** Degrees wrapped to (-180, 180]. */
    static double wrapDeg(double deg) {
        double d = deg % 360;
        if (d <= -180) {
            d += 360;
        } else if (d > 180) {
            d -= 360;
        }
        return d;
    }
}
