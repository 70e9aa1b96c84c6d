// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import java.util.Arrays;

/**
 * A piecewise-linear fuzzy set: the polyline through points (x, degree), held constant beyond the
 * first and last point, as IEC 61131-7 defines point-list terms. Triangles, trapezoids and
 * shoulders are all such polylines, so one representation serves every shape and the centroid can
 * be integrated exactly.
 *
 * <p>Two points may share an x (a vertical edge); at that x the degree is the larger of the two,
 * which is what scikit-fuzzy's {@code trimf}/{@code trapmf} give at a vertical edge.
 */
public final class MembershipFunction {
    private final double[] xs;
    private final double[] degrees;

    private MembershipFunction(double[] xs, double[] degrees) {
        if (xs.length == 0 || xs.length != degrees.length) {
            throw new IllegalArgumentException("a fuzzy set needs at least one point");
        }
        for (int i = 0; i < xs.length; i++) {
            if (!Double.isFinite(xs[i]) || !Double.isFinite(degrees[i])) {
                throw new IllegalArgumentException("point " + (i + 1) + " is not a finite number");
            }
            if (degrees[i] < 0 || degrees[i] > 1) {
                throw new IllegalArgumentException(
                        "point " + (i + 1) + " has degree " + degrees[i] + " outside 0..1");
            }
            if (i > 0 && xs[i] < xs[i - 1]) {
                throw new IllegalArgumentException(
                        "point " + (i + 1) + " has x " + xs[i] + " below the previous point's " + xs[i - 1]);
            }
        }
        this.xs = xs;
        this.degrees = degrees;
    }

    /** The polyline through the given points; x must not decrease, degrees in 0..1. */
    public static MembershipFunction points(double[] xs, double[] degrees) {
        return new MembershipFunction(xs.clone(), degrees.clone());
    }

    /** Rises from 0 at a to 1 at b, falls to 0 at c; 0 outside a..c. */
    public static MembershipFunction triangle(double a, double b, double c) {
        checkOrder(a, b, c);
        return new MembershipFunction(new double[] {a, b, c}, new double[] {0, 1, 0});
    }

    /** Rises from 0 at a to 1 at b, stays 1 to c, falls to 0 at d; 0 outside a..d. */
    public static MembershipFunction trapezoid(double a, double b, double c, double d) {
        checkOrder(a, b, c, d);
        return new MembershipFunction(new double[] {a, b, c, d}, new double[] {0, 1, 1, 0});
    }

    /** 1 up to a, falls to 0 at b, 0 beyond: the set at the low end of a universe. */
    public static MembershipFunction leftShoulder(double a, double b) {
        checkOrder(a, b);
        return new MembershipFunction(new double[] {a, b}, new double[] {1, 0});
    }

    /** 0 up to a, rises to 1 at b, 1 beyond: the set at the high end of a universe. */
    public static MembershipFunction rightShoulder(double a, double b) {
        checkOrder(a, b);
        return new MembershipFunction(new double[] {a, b}, new double[] {0, 1});
    }

    private static void checkOrder(double... xs) {
        for (int i = 1; i < xs.length; i++) {
            if (!(xs[i] >= xs[i - 1])) {
                throw new IllegalArgumentException("parameters must not decrease: " + Arrays.toString(xs));
            }
        }
    }

    /** The degree of membership of x, 0..1. */
    public double degree(double x) {
        int n = xs.length;
        if (x <= xs[0]) {
            return x == xs[0] ? maxDegreeAt(0) : degrees[0];
        }
        if (x >= xs[n - 1]) {
            return x == xs[n - 1] ? maxDegreeAt(n - 1) : degrees[n - 1];
        }
        int i = 1;
        while (xs[i] < x) {
            i++;
        }
        if (xs[i] == x) {
            return maxDegreeAt(i);
        }
        return interpolate(i - 1, i, x);
    }

    private double interpolate(int lo, int hi, double x) {
        double span = xs[hi] - xs[lo];
        return degrees[lo] + (degrees[hi] - degrees[lo]) * (x - xs[lo]) / span;
    }

    private double maxDegreeAt(int index) {
        double x = xs[index];
        double best = degrees[index];
        for (int j = index - 1; j >= 0 && xs[j] == x; j--) {
            best = Math.max(best, degrees[j]);
        }
        for (int j = index + 1; j < xs.length && xs[j] == x; j++) {
            best = Math.max(best, degrees[j]);
        }
        return best;
    }

    /** Number of defining points. */
    public int pointCount() {
        return xs.length;
    }

    /** The x of point i (0-based). */
    public double x(int i) {
        return xs[i];
    }

    /** The degree at point i (0-based) as written; see {@link #degree} for the value at a vertical edge. */
    public double degreeAt(int i) {
        return degrees[i];
    }

    @Override
    public String toString() {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < xs.length; i++) {
            text.append(i == 0 ? "" : " ").append('(').append(xs[i]).append(", ").append(degrees[i]).append(')');
        }
        return text.toString();
    }
}
