package org.glovearm.client.vision;

import org.opencv.core.Mat;

/**
 * Sub-pixel LED centre: the intensity-weighted centroid of the raw frame around a blob. A LED's
 * image (a saturated disc with a soft edge, or its motion-blurred streak) is symmetric about its
 * centre, so the centroid of its light above the local background is unbiased; it uses every
 * pixel of the soft edge, which the binary image throws away, and is 5-10x more precise than a
 * Hough centre (which lies on a half-pixel grid).
 *
 * <p>The background is the median of the window's border ring, so an ambient gradient or flicker
 * cancels; pixels count with weight {@code value - (background + 3 sigma)}, sigma from the ring's
 * median absolute deviation, so camera noise around the spot adds no pull of its own. Pure Java
 * over pixels copied from the frame; one instance per detector (it reuses its buffers).
 */
public final class SubPixelCentre {
    /** MAD to standard deviation for Gaussian noise. */
    private static final double MAD_TO_SIGMA = 1.4826;
    /** Weights start this many noise sigmas above the background. */
    private static final double NOISE_SIGMAS = 3;
    /** Minimum step above the background, DN: JPEG blocks wobble by about this much. */
    private static final double MIN_STEP_DN = 1;

    private byte[] pixels = new byte[0];
    private byte[] rowPixels = new byte[0];
    private int[] ring = new int[0];

    /**
     * Refines {@code blob} of {@code gray} (the raw 8-bit frame) into a LED spot with a sub-pixel
     * centre and the blob's equivalent radius.
     */
    public LedSpot refine(Mat gray, Blob blob) {
        int marginPx = 2 + (int) Math.ceil(0.3 * Math.max(blob.widthPx(), blob.heightPx()));
        int x0 = Math.max(0, blob.x0Px() - marginPx);
        int y0 = Math.max(0, blob.y0Px() - marginPx);
        int x1 = Math.min(gray.cols(), blob.x0Px() + blob.widthPx() + marginPx);
        int y1 = Math.min(gray.rows(), blob.y0Px() + blob.heightPx() + marginPx);
        int w = x1 - x0;
        int h = y1 - y0;
        read(gray, x0, y0, w, h);
        double thresholdDn = weightThreshold(w, h);
        double sum = 0;
        double sumX = 0;
        double sumY = 0;
        for (int row = 0; row < h; row++) {
            int base = row * w;
            for (int col = 0; col < w; col++) {
                double weight = (pixels[base + col] & 0xff) - thresholdDn;
                if (weight > 0) {
                    sum += weight;
                    sumX += weight * col;
                    sumY += weight * row;
                }
            }
        }
        double radiusPx = blob.equivalentRadiusPx();
        if (sum <= 0) {
            // Nothing above the ring: a blob on a bright plateau. Its box centre is all we know.
            return new LedSpot(blob.x0Px() + (blob.widthPx() - 1) / 2.0, blob.y0Px() + (blob.heightPx() - 1) / 2.0,
                    radiusPx);
        }
        return new LedSpot(x0 + sumX / sum, y0 + sumY / sum, radiusPx);
    }

    /** Copies the window's pixels, row by row, into {@link #pixels}. */
    private void read(Mat gray, int x0, int y0, int w, int h) {
        if (pixels.length < w * h) {
            pixels = new byte[w * h];
        }
        if (gray.isContinuous() && w == gray.cols()) {
            gray.get(y0, 0, pixels);
            return;
        }
        if (rowPixels.length != w) {
            rowPixels = new byte[w];
        }
        for (int r = 0; r < h; r++) {
            gray.get(y0 + r, x0, rowPixels);
            System.arraycopy(rowPixels, 0, pixels, r * w, w);
        }
    }

    /** Background plus noise margin, from the window's one-pixel border ring. */
    private double weightThreshold(int w, int h) {
        int n = 0;
        int ringSize = 2 * (w + h);
        if (ring.length < ringSize) {
            ring = new int[ringSize];
        }
        for (int col = 0; col < w; col++) {
            ring[n++] = pixels[col] & 0xff;
            ring[n++] = pixels[(h - 1) * w + col] & 0xff;
        }
        for (int row = 1; row < h - 1; row++) {
            ring[n++] = pixels[row * w] & 0xff;
            ring[n++] = pixels[row * w + w - 1] & 0xff;
        }
        double median = median(ring, n);
        for (int i = 0; i < n; i++) {
            ring[i] = Math.abs(ring[i] - (int) Math.round(median));
        }
        double sigmaDn = MAD_TO_SIGMA * median(ring, n);
        return median + Math.max(MIN_STEP_DN, NOISE_SIGMAS * sigmaDn);
    }

    private static double median(int[] values, int n) {
        java.util.Arrays.sort(values, 0, n);
        return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
    }
}
