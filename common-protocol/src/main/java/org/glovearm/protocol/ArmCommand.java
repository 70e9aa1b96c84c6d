// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

/**
 * One command line for the arm, in whole degrees, each 0..180: the paper's three angles
 * {@code (x,y,z)}, or the extended line {@code (x,y,z,w,g)} that also sets the wrist and the claw.
 *
 * <p>{@code xDeg} drives the base (turn left/right), {@code yDeg} the shoulder (up/down),
 * {@code zDeg} the elbow, {@code wDeg} the wrist roll and {@code gDeg} the claw (grip); see
 * docs/protocol.md for how the firmware maps them to its channels. A three-angle command has
 * {@code wDeg} and {@code gDeg} equal to {@link #UNSET}: it leaves the wrist and the claw where
 * they are, which is the paper's meaning of {@code (x,y,z)}. Wrist and claw are set together or
 * not at all, as the line has three fields or five. The values are what is commanded, not what a
 * servo measured.
 */
public record ArmCommand(int xDeg, int yDeg, int zDeg, int wDeg, int gDeg) {
    public static final int MIN_DEG = 0;
    public static final int MAX_DEG = 180;
    /** {@code wDeg} and {@code gDeg} of a three-angle command: the wrist and the claw stay put. */
    public static final int UNSET = -1;
    /** The pose the arm is sent when it must centre itself: every joint at mid travel. */
    public static final ArmCommand CENTRE = new ArmCommand(90, 90, 90);

    public ArmCommand {
        checkAngle("x", xDeg);
        checkAngle("y", yDeg);
        checkAngle("z", zDeg);
        if (wDeg == UNSET || gDeg == UNSET) {
            if (wDeg != gDeg) {
                throw new IllegalArgumentException("wrist and claw are set together: w=" + wDeg + " g=" + gDeg);
            }
        } else {
            checkAngle("w", wDeg);
            checkAngle("g", gDeg);
        }
    }

    /** The paper's three-angle command: base, shoulder, elbow; the wrist and the claw stay put. */
    public ArmCommand(int xDeg, int yDeg, int zDeg) {
        this(xDeg, yDeg, zDeg, UNSET, UNSET);
    }

    /** Rounds and clamps each angle into 0..180; for callers that compute angles as doubles. */
    public static ArmCommand clamped(double xDeg, double yDeg, double zDeg) {
        return new ArmCommand(clampDeg(xDeg), clampDeg(yDeg), clampDeg(zDeg));
    }

    /** As {@link #clamped(double, double, double)}, for all five servos. */
    public static ArmCommand clamped(double xDeg, double yDeg, double zDeg, double wDeg, double gDeg) {
        return new ArmCommand(clampDeg(xDeg), clampDeg(yDeg), clampDeg(zDeg), clampDeg(wDeg), clampDeg(gDeg));
    }

    /** Rounds to the nearest whole degree and clamps into 0..180; NaN is refused. */
    public static int clampDeg(double deg) {
        if (Double.isNaN(deg)) {
            throw new IllegalArgumentException("angle is NaN");
        }
        long rounded = Math.round(deg);
        return (int) Math.max(MIN_DEG, Math.min(MAX_DEG, rounded));
    }

    private static void checkAngle(String axis, int deg) {
        if (deg < MIN_DEG || deg > MAX_DEG) {
            throw new IllegalArgumentException(axis + " angle " + deg + " outside 0..180");
        }
    }

    /** True for the five-angle line {@code (x,y,z,w,g)}, false for the paper's {@code (x,y,z)}. */
    public boolean setsWristAndClaw() {
        return wDeg != UNSET;
    }

    /** How many servos the line drives: 3 or 5. */
    public int servoCount() {
        return setsWristAndClaw() ? 5 : 3;
    }

    /** This command with the wrist and the claw set too (a five-angle line). */
    public ArmCommand withWristAndClaw(int wristDeg, int clawDeg) {
        return new ArmCommand(xDeg, yDeg, zDeg, wristDeg, clawDeg);
    }

    /** The paper's three-angle line of this command: base, shoulder and elbow only. */
    public ArmCommand threeAngles() {
        return setsWristAndClaw() ? new ArmCommand(xDeg, yDeg, zDeg) : this;
    }

    /** The wire text without its terminator, e.g. {@code (90,45,180)} or {@code (90,45,180,90,30)}. */
    @Override
    public String toString() {
        return ArmCommandCodec.format(this);
    }
}
