package org.glovearm.client.control;

import org.glovearm.client.base.TrackingStatus;

/**
 * One frame's hand measurement as the controller sees it: the hand centre's displacement from the
 * reference, normalised by the frame height so one pixel weighs the same on both axes and the same
 * rules work at every resolution. Image axes: x to the right, y downwards.
 *
 * @param tMs     capture time of the frame, milliseconds on the injected clock
 * @param status  tracking quality; for {@link TrackingStatus#LOST} the other fields are 0
 * @param dxNorm  (cx - reference cx) / frame height
 * @param dyNorm  (cy - reference cy) / frame height
 * @param zNorm   the paper's z term (docs/vision.md) / frame height
 */
public record HandSample(long tMs, TrackingStatus status, double dxNorm, double dyNorm, double zNorm) {
    /** A frame without a hand. */
    public static HandSample lost(long tMs) {
        return new HandSample(tMs, TrackingStatus.LOST, 0, 0, 0);
    }
}
