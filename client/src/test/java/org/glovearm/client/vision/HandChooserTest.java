package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.control.TrackingStatus;
import org.junit.jupiter.api.Test;

/** The choice of the glove's LEDs and the missing-LED policy, on spot lists (pure logic). */
class HandChooserTest {
    /** An open hand, fingertips as offsets from the palm in units of its span (thumb..little). */
    private static final double[] OX = {-0.95, -0.42, 0.0, 0.38, 0.72};
    private static final double[] OY = {-0.18, -0.88, -1.0, -0.90, -0.66};

    private static List<LedSpot> hand(double cx, double cy, double span, double rollDeg, double radius) {
        double c = Math.cos(Math.toRadians(rollDeg));
        double s = Math.sin(Math.toRadians(rollDeg));
        List<LedSpot> leds = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            double ox = OX[i] * span;
            double oy = OY[i] * span;
            leds.add(new LedSpot(cx + c * ox - s * oy, cy + s * ox + c * oy, radius));
        }
        return leds;
    }

    @Test
    void similarityFitRecoversAKnownTransform() {
        double[] px = {0, 10, 0, 5};
        double[] py = {0, 0, 10, 5};
        double a = Math.toRadians(20);
        double scale = 1.3;
        double[] qx = new double[4];
        double[] qy = new double[4];
        for (int i = 0; i < 4; i++) {
            qx[i] = scale * (Math.cos(a) * px[i] - Math.sin(a) * py[i]) + 7;
            qy[i] = scale * (Math.sin(a) * px[i] + Math.cos(a) * py[i]) - 3;
        }
        int[] idx = {0, 1, 2, 3};
        Similarity.Fit fit = Similarity.fit(px, py, idx, qx, qy, idx, 4);
        assertEquals(scale, fit.transform().scale(), 1e-9);
        assertEquals(a, fit.transform().angleRad(), 1e-9);
        assertEquals(0, fit.rmsPx(), 1e-9);
        Similarity.Fit degenerate = Similarity.fit(new double[] {1, 1}, new double[] {2, 2}, new int[] {0, 1},
                new double[] {3, 3}, new double[] {4, 4}, new int[] {0, 1}, 2);
        assertFalse(Double.isNaN(degenerate.rmsPx()), "coincident points give a number, not NaN");
    }

    @Test
    void firstSightIgnoresAStraySpotOfAnotherSizeFarFromTheHand() {
        List<LedSpot> spots = new ArrayList<>(hand(300, 300, 80, 0, 4.5));
        spots.add(2, new LedSpot(90, 60, 6.1));
        HandChooser.Choice c = new HandChooser().choose(spots);
        assertEquals(TrackingStatus.OK, c.status());
        assertFalse(c.seen().contains(spots.get(2)), "the stray spot is not a fingertip");
    }

    @Test
    void withATemplateAStrayOfTheSameSizeNearTheHandIsRejected() {
        HandChooser chooser = new HandChooser();
        chooser.choose(hand(300, 300, 80, 0, 4.5));
        List<LedSpot> next = new ArrayList<>(hand(310, 296, 82, 5, 4.5));
        LedSpot stray = new LedSpot(250, 330, 4.5);
        next.add(0, stray);
        HandChooser.Choice c = chooser.choose(next);
        assertEquals(TrackingStatus.OK, c.status());
        assertFalse(c.seen().contains(stray));
    }

    @Test
    void fourVisibleAreCompletedFromTheLastPose() {
        HandChooser chooser = new HandChooser();
        chooser.choose(hand(300, 300, 80, 0, 4.5));
        List<LedSpot> moved = hand(340, 280, 88, 12, 4.5);
        List<LedSpot> seen = new ArrayList<>(moved);
        seen.remove(0); // the thumb is hidden
        HandChooser.Choice c = chooser.choose(seen);
        assertEquals(TrackingStatus.PARTIAL, c.status());
        assertEquals(4, c.seen().size());
        int est = c.estimatedLed();
        assertTrue(est >= 0);
        assertEquals(moved.get(0).xPx(), c.ledsX()[est], 1e-6);
        assertEquals(moved.get(0).yPx(), c.ledsY()[est], 1e-6);
    }

    @Test
    void fourWithoutAnyLastPoseAreNoHand() {
        List<LedSpot> four = hand(300, 300, 80, 0, 4.5).subList(0, 4);
        HandChooser.Choice c = new HandChooser().choose(four);
        assertEquals(TrackingStatus.LOST, c.status());
        assertEquals(4, c.seen().size(), "the spots are still reported");
        assertNull(c.ledsX());
    }

    @Test
    void threeSpotsAreNeverAHand() {
        HandChooser chooser = new HandChooser();
        chooser.choose(hand(300, 300, 80, 0, 4.5));
        HandChooser.Choice c = chooser.choose(hand(300, 300, 80, 0, 4.5).subList(1, 4));
        assertEquals(TrackingStatus.LOST, c.status());
        assertEquals(3, c.seen().size());
    }

    @Test
    void aJumpNoHandCanMakeIsNotTakenForTheLastPose() {
        HandChooser chooser = new HandChooser();
        chooser.choose(hand(300, 300, 80, 0, 4.5));
        assertNull(chooser.chooseByTemplate(hand(300, 300, 200, 0, 4.5)), "2.5x the size between frames");
        assertNull(chooser.chooseByTemplate(hand(300, 300, 80, 120, 4.5)), "rolled 120 degrees between frames");
        assertEquals(TrackingStatus.OK, chooser.chooseByTemplate(hand(420, 250, 90, 20, 4.5)).status());
    }

    @Test
    void spotsOfVeryDifferentSizesAreNotOneGlove() {
        List<LedSpot> spots = hand(300, 300, 80, 0, 4.5);
        spots.set(3, new LedSpot(spots.get(3).xPx(), spots.get(3).yPx(), 12));
        assertEquals(TrackingStatus.LOST, new HandChooser().choose(spots).status());
    }

    @Test
    void subsetsAndPermutationsAreComplete() {
        assertEquals(126, HandChooser.subsets(9, 5).size());
        assertEquals(0, HandChooser.subsets(3, 5).size());
        assertEquals(120, HandChooser.permutations(5).length);
    }
}
