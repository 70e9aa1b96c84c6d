// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.util.EnumMap;
import java.util.Map;
import org.glovearm.client.base.TrackingStatus;

/** Counts over a run, for the summary printed at its end. */
public final class RunSummary {
    private final Map<TrackingStatus, Long> byStatus = new EnumMap<>(TrackingStatus.class);
    private long frames;
    private long ledsFound;
    private long commands;

    public void add(FrameResult r) {
        frames++;
        ledsFound += r.detection().leds().size();
        byStatus.merge(r.detection().status(), 1L, Long::sum);
        if (r.command() != null) {
            commands++;
        }
    }

    public long frames() {
        return frames;
    }

    public long ledsFound() {
        return ledsFound;
    }

    public long commands() {
        return commands;
    }

    public long frames(TrackingStatus status) {
        return byStatus.getOrDefault(status, 0L);
    }

    @Override
    public String toString() {
        return String.format("frames %d (ok %d, partial %d, lost %d), LEDs found %d (%.2f a frame), new commands %d",
                frames, frames(TrackingStatus.OK), frames(TrackingStatus.PARTIAL), frames(TrackingStatus.LOST),
                ledsFound, frames == 0 ? 0.0 : (double) ledsFound / frames, commands);
    }
}
