// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import org.glovearm.client.base.TrackingStatus;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

class CartesianMappingTest {
    private final TwoLinkIk ik = TwoLinkIk.markTwo();

    @Test
    void forwardOfInverseIsThePointWithinAMillimetreOverTheReachableWorkspace() {
        int checked = 0;
        for (double reach = -60; reach <= 60; reach += 0.5) {
            for (double height = -60; height <= 60; height += 0.5) {
                if (!ik.reachable(reach, height)) {
                    continue;
                }
                TwoLinkIk.Joints j = ik.inverse(reach, height);
                assertTrue(j.shoulderRad() >= 0 && j.shoulderRad() <= Math.PI, "shoulder out of its limits");
                assertTrue(j.elbowRad() >= -Math.PI && j.elbowRad() <= 0, "elbow out of its limits");
                double[] p = ik.forward(j.shoulderRad(), j.elbowRad());
                assertEquals(0, Math.hypot(p[0] - reach, p[1] - height), 0.1, "at " + reach + ", " + height);
                checked++;
            }
        }
        assertTrue(checked > 15_000, checked + " points");
        // And in 3-D through the servo angles, over the front of the workspace.
        CartesianMapping m = CartesianMapping.markTwo();
        double[] servo = new double[3];
        for (double lateral = -55; lateral <= 55; lateral += 5) {
            for (double forward = 0; forward <= 55; forward += 5) {
                for (double up = -55; up <= 55; up += 5) {
                    if (!ik.reachable(Math.hypot(lateral, forward), up)) {
                        continue;
                    }
                    m.servoDeg(lateral, forward, up, servo);
                    for (double deg : servo) {
                        assertTrue(deg >= 0 && deg <= 180, "servo angle " + deg);
                    }
                    double[] c = m.claw(servo[0], servo[1], servo[2]);
                    assertEquals(0, Math.sqrt(sq(c[0] - lateral) + sq(c[1] - forward) + sq(c[2] - up)), 0.1);
                }
            }
        }
    }

    @Test
    void theCentreCommandIsTheHomePointAndZeroDisplacementSendsIt() {
        CartesianMapping m = CartesianMapping.markTwo();
        double[] c = m.claw(90, 90, 90);
        assertEquals(0, c[0], 1e-9);
        assertEquals(20, c[1], 1e-9);
        assertEquals(40, c[2], 1e-9);
        double[] servo = new double[3];
        m.targetsDeg(0, 0, 0, servo);
        assertEquals(90, servo[0], 1e-9);
        assertEquals(90, servo[1], 1e-9);
        assertEquals(90, servo[2], 1e-9);
        // Raising the hand (image y up) raises the claw; moving it right turns the base right.
        m.targetsDeg(0.1, -0.1, 0, servo);
        double[] moved = m.claw(servo[0], servo[1], servo[2]);
        assertTrue(moved[2] > 40 && moved[0] > 0 && servo[0] > 90);
    }

    @Test
    void anUnreachablePointGoesToTheNearestReachableOne() {
        for (double angle = -Math.PI; angle < Math.PI; angle += 0.13) {
            for (double radius : new double[] {0.5, 10, 19, 61, 80, 200}) {
                double x = radius * Math.cos(angle);
                double y = radius * Math.sin(angle);
                TwoLinkIk.Joints j = ik.inverse(x, y);
                double[] p = ik.forward(j.shoulderRad(), j.elbowRad());
                double found = Math.hypot(p[0] - x, p[1] - y);
                // No reachable point on a fine grid of the joints is nearer.
                double best = Double.POSITIVE_INFINITY;
                for (double s = 0; s <= Math.PI + 1e-9; s += Math.PI / 240) {
                    for (double e = -Math.PI; e <= 1e-9; e += Math.PI / 240) {
                        double[] q = ik.forward(s, e);
                        best = Math.min(best, Math.hypot(q[0] - x, q[1] - y));
                    }
                }
                assertTrue(found <= best + 1e-6, "at " + x + ", " + y + ": " + found + " > " + best);
            }
        }
    }

    @Test
    void aStraightHandPathGivesAStraightClawPathWithinFiveMillimetres() {
        // Through the whole controller, filters and rate limiter included, at a hand's pace:
        // 0.15 frame heights a second right, up and toward the camera for 2 s.
        FuzzyArmController c = FuzzyArmController.cartesian(CartesianMapping.markTwo(), ControllerTuning.defaults());
        CartesianMapping m = CartesianMapping.markTwo();
        double[] from = m.target(-0.15, 0.1, -0.05);
        double[] to = m.target(0.15, -0.1, 0.05);
        double worstCm = 0;
        for (int k = 0; k <= 120; k++) {
            double s = Math.min(1, Math.max(0, (k - 30) / 60.0));
            c.update(new HandSample(k * 33L, TrackingStatus.OK, -0.15 + 0.3 * s, 0.1 - 0.2 * s, -0.05 + 0.1 * s));
            if (k < 20) {
                continue; // the ramp from the centre to the start of the path
            }
            double[] a = c.smoothedAnglesDeg();
            worstCm = Math.max(worstCm, distanceToSegment(m.claw(a[0], a[1], a[2]), from, to));
        }
        assertTrue(worstCm <= 0.5, "claw left the straight path by " + worstCm + " cm");
        double[] a = c.smoothedAnglesDeg();
        double[] end = m.claw(a[0], a[1], a[2]);
        assertEquals(0, Math.sqrt(sq(end[0] - to[0]) + sq(end[1] - to[1]) + sq(end[2] - to[2])), 0.5);
    }

    @Test
    void aPathThroughAnUnreachablePointIsContinuous() {
        // Out past the arm's reach (60 cm) and back, through the hole round the shoulder (nearer
        // than 20 cm), and from side to side below it. A jump would stay as the path is sampled
        // finer; a continuous path's largest step shrinks (at the folded elbow, as the square root
        // of the step: the arm's own singularity).
        for (double[][] path : new double[][][] {{{-20, 30, 50}, {30, 50, 40}}, {{5, 0, 40}, {5, 5, -30}},
                {{-50, 10, 0}, {50, 10, 0}}}) {
            double[] coarse = largestSteps(path, 2000);
            double[] fine = largestSteps(path, 8000);
            assertTrue(coarse[0] < 3 && coarse[1] < 1, "coarse steps " + coarse[0] + " deg, " + coarse[1] + " cm");
            assertTrue(fine[0] <= 0.75 * coarse[0] + 0.05, "servo step " + coarse[0] + " -> " + fine[0] + " deg");
            assertTrue(fine[1] <= 0.75 * coarse[1] + 0.01, "claw step " + coarse[1] + " -> " + fine[1] + " cm");
        }
    }

    /** The largest change of a servo angle (deg) and of the claw's place (cm) between samples of the path. */
    private static double[] largestSteps(double[][] path, int samples) {
        CartesianMapping m = CartesianMapping.markTwo();
        double[] servo = new double[3];
        double[] last = null;
        double[] lastClaw = null;
        double servoStep = 0;
        double clawStep = 0;
        for (int k = 0; k <= samples; k++) {
            double s = k / (double) samples;
            double[] p = new double[3];
            for (int i = 0; i < 3; i++) {
                p[i] = path[0][i] + (path[1][i] - path[0][i]) * s;
            }
            m.servoDeg(p[0], p[1], p[2], servo);
            double[] claw = m.claw(servo[0], servo[1], servo[2]);
            if (last != null) {
                for (int i = 0; i < 3; i++) {
                    servoStep = Math.max(servoStep, Math.abs(servo[i] - last[i]));
                }
                clawStep = Math.max(clawStep, Math.sqrt(sq(claw[0] - lastClaw[0]) + sq(claw[1] - lastClaw[1])
                        + sq(claw[2] - lastClaw[2])));
            }
            last = servo.clone();
            lastClaw = claw;
        }
        return new double[] {servoStep, clawStep};
    }

    @Test
    void theControllerStartsAtTheCentreInCartesianModeToo() {
        FuzzyArmController c = FuzzyArmController.cartesian(CartesianMapping.markTwo(), ControllerTuning.defaults());
        assertEquals(Optional.of(ArmCommand.CENTRE), c.update(new HandSample(0, TrackingStatus.OK, 0, 0, 0)));
    }

    private static double distanceToSegment(double[] p, double[] a, double[] b) {
        double[] ab = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2])
                / (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
        t = Math.max(0, Math.min(1, t));
        return Math.sqrt(sq(p[0] - a[0] - t * ab[0]) + sq(p[1] - a[1] - t * ab[1]) + sq(p[2] - a[2] - t * ab[2]));
    }

    private static double sq(double v) {
        return v * v;
    }
}
