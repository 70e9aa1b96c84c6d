// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.server.LineClient;

/**
 * A glove source for the browser test that publishes, over the TCP protocol, the commands the
 * real client produced when it replayed a committed video, at the video's timing, looped.
 * The trace in test resources was written by
 * {@code ClientMain --video test-videos/circle_640x480_ambient.avi --fast --trace FILE}.
 */
final class RecordedSource implements AutoCloseable {
    static final String TRACE = "/web/circle_640x480_ambient.client-trace.csv";

    record Step(long offsetMs, ArmCommand command) {
    }

    private final LineClient tcp;
    private final List<Step> steps;
    private final Thread thread;
    private final long maxRunMs;
    private volatile boolean stopped;
    private volatile long published;
    private volatile IOException failure;

    private RecordedSource(LineClient tcp, List<Step> steps, long maxRunMs) {
        this.tcp = tcp;
        this.steps = steps;
        this.maxRunMs = maxRunMs;
        this.thread = new Thread(this::run, "web-test-recorded-source");
    }

    /** Starts publishing through {@code tcp} (a connected source) for at most {@code maxRunMs}. */
    static RecordedSource start(LineClient tcp, long maxRunMs) throws IOException {
        RecordedSource s = new RecordedSource(tcp, load(), maxRunMs);
        s.thread.start();
        return s;
    }

    /** The trace's commands, in order. */
    static List<Step> load() throws IOException {
        try (InputStream in = RecordedSource.class.getResourceAsStream(TRACE)) {
            if (in == null) {
                throw new IOException(TRACE + " missing from test resources");
            }
            String[] lines = new String(in.readAllBytes(), StandardCharsets.US_ASCII).split("\n");
            List<String> header = Arrays.asList(lines[0].split(","));
            int t = header.indexOf("t_ms");
            int x = header.indexOf("x_deg");
            int y = header.indexOf("y_deg");
            int z = header.indexOf("z_deg");
            List<Step> steps = new ArrayList<>();
            for (int i = 1; i < lines.length; i++) {
                String[] f = lines[i].split(",");
                steps.add(new Step(Long.parseLong(f[t]), new ArmCommand(Integer.parseInt(f[x]),
                        Integer.parseInt(f[y]), Integer.parseInt(f[z]))));
            }
            return steps;
        }
    }

    long published() {
        return published;
    }

    private void run() {
        long startNanos = System.nanoTime();
        long loopMs = steps.get(steps.size() - 1).offsetMs() + 33;
        try {
            for (long loop = 0; !stopped; loop++) {
                for (Step step : steps) {
                    long dueMs = loop * loopMs + step.offsetMs();
                    long waitMs = dueMs - TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - startNanos);
                    if (stopped || dueMs > maxRunMs) {
                        return;
                    }
                    if (waitMs > 0) {
                        Thread.sleep(waitMs);
                    }
                    tcp.send(ArmCommandCodec.format(step.command()));
                    published++;
                }
            }
        } catch (IOException e) {
            failure = e;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Stops publishing; rethrows what broke the publishing, if anything did. */
    @Override
    public void close() throws IOException {
        stopped = true;
        thread.interrupt();
        try {
            thread.join(2_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        tcp.close();
        if (failure != null) {
            throw failure;
        }
    }
}
