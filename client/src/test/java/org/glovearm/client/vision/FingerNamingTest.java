// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.sim.video.GloveModel;
import org.glovearm.sim.video.HandPose;
import org.junit.jupiter.api.Test;

class FingerNamingTest {
    /** The simulator's glove at a pose, LEDs listed in {@code order} (order[k] = finger of LED k). */
    private static double[][] glove(HandPose pose, int[] order) {
        double[] x = new double[5];
        double[] y = new double[5];
        GloveModel.ledCentres(pose, x, y);
        double[][] out = new double[2][5];
        for (int k = 0; k < 5; k++) {
            out[0][k] = x[order[k]];
            out[1][k] = y[order[k]];
        }
        return out;
    }

    private static HandDetection detection(double[][] leds, int skip) {
        List<LedSpot> spots = new ArrayList<>();
        for (int k = 0; k < 5; k++) {
            if (k != skip) {
                spots.add(new LedSpot(leds[0][k], leds[1][k], 2));
            }
        }
        List<LedSpot> all = new ArrayList<>();
        for (int k = 0; k < 5; k++) {
            all.add(new LedSpot(leds[0][k], leds[1][k], 2));
        }
        HandGeometry.HandCentre c = HandGeometry.centreOf(all);
        return new HandDetection(skip < 0 ? TrackingStatus.OK : TrackingStatus.PARTIAL, spots, c.cxPx(), c.cyPx(),
                c.z());
    }

    @Test
    void theArcNamesTheFingersAtAnyRollSizeAndListingOrder() {
        int[] order = {3, 0, 4, 1, 2}; // LED 0 is the ring finger, LED 1 the thumb, ...
        for (int rollDeg = -180; rollDeg < 180; rollDeg += 15) {
            for (double span : new double[] {12, 40, 150}) {
                double[][] g = glove(new HandPose(300, 200, span, Math.toRadians(rollDeg)), order);
                int[] led = FingerNaming.byArc(g[0], g[1]);
                for (int finger = 0; finger < 5; finger++) {
                    assertEquals(finger, order[led[finger]], "roll " + rollDeg + " span " + span);
                }
            }
        }
    }

    @Test
    void theArcRuleNeedsFiveLeds() {
        assertThrows(IllegalArgumentException.class, () -> FingerNaming.byArc(new double[4], new double[4]));
    }

    @Test
    void aDeepPinchFoolsTheArcButTrackingKeepsTheNames() {
        int[] order = {0, 1, 2, 3, 4};
        double[][] open = glove(new HandPose(300, 200, 50, 0.2), order);
        double[][] pinched = glove(new HandPose(300, 200, 50, 0.2, 0.8, 0), order);
        // At grip 0.2 the thumb's gap is the smaller end gap: the arc alone would swap thumb and little.
        assertEquals(4, FingerNaming.byArc(pinched[0], pinched[1])[FingerNaming.THUMB]);
        RollGripTracker tracker = new RollGripTracker();
        tracker.measure(detection(open, -1));
        RollAndGrip last = null;
        for (int step = 1; step <= 16; step++) {
            double[][] g = glove(new HandPose(300 + step, 200, 50, 0.2, 0.05 * step, 0), order);
            last = tracker.measure(detection(g, -1));
        }
        double ratio = Math.hypot(pinched[0][0] - pinched[0][1], pinched[1][0] - pinched[1][1])
                / Math.hypot(pinched[0][4] - pinched[0][1], pinched[1][4] - pinched[1][1]);
        double openRatio = Math.hypot(open[0][0] - open[0][1], open[1][0] - open[1][1])
                / Math.hypot(open[0][4] - open[0][1], open[1][4] - open[1][1]);
        assertEquals(ratio / openRatio, last.grip(), 1e-9);
        assertEquals(0, last.rollDeg(), 1e-9);
    }

    @Test
    void trackingRefusesALedThatMovedMoreThanAThirdOfTheSmallestGap() {
        int[] order = {0, 1, 2, 3, 4};
        double[][] g = glove(new HandPose(300, 200, 50, 0), order);
        double cx = 300;
        double cy = 200;
        double gap = FingerNaming.smallestGap(g[0], g[1]);
        double[] x = g[0].clone();
        x[2] += 0.3 * gap;
        int[] kept = FingerNaming.byTracking(g[0], g[1], cx, cy, x, g[1].clone(), cx, cy);
        assertArrayEquals(new int[] {0, 1, 2, 3, 4}, kept);
        x[2] += 0.1 * gap;
        assertNull(FingerNaming.byTracking(g[0], g[1], cx, cy, x, g[1].clone(), cx, cy));
        assertThrows(IllegalArgumentException.class,
                () -> FingerNaming.byTracking(g[0], g[1], cx, cy, new double[3], new double[3], cx, cy));
    }

    @Test
    void aHiddenMiddleFingerKeepsRollAndGripAHiddenThumbLosesThem() {
        int[] order = {0, 1, 2, 3, 4};
        RollGripTracker tracker = new RollGripTracker();
        assertTrue(tracker.measure(detection(glove(new HandPose(300, 200, 50, 0), order), -1)).known());
        RollAndGrip rolled = tracker.measure(detection(glove(new HandPose(302, 200, 50, Math.toRadians(4)), order), 2));
        assertEquals(4, rolled.rollDeg(), 1e-9);
        assertEquals(1, rolled.grip(), 1e-9);
        assertEquals(RollAndGrip.UNKNOWN, tracker.measure(detection(glove(new HandPose(304, 200, 50, 0), order), 0)));
        // Back to five: the names were carried through, the roll is from the reference.
        RollAndGrip back = tracker.measure(detection(glove(new HandPose(306, 200, 50, Math.toRadians(-3)), order), -1));
        assertEquals(-3, back.rollDeg(), 1e-9);
    }

    @Test
    void rollWrapsToTheHalfOpenInterval() {
        assertEquals(180, RollGripTracker.wrapDeg(-180), 0);
        assertEquals(180, RollGripTracker.wrapDeg(180), 0);
        assertEquals(-170, RollGripTracker.wrapDeg(190), 1e-12);
        assertEquals(10, RollGripTracker.wrapDeg(-350), 1e-12);
    }

    @Test
    void noReferenceFromAPartialHandAndNothingFromALostOne() {
        RollGripTracker tracker = new RollGripTracker();
        double[][] g = glove(new HandPose(300, 200, 50, 0), new int[] {0, 1, 2, 3, 4});
        assertEquals(RollAndGrip.UNKNOWN, tracker.measure(detection(g, 3)));
        assertEquals(RollAndGrip.UNKNOWN, tracker.measure(HandDetection.lost()));
        assertTrue(!tracker.hasReference());
        assertTrue(tracker.measure(detection(g, -1)).known());
        tracker.recentre();
        assertTrue(!tracker.hasReference());
    }
}
