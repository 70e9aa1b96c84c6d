// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * A short FIR filter designed for hand tracking at a locked frame rate: of all filters with the
 * given number of taps that pass a constant unchanged and delay a ramp by exactly
 * {@code delayFrames}, it is the one with the least output noise for the noise model "white
 * sensor noise plus tremor spread evenly over tremorLowHz..tremorHighHz" (constrained least
 * squares, solved once at construction). A moving average of the same length delays by
 * (taps-1)/2 frames; asking for less trades some noise for lag, which is the point.
 *
 * <p>It counts samples, not milliseconds: across a few dropped frames the hand's motion arrives
 * as a one-sample step, and the filter's step response overshoots (by 18% with the default
 * tuning's taps). The caller resets it only after a gap longer than {@code gapResetMs} (see
 * {@link FuzzyArmController}); shorter drops are left to the stages after it, the One Euro filter
 * and the rate limiter.
 */
public final class TremorFir {
    private final double[] taps;
    private final double[] history;
    private int newest;
    private boolean primed;

    /**
     * @param tapCount             filter length, 2..32
     * @param delayFrames          ramp delay wanted, in frames (0 <= delay <= tapCount - 1)
     * @param framePeriodMs        the camera's locked frame period
     * @param tremorLowHz          low edge of the tremor band
     * @param tremorHighHz         high edge of the tremor band
     * @param tremorToSensorRatio  tremor RMS over sensor-noise RMS assumed by the design
     */
    public TremorFir(int tapCount, double delayFrames, double framePeriodMs, double tremorLowHz,
            double tremorHighHz, double tremorToSensorRatio) {
        if (tapCount < 2 || tapCount > 32 || !(delayFrames >= 0) || delayFrames > tapCount - 1) {
            throw new IllegalArgumentException("need 2..32 taps and 0 <= delayFrames <= taps - 1");
        }
        if (!(framePeriodMs > 0) || !(tremorLowHz > 0) || !(tremorHighHz > tremorLowHz) || !(tremorToSensorRatio >= 0)) {
            throw new IllegalArgumentException("need framePeriodMs > 0, 0 < tremorLowHz < tremorHighHz, ratio >= 0");
        }
        this.taps = design(tapCount, delayFrames, framePeriodMs / 1000, tremorLowHz, tremorHighHz, tremorToSensorRatio);
        this.history = new double[tapCount];
    }

    /** The designed coefficients, newest sample first. */
    public double[] taps() {
        return taps.clone();
    }

    /** Feeds the next frame's value; returns the filtered value. */
    public double filter(double x) {
        if (!primed) {
            reset(x);
            return x;
        }
        newest = (newest + 1) % history.length;
        history[newest] = x;
        double sum = 0;
        int index = newest;
        for (double tap : taps) {
            sum += tap * history[index];
            index = index == 0 ? history.length - 1 : index - 1;
        }
        return sum;
    }

    /** Forgets the past: behaves as if x had been held forever. */
    public void reset(double x) {
        java.util.Arrays.fill(history, x);
        primed = true;
    }

    private static double[] design(int n, double delay, double dtS, double lowHz, double highHz, double ratio) {
        double[][] noise = new double[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                noise[i][j] = autocorrelation(Math.abs(i - j), dtS, lowHz, highHz, ratio);
            }
        }
        // Minimise h' R h subject to C' h = b, C = [1, k], b = [1, delay]:
        // h = R^-1 C (C' R^-1 C)^-1 b.
        double[][] constraints = new double[n][2];
        for (int k = 0; k < n; k++) {
            constraints[k][0] = 1;
            constraints[k][1] = k;
        }
        double[][] y = solve(noise, constraints);
        double m00 = 0;
        double m01 = 0;
        double m11 = 0;
        for (int k = 0; k < n; k++) {
            m00 += y[k][0];
            m01 += y[k][1];
            m11 += k * y[k][1];
        }
        double det = m00 * m11 - m01 * m01;
        double lambda0 = (m11 * 1 - m01 * delay) / det;
        double lambda1 = (m00 * delay - m01 * 1) / det;
        double[] h = new double[n];
        for (int k = 0; k < n; k++) {
            h[k] = y[k][0] * lambda0 + y[k][1] * lambda1;
        }
        return h;
    }

    /** Noise autocorrelation at lag k frames, in units of the sensor noise variance. */
    private static double autocorrelation(int k, double dtS, double lowHz, double highHz, double ratio) {
        double tremorVariance = ratio * ratio;
        if (k == 0) {
            return 1 + tremorVariance;
        }
        double t = k * dtS;
        return tremorVariance * (Math.sin(2 * Math.PI * highHz * t) - Math.sin(2 * Math.PI * lowHz * t))
                / (2 * Math.PI * (highHz - lowHz) * t);
    }

    /** Solves A X = B by Gaussian elimination with partial pivoting (A is small and well conditioned). */
    private static double[][] solve(double[][] a, double[][] b) {
        int n = a.length;
        int m = b[0].length;
        double[][] lu = new double[n][];
        double[][] x = new double[n][];
        for (int i = 0; i < n; i++) {
            lu[i] = a[i].clone();
            x[i] = b[i].clone();
        }
        for (int col = 0; col < n; col++) {
            int pivot = col;
            for (int row = col + 1; row < n; row++) {
                if (Math.abs(lu[row][col]) > Math.abs(lu[pivot][col])) {
                    pivot = row;
                }
            }
            double[] swap = lu[col];
            lu[col] = lu[pivot];
            lu[pivot] = swap;
            swap = x[col];
            x[col] = x[pivot];
            x[pivot] = swap;
            for (int row = col + 1; row < n; row++) {
                double factor = lu[row][col] / lu[col][col];
                for (int k = col; k < n; k++) {
                    lu[row][k] -= factor * lu[col][k];
                }
                for (int k = 0; k < m; k++) {
                    x[row][k] -= factor * x[col][k];
                }
            }
        }
        for (int row = n - 1; row >= 0; row--) {
            for (int k = 0; k < m; k++) {
                double sum = x[row][k];
                for (int j = row + 1; j < n; j++) {
                    sum -= lu[row][j] * x[j][k];
                }
                x[row][k] = sum / lu[row][row];
            }
        }
        return x;
    }
}
