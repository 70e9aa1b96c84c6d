// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * Which LED is which finger. Names are indices into {@link #FINGERS}: 0 thumb, 1 index, 2 middle,
 * 3 ring, 4 little. Pure arithmetic on LED centres (pixels), no state.
 *
 * <ul>
 *   <li>{@link #byArc}: from one frame's five LEDs alone. The fingertips lie on an arc; its order
 *       is the shortest open path through the five (for a hand, the path along the arc: any
 *       other order crosses the hand). Of the arc's two ends, the one with the larger gap to its
 *       neighbour is the thumb (it stands apart from the four fingers), its neighbour the index,
 *       the other end the little finger. The rule looks only at distances, so it holds at any
 *       roll, size and place of the hand.</li>
 *   <li>{@link #byTracking}: from the names of the last frame. A pinch closes the thumb's gap
 *       and would fool the arc rule, so names are carried over: each LED takes the name of the
 *       last frame's LED nearest to it once both hands are centred on their hand centres, the
 *       assignment with the least total squared distance. It is refused when one LED moved more
 *       than a third of the smallest gap between two fingers (the names would be a guess).</li>
 * </ul>
 */
public final class FingerNaming {
    public static final String[] FINGERS = {"thumb", "index", "middle", "ring", "little"};
    public static final int THUMB = 0;
    public static final int INDEX = 1;
    public static final int LITTLE = 4;
    static final int LEDS = FINGERS.length;
    /** A LED may move this part of the smallest finger gap between two frames and keep its name. */
    static final double MAX_MOVE_OF_GAP = 1.0 / 3;

    /** Every order of five LEDs, as {@code PATHS_5[k][position] = led}, each open path once (not also reversed). */
    private static final int[][] PATHS_5 = openPaths();
    private static final int[][] PERMUTATIONS_5 = HandChooser.permutations(LEDS);

    private FingerNaming() {
    }

    /**
     * Names five LEDs by the arc rule.
     *
     * @return {@code led[finger]}: the index in {@code xs, ys} of each finger's LED
     */
    public static int[] byArc(double[] xs, double[] ys) {
        requireFive(xs.length);
        int[] best = null;
        double bestLength = Double.POSITIVE_INFINITY;
        for (int[] path : PATHS_5) {
            double length = 0;
            for (int k = 1; k < LEDS; k++) {
                length += distance(xs, ys, path[k - 1], path[k]);
            }
            if (length < bestLength) {
                bestLength = length;
                best = path;
            }
        }
        double gapAtStart = distance(xs, ys, best[0], best[1]);
        double gapAtEnd = distance(xs, ys, best[LEDS - 1], best[LEDS - 2]);
        int[] led = new int[LEDS];
        for (int finger = 0; finger < LEDS; finger++) {
            led[finger] = gapAtStart >= gapAtEnd ? best[finger] : best[LEDS - 1 - finger];
        }
        return led;
    }

    /**
     * Carries the last frame's names over to this frame's LEDs, or null when they cannot be kept.
     *
     * @param lastX        the last frame's finger positions by finger (five, pixels)
     * @param lastY        as {@code lastX}
     * @param lastCxPx     the last frame's hand centre
     * @param lastCyPx     as {@code lastCxPx}
     * @param xs           this frame's LEDs (four or five; with four, one finger is hidden)
     * @param ys           as {@code xs}
     * @param cxPx         this frame's hand centre (with four LEDs, the detector's estimate of the
     *                     whole hand's)
     * @param cyPx         as {@code cxPx}
     * @return {@code led[finger]}, -1 for the hidden finger; null when a LED moved too far to be named
     */
    public static int[] byTracking(double[] lastX, double[] lastY, double lastCxPx, double lastCyPx,
            double[] xs, double[] ys, double cxPx, double cyPx) {
        int n = xs.length;
        if (n != LEDS && n != LEDS - 1) {
            throw new IllegalArgumentException("four or five LEDs, got " + n);
        }
        int[] best = null;
        double bestCost = Double.POSITIVE_INFINITY;
        for (int[] perm : PERMUTATIONS_5) {
            // finger perm[k] is LED k; with four LEDs, finger perm[4] is the hidden one
            double cost = 0;
            for (int k = 0; k < n; k++) {
                double dx = (xs[k] - cxPx) - (lastX[perm[k]] - lastCxPx);
                double dy = (ys[k] - cyPx) - (lastY[perm[k]] - lastCyPx);
                cost += dx * dx + dy * dy;
            }
            if (cost < bestCost) {
                bestCost = cost;
                best = perm;
            }
        }
        double maxMovePx = MAX_MOVE_OF_GAP * smallestGap(lastX, lastY);
        int[] led = {-1, -1, -1, -1, -1};
        for (int k = 0; k < n; k++) {
            double dx = (xs[k] - cxPx) - (lastX[best[k]] - lastCxPx);
            double dy = (ys[k] - cyPx) - (lastY[best[k]] - lastCyPx);
            if (dx * dx + dy * dy > maxMovePx * maxMovePx) {
                return null;
            }
            led[best[k]] = k;
        }
        return led;
    }

    /** The smallest distance between two of the five fingers. */
    static double smallestGap(double[] xs, double[] ys) {
        double gap = Double.POSITIVE_INFINITY;
        for (int i = 0; i < xs.length; i++) {
            for (int j = i + 1; j < xs.length; j++) {
                gap = Math.min(gap, distance(xs, ys, i, j));
            }
        }
        return gap;
    }

    private static double distance(double[] xs, double[] ys, int i, int j) {
        return Math.hypot(xs[i] - xs[j], ys[i] - ys[j]);
    }

    private static void requireFive(int n) {
        if (n != LEDS) {
            throw new IllegalArgumentException("five LEDs are named by the arc, got " + n);
        }
    }

    /** The 60 open paths through five points: permutations whose first element is below their last. */
    private static int[][] openPaths() {
        return java.util.Arrays.stream(HandChooser.permutations(LEDS)).filter(p -> p[0] < p[LEDS - 1])
                .toArray(int[][]::new);
    }
}
