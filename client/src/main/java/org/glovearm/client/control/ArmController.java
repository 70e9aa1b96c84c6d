// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

import java.util.Optional;
import org.glovearm.protocol.ArmCommand;

/**
 * Turns the hand's motion into servo commands, frame by frame. Implementations are pure logic:
 * they read time only from {@link HandSample#tMs()}.
 */
public interface ArmController {
    /**
     * Feeds one frame.
     *
     * @return the command to send now, or empty when nothing should be sent (the arm holds its
     *     last command: no hand, no rule fired, or no change worth a servo move)
     */
    Optional<ArmCommand> update(HandSample sample);

    /** The reference is being taken again: the next target is reached along a ramp, never a jump. */
    void recentre();
}
