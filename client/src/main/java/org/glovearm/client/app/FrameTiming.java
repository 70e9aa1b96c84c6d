// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

/**
 * Times of one frame on the injected clock: ready (read whole from its source), its command
 * ready (vision and controller done) and the command handed to every link; and the CPU time the
 * capture thread used between ready and command ready (less than the wall time between them when
 * the thread waited for a core). The last three are -1 when the arm was left holding.
 */
public record FrameTiming(long readyNs, long commandNs, long submittedNs, long processCpuNs) {
    public static final long NOT_SUBMITTED = -1;

    /** A frame that sent nothing. */
    public static FrameTiming held(long readyNs) {
        return new FrameTiming(readyNs, NOT_SUBMITTED, NOT_SUBMITTED, NOT_SUBMITTED);
    }

    public boolean submitted() {
        return submittedNs != NOT_SUBMITTED;
    }
}
