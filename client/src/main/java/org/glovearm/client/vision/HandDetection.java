package org.glovearm.client.vision;

import java.util.List;
import org.glovearm.client.control.TrackingStatus;

/**
 * What a detector made of one frame. For {@link TrackingStatus#LOST} the LED list is empty and the
 * centre fields are NaN.
 */
public record HandDetection(TrackingStatus status, List<LedSpot> leds, double cxPx, double cyPx, double z) {
    public static HandDetection lost() {
        return new HandDetection(TrackingStatus.LOST, List.of(), Double.NaN, Double.NaN, Double.NaN);
    }

    public static HandDetection of(TrackingStatus status, List<LedSpot> leds) {
        HandGeometry.HandCentre c = HandGeometry.centreOf(leds);
        return new HandDetection(status, List.copyOf(leds), c.cxPx(), c.cyPx(), c.z());
    }
}
