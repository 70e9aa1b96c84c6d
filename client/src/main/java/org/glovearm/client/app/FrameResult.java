package org.glovearm.client.app;

import org.glovearm.client.vision.HandDetection;
import org.glovearm.protocol.ArmCommand;

/**
 * Everything the client knows about one processed frame: for the trace, the preview and the
 * console. {@code command} is what was submitted to the links this frame, or null when the arm
 * was left holding.
 */
public record FrameResult(long frame, long tMs, HandDetection detection, ArmCommand command) {
}
