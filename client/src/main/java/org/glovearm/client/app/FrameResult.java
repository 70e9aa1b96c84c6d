// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.RollAndGrip;
import org.glovearm.protocol.ArmCommand;

/**
 * Everything the client knows about one processed frame: for the trace, the preview and the
 * console. {@code command} is what was submitted to the links this frame, or null when the arm
 * was left holding; {@code pose} the hand's roll and grip, measured for five servos only.
 */
public record FrameResult(long frame, long tMs, HandDetection detection, ArmCommand command, RollAndGrip pose) {
    /** A frame whose roll and grip were not measured (the paper's three servos). */
    public FrameResult(long frame, long tMs, HandDetection detection, ArmCommand command) {
        this(frame, tMs, detection, command, RollAndGrip.UNKNOWN);
    }
}
