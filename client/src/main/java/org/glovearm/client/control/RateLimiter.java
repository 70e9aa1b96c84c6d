// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/** Moves a value toward its target no faster than a rate, in degrees per second; dt is given. */
public final class RateLimiter {
    private double valueDeg;

    public RateLimiter(double startDeg) {
        this.valueDeg = startDeg;
    }

    /** One step of dtMs toward targetDeg at most rateDegPerS; returns the new value. */
    public double step(double targetDeg, double rateDegPerS, double dtMs) {
        double maxStepDeg = rateDegPerS * dtMs / 1000;
        valueDeg += Math.max(-maxStepDeg, Math.min(maxStepDeg, targetDeg - valueDeg));
        return valueDeg;
    }

    public double valueDeg() {
        return valueDeg;
    }
}
