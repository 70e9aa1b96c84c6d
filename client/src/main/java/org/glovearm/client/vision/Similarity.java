// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

/**
 * A 2-D similarity transform (rotation, uniform scale, translation) {@code q = c * p + t} with
 * {@code c = scale * e^(i angle)} written as the complex number {@code (cRe, cIm)}. Used to carry
 * the glove's last seen LED layout onto the current frame. Pure arithmetic.
 */
public record Similarity(double cRe, double cIm, double txPx, double tyPx) {
    public double scale() {
        return Math.hypot(cRe, cIm);
    }

    public double angleRad() {
        return Math.atan2(cIm, cRe);
    }

    public double applyX(double x, double y) {
        return cRe * x - cIm * y + txPx;
    }

    public double applyY(double x, double y) {
        return cIm * x + cRe * y + tyPx;
    }

    /** A least-squares fit and its RMS residual, pixels. */
    public record Fit(Similarity transform, double rmsPx) {
    }

    /**
     * Least-squares similarity taking {@code (px[k], py[k])} onto {@code (qx[k], qy[k])} for the
     * {@code n} pairs listed by index in {@code pIndex} / {@code qIndex} (closed form: centre both
     * sets, then {@code c = sum(q~ conj(p~)) / sum(|p~|^2)}).
     */
    public static Fit fit(double[] px, double[] py, int[] pIndex, double[] qx, double[] qy, int[] qIndex, int n) {
        double pmx = 0;
        double pmy = 0;
        double qmx = 0;
        double qmy = 0;
        for (int k = 0; k < n; k++) {
            pmx += px[pIndex[k]];
            pmy += py[pIndex[k]];
            qmx += qx[qIndex[k]];
            qmy += qy[qIndex[k]];
        }
        pmx /= n;
        pmy /= n;
        qmx /= n;
        qmy /= n;
        double re = 0;
        double im = 0;
        double norm = 0;
        for (int k = 0; k < n; k++) {
            double ax = px[pIndex[k]] - pmx;
            double ay = py[pIndex[k]] - pmy;
            double bx = qx[qIndex[k]] - qmx;
            double by = qy[qIndex[k]] - qmy;
            re += bx * ax + by * ay;
            im += by * ax - bx * ay;
            norm += ax * ax + ay * ay;
        }
        double cRe = norm > 0 ? re / norm : 1;
        double cIm = norm > 0 ? im / norm : 0;
        Similarity s = new Similarity(cRe, cIm, qmx - (cRe * pmx - cIm * pmy), qmy - (cIm * pmx + cRe * pmy));
        double sq = 0;
        for (int k = 0; k < n; k++) {
            double dx = s.applyX(px[pIndex[k]], py[pIndex[k]]) - qx[qIndex[k]];
            double dy = s.applyY(px[pIndex[k]], py[pIndex[k]]) - qy[qIndex[k]];
            sq += dx * dx + dy * dy;
        }
        return new Fit(s, Math.sqrt(sq / n));
    }

    /**
     * Scores many pairings of two small point sets by the RMS residual of their least-squares
     * similarity, without building a transform or allocating: the fit a chooser tries for every
     * permutation of every subset of candidates (up to 15,120 for nine candidates), so the cost
     * of each is the frame's cost. Each set is centred once; for the optimal similarity the
     * residual sum is then {@code sum|b|^2 - |sum b conj(a)|^2 / sum|a|^2}, n products a pairing.
     * Agrees with {@link #fit} to rounding. Mutable, for one thread.
     */
    public static final class PairingScore {
        private final double[] ax;
        private final double[] ay;
        private final double[] bx;
        private final double[] by;
        private int n;
        private double aNorm;
        private double bNorm;
        private double cRe;
        private double cIm;

        public PairingScore(int maxPoints) {
            ax = new double[maxPoints];
            ay = new double[maxPoints];
            bx = new double[maxPoints];
            by = new double[maxPoints];
        }

        /** Sets the points mapped from: {@code (px[pIndex[k]], py[pIndex[k]])}, k < n. */
        public void centreTemplate(double[] px, double[] py, int[] pIndex, int n) {
            this.n = n;
            aNorm = centre(px, py, pIndex, n, ax, ay);
        }

        /** Sets the points mapped onto: {@code (qx[qIndex[k]], qy[qIndex[k]])}, k < n. */
        public void centreCandidates(double[] qx, double[] qy, int[] qIndex, int n) {
            this.n = n;
            bNorm = centre(qx, qy, qIndex, n, bx, by);
        }

        /**
         * The RMS residual, pixels, of the best similarity taking template point k onto candidate
         * point {@code order[k]}; {@link #scale()} and {@link #angleRad()} then describe that fit.
         */
        public double rmsPx(int[] order) {
            double re = 0;
            double im = 0;
            for (int k = 0; k < n; k++) {
                double qx = bx[order[k]];
                double qy = by[order[k]];
                re += qx * ax[k] + qy * ay[k];
                im += qy * ax[k] - qx * ay[k];
            }
            // Coincident template points: fit() falls back to the identity, and so does this.
            cRe = aNorm > 0 ? re / aNorm : 1;
            cIm = aNorm > 0 ? im / aNorm : 0;
            double residualSq = aNorm > 0 ? bNorm - (re * re + im * im) / aNorm : bNorm;
            return Math.sqrt(Math.max(0, residualSq) / n);
        }

        public double scale() {
            return Math.hypot(cRe, cIm);
        }

        public double angleRad() {
            return Math.atan2(cIm, cRe);
        }

        private static double centre(double[] x, double[] y, int[] index, int n, double[] outX, double[] outY) {
            double mx = 0;
            double my = 0;
            for (int k = 0; k < n; k++) {
                mx += x[index[k]];
                my += y[index[k]];
            }
            mx /= n;
            my /= n;
            double norm = 0;
            for (int k = 0; k < n; k++) {
                outX[k] = x[index[k]] - mx;
                outY[k] = y[index[k]] - my;
                norm += outX[k] * outX[k] + outY[k] * outY[k];
            }
            return norm;
        }
    }
}
