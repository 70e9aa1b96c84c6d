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
}
