// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control;

/**
 * The time between a controller's frames, kept once for every controller that filters and
 * rate-limits by frame time (the joints' and the wrist and claw's): which frame is new, its
 * {@code dtMs} for the filters, whether a gap means the filters start again, and the
 * {@code stepMs} the rate limiters may move. Pure: time comes in with each sample.
 */
final class FrameStep {
    private final ControllerTuning tuning;
    private long lastTMs;
    private boolean started;
    private double dtMs;
    private double stepMs;
    private boolean gap;

    FrameStep(ControllerTuning tuning) {
        this.tuning = tuning;
    }

    /**
     * Takes the frame at {@code tMs}; false for a repeated or out-of-order frame, which carries no
     * new time and cannot be filtered honestly (nothing else changes then).
     */
    boolean advance(long tMs) {
        if (started && tMs <= lastTMs) {
            return false;
        }
        dtMs = started ? tMs - lastTMs : tuning.framePeriodMs();
        gap = dtMs > tuning.gapResetMs();
        if (gap) {
            // The arm held still during the gap: it moves on from there one frame at a time.
            dtMs = tuning.framePeriodMs();
        }
        // The first frame moves nothing: it sends the centre, and the ramp starts from there.
        stepMs = started ? Math.min(dtMs, tuning.framePeriodMs() * 2) : 0;
        started = true;
        lastTMs = tMs;
        return true;
    }

    /** The time the filters take for this frame, ms (one frame period after a gap or at the first). */
    double dtMs() {
        return dtMs;
    }

    /** How long the rate limiters may move for this frame, ms (0 at the first frame). */
    double stepMs() {
        return stepMs;
    }

    /** True when this frame came after a gap longer than the tuning's gapResetMs. */
    boolean gap() {
        return gap;
    }
}
