package org.glovearm.client.app;

/**
 * When a frame was ready (read whole from its source) and when its command had been handed to
 * every link, on the injected clock; {@code submittedNs} is -1 when the arm was left holding.
 */
public record FrameTiming(long readyNs, long submittedNs) {
    public static final long NOT_SUBMITTED = -1;

    public boolean submitted() {
        return submittedNs != NOT_SUBMITTED;
    }
}
