// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * {@code --mapping cartesian}: the hand's displacement moves the claw in the arm's own frame, so
 * raising the hand raises the claw (docs/cartesian.md, with a drawing). Base yaw plus the closed
 * form two-link inverse kinematics of {@link TwoLinkIk} on the Mark II's arms. Pure arithmetic.
 *
 * <p>The arm's frame, centimetres from the shoulder pivot (on the base's axis): {@code lateral}
 * to the right as the camera sees the hand, {@code forward} along the base's heading at 90
 * degrees, {@code up}. The servo angles (an assumption about how the servos are mounted, the
 * paper gives none): base {@code 90 + yaw}, yaw positive to the right; shoulder = the lower arm's
 * elevation (0 forward horizontal, 90 upright); elbow = 180 plus the upper arm's turn from the
 * lower arm's line (180 straight, 90 a right angle). {@link org.glovearm.protocol.ArmCommand#CENTRE}
 * (90, 90, 90) puts the claw at the home point, 20 cm forward and 40 cm up.
 *
 * <p>The reference hand is the home point; the hand's displacement moves the claw from there:
 * {@code lateral = dxNorm * LATERAL_CM_PER_NORM}, {@code up = -dyNorm * UP_CM_PER_NORM} (image y
 * grows downwards), {@code forward = zNorm * FORWARD_CM_PER_NORM} (the paper's z term, the only
 * depth cue of one camera). A point out of reach goes to the nearest reachable point in its
 * vertical plane through the base's axis; a point behind the base (which turns 0..180 only) to
 * the nearest in front of it.
 */
public final class CartesianMapping implements JointMap {
    /** Claw travel per frame height of hand travel, sideways and up: the whole frame spans the reach. */
    public static final double LATERAL_CM_PER_NORM = 60;
    public static final double UP_CM_PER_NORM = 60;
    /** Forward travel per unit of zNorm (z moves by ~0.2 frame heights between near and far). */
    public static final double FORWARD_CM_PER_NORM = 100;

    private final TwoLinkIk ik;
    private final double homeForwardCm;
    private final double homeUpCm;
    /** The yaw held while the claw is on the base's axis, where any yaw is right. */
    private double lastYawRad;

    public CartesianMapping(TwoLinkIk ik) {
        this.ik = ik;
        double[] home = ik.forward(Math.PI / 2, -Math.PI / 2);
        this.homeForwardCm = home[0];
        this.homeUpCm = home[1];
    }

    /** The Mark II's. */
    public static CartesianMapping markTwo() {
        return new CartesianMapping(TwoLinkIk.markTwo());
    }

    @Override
    public void targetsDeg(double dxNorm, double dyNorm, double zNorm, double[] targetsDeg) {
        servoDeg(dxNorm * LATERAL_CM_PER_NORM, homeForwardCm + zNorm * FORWARD_CM_PER_NORM,
                homeUpCm - dyNorm * UP_CM_PER_NORM, targetsDeg);
    }

    /** Base, shoulder and elbow servo angles (degrees, continuous) putting the claw at the point, or nearest it. */
    public void servoDeg(double lateralCm, double forwardCm, double upCm, double[] servoDeg) {
        double front = Math.max(0, forwardCm);
        double reachCm = Math.hypot(lateralCm, front);
        double yawRad = reachCm > 1e-9 ? Math.atan2(lateralCm, front) : lastYawRad;
        lastYawRad = yawRad;
        TwoLinkIk.Joints j = ik.inverse(reachCm, upCm);
        servoDeg[0] = 90 + Math.toDegrees(yawRad);
        servoDeg[1] = Math.toDegrees(j.shoulderRad());
        servoDeg[2] = 180 + Math.toDegrees(j.elbowRad());
    }

    /** Where the claw is for these servo angles: {lateral, forward, up}, centimetres. */
    public double[] claw(double baseDeg, double shoulderDeg, double elbowDeg) {
        double[] plane = ik.forward(Math.toRadians(shoulderDeg), Math.toRadians(elbowDeg - 180));
        double yawRad = Math.toRadians(baseDeg - 90);
        return new double[] {plane[0] * Math.sin(yawRad), plane[0] * Math.cos(yawRad), plane[1]};
    }

    /** The claw's point for a hand displacement, before any reach limit: {lateral, forward, up}. */
    public double[] target(double dxNorm, double dyNorm, double zNorm) {
        return new double[] {dxNorm * LATERAL_CM_PER_NORM, homeForwardCm + zNorm * FORWARD_CM_PER_NORM,
                homeUpCm - dyNorm * UP_CM_PER_NORM};
    }
}
