// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

class CentroidTest {
    private static LinguisticVariable output(double min, double max, MembershipFunction... terms) {
        Map<String, MembershipFunction> named = new LinkedHashMap<>();
        for (int i = 0; i < terms.length; i++) {
            named.put("t" + i, terms[i]);
        }
        return new LinguisticVariable("out", min, max, named);
    }

    @Test
    void clippedSymmetricTriangleCentresOnItsPeak() {
        Centroid c = new Centroid(output(-45, 225, MembershipFunction.triangle(-45, 0, 45)));
        assertEquals(0, c.of(new double[] {0.3}), 1e-12);
        assertEquals(0, c.of(new double[] {1}), 1e-12);
    }

    @Test
    void shoulderCutByTheUniverseIsIntegratedOnlyInside() {
        // 1 from 0 to 10 inside a universe 0..10: a rectangle, centroid 5.
        Centroid c = new Centroid(output(0, 10, MembershipFunction.leftShoulder(20, 30)));
        assertEquals(5, c.of(new double[] {0.7}), 1e-12);
    }

    @Test
    void twoOverlappingTermsMatchAHandWorkedCase() {
        // Left triangle 0..2..4 clipped at 1, right triangle 2..4..6 clipped at 1: symmetric about 3.
        Centroid c = new Centroid(output(0, 6, MembershipFunction.triangle(0, 2, 4), MembershipFunction.triangle(2, 4, 6)));
        assertEquals(3, c.of(new double[] {1, 1}), 1e-12);
        // Only the left one, clipped at 0.5: trapezoid 0..1..3..4 of heights 0,.5,.5,0: centroid 2.
        assertEquals(2, c.of(new double[] {0.5, 0}), 1e-12);
    }

    @Test
    void verticalEdgesInsideTheUniverseAreIntegratedFromTheRightSide() {
        // 0 until 2, then a rectangle of height 1 from 2 to 4 (vertical edges at both ends).
        Centroid c = new Centroid(output(0, 10, MembershipFunction.trapezoid(2, 2, 4, 4)));
        assertEquals(3, c.of(new double[] {0.5}), 1e-12);
        // A step down inside the support: 1 on 0..1, 0.5 on 1..3 -> moment 0.5 + 2, area 2.
        Centroid step = new Centroid(output(0, 3,
                MembershipFunction.points(new double[] {0, 1, 1, 3}, new double[] {1, 1, 0.5, 0.5})));
        assertEquals(2.5 / 2, step.of(new double[] {1}), 1e-12);
    }

    @Test
    void noActivationIsNoResultNotADefault() {
        Centroid c = new Centroid(output(0, 6, MembershipFunction.triangle(0, 2, 4)));
        assertTrue(Double.isNaN(c.of(new double[] {0})));
        // A term that lies wholly outside the universe has no area there either.
        Centroid outside = new Centroid(output(0, 6, MembershipFunction.triangle(10, 12, 14)));
        assertTrue(Double.isNaN(outside.of(new double[] {1})));
    }

    @Test
    void exactCentroidAgreesWithFineNumericalIntegrationOnRandomCases() {
        Random random = new Random(42);
        for (int trial = 0; trial < 300; trial++) {
            MembershipFunction[] terms = new MembershipFunction[1 + random.nextInt(4)];
            for (int t = 0; t < terms.length; t++) {
                double a = -20 + 120 * random.nextDouble();
                double b = a + 40 * random.nextDouble();
                double d = b + 40 * random.nextDouble();
                double e = d + 40 * random.nextDouble();
                terms[t] = random.nextBoolean() ? MembershipFunction.triangle(a, b, d) : MembershipFunction.trapezoid(a, b, d, e);
            }
            LinguisticVariable out = output(0, 100, terms);
            double[] activation = new double[terms.length];
            for (int t = 0; t < terms.length; t++) {
                activation[t] = random.nextDouble();
            }
            double exact = new Centroid(out).of(activation);
            double sampled = sampledCentroid(out, activation, 200_000);
            if (Double.isNaN(sampled)) {
                assertTrue(Double.isNaN(exact), "trial " + trial);
            } else {
                assertEquals(sampled, exact, 1e-4, "trial " + trial);
            }
        }
    }

    private static double sampledCentroid(LinguisticVariable out, double[] activation, int steps) {
        double area = 0;
        double moment = 0;
        double width = (out.max() - out.min()) / steps;
        for (int i = 0; i < steps; i++) {
            double x = out.min() + (i + 0.5) * width;
            double y = 0;
            for (int t = 0; t < activation.length; t++) {
                y = Math.max(y, Math.min(activation[t], out.term(t).degree(x)));
            }
            area += y;
            moment += x * y;
        }
        return area > 1e-9 ? moment / area : Double.NaN;
    }
}
