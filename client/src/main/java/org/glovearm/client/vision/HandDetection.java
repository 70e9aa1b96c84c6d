// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import java.util.List;
import org.glovearm.client.base.TrackingStatus;

/**
 * What a detector made of one frame: its status, the LED spots it reports and the hand centre and
 * z of Fig. 4 (pixels). {@code leds} are the LEDs the hand was built from (five for OK, the four
 * seen for PARTIAL, whose centre also uses the estimated fifth); for {@link TrackingStatus#LOST}
 * they are the spots seen, possibly none, and the centre fields are NaN.
 */
public record HandDetection(TrackingStatus status, List<LedSpot> leds, double cxPx, double cyPx, double z) {
    /** No hand and no spot. */
    public static HandDetection lost() {
        return new HandDetection(TrackingStatus.LOST, List.of(), Double.NaN, Double.NaN, Double.NaN);
    }

    /** A hand whose centre is that of exactly {@code leds}. */
    public static HandDetection of(TrackingStatus status, List<LedSpot> leds) {
        HandGeometry.HandCentre c = HandGeometry.centreOf(leds);
        return new HandDetection(status, List.copyOf(leds), c.cxPx(), c.cyPx(), c.z());
    }
}
