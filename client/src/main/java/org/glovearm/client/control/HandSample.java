// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import org.glovearm.client.base.TrackingStatus;

/**
 * One frame's hand measurement as the controller sees it: the hand centre's displacement from the
 * reference, normalised by the frame height so one pixel weighs the same on both axes and the same
 * rules work at every resolution, and (when measured) the hand's roll and grip. Image axes: x to
 * the right, y downwards.
 *
 * @param tMs     capture time of the frame, milliseconds on the injected clock
 * @param status  tracking quality; for {@link TrackingStatus#LOST} the other fields are 0 (NaN
 *                for roll and grip)
 * @param dxNorm  (cx - reference cx) / frame height
 * @param dyNorm  (cy - reference cy) / frame height
 * @param zNorm   the paper's z term (docs/vision.md) / frame height
 * @param rollDeg the hand's roll from the reference (vision's RollAndGrip), NaN when not measured
 * @param grip    the hand's grip from the reference, 1 as at the reference, NaN when not measured
 */
public record HandSample(long tMs, TrackingStatus status, double dxNorm, double dyNorm, double zNorm,
        double rollDeg, double grip) {
    /** The paper's sample: the centre's displacement and z only. */
    public HandSample(long tMs, TrackingStatus status, double dxNorm, double dyNorm, double zNorm) {
        this(tMs, status, dxNorm, dyNorm, zNorm, Double.NaN, Double.NaN);
    }

    /** A frame without a hand. */
    public static HandSample lost(long tMs) {
        return new HandSample(tMs, TrackingStatus.LOST, 0, 0, 0);
    }
}
