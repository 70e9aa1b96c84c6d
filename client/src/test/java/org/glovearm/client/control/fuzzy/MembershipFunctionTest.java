// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class MembershipFunctionTest {
    private static final double EPS = 1e-12;

    @Test
    void triangleRisesPeaksAndFalls() {
        MembershipFunction t = MembershipFunction.triangle(0, 2, 6);
        assertEquals(0, t.degree(-1), EPS);
        assertEquals(0, t.degree(0), EPS);
        assertEquals(0.5, t.degree(1), EPS);
        assertEquals(1, t.degree(2), EPS);
        assertEquals(0.25, t.degree(5), EPS);
        assertEquals(0, t.degree(6), EPS);
        assertEquals(0, t.degree(100), EPS);
    }

    @Test
    void trapezoidHasAFlatTop() {
        MembershipFunction t = MembershipFunction.trapezoid(-1, 0, 1, 3);
        assertEquals(0.5, t.degree(-0.5), EPS);
        assertEquals(1, t.degree(0.3), EPS);
        assertEquals(0.5, t.degree(2), EPS);
        assertEquals(0, t.degree(3.5), EPS);
    }

    @Test
    void shouldersStayAtOneBeyondTheirEnd() {
        MembershipFunction left = MembershipFunction.leftShoulder(1, 2);
        MembershipFunction right = MembershipFunction.rightShoulder(1, 2);
        assertEquals(1, left.degree(-50), EPS);
        assertEquals(0.25, left.degree(1.75), EPS);
        assertEquals(0, left.degree(9), EPS);
        assertEquals(0, right.degree(-50), EPS);
        assertEquals(0.75, right.degree(1.75), EPS);
        assertEquals(1, right.degree(9), EPS);
    }

    @Test
    void verticalEdgeTakesTheUpperDegree() {
        MembershipFunction step = MembershipFunction.trapezoid(0, 0, 1, 2);
        assertEquals(1, step.degree(0), EPS);
        assertEquals(0, step.degree(-0.1), EPS);
        assertEquals(1, step.degree(0.1), EPS);
        assertEquals(0.5, step.degree(1.5), EPS);
        MembershipFunction drop = MembershipFunction.points(new double[] {0, 1, 1, 2}, new double[] {0.2, 0.2, 0.9, 0.9});
        assertEquals(0.9, drop.degree(1), EPS);
        assertEquals(0.2, drop.degree(0.999), EPS);
    }

    @Test
    void badShapesAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> MembershipFunction.triangle(2, 1, 3));
        assertThrows(IllegalArgumentException.class, () -> MembershipFunction.trapezoid(0, 1, Double.NaN, 3));
        assertThrows(IllegalArgumentException.class,
                () -> MembershipFunction.points(new double[] {0, 1}, new double[] {0, 1.5}));
        assertThrows(IllegalArgumentException.class,
                () -> MembershipFunction.points(new double[] {1, 0}, new double[] {0, 1}));
        assertThrows(IllegalArgumentException.class,
                () -> MembershipFunction.points(new double[] {0, Double.POSITIVE_INFINITY}, new double[] {0, 1}));
        assertThrows(IllegalArgumentException.class, () -> MembershipFunction.points(new double[0], new double[0]));
    }
}
