// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * The map inside {@link FuzzyArmController}, between the smoothing stage and the rate limiter:
 * the smoothed hand displacement to the three joints' target angles. The paper's per-axis map
 * (the fuzzy rules, {@code --mapping joint}) or the claw's position ({@link CartesianMapping},
 * {@code --mapping cartesian}). Pure logic.
 */
interface JointMap {
    /**
     * Writes the base, shoulder and elbow targets (degrees, continuous) for one frame's smoothed
     * inputs (frame heights); NaN for an axis that should hold its last target.
     */
    void targetsDeg(double dxNorm, double dyNorm, double zNorm, double[] targetsDeg);
}
