// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.util.Optional;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.protocol.ArmCommand;

/**
 * A test twin of the controller: a static, stateless mapping (the project's first slice, before
 * the fuzzy controller) whose output a test can compute by hand. The first, static mapping from hand displacement to angles: every joint at 90 degrees when the
 * hand is at the reference, moving {@code degPerNorm} degrees per frame height of displacement.
 * Hand right turns the base up from 90, hand up (image y decreasing) raises the shoulder, z turns
 * the elbow. Sends a command every frame the hand is seen and holds when it is lost.
 */
public final class LinearArmController implements ArmController {
    /** Half the frame height of motion sweeps a joint over its whole 0..180 travel. */
    public static final double DEFAULT_DEG_PER_NORM = 180;

    private final double degPerNorm;

    public LinearArmController(double degPerNorm) {
        this.degPerNorm = degPerNorm;
    }

    /** The angles this mapping gives for a displacement; shared by the controller and its tests. */
    public ArmCommand angles(double dxNorm, double dyNorm, double zNorm) {
        return ArmCommand.clamped(90 + degPerNorm * dxNorm, 90 - degPerNorm * dyNorm, 90 + degPerNorm * zNorm);
    }

    @Override
    public Optional<ArmCommand> update(HandSample sample) {
        if (sample.status() == TrackingStatus.LOST) {
            return Optional.empty();
        }
        return Optional.of(angles(sample.dxNorm(), sample.dyNorm(), sample.zNorm()));
    }

    @Override
    public void recentre() {
        // Stateless: the reference tracker takes the new reference; 0 displacement maps to 90.
    }
}
