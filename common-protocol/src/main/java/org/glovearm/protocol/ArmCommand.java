package org.glovearm.protocol;

/**
 * The paper's command: three servo angles in whole degrees, each 0..180.
 *
 * <p>{@code xDeg} drives the base (turn left/right), {@code yDeg} the shoulder (up/down) and
 * {@code zDeg} the elbow; see docs/protocol.md for how the firmware maps them to its channels.
 * The values are what is commanded, not what a servo measured.
 */
public record ArmCommand(int xDeg, int yDeg, int zDeg) {
    public static final int MIN_DEG = 0;
    public static final int MAX_DEG = 180;
    /** The pose the arm is sent when it must centre itself: every joint at mid travel. */
    public static final ArmCommand CENTRE = new ArmCommand(90, 90, 90);

    public ArmCommand {
        checkAngle("x", xDeg);
        checkAngle("y", yDeg);
        checkAngle("z", zDeg);
    }

    /** Rounds and clamps each angle into 0..180; for callers that compute angles as doubles. */
    public static ArmCommand clamped(double xDeg, double yDeg, double zDeg) {
        return new ArmCommand(clampDeg(xDeg), clampDeg(yDeg), clampDeg(zDeg));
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

    /** The wire text without its terminator, e.g. {@code (90,45,180)}. */
    @Override
    public String toString() {
        return ArmCommandCodec.format(this);
    }
}
