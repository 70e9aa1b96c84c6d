// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * The One Euro filter (Casiez, Roussel, Vogel, CHI 2012): a first-order low-pass whose cutoff
 * rises with the signal's speed, so it smooths hard at rest and lags little while moving. The
 * speed is itself low-passed at {@code dCutoffHz}; a low value keeps tremor's own speed from
 * opening the filter. Time comes in as dt; the filter never reads a clock.
 */
public final class OneEuroFilter {
    private final double minCutoffHz;
    private final double beta;
    private final double dCutoffHz;
    private boolean primed;
    private double value;
    private double speed;

    /**
     * @param minCutoffHz cutoff at rest
     * @param beta        cutoff added per unit of speed (Hz per signal unit per second)
     * @param dCutoffHz   cutoff of the speed estimate
     */
    public OneEuroFilter(double minCutoffHz, double beta, double dCutoffHz) {
        if (!(minCutoffHz > 0) || !(beta >= 0) || !(dCutoffHz > 0)) {
            throw new IllegalArgumentException("One Euro needs minCutoffHz > 0, beta >= 0, dCutoffHz > 0");
        }
        this.minCutoffHz = minCutoffHz;
        this.beta = beta;
        this.dCutoffHz = dCutoffHz;
    }

    /** Feeds one sample taken dtS seconds after the previous one; returns the filtered value. */
    public double filter(double x, double dtS) {
        if (!primed) {
            reset(x);
            return x;
        }
        if (!(dtS > 0)) {
            throw new IllegalArgumentException("dt must be positive, got " + dtS);
        }
        double rawSpeed = (x - value) / dtS;
        speed += alpha(dCutoffHz, dtS) * (rawSpeed - speed);
        double cutoffHz = minCutoffHz + beta * Math.abs(speed);
        value += alpha(cutoffHz, dtS) * (x - value);
        return value;
    }

    /** Starts again from x at rest, as if x had been held forever. */
    public void reset(double x) {
        primed = true;
        value = x;
        speed = 0;
    }

    /** The current speed estimate, signal units per second. */
    public double speed() {
        return speed;
    }

    private static double alpha(double cutoffHz, double dtS) {
        double tau = 1 / (2 * Math.PI * cutoffHz);
        return 1 / (1 + tau / dtS);
    }
}
