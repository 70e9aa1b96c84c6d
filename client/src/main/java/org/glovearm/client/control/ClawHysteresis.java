// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * Makes the claw decisive: the fuzzy rules give a continuous claw angle, and this stage sends
 * only the claw's two angles, fully open or fully closed. It closes when that angle falls below
 * the middle of the two by half the band, and opens when it rises above the middle by half the
 * band, so a grip hovering at the threshold does not make the claw chatter; at a steady grip it
 * never changes. Pure state.
 */
public final class ClawHysteresis {
    private final double closedDeg;
    private final double openDeg;
    private final double closeBelowDeg;
    private final double openAboveDeg;
    private boolean closed;

    /**
     * @param closedDeg    the claw's closed angle
     * @param openDeg      the claw's open angle (the claw starts open)
     * @param bandFraction the hysteresis band as a part of the open-closed travel, 0 (a plain
     *                     threshold) to under 1
     */
    public ClawHysteresis(double closedDeg, double openDeg, double bandFraction) {
        if (!(bandFraction >= 0 && bandFraction < 1) || !Double.isFinite(closedDeg) || !Double.isFinite(openDeg)
                || closedDeg == openDeg) {
            throw new IllegalArgumentException("claw angles must differ and the band be in [0, 1): closed "
                    + closedDeg + " open " + openDeg + " band " + bandFraction);
        }
        this.closedDeg = closedDeg;
        this.openDeg = openDeg;
        double middleDeg = (closedDeg + openDeg) / 2;
        double halfBandDeg = bandFraction * (openDeg - closedDeg) / 2;
        this.closeBelowDeg = middleDeg - halfBandDeg;
        this.openAboveDeg = middleDeg + halfBandDeg;
    }

    /** The claw angle to command for the rules' {@code targetDeg}. */
    public double decide(double targetDeg) {
        // Written for open > closed; the other way round, the comparisons swap with the sign.
        double sign = Math.signum(openDeg - closedDeg);
        if (!closed && sign * targetDeg <= sign * closeBelowDeg) {
            closed = true;
        } else if (closed && sign * targetDeg >= sign * openAboveDeg) {
            closed = false;
        }
        return closed ? closedDeg : openDeg;
    }

    public boolean closed() {
        return closed;
    }

    /** Opens the claw, as at the start (a new reference: the hand is open again). */
    public void reset() {
        closed = false;
    }
}
