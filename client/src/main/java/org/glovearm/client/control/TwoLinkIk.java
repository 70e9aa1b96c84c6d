// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * Closed-form inverse kinematics of the Mark II's shoulder and elbow in the arm's vertical plane
 * (the paper: lower arm 40 cm, upper arm 20 cm), with the servos' limits. Pure arithmetic.
 *
 * <p>Plane coordinates from the shoulder pivot: {@code reach} forward along the base's heading,
 * {@code height} up, centimetres. Joint angles, radians: {@code shoulder} is the lower arm's
 * elevation above the forward horizontal, 0..pi (the shoulder servo's 0..180 degrees);
 * {@code elbow} is the upper arm's turn from the lower arm's line, -pi..0 (the elbow servo's
 * 0..180 degrees minus 180: 180 is a straight arm, 90 a right angle bending forward and down).
 * The elbow servo bends one way only, so every reachable point has exactly one solution and the
 * arm can never jump between the two elbow configurations of a free two-link arm.
 *
 * <p>A point out of reach is replaced by the nearest reachable one. The reachable set is the
 * image of the joint-limit rectangle; a point outside it is nearest to the image of the
 * rectangle's edges (no interior point of the rectangle is singular but the edges themselves),
 * four arcs: shoulder at 0 or at pi with the elbow free, the arm straight or folded with the
 * shoulder free. Each arc's nearest point is closed-form; the nearest of the four wins.
 */
public final class TwoLinkIk {
    /** The Mark II's lower arm, shoulder to elbow (the paper). */
    public static final double LOWER_ARM_CM = 40;
    /** The Mark II's upper arm, elbow to claw (the paper). */
    public static final double UPPER_ARM_CM = 20;

    private final double lowerCm;
    private final double upperCm;

    public TwoLinkIk(double lowerCm, double upperCm) {
        if (!(lowerCm > 0 && upperCm > 0) || !Double.isFinite(lowerCm + upperCm)) {
            throw new IllegalArgumentException("arm lengths must be positive: " + lowerCm + ", " + upperCm);
        }
        this.lowerCm = lowerCm;
        this.upperCm = upperCm;
    }

    /** The Mark II. */
    public static TwoLinkIk markTwo() {
        return new TwoLinkIk(LOWER_ARM_CM, UPPER_ARM_CM);
    }

    /** Joint angles, radians, within the servos' limits. */
    public record Joints(double shoulderRad, double elbowRad) {
    }

    /** Where the claw is for {@code joints}: {reach, height}, centimetres. */
    public double[] forward(double shoulderRad, double elbowRad) {
        double upperRad = shoulderRad + elbowRad;
        return new double[] {lowerCm * Math.cos(shoulderRad) + upperCm * Math.cos(upperRad),
                lowerCm * Math.sin(shoulderRad) + upperCm * Math.sin(upperRad)};
    }

    /** The joints that put the claw at (reachCm, heightCm), or at the nearest reachable point. */
    public Joints inverse(double reachCm, double heightCm) {
        Joints exact = exact(reachCm, heightCm);
        return exact != null ? exact : nearest(reachCm, heightCm);
    }

    /** True when (reachCm, heightCm) is reachable within the limits. */
    public boolean reachable(double reachCm, double heightCm) {
        return exact(reachCm, heightCm) != null;
    }

    private Joints exact(double x, double y) {
        double d2 = x * x + y * y;
        double d = Math.sqrt(d2);
        if (d > lowerCm + upperCm || d < Math.abs(lowerCm - upperCm) || d == 0) {
            return null;
        }
        double cosElbow = clampUnit((d2 - lowerCm * lowerCm - upperCm * upperCm) / (2 * lowerCm * upperCm));
        double elbow = -Math.acos(cosElbow);
        double shoulder = Math.atan2(y, x) + Math.acos(clampUnit((lowerCm * lowerCm + d2 - upperCm * upperCm)
                / (2 * lowerCm * d)));
        // atan2 gives (-pi, pi] and the acos term [0, pi]: bring the sum into [-pi/2, 3pi/2).
        if (shoulder >= 1.5 * Math.PI) {
            shoulder -= 2 * Math.PI;
        }
        return shoulder >= 0 && shoulder <= Math.PI ? new Joints(shoulder, elbow) : null;
    }

    private Joints nearest(double x, double y) {
        Joints best = null;
        double bestD2 = Double.POSITIVE_INFINITY;
        // Shoulder at 0 or pi, elbow free: the claw on a half circle round the elbow.
        for (double shoulder : new double[] {0, Math.PI}) {
            double ex = lowerCm * Math.cos(shoulder);
            double ey = lowerCm * Math.sin(shoulder);
            double upper = clampAngle(Math.atan2(y - ey, x - ex), shoulder - Math.PI, shoulder);
            Joints j = new Joints(shoulder, upper - shoulder);
            double d2 = distance2(j, x, y);
            if (d2 < bestD2) {
                bestD2 = d2;
                best = j;
            }
        }
        // Straight (elbow 0) or folded (elbow -pi), shoulder free: a half circle round the shoulder.
        for (double elbow : new double[] {0, -Math.PI}) {
            double radius = elbow == 0 ? lowerCm + upperCm : lowerCm - upperCm;
            double direction = Math.atan2(y, x);
            // A folded arm longer above than below points the claw the other way.
            double shoulder = clampAngle(radius >= 0 ? direction : direction + Math.PI, 0, Math.PI);
            Joints j = new Joints(shoulder, elbow);
            double d2 = distance2(j, x, y);
            if (d2 < bestD2) {
                bestD2 = d2;
                best = j;
            }
        }
        return best;
    }

    private double distance2(Joints j, double x, double y) {
        double[] p = forward(j.shoulderRad(), j.elbowRad());
        return (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
    }

    /** The angle in [lo, lo + pi] nearest (round the circle) to {@code angle}. */
    private static double clampAngle(double angle, double lo, double hi) {
        double a = lo + Math.IEEEremainder(angle - lo - Math.PI / 2, 2 * Math.PI) + Math.PI / 2;
        if (a >= lo && a <= hi) {
            return a;
        }
        // Outside the half circle: the nearer end, by the angle round the circle.
        double toLo = Math.abs(Math.IEEEremainder(angle - lo, 2 * Math.PI));
        double toHi = Math.abs(Math.IEEEremainder(angle - hi, 2 * Math.PI));
        return toLo <= toHi ? lo : hi;
    }

    private static double clampUnit(double v) {
        return Math.max(-1, Math.min(1, v));
    }
}
