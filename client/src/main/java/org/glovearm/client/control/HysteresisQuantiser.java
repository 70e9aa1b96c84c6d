// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * Whole degrees for the servo, changed only when the value has moved at least
 * {@code hysteresisDeg} from the angle last given. Plain rounding chatters between two
 * neighbours whenever the value sits near a half degree, and each change is a servo move and a
 * line on the 9600-bps link.
 */
public final class HysteresisQuantiser {
    private final double hysteresisDeg;
    private int angleDeg;

    /**
     * @param hysteresisDeg band kept around the last angle, at least 0.5 (below that it is rounding)
     * @param startDeg      the angle held before the first value
     */
    public HysteresisQuantiser(double hysteresisDeg, int startDeg) {
        if (!(hysteresisDeg >= 0.5)) {
            throw new IllegalArgumentException("hysteresis must be at least 0.5 deg, got " + hysteresisDeg);
        }
        this.hysteresisDeg = hysteresisDeg;
        this.angleDeg = startDeg;
    }

    /** The whole-degree angle for valueDeg. */
    public int quantise(double valueDeg) {
        if (Math.abs(valueDeg - angleDeg) >= hysteresisDeg) {
            angleDeg = (int) Math.round(valueDeg);
        }
        return angleDeg;
    }

    public int angleDeg() {
        return angleDeg;
    }
}
