// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import org.glovearm.client.base.Clock;

/**
 * The one place a camera setting becomes a frame source: {@code rpicam} for the Pi's camera
 * module, {@code gst:PIPELINE} for a GStreamer pipeline, anything else a V4L2 device.
 */
public final class Cameras {
    private Cameras() {
    }

    public static FrameSourceFactory factory(CameraSettings settings, Clock clock) {
        if (settings.rpicam()) {
            return RpicamSource.factory(settings, clock);
        }
        if (settings.gstreamer()) {
            return GstreamerSource.factory(settings, clock);
        }
        return WebcamSource.factory(settings, clock);
    }
}
