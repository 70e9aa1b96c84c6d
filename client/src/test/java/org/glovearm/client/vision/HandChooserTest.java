// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.vision;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.glovearm.client.base.TrackingStatus;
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

    @Test
    void pairingScoreAgreesWithTheFitOnRandomPointSets() {
        Random rnd = new Random(11);
        Similarity.PairingScore score = new Similarity.PairingScore(5);
        for (int trial = 0; trial < 500; trial++) {
            int n = 2 + rnd.nextInt(4);
            double[] px = randomCoordinates(rnd, n);
            double[] py = randomCoordinates(rnd, n);
            double[] qx = randomCoordinates(rnd, n);
            double[] qy = randomCoordinates(rnd, n);
            int[] identity = HandChooser.permutations(n)[0];
            int[] order = HandChooser.permutations(n)[rnd.nextInt(HandChooser.permutations(n).length)];
            score.centreTemplate(px, py, identity, n);
            score.centreCandidates(qx, qy, identity, n);
            double rms = score.rmsPx(order);
            Similarity.Fit fit = Similarity.fit(px, py, identity, qx, qy, order, n);
            // The closed form subtracts two sums of ~1e6 px^2: near an exact fit its residual is
            // ~1e-5 px instead of ~1e-14; a residual is only ever compared with others and with a
            // tolerance of at least a pixel.
            assertEquals(fit.rmsPx(), rms, 1e-4);
            assertEquals(fit.transform().scale(), score.scale(), 1e-9);
            assertEquals(fit.transform().angleRad(), score.angleRad(), 1e-9);
        }
    }

    /**
     * The chooser's template search against the plain search it replaced (a transform built and
     * its residual summed for every pairing): the same spots in the same LED order, on hands
     * moved, turned, scaled, jittered, with a finger hidden and with strays of the same size.
     */
    @Test
    void templateSearchPicksWhatAFullFitOfEveryPairingPicks() {
        Random rnd = new Random(5);
        int agreedOk = 0;
        int agreedPartial = 0;
        for (int trial = 0; trial < 300; trial++) {
            List<LedSpot> first = hand(300, 300, 80, 0, 4.5);
            HandChooser chooser = new HandChooser();
            chooser.choose(first);
            List<LedSpot> next = new ArrayList<>();
            for (LedSpot s : hand(300 + 40 * rnd.nextGaussian(), 300 + 40 * rnd.nextGaussian(),
                    80 * (1 + 0.2 * rnd.nextGaussian()), 25 * rnd.nextGaussian(), 4.5)) {
                next.add(new LedSpot(s.xPx() + 2 * rnd.nextGaussian(), s.yPx() + 2 * rnd.nextGaussian(), 4.5));
            }
            if (rnd.nextBoolean()) {
                next.remove(rnd.nextInt(next.size()));
            }
            for (int strays = rnd.nextInt(4); strays > 0; strays--) {
                next.add(rnd.nextInt(next.size() + 1), new LedSpot(200 + 200 * rnd.nextDouble(), 200 + 200 * rnd.nextDouble(), 4.5));
            }
            int[] expectedFive = bruteForce(first, next, 5);
            int[] expectedFour = bruteForce(first, next, 4);
            HandChooser.Choice five = chooser.chooseByTemplate(next);
            chooser = new HandChooser();
            chooser.choose(first);
            HandChooser.Choice four = chooser.chooseFourByTemplate(next);
            assertEquals(expectedFive == null, five == null, "trial " + trial);
            assertEquals(expectedFour == null, four == null, "trial " + trial);
            if (five != null) {
                for (int led = 0; led < 5; led++) {
                    assertEquals(next.get(expectedFive[led]), five.seen().get(led), "trial " + trial);
                }
                agreedOk++;
            }
            if (four != null) {
                assertEquals(expectedFour.length - 1, four.seen().size());
                for (int k = 0; k < 4; k++) {
                    assertEquals(next.get(expectedFour[k + 1]), four.seen().get(k), "trial " + trial);
                }
                assertEquals(expectedFour[0], four.estimatedLed(), "trial " + trial);
                agreedPartial++;
            }
        }
        assertTrue(agreedOk > 50 && agreedPartial > 100, agreedOk + " five, " + agreedPartial + " four");
    }

    /**
     * The reference: every subset of {@code m} spots, every pairing with the template (every
     * template LED hidden in turn when m is 4), a full fit for each; the least residual among
     * plausible fits within the tolerance. Returns the candidate index per template LED (m = 5)
     * or {missing LED, then the candidate of each other LED in order} (m = 4); null for none.
     */
    private static int[] bruteForce(List<LedSpot> template, List<LedSpot> candidates, int m) {
        double[] tx = new double[5];
        double[] ty = new double[5];
        double extentPx = 0;
        for (int i = 0; i < 5; i++) {
            tx[i] = template.get(i).xPx();
            ty[i] = template.get(i).yPx();
            for (int j = 0; j < i; j++) {
                extentPx = Math.max(extentPx, Math.hypot(tx[i] - tx[j], ty[i] - ty[j]));
            }
        }
        double[] qx = new double[candidates.size()];
        double[] qy = new double[candidates.size()];
        for (int i = 0; i < qx.length; i++) {
            qx[i] = candidates.get(i).xPx();
            qy[i] = candidates.get(i).yPx();
        }
        int[] best = null;
        double bestRms = Double.POSITIVE_INFINITY;
        for (int[] subset : HandChooser.subsets(candidates.size(), m)) {
            for (int missing = m == 5 ? -1 : 0; missing < (m == 5 ? 0 : 5); missing++) {
                int[] p = new int[m];
                for (int k = 0, led = 0; led < 5; led++) {
                    if (led != missing) {
                        p[k++] = led;
                    }
                }
                for (int[] perm : HandChooser.permutations(m)) {
                    int[] q = new int[m];
                    for (int k = 0; k < m; k++) {
                        q[k] = subset[perm[k]];
                    }
                    Similarity.Fit fit = Similarity.fit(tx, ty, p, qx, qy, q, m);
                    double scale = fit.transform().scale();
                    boolean plausible = scale <= HandChooser.MAX_SCALE_CHANGE && scale >= 1 / HandChooser.MAX_SCALE_CHANGE
                            && Math.abs(fit.transform().angleRad()) <= HandChooser.MAX_ROLL_CHANGE_RAD;
                    if (plausible && fit.rmsPx() < bestRms) {
                        bestRms = fit.rmsPx();
                        best = new int[5];
                        if (m == 5) {
                            System.arraycopy(q, 0, best, 0, 5);
                        } else {
                            best[0] = missing;
                            System.arraycopy(q, 0, best, 1, 4);
                        }
                    }
                }
            }
        }
        double tolerancePx = HandChooser.RESIDUAL_BASE_PX + HandChooser.RESIDUAL_OF_EXTENT * extentPx;
        return bestRms <= tolerancePx ? best : null;
    }

    private static double[] randomCoordinates(Random rnd, int n) {
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 640 * rnd.nextDouble();
        }
        return v;
    }
}
