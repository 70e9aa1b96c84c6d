// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;

/**
 * The default detector's version of the paper's "five circles of most similar diameter": picks
 * the glove's LEDs among the candidate spots of a frame, and applies the missing-LED policy.
 * Pure logic; it keeps one piece of state, the LED layout of the last frame that showed all five
 * (the template, in a fixed LED order).
 *
 * <p>In order of preference (docs/vision.md):
 * <ol>
 *   <li>five spots that the template maps onto by a similarity (move, turn, scale within the
 *       bounds a hand can reach between frames) with a small residual: {@code OK};</li>
 *   <li>four such spots: {@code PARTIAL}, the fifth LED estimated where the same transform puts
 *       it, so the hand centre stays where the hand is;</li>
 *   <li>no template fit (first frame, or the hand changed shape): the five spots of most similar
 *       size that lie closest together, which becomes the new template: {@code OK};</li>
 *   <li>otherwise {@code LOST}: no hand is built from three spots or from four without a template.</li>
 * </ol>
 */
public final class HandChooser {
    public static final int LEDS = 5;
    /** Spots of one glove differ in size by less than this (same LED type, similar distance). */
    static final double MAX_RADIUS_RATIO = 1.5;
    /**
     * The same bound once the template fits: a hand turning away from the camera brings some
     * fingertips nearer than others and its LEDs' radii spread to 3x (issue 15, real IR footage);
     * the template's shape, not the sizes, then tells the glove from a stray light.
     */
    static final double MAX_RADIUS_RATIO_TRACKED = 4.0;
    /** Template fit residual allowed: this many pixels plus {@link #RESIDUAL_OF_EXTENT} of the hand's extent. */
    static final double RESIDUAL_BASE_PX = 1.0;
    /** Fingers flex a little between frames; a wrong spot lies a finger's length away. */
    static final double RESIDUAL_OF_EXTENT = 0.04;
    /** Bounds of the scale change from the template: the hand's distance changes by less. */
    static final double MAX_SCALE_CHANGE = 1.6;
    /** Bound of the roll change from the template. */
    static final double MAX_ROLL_CHANGE_RAD = Math.toRadians(60);

    private static final int[] IDENTITY_5 = {0, 1, 2, 3, 4};
    private static final int[][] PERMUTATIONS_5 = permutations(5);
    private static final int[][] PERMUTATIONS_4 = permutations(4);
    /** For each LED, the other four in order: the template points of a fit with that LED hidden. */
    private static final int[][] ALL_BUT = allBut(LEDS);

    private final double[] templateX = new double[LEDS];
    private final double[] templateY = new double[LEDS];
    private boolean hasTemplate;
    private final Similarity.PairingScore pairing = new Similarity.PairingScore(LEDS);

    /**
     * What the chooser made of a frame.
     *
     * @param status        OK, PARTIAL or LOST
     * @param seen          the spots taken for LEDs (OK, PARTIAL), or every candidate (LOST)
     * @param ledsX         the five LED centres in template order, the estimated one included; null when LOST
     * @param ledsY         as {@code ledsX}
     * @param estimatedLed  template index of the estimated LED, or -1
     */
    public record Choice(TrackingStatus status, List<LedSpot> seen, double[] ledsX, double[] ledsY, int estimatedLed) {
        static Choice lost(List<LedSpot> candidates) {
            return new Choice(TrackingStatus.LOST, List.copyOf(candidates), null, null, -1);
        }
    }

    public boolean hasTemplate() {
        return hasTemplate;
    }

    /** Forgets the template: the next hand is taken by size and compactness alone. */
    public void forget() {
        hasTemplate = false;
    }

    /** The full policy over {@code candidates} (at most {@link RobustDetector#MAX_CANDIDATES}: the search bounds them). */
    public Choice choose(List<LedSpot> candidates) {
        Choice c = chooseByTemplate(candidates);
        if (c != null) {
            return c;
        }
        c = chooseFourByTemplate(candidates);
        if (c != null) {
            return c;
        }
        c = chooseBySizeAndCompactness(candidates);
        return c != null ? c : Choice.lost(candidates);
    }

    /** Five spots the template fits, or null; used alone on a search window, where only this is trusted. */
    public Choice chooseByTemplate(List<LedSpot> candidates) {
        if (!hasTemplate || candidates.size() < LEDS) {
            return null;
        }
        double[] qx = xs(candidates);
        double[] qy = ys(candidates);
        int[] best = null;
        double bestRms = Double.POSITIVE_INFINITY;
        pairing.centreTemplate(templateX, templateY, IDENTITY_5, LEDS);
        for (int[] subset : subsets(candidates.size(), LEDS)) {
            if (radiusRatio(candidates, subset) > MAX_RADIUS_RATIO_TRACKED) {
                continue;
            }
            pairing.centreCandidates(qx, qy, subset, LEDS);
            for (int[] perm : PERMUTATIONS_5) {
                // template LED k is candidate subset[perm[k]]
                double rms = pairing.rmsPx(perm);
                if (rms < bestRms && plausible(pairing.scale(), pairing.angleRad())) {
                    bestRms = rms;
                    best = new int[LEDS];
                    for (int k = 0; k < LEDS; k++) {
                        best[k] = subset[perm[k]];
                    }
                }
            }
        }
        if (best == null || Similarity.fit(templateX, templateY, IDENTITY_5, qx, qy, best, LEDS).rmsPx() > tolerancePx()) {
            return null;
        }
        List<LedSpot> seen = new ArrayList<>(LEDS);
        double[] lx = new double[LEDS];
        double[] ly = new double[LEDS];
        for (int led = 0; led < LEDS; led++) {
            seen.add(candidates.get(best[led]));
            lx[led] = qx[best[led]];
            ly[led] = qy[best[led]];
        }
        setTemplate(lx, ly);
        return new Choice(TrackingStatus.OK, List.copyOf(seen), lx, ly, -1);
    }

    /** Four spots the template fits, the fifth LED estimated through the fit; or null. */
    public Choice chooseFourByTemplate(List<LedSpot> candidates) {
        if (!hasTemplate || candidates.size() < LEDS - 1) {
            return null;
        }
        double[] qx = xs(candidates);
        double[] qy = ys(candidates);
        int[] bestP = null;
        int[] bestQ = null;
        double bestRms = Double.POSITIVE_INFINITY;
        for (int[] subset : subsets(candidates.size(), LEDS - 1)) {
            if (radiusRatio(candidates, subset) > MAX_RADIUS_RATIO_TRACKED) {
                continue;
            }
            pairing.centreCandidates(qx, qy, subset, LEDS - 1);
            for (int missing = 0; missing < LEDS; missing++) {
                int[] pIndex = ALL_BUT[missing];
                pairing.centreTemplate(templateX, templateY, pIndex, LEDS - 1);
                for (int[] perm : PERMUTATIONS_4) {
                    // template LED pIndex[k] is candidate subset[perm[k]]
                    double rms = pairing.rmsPx(perm);
                    if (rms < bestRms && plausible(pairing.scale(), pairing.angleRad())) {
                        bestRms = rms;
                        bestP = pIndex;
                        bestQ = new int[LEDS - 1];
                        for (int k = 0; k < LEDS - 1; k++) {
                            bestQ[k] = subset[perm[k]];
                        }
                    }
                }
            }
        }
        if (bestP == null) {
            return null;
        }
        Similarity.Fit bestFit = Similarity.fit(templateX, templateY, bestP, qx, qy, bestQ, LEDS - 1);
        if (bestFit.rmsPx() > tolerancePx()) {
            return null;
        }
        double[] lx = new double[LEDS];
        double[] ly = new double[LEDS];
        Similarity t = bestFit.transform();
        List<LedSpot> seen = new ArrayList<>(LEDS - 1);
        int estimated = -1;
        for (int led = 0; led < LEDS; led++) {
            lx[led] = t.applyX(templateX[led], templateY[led]);
            ly[led] = t.applyY(templateX[led], templateY[led]);
        }
        boolean[] isSeen = new boolean[LEDS];
        for (int k = 0; k < LEDS - 1; k++) {
            // Seen LEDs keep their measured centres; only the missing one comes from the fit.
            lx[bestP[k]] = qx[bestQ[k]];
            ly[bestP[k]] = qy[bestQ[k]];
            isSeen[bestP[k]] = true;
            seen.add(candidates.get(bestQ[k]));
        }
        for (int led = 0; led < LEDS; led++) {
            if (!isSeen[led]) {
                estimated = led;
            }
        }
        return new Choice(TrackingStatus.PARTIAL, List.copyOf(seen), lx, ly, estimated);
    }

    /** The first-sight rule: similar sizes, then the tightest group; becomes the template. */
    private Choice chooseBySizeAndCompactness(List<LedSpot> candidates) {
        if (candidates.size() < LEDS) {
            return null;
        }
        int[] best = null;
        double bestScore = Double.POSITIVE_INFINITY;
        for (int[] subset : subsets(candidates.size(), LEDS)) {
            double ratio = radiusRatio(candidates, subset);
            if (ratio > MAX_RADIUS_RATIO) {
                continue;
            }
            double extentPx = extentPx(candidates, subset);
            // Five spots nearly touching are the fragments of one flare, not five fingertips.
            if (extentPx < 6 * maxRadius(candidates, subset)) {
                continue;
            }
            double score = extentPx * ratio * ratio;
            if (score < bestScore) {
                bestScore = score;
                best = subset;
            }
        }
        if (best == null) {
            return null;
        }
        List<LedSpot> seen = new ArrayList<>(LEDS);
        double[] lx = new double[LEDS];
        double[] ly = new double[LEDS];
        for (int led = 0; led < LEDS; led++) {
            LedSpot s = candidates.get(best[led]);
            seen.add(s);
            lx[led] = s.xPx();
            ly[led] = s.yPx();
        }
        setTemplate(lx, ly);
        return new Choice(TrackingStatus.OK, List.copyOf(seen), lx, ly, -1);
    }

    private void setTemplate(double[] lx, double[] ly) {
        System.arraycopy(lx, 0, templateX, 0, LEDS);
        System.arraycopy(ly, 0, templateY, 0, LEDS);
        hasTemplate = true;
    }

    private double tolerancePx() {
        double extent = 0;
        for (int i = 0; i < LEDS; i++) {
            for (int j = i + 1; j < LEDS; j++) {
                extent = Math.max(extent, Math.hypot(templateX[i] - templateX[j], templateY[i] - templateY[j]));
            }
        }
        return RESIDUAL_BASE_PX + RESIDUAL_OF_EXTENT * extent;
    }

    private static boolean plausible(double scale, double angleRad) {
        return scale <= MAX_SCALE_CHANGE && scale >= 1 / MAX_SCALE_CHANGE && Math.abs(angleRad) <= MAX_ROLL_CHANGE_RAD;
    }

    private static double radiusRatio(List<LedSpot> c, int[] subset) {
        double min = Double.POSITIVE_INFINITY;
        double max = 0;
        for (int i : subset) {
            min = Math.min(min, c.get(i).radiusPx());
            max = Math.max(max, c.get(i).radiusPx());
        }
        return min > 0 ? max / min : Double.POSITIVE_INFINITY;
    }

    private static double maxRadius(List<LedSpot> c, int[] subset) {
        double max = 0;
        for (int i : subset) {
            max = Math.max(max, c.get(i).radiusPx());
        }
        return max;
    }

    private static double extentPx(List<LedSpot> c, int[] subset) {
        double extent = 0;
        for (int i : subset) {
            for (int j : subset) {
                extent = Math.max(extent, Math.hypot(c.get(i).xPx() - c.get(j).xPx(), c.get(i).yPx() - c.get(j).yPx()));
            }
        }
        return extent;
    }

    private static double[] xs(List<LedSpot> spots) {
        double[] v = new double[spots.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = spots.get(i).xPx();
        }
        return v;
    }

    private static double[] ys(List<LedSpot> spots) {
        double[] v = new double[spots.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = spots.get(i).yPx();
        }
        return v;
    }

    /** All k-element subsets of 0..n-1, each ascending. */
    static List<int[]> subsets(int n, int k) {
        List<int[]> out = new ArrayList<>();
        int[] idx = new int[k];
        for (int i = 0; i < k; i++) {
            idx[i] = i;
        }
        while (k <= n) {
            out.add(idx.clone());
            int i = k - 1;
            while (i >= 0 && idx[i] == n - k + i) {
                i--;
            }
            if (i < 0) {
                break;
            }
            idx[i]++;
            for (int j = i + 1; j < k; j++) {
                idx[j] = idx[j - 1] + 1;
            }
        }
        return out;
    }

    private static int[][] allBut(int n) {
        int[][] out = new int[n][n - 1];
        for (int missing = 0; missing < n; missing++) {
            for (int k = 0, i = 0; i < n; i++) {
                if (i != missing) {
                    out[missing][k++] = i;
                }
            }
        }
        return out;
    }

    static int[][] permutations(int n) {
        List<int[]> out = new ArrayList<>();
        permute(new int[n], new boolean[n], 0, out);
        return out.toArray(new int[0][]);
    }

    private static void permute(int[] current, boolean[] used, int depth, List<int[]> out) {
        if (depth == current.length) {
            out.add(current.clone());
            return;
        }
        for (int v = 0; v < current.length; v++) {
            if (!used[v]) {
                used[v] = true;
                current[depth] = v;
                permute(current, used, depth + 1, out);
                used[v] = false;
            }
        }
    }
}
