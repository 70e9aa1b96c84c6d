// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.testing;

import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.protocol.ArmCommand;

/** An arm link that only remembers what it was given. */
public final class RecordingLink implements ArmLink {
    private final List<ArmCommand> submitted = new ArrayList<>();
    private boolean closed;
    private boolean stopped;

    /** Remembers the command, unless the link is stopped (then it is dropped, as the contract says). */
    @Override
    public synchronized void submit(ArmCommand command) {
        if (!stopped) {
            submitted.add(command);
        }
    }

    @Override
    public synchronized void stop() {
        stopped = true;
    }

    @Override
    public synchronized void resume() {
        stopped = false;
    }

    public synchronized boolean stopped() {
        return stopped;
    }

    public synchronized List<ArmCommand> submitted() {
        return List.copyOf(submitted);
    }

    public synchronized boolean closed() {
        return closed;
    }

    /** Everything given is taken at once. */
    @Override
    public boolean isIdle() {
        return true;
    }

    @Override
    public synchronized LinkStats stats() {
        return new LinkStats(submitted.size(), submitted.size(), submitted.size(), 0, 0, 0, 0);
    }

    @Override
    public synchronized void close() {
        closed = true;
    }
}
