// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import org.glovearm.client.capture.FrameSource;
import org.glovearm.client.capture.FrameSourceFactory;

/**
 * A factory twin: each {@link #open()} takes the next step of its script, either a source or a
 * failure to open (the camera not back yet). Keeps every source it handed out.
 */
public final class ScriptedSources implements FrameSourceFactory {
    private final boolean live;
    private final Deque<FrameSource> script = new ArrayDeque<>();
    private final List<FrameSource> opened = new ArrayList<>();
    private int opens;

    public ScriptedSources(boolean live) {
        this.live = live;
    }

    public ScriptedSources then(FrameSource source) {
        script.add(source);
        return this;
    }

    /** The next open fails. */
    public ScriptedSources thenMissing() {
        script.add(MISSING);
        return this;
    }

    public int opens() {
        return opens;
    }

    public List<FrameSource> opened() {
        return List.copyOf(opened);
    }

    @Override
    public FrameSource open() throws IOException {
        opens++;
        FrameSource next = script.poll();
        if (next == null || next == MISSING) {
            throw new IOException("no such device");
        }
        opened.add(next);
        return next;
    }

    @Override
    public boolean live() {
        return live;
    }

    @Override
    public String describe() {
        return live ? "camera twin" : "recording twin";
    }

    private static final FrameSource MISSING = new ScriptedSource(0, false, 1);
}
