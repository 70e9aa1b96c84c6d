// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

/**
 * Named hand motions, each a pure function of time and frame size. Distances scale with the frame
 * height so the same motion looks the same at every resolution.
 */
public enum Trajectory {
    /** A still hand in the middle of the frame. */
    REST,
    /** Holds, then moves quickly (0.2 s minimum-jerk) to the next of four targets, every second. */
    STEPS,
    /** The palm point goes round a circle of radius 0.2 H once every 4 s. */
    CIRCLE,
    /** Left-right sweeps over 0.8 of the width at constant speed, one way per 1.5 s: blur-prone. */
    SWEEP,
    /** The hand comes closer and goes away: span 0.7x..1.3x, period 3 s. */
    DEPTH,
    /** The hand rolls +-35 degrees about the camera axis, period 3 s. */
    ROTATION,
    /**
     * The wrist's motion: the hand rolls +-70 degrees (period 2 s) while it drifts round a small
     * circle and comes a little closer and away; the hand stays open.
     */
    ROLL,
    /**
     * The claw's motion: the thumb closes toward the index and opens again once every 2 s (grip
     * 1 to 0.3 and back), while the hand drifts, rolls +-20 degrees and changes distance.
     */
    PINCH,
    /**
     * The hand turns away from the camera over 2 s ({@link HandPose#turn} 0 to 1: LED radii
     * spreading to 3x, the hand foreshortened) while it drifts round a small circle.
     */
    TURN_AWAY;

    /** Span at rest as a fraction of frame height: fingertips spread over about 0.3 H. */
    public static final double SPAN_OF_HEIGHT = 0.17;

    public HandPose pose(double tSec, int widthPx, int heightPx) {
        double cx = widthPx / 2.0;
        double cy = heightPx * 0.58;
        double span = SPAN_OF_HEIGHT * heightPx;
        double h = heightPx;
        switch (this) {
            case REST:
                return new HandPose(cx, cy, span, 0);
            case STEPS: {
                double[][] targets = {{0, 0}, {0.22, -0.05}, {0.1, 0.12}, {-0.2, 0.04}};
                // Before t = 0 (the first frame's blur sub-exposures) the hand already rests at the first target.
                int k = (int) Math.floor(Math.max(0, tSec));
                double[] from = targets[Math.floorMod(k - 1, targets.length)];
                double[] to = targets[Math.floorMod(k, targets.length)];
                double s = minimumJerk((tSec - k) / 0.2);
                if (k == 0) {
                    from = to;
                }
                return new HandPose(cx + h * lerp(from[0], to[0], s), cy + h * lerp(from[1], to[1], s), span, 0);
            }
            case CIRCLE: {
                double a = 2 * Math.PI * tSec / 4.0;
                return new HandPose(cx + 0.2 * h * StrictMath.cos(a), cy + 0.2 * h * StrictMath.sin(a), span, 0);
            }
            case SWEEP: {
                double amplitude = 0.4 * widthPx - 1.1 * span;
                double phase = (tSec / 1.5) % 2.0;
                double u = phase < 1 ? phase : 2 - phase; // triangle wave 0..1..0
                return new HandPose(cx + amplitude * (2 * u - 1), cy, span, 0);
            }
            case DEPTH:
                return new HandPose(cx, cy, span * (1 + 0.3 * StrictMath.sin(2 * Math.PI * tSec / 3.0)), 0);
            case ROTATION:
                return new HandPose(cx, cy, span, Math.toRadians(35) * StrictMath.sin(2 * Math.PI * tSec / 3.0));
            case ROLL: {
                double a = 2 * Math.PI * tSec / 2.0;
                return new HandPose(cx + 0.08 * h * StrictMath.sin(a / 2), cy + 0.05 * h * (1 - StrictMath.cos(a / 2)),
                        span * (1 + 0.1 * StrictMath.sin(a / 2)), Math.toRadians(70) * StrictMath.sin(a), 0, 0);
            }
            case PINCH: {
                double a = 2 * Math.PI * tSec / 2.0;
                return new HandPose(cx + 0.08 * h * StrictMath.sin(a / 2), cy - 0.04 * h * StrictMath.sin(a),
                        span * (1 - 0.1 * StrictMath.sin(a / 2)), Math.toRadians(20) * StrictMath.sin(a / 1.25),
                        0.7 * (1 - StrictMath.cos(a)) / 2, 0);
            }
            case TURN_AWAY: {
                double a = 2 * Math.PI * tSec / 4.0;
                double turn = (1 - StrictMath.cos(Math.min(Math.PI, Math.PI * Math.max(0, tSec) / 2.0))) / 2;
                return new HandPose(cx + 0.1 * h * StrictMath.sin(a), cy + 0.1 * h * (1 - StrictMath.cos(a)), span,
                        Math.toRadians(10) * StrictMath.sin(a), 0, turn);
            }
            default:
                throw new AssertionError(this);
        }
    }

    private static double lerp(double a, double b, double s) {
        return a + (b - a) * s;
    }

    /** Minimum-jerk profile 10s^3 - 15s^4 + 6s^5, clamped to 0..1. */
    private static double minimumJerk(double s) {
        double u = Math.max(0, Math.min(1, s));
        return u * u * u * (10 - 15 * u + 6 * u * u);
    }
}
