// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

/**
 * The exact centre of gravity of a Mamdani aggregate: max over terms of min(activation, term),
 * over the output universe. The aggregate is piecewise linear, so it is integrated analytically:
 * breakpoints are the terms' own points, the points where a term crosses its clip level, and the
 * points where two clipped terms cross; between them the aggregate is a straight line.
 *
 * <p>Holds scratch buffers sized for one output variable, so it allocates nothing per call and
 * is not thread-safe (one per engine instance).
 */
final class Centroid {
    private final LinguisticVariable output;
    private final double[] cuts;
    private int cutCount;
    private final int[] active;
    private final double[] startValues;
    private final double[] endValues;
    private final double[] subCuts;
    /** Per active term (slot k), its clipped degree just right of / just left of each cut. */
    private final double[][] rightAt;
    private final double[][] leftAt;

    Centroid(LinguisticVariable output) {
        this.output = output;
        int points = 2;
        for (int t = 0; t < output.termCount(); t++) {
            points += 2 * output.term(t).pointCount();
        }
        int terms = output.termCount();
        this.cuts = new double[points];
        this.active = new int[terms];
        this.startValues = new double[terms];
        this.endValues = new double[terms];
        this.subCuts = new double[2 + terms * (terms - 1) / 2];
        this.rightAt = new double[terms][points];
        this.leftAt = new double[terms][points];
    }

    /**
     * @param activation clip level of each term, 0..1 (0: no rule fired for that term)
     * @return the centroid, or NaN when the aggregate has no area (no rule fired)
     */
    double of(double[] activation) {
        int activeCount = collectActive(activation);
        if (activeCount == 0) {
            return Double.NaN;
        }
        collectCuts(activation, activeCount);
        for (int k = 0; k < activeCount; k++) {
            sweepLimits(k, activation[active[k]]);
        }
        double area = 0;
        double moment = 0;
        for (int c = 1; c < cutCount; c++) {
            double a = cuts[c - 1];
            double b = cuts[c];
            if (b <= a) {
                continue;
            }
            int subCount = envelopeCuts(activeCount, c, a, b);
            if (subCount < 0) {
                continue;
            }
            for (int s = 1; s < subCount; s++) {
                double lo = subCuts[s - 1];
                double hi = subCuts[s];
                // Without a crossing inside, the envelope's ends are the larger end values.
                double yLo = subCount == 2 ? maxOf(startValues, activeCount) : envelope(activeCount, a, b, lo);
                double yHi = subCount == 2 ? maxOf(endValues, activeCount) : envelope(activeCount, a, b, hi);
                double width = hi - lo;
                area += width * (yLo + yHi) / 2;
                moment += width / 6 * (yLo * (2 * lo + hi) + yHi * (lo + 2 * hi));
            }
        }
        return area > 0 ? moment / area : Double.NaN;
    }

    private int collectActive(double[] activation) {
        int count = 0;
        for (int t = 0; t < activation.length; t++) {
            if (activation[t] > 0) {
                active[count++] = t;
            }
        }
        return count;
    }

    /** Universe ends, term points and clip crossings inside the universe, sorted. */
    private void collectCuts(double[] activation, int activeCount) {
        double min = output.min();
        double max = output.max();
        cutCount = 0;
        cuts[cutCount++] = min;
        cuts[cutCount++] = max;
        for (int k = 0; k < activeCount; k++) {
            int t = active[k];
            MembershipFunction mf = output.term(t);
            double level = activation[t];
            for (int i = 0; i < mf.pointCount(); i++) {
                addCut(mf.x(i), min, max);
                if (i > 0) {
                    addClipCrossing(mf, i, level, min, max);
                }
            }
        }
        insertionSort(cuts, 0, cutCount);
    }

    /** Cuts arrive nearly sorted (each term's points are), where insertion sort is the fastest. */
    private static void insertionSort(double[] values, int from, int to) {
        for (int i = from + 1; i < to; i++) {
            double value = values[i];
            int j = i - 1;
            while (j >= from && values[j] > value) {
                values[j + 1] = values[j];
                j--;
            }
            values[j + 1] = value;
        }
    }

    /**
     * One pass over the sorted cuts with two cursors into the term's points: the degree just
     * right of each cut (segment xs[i] <= x < xs[i+1]) and just left of it (xs[j-1] < x <= xs[j]),
     * clipped at the term's level. At a vertical edge the two differ, which is why both are kept.
     */
    private void sweepLimits(int k, double level) {
        MembershipFunction mf = output.term(active[k]);
        int last = mf.pointCount() - 1;
        int i = 0;
        int j = 0;
        for (int c = 0; c < cutCount; c++) {
            double x = cuts[c];
            double right;
            if (x >= mf.x(last)) {
                right = mf.degreeAt(last);
            } else if (x < mf.x(0)) {
                right = mf.degreeAt(0);
            } else {
                while (mf.x(i + 1) <= x) {
                    i++;
                }
                right = along(mf, i, x);
            }
            double left;
            if (x <= mf.x(0)) {
                left = mf.degreeAt(0);
            } else if (x > mf.x(last)) {
                left = mf.degreeAt(last);
            } else {
                while (mf.x(j) < x) {
                    j++;
                }
                left = along(mf, j - 1, x);
            }
            rightAt[k][c] = Math.min(level, right);
            leftAt[k][c] = Math.min(level, left);
        }
    }

    /** The degree at x on the segment from point lo to point lo + 1 (which has some width). */
    private static double along(MembershipFunction mf, int lo, double x) {
        double x0 = mf.x(lo);
        double y0 = mf.degreeAt(lo);
        return y0 + (mf.degreeAt(lo + 1) - y0) * (x - x0) / (mf.x(lo + 1) - x0);
    }

    private void addClipCrossing(MembershipFunction mf, int i, double level, double min, double max) {
        double x0 = mf.x(i - 1);
        double x1 = mf.x(i);
        double y0 = mf.degreeAt(i - 1);
        double y1 = mf.degreeAt(i);
        if (x1 > x0 && (y0 - level) * (y1 - level) < 0) {
            addCut(x0 + (x1 - x0) * (level - y0) / (y1 - y0), min, max);
        }
    }

    private void addCut(double x, double min, double max) {
        if (x > min && x < max) {
            cuts[cutCount++] = x;
        }
    }

    /**
     * Within [a, b] every clipped term is one straight line; the envelope (their max) can switch
     * line only where two of them cross. Records a, those crossings and b, sorted, in subCuts and
     * returns their count; -1 when the aggregate is zero all over [a, b] (nothing to integrate).
     */
    private int envelopeCuts(int activeCount, int cut, double a, double b) {
        for (int k = 0; k < activeCount; k++) {
            startValues[k] = rightAt[k][cut - 1];
            endValues[k] = leftAt[k][cut];
        }
        if (allZero(activeCount)) {
            return -1;
        }
        int count = 0;
        subCuts[count++] = a;
        for (int p = 0; p < activeCount; p++) {
            for (int q = p + 1; q < activeCount; q++) {
                double startGap = startValues[p] - startValues[q];
                double endGap = endValues[p] - endValues[q];
                if (startGap * endGap < 0) {
                    subCuts[count++] = a + (b - a) * startGap / (startGap - endGap);
                }
            }
        }
        subCuts[count++] = b;
        if (count > 3) {
            insertionSort(subCuts, 1, count - 1);
        }
        return count;
    }

    private static double maxOf(double[] values, int count) {
        double best = 0;
        for (int k = 0; k < count; k++) {
            best = Math.max(best, values[k]);
        }
        return best;
    }

    private boolean allZero(int activeCount) {
        for (int k = 0; k < activeCount; k++) {
            if (startValues[k] > 0 || endValues[k] > 0) {
                return false;
            }
        }
        return true;
    }

    /** The aggregate at x inside [a, b], from the line of each clipped term there. */
    private double envelope(int activeCount, double a, double b, double x) {
        double fraction = (x - a) / (b - a);
        double best = 0;
        for (int k = 0; k < activeCount; k++) {
            best = Math.max(best, startValues[k] + (endValues[k] - startValues[k]) * fraction);
        }
        return best;
    }
}
