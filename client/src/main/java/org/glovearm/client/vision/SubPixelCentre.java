// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import org.opencv.core.Mat;

/**
 * Sub-pixel LED centre: the intensity-weighted centroid of the raw frame around a blob. A LED's
 * image (a saturated disc with a soft edge, or its motion-blurred streak) is symmetric about its
 * centre, so the centroid of its light above the local background is unbiased; it uses every
 * pixel of the soft edge, which the binary image throws away, and is 5-10x more precise than a
 * Hough centre (which lies on a half-pixel grid).
 *
 * <p>The background is a plane fitted to the window's border ring, so an ambient gradient or
 * flicker cancels; pixels count with weight {@code value - (background + 3 sigma)}, sigma from the
 * ring's median absolute deviation, so camera noise around the spot adds no pull of its own. Pure Java
 * over pixels copied from the frame; one instance per detector (it reuses its buffers).
 */
public final class SubPixelCentre {
    /** MAD to standard deviation for Gaussian noise. */
    private static final double MAD_TO_SIGMA = 1.4826;
    /** Weights start this many noise sigmas above the background. */
    private static final double NOISE_SIGMAS = 3;
    /** Minimum step above the background, DN: JPEG blocks wobble by about this much. */
    private static final double MIN_STEP_DN = 1;
    /** A LED stands out of its surroundings by at least this much, DN... */
    static final double MIN_CONTRAST_DN = 24;
    /** ...and by this many noise sigmas: a bright speck of noise on noise is no light source. */
    static final double MIN_CONTRAST_SIGMAS = 6;

    private byte[] pixels = new byte[0];
    private int[] ring = new int[0];
    private int[] ringCol = new int[0];
    private int[] ringRow = new int[0];
    private double[] residuals = new double[0];
    private final int[] histogram = new int[256];
    private double planeA;
    private double planeB;
    private double planeC;
    private double marginDn;

    /**
     * Refines {@code blob} of {@code gray} (the raw 8-bit frame) into a LED spot with a sub-pixel
     * centre and the blob's equivalent radius.
     *
     * @return the spot, or null when the blob does not stand out of its surroundings as a light
     *         source does (at least {@link #MIN_CONTRAST_DN} and {@link #MIN_CONTRAST_SIGMAS} noise
     *         sigmas above the background)
     */
    public LedSpot refine(Mat gray, Blob blob) {
        return refine(gray, blob, Integer.MAX_VALUE);
    }

    /**
     * As {@link #refine(Mat, Blob)}, with the weighted pixels kept within {@code maxMarginPx}
     * (at least 1) of the blob, so that they stay clear of a neighbouring spot's light. The
     * background is still read on the full-margin ring, its bright (neighbour-lit) pixels left out.
     */
    public LedSpot refine(Mat gray, Blob blob, int maxMarginPx) {
        int marginPx = 2 + (int) Math.ceil(0.3 * Math.max(blob.widthPx(), blob.heightPx()));
        int innerPx = Math.max(1, Math.min(maxMarginPx, marginPx));
        int bx1 = blob.x0Px() + blob.widthPx();
        int by1 = blob.y0Px() + blob.heightPx();
        int x0 = Math.max(0, blob.x0Px() - marginPx);
        int y0 = Math.max(0, blob.y0Px() - marginPx);
        int x1 = Math.min(gray.cols(), bx1 + marginPx);
        int y1 = Math.min(gray.rows(), by1 + marginPx);
        int w = x1 - x0;
        int h = y1 - y0;
        read(gray, x0, y0, w, h);
        fitBackground(w, h, blob.x0Px() - marginPx < 0, bx1 + marginPx > gray.cols(), blob.y0Px() - marginPx < 0,
                by1 + marginPx > gray.rows());
        int c0 = Math.max(0, blob.x0Px() - innerPx) - x0;
        int c1 = Math.min(gray.cols(), bx1 + innerPx) - x0;
        int r0 = Math.max(0, blob.y0Px() - innerPx) - y0;
        int r1 = Math.min(gray.rows(), by1 + innerPx) - y0;
        double sum = 0;
        double peakAboveDn = 0;
        double sumX = 0;
        double sumY = 0;
        for (int row = r0; row < r1; row++) {
            int base = row * w;
            double rowThresholdDn = planeA + planeC * row + marginDn;
            for (int col = c0; col < c1; col++) {
                double weight = (pixels[base + col] & 0xff) - (rowThresholdDn + planeB * col);
                peakAboveDn = Math.max(peakAboveDn, weight);
                if (weight > 0) {
                    sum += weight;
                    sumX += weight * col;
                    sumY += weight * row;
                }
            }
        }
        // peakAboveDn is measured from background + margin; the contrast is from the background.
        double contrastDn = peakAboveDn + marginDn;
        double sigmaDn = marginDn / NOISE_SIGMAS;
        if (sum <= 0 || contrastDn < Math.max(MIN_CONTRAST_DN, MIN_CONTRAST_SIGMAS * sigmaDn)) {
            return null;
        }
        return new LedSpot(x0 + sumX / sum, y0 + sumY / sum, blob.equivalentRadiusPx());
    }

    /**
     * Copies the window's pixels, row by row, into {@link #pixels}: one native call for the whole
     * window (a native call per row cost more than the arithmetic on a cold 30 fps loop).
     */
    private void read(Mat gray, int x0, int y0, int w, int h) {
        if (pixels.length < w * h) {
            pixels = new byte[w * h];
        }
        Mat window = gray.submat(y0, y0 + h, x0, x0 + w);
        try {
            window.get(0, 0, pixels);
        } finally {
            window.release();
        }
    }

    /**
     * Fits the background plane {@code a + b*col + c*row} to the window's one-pixel border ring
     * (an ambient gradient is a plane at this scale) and sets the noise margin from the ring's
     * residuals: {@link #NOISE_SIGMAS} times their MAD-estimated sigma, at least {@link #MIN_STEP_DN}.
     * Sides cut short by the frame edge may run through the spot itself and are left out, unless
     * that would leave no side at all.
     */
    private void fitBackground(int w, int h, boolean cutLeft, boolean cutRight, boolean cutTop, boolean cutBottom) {
        boolean all = cutLeft && cutRight && cutTop && cutBottom;
        int n = 0;
        int ringSize = 2 * (w + h);
        if (ring.length < ringSize) {
            ring = new int[ringSize];
            ringCol = new int[ringSize];
            ringRow = new int[ringSize];
        }
        for (int col = 0; col < w; col++) {
            if (!cutTop || all) {
                n = addRing(n, col, 0, w);
            }
            if (!cutBottom || all) {
                n = addRing(n, col, h - 1, w);
            }
        }
        for (int row = 1; row < h - 1; row++) {
            if (!cutLeft || all) {
                n = addRing(n, 0, row, w);
            }
            if (!cutRight || all) {
                n = addRing(n, w - 1, row, w);
            }
        }
        n = dropBrightOutliers(n);
        solvePlane(n);
        double[] residual = residuals.length >= n ? residuals : (residuals = new double[ringSize]);
        for (int i = 0; i < n; i++) {
            residual[i] = Math.abs(ring[i] - (planeA + planeB * ringCol[i] + planeC * ringRow[i]));
        }
        double mad = median(residual, n);
        marginDn = Math.max(MIN_STEP_DN, NOISE_SIGMAS * MAD_TO_SIGMA * mad);
    }

    /**
     * Leaves out ring pixels lit by a neighbouring spot: those above the ring's median by more
     * than four MAD-sigmas (plus 2 DN for a flat, noiseless ring). Keeps the ring order compact.
     * Ring values and their distances from a ring value are whole DN in 0..255, so both order
     * statistics come from a histogram: no sort.
     */
    private int dropBrightOutliers(int n) {
        java.util.Arrays.fill(histogram, 0);
        for (int i = 0; i < n; i++) {
            histogram[ring[i]]++;
        }
        int median = valueOfRank(n / 2);
        java.util.Arrays.fill(histogram, 0);
        for (int i = 0; i < n; i++) {
            histogram[Math.abs(ring[i] - median)]++;
        }
        double limit = median + 2 + 4 * MAD_TO_SIGMA * valueOfRank(n / 2);
        int kept = 0;
        for (int i = 0; i < n; i++) {
            if (ring[i] <= limit) {
                ring[kept] = ring[i];
                ringCol[kept] = ringCol[i];
                ringRow[kept] = ringRow[i];
                kept++;
            }
        }
        return kept;
    }

    /** The value of rank {@code rank} (0 = smallest) among those counted in {@link #histogram}. */
    private int valueOfRank(int rank) {
        int seen = 0;
        for (int v = 0; v < histogram.length; v++) {
            seen += histogram[v];
            if (seen > rank) {
                return v;
            }
        }
        throw new IllegalStateException("rank " + rank + " of " + seen + " values");
    }

    /**
     * The median of {@code v[0..n)} (the mean of the middle two for even n), by selection rather
     * than a sort: this runs for every spot of every frame. Reorders {@code v}.
     */
    static double median(double[] v, int n) {
        int upper = n / 2;
        select(v, n, upper);
        if (n % 2 == 1) {
            return v[upper];
        }
        double lowerMiddle = v[0];
        for (int i = 1; i < upper; i++) {
            lowerMiddle = Math.max(lowerMiddle, v[i]); // select left the smaller half below upper
        }
        return (lowerMiddle + v[upper]) / 2;
    }

    /** Puts the value of rank k at v[k], smaller ones before it and larger ones after (Hoare). */
    private static void select(double[] v, int n, int k) {
        int lo = 0;
        int hi = n - 1;
        while (lo < hi) {
            double pivot = v[(lo + hi) >>> 1];
            int i = lo;
            int j = hi;
            while (i <= j) {
                while (v[i] < pivot) {
                    i++;
                }
                while (v[j] > pivot) {
                    j--;
                }
                if (i <= j) {
                    double t = v[i];
                    v[i] = v[j];
                    v[j] = t;
                    i++;
                    j--;
                }
            }
            if (k <= j) {
                hi = j;
            } else if (k >= i) {
                lo = i;
            } else {
                return;
            }
        }
    }

    private int addRing(int n, int col, int row, int w) {
        ring[n] = pixels[row * w + col] & 0xff;
        ringCol[n] = col;
        ringRow[n] = row;
        return n + 1;
    }

    /** Least-squares plane through the ring values (3x3 normal equations, Cramer's rule). */
    private void solvePlane(int n) {
        double s1 = n;
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double sxy = 0;
        double syy = 0;
        double sv = 0;
        double sxv = 0;
        double syv = 0;
        for (int i = 0; i < n; i++) {
            double x = ringCol[i];
            double y = ringRow[i];
            double v = ring[i];
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            syy += y * y;
            sv += v;
            sxv += x * v;
            syv += y * v;
        }
        double det = s1 * (sxx * syy - sxy * sxy) - sx * (sx * syy - sxy * sy) + sy * (sx * sxy - sxx * sy);
        if (Math.abs(det) < 1e-9) {
            planeA = sv / n;
            planeB = 0;
            planeC = 0;
            return;
        }
        planeA = (sv * (sxx * syy - sxy * sxy) - sx * (sxv * syy - sxy * syv) + sy * (sxv * sxy - sxx * syv)) / det;
        planeB = (s1 * (sxv * syy - sxy * syv) - sv * (sx * syy - sxy * sy) + sy * (sx * syv - sxv * sy)) / det;
        planeC = (s1 * (sxx * syv - sxv * sxy) - sx * (sx * syv - sxv * sy) + sv * (sx * sxy - sxx * sy)) / det;
    }
}
