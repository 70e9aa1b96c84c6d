// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.capture;

import java.util.Locale;
import java.util.Optional;

/**
 * Measures the rate at which frames actually arrive, over windows of a few seconds, and says when
 * it strays from the rate the camera promised (a driver may accept 30 fps and then halve it when
 * auto exposure lengthens frames). Pure logic: frame times are passed in.
 */
public final class FrameRateMonitor {
    /** A measured rate more than 10% off the promise is reported. */
    static final double TOLERANCE = 0.10;

    private final double expectedFps;
    private final long windowNs;
    private long windowStartNs = Long.MIN_VALUE;
    private long framesInWindow;
    private double lastFps = Double.NaN;

    public FrameRateMonitor(double expectedFps, long windowMs) {
        this.expectedFps = expectedFps;
        this.windowNs = windowMs * 1_000_000L;
    }

    /**
     * Counts a frame that arrived at {@code nowNs}; at the end of each window returns a warning if
     * that window's rate was off.
     */
    public Optional<String> frameAt(long nowNs) {
        if (windowStartNs == Long.MIN_VALUE) {
            windowStartNs = nowNs;
            return Optional.empty();
        }
        framesInWindow++;
        long elapsedNs = nowNs - windowStartNs;
        if (elapsedNs < windowNs) {
            return Optional.empty();
        }
        lastFps = framesInWindow * 1e9 / elapsedNs;
        windowStartNs = nowNs;
        framesInWindow = 0;
        if (Math.abs(lastFps - expectedFps) <= TOLERANCE * expectedFps) {
            return Optional.empty();
        }
        return Optional.of(String.format(Locale.ROOT, "camera delivers %.1f fps, not the %.1f fps it accepted;"
                + " tremor filtering assumes a steady rate", lastFps, expectedFps));
    }

    /** The rate of the last full window, NaN before the first. */
    public double lastFps() {
        return lastFps;
    }
}
