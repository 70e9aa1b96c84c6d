// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The pure stages: five circles of most similar diameter, Fig. 4's centre and z, the reference. */
class PaperStagesLogicTest {
    @Test
    void chooserKeepsTheFiveOfMostSimilarRadius() {
        List<LedSpot> circles = List.of(new LedSpot(0, 0, 4.0), new LedSpot(10, 0, 9.0), new LedSpot(20, 0, 4.2),
                new LedSpot(30, 0, 3.9), new LedSpot(40, 0, 4.1), new LedSpot(50, 0, 1.0), new LedSpot(60, 0, 4.3));
        List<LedSpot> five = FiveCircleChooser.choose(circles);
        assertEquals(5, five.size());
        assertTrue(five.stream().allMatch(s -> s.radiusPx() >= 3.9 && s.radiusPx() <= 4.3), five.toString());
        assertEquals(2, FiveCircleChooser.choose(circles.subList(0, 2)).size(), "five or fewer are all kept");
    }

    /** The evident reading: centre = min + |max - min| / 2, z = mean(x - cx) - mean(y - cy). */
    @Test
    void handCentreAndZOfFigure4() {
        List<LedSpot> leds = List.of(new LedSpot(100, 200, 3), new LedSpot(140, 150, 3), new LedSpot(170, 140, 3),
                new LedSpot(200, 150, 3), new LedSpot(220, 170, 3));
        HandGeometry.HandCentre c = HandGeometry.centreOf(leds);
        assertEquals(160, c.cxPx(), 1e-12);
        assertEquals(170, c.cyPx(), 1e-12);
        double meanX = (100 + 140 + 170 + 200 + 220) / 5.0;
        double meanY = (200 + 150 + 140 + 150 + 170) / 5.0;
        assertEquals((meanX - 160) - (meanY - 170), c.z(), 1e-12);
        // A position, unlike the literal formula sqrt((max - min)^2) / 2 (a half-width, the same
        // wherever the hand is): moving every LED by (d, e) moves the centre by (d, e) and keeps z.
        HandGeometry.HandCentre moved = HandGeometry.centreOf(leds.stream()
                .map(s -> new LedSpot(s.xPx() + 37.5, s.yPx() - 12.25, s.radiusPx())).toList());
        assertEquals(c.cxPx() + 37.5, moved.cxPx(), 1e-12);
        assertEquals(c.cyPx() - 12.25, moved.cyPx(), 1e-12);
        assertEquals(c.z(), moved.z(), 1e-12);
        assertThrows(IllegalArgumentException.class, () -> HandGeometry.centreOf(List.of()));
    }

    @Test
    void firstCentreIsTheReferenceUntilRecentred() {
        ReferenceTracker ref = new ReferenceTracker();
        assertFalse(ref.hasReference());
        assertArrayEquals(new double[] {0, 0, 0}, ref.displacement(100, 50, 3), 1e-12);
        assertArrayEquals(new double[] {5, -2, 1}, ref.displacement(105, 48, 4), 1e-12);
        ref.recentre();
        assertArrayEquals(new double[] {0, 0, 0}, ref.displacement(105, 48, 4), 1e-12);
    }
}
