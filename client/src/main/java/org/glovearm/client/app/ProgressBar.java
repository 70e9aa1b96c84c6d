// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.PrintStream;
import java.util.Locale;

/**
 * A one-line progress bar for a replay, redrawn in place with a carriage return on stderr (so
 * stdout stays a clean command stream), at most every {@code redrawMs} so it costs nothing per
 * frame. Time comes from the caller.
 */
public final class ProgressBar {
    private static final int WIDTH = 30;

    private final PrintStream out;
    private final long totalFrames;
    private final long redrawNs;
    private long startNs = Long.MIN_VALUE;
    private long lastDrawNs = Long.MIN_VALUE;
    private long frames;

    public ProgressBar(PrintStream out, long totalFrames, long redrawMs) {
        this.out = out;
        this.totalFrames = totalFrames;
        this.redrawNs = redrawMs * 1_000_000L;
    }

    /** Counts one frame done at {@code nowNs}; redraws if the last draw is old enough. */
    public void frameDone(long nowNs) {
        if (startNs == Long.MIN_VALUE) {
            startNs = nowNs;
        }
        frames++;
        if (lastDrawNs == Long.MIN_VALUE || nowNs - lastDrawNs >= redrawNs) {
            draw(nowNs);
        }
    }

    /** Draws the final state and ends the line. */
    public void finish(long nowNs) {
        if (frames > 0) {
            draw(nowNs);
        }
        out.print('\n');
        out.flush();
    }

    private void draw(long nowNs) {
        lastDrawNs = nowNs;
        out.print('\r');
        out.print(line(nowNs));
        out.flush();
    }

    /** The text of the bar, e.g. {@code [#######.......]  45%  123/270 frames  29.8 fps}. */
    String line(long nowNs) {
        double elapsedS = (nowNs - startNs) / 1e9;
        String rate = elapsedS > 0 ? String.format(Locale.ROOT, "%5.1f fps", frames / elapsedS) : "    - fps";
        if (totalFrames <= 0) {
            return String.format(Locale.ROOT, "%d frames  %s", frames, rate);
        }
        double done = Math.min(1.0, (double) frames / totalFrames);
        int filled = (int) Math.round(done * WIDTH);
        return "[" + "#".repeat(filled) + ".".repeat(WIDTH - filled) + "] "
                + String.format(Locale.ROOT, "%3d%%  %d/%d frames  %s", Math.round(done * 100), frames, totalFrames,
                        rate);
    }
}
