// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.util.Optional;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.base.Clock;
import org.glovearm.client.base.Retry;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.capture.FrameSource;
import org.glovearm.client.capture.FrameSourceFactory;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.protocol.ArmCommand;
import org.opencv.core.Mat;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The client program as the explicit state machine of the paper's Fig. 9 ({@link ClientState}).
 * Each {@link #step()} does the work of one state and moves to the next; every transition is
 * logged and reported to a {@link TransitionListener}. Runs on the caller's thread, owns the frame
 * source (opening it again after a camera failure) but not the links, which reconnect on their own
 * threads and never block {@link ClientState#SEND}. Time comes only from the injected {@link Clock}.
 *
 * <p>Frame times ({@link FrameResult#tMs()}): for a recording, {@code frame * 1000 / fps} of the
 * recording, so replays are deterministic; for a camera, milliseconds on the clock since the
 * machine started.
 *
 * <p>After a camera failure the reference is kept: the arm holds where it was and moves on from
 * there when frames come back, instead of re-centring on wherever the hand happens to be. While
 * the camera is away the last command is sent again every {@link #HOLD_PERIOD_MS}, so the
 * firmware, which takes a second of silence for a lost link and goes to its safe pose, keeps the
 * arm where it is.
 */
public final class ClientStateMachine {
    private static final Logger log = LoggerFactory.getLogger(ClientStateMachine.class);
    /** A quarter of the firmware's default command timeout (1000 ms, firmware/defaults.h). */
    static final long HOLD_PERIOD_MS = 250;

    /** Sees every transition, including a state's transition to itself. */
    @FunctionalInterface
    public interface TransitionListener {
        void onTransition(ClientState from, ClientState to, String reason);
    }

    /** Sees every frame once its states are done, with the grey frame still valid. */
    @FunctionalInterface
    public interface FrameListener {
        void onFrame(Mat gray, FrameResult result, FrameTiming timing) throws IOException;
    }

    private final FrameSourceFactory sources;
    private final ClientPipeline pipeline;
    private final Clock clock;
    /**
     * The camera's retry policy, the links' one ({@link Retry}): back-off, and a camera away for an
     * hour is one warning and one line when it is back, not one per attempt. The machine's
     * ERROR -> CONNECT steps are its reconnect loop, so a stop request ends it between steps.
     */
    private final Retry retry;
    private final TransitionListener transitions;
    private final FrameListener frames;
    private final Mat gray = new Mat();
    private final long startNs;

    private ClientState state = ClientState.START;
    private volatile boolean stopRequested;
    private FrameSource source;
    private long sourceFrames;
    private long readyNs;
    private long readyCpuNs;
    private long tMs;
    private HandDetection detection;
    private HandSample sample;
    private ArmCommand command;
    private ArmCommand lastSent;
    private long lastSentNs;
    private String lastError;
    private String failure;
    private long errors;

    public ClientStateMachine(FrameSourceFactory sources, ClientPipeline pipeline, Clock clock, Backoff backoff,
            TransitionListener transitions, FrameListener frames) {
        this.sources = sources;
        this.pipeline = pipeline;
        this.clock = clock;
        this.retry = new Retry(backoff);
        this.transitions = transitions;
        this.frames = frames;
        this.startNs = clock.nowNs();
    }

    public ClientState state() {
        return state;
    }

    /** Why the run ended badly, or null when it ended at the end of a recording or on request. */
    public String failure() {
        return failure;
    }

    /** How many times the source failed (each one an ERROR state). */
    public long errors() {
        return errors;
    }

    /** Asks the machine to stop at its next step; safe from any thread (e.g. a shutdown hook). */
    public void requestStop() {
        stopRequested = true;
    }

    /** Steps until {@link ClientState#STOPPED}; returns true when the run ended without failure. */
    public boolean run() throws IOException, InterruptedException {
        try {
            while (state != ClientState.STOPPED) {
                step();
            }
        } finally {
            closeSource();
            gray.release();
        }
        return failure == null;
    }

    /** Does the current state's work and moves on; returns the new state. */
    public ClientState step() throws IOException, InterruptedException {
        if (stopRequested && state != ClientState.STOPPED) {
            closeSource();
            moveTo(ClientState.STOPPED, "stop requested");
            return state;
        }
        switch (state) {
            case START -> moveTo(ClientState.CONNECT, "opening " + sources.describe());
            case CONNECT -> connect();
            case TAKE_REFERENCE -> takeReference();
            case CAPTURE -> capture();
            case PROCESS -> process();
            case FUZZY -> fuzzy();
            case SEND -> send();
            case ERROR -> recover();
            case STOPPED -> { }
        }
        return state;
    }

    private void connect() {
        try {
            source = sources.open();
            sourceFrames = 0;
            log.info("source {}: {}x{} at {} fps", sources.describe(), source.widthPx(), source.heightPx(),
                    source.fps());
            moveTo(pipeline.hasReference() ? ClientState.CAPTURE : ClientState.TAKE_REFERENCE,
                    "opened " + sources.describe());
        } catch (IOException e) {
            fail("cannot open " + sources.describe() + ": " + e.getMessage());
        }
    }

    private void takeReference() throws IOException {
        if (!grab()) {
            return;
        }
        detection = pipeline.detect(gray);
        if (detection.status() != TrackingStatus.OK) {
            emit(null, FrameTiming.held(readyNs));
            moveTo(ClientState.TAKE_REFERENCE, "reference needs all five LEDs, saw " + detection.leds().size());
            return;
        }
        pipeline.measure(detection, gray.rows(), tMs);
        emit(null, FrameTiming.held(readyNs));
        moveTo(ClientState.CAPTURE, String.format("reference taken at (%.1f, %.1f) px", detection.cxPx(),
                detection.cyPx()));
    }

    private void capture() {
        if (grab()) {
            moveTo(ClientState.PROCESS, "frame ready");
        }
    }

    private void process() {
        detection = pipeline.detect(gray);
        sample = pipeline.measure(detection, gray.rows(), tMs);
        moveTo(ClientState.FUZZY, detection.status().word());
    }

    private void fuzzy() throws IOException {
        Optional<ArmCommand> next = pipeline.control(sample);
        if (next.isEmpty()) {
            keepAlive();
            emit(null, FrameTiming.held(readyNs));
            moveTo(ClientState.CAPTURE, "hold");
            return;
        }
        command = next.get();
        moveTo(ClientState.SEND, "command");
    }

    private void send() throws IOException {
        long commandCpuNs = clock.threadCpuNs();
        long commandNs = clock.nowNs();
        pipeline.send(command);
        lastSent = command;
        lastSentNs = commandNs;
        emit(command, new FrameTiming(readyNs, commandNs, clock.nowNs(), commandCpuNs - readyCpuNs));
        moveTo(ClientState.CAPTURE, "sent");
    }

    private void recover() throws InterruptedException {
        closeSource();
        if (!sources.live()) {
            failure = lastError;
            moveTo(ClientState.STOPPED, "a recording is not retried");
            return;
        }
        Retry.Failure f = retry.failed(lastError, clock.nowNs() / 1_000_000);
        long delayMs = f.delayMs();
        if (f.news()) {
            log.warn("{}; the arm holds, retrying in {} ms, then at most {} ms apart, until it is back", lastError,
                    delayMs, retry.maxDelayMs());
        } else {
            log.debug("{}; the arm holds, retrying in {} ms", lastError, delayMs);
        }
        holdFor(delayMs);
        moveTo(ClientState.CONNECT, "retry after " + delayMs + " ms");
    }

    /**
     * While the controller holds (hand at rest, no rule fired, hand lost), sends the last command
     * again once every {@link #HOLD_PERIOD_MS}: the firmware takes a second without commands for a
     * lost link and would move the arm to its safe pose.
     */
    private void keepAlive() {
        long now = clock.nowNs();
        if (lastSent != null && now - lastSentNs >= HOLD_PERIOD_MS * 1_000_000L) {
            pipeline.send(lastSent);
            lastSentNs = now;
        }
    }

    /**
     * Waits {@code delayMs}, re-sending the last command every {@link #HOLD_PERIOD_MS} meanwhile;
     * a stop request ends the wait at the next step, so a stop during a camera outage is not kept
     * waiting for the back-off (up to 5 s) and fits in the shutdown hook's time.
     */
    private void holdFor(long delayMs) throws InterruptedException {
        for (long leftMs = delayMs; leftMs > 0 && !stopRequested; leftMs -= HOLD_PERIOD_MS) {
            if (lastSent != null) {
                pipeline.send(lastSent);
                lastSentNs = clock.nowNs();
            }
            clock.sleepNs(Math.min(leftMs, HOLD_PERIOD_MS) * 1_000_000L);
        }
    }

    /** Reads one frame into {@link #gray}; on failure moves to ERROR or STOPPED and returns false. */
    private boolean grab() {
        boolean ok;
        try {
            ok = source.read(gray);
        } catch (IOException e) {
            fail(sources.describe() + " failed: " + e.getMessage());
            return false;
        }
        if (!ok) {
            if (sources.live()) {
                fail(sources.describe() + " delivered no frame");
            } else {
                moveTo(ClientState.STOPPED, "end of recording after " + sourceFrames + " frames");
            }
            return false;
        }
        readyNs = clock.nowNs();
        readyCpuNs = clock.threadCpuNs();
        tMs = sources.live() ? (readyNs - startNs) / 1_000_000 : Math.round(sourceFrames * 1000.0 / source.fps());
        sourceFrames++;
        retry.succeeded();
        if (retry.isDown()) { // back once it delivers a frame: a camera that opens and fails is still away
            log.info("{} is back, {} ms after it went away", sources.describe(), retry.recovered(readyNs / 1_000_000));
        }
        return true;
    }

    private void emit(ArmCommand sent, FrameTiming timing) throws IOException {
        frames.onFrame(gray, pipeline.result(tMs, detection, sent), timing);
    }

    /**
     * Logged at debug, as each attempt's transitions are: the user's lines are the retry warning of
     * {@link #recover} (once per outage and reason), the line when the source is back, or the run's end
     * for a recording.
     */
    private void fail(String why) {
        errors++;
        lastError = why;
        moveTo(ClientState.ERROR, why);
    }

    private void moveTo(ClientState to, String reason) {
        ClientState from = state;
        state = to;
        if (loggedAtDebug(from, to)) {
            log.debug("{} -> {}: {}", from, to, reason);
        } else {
            log.info("{} -> {}: {}", from, to, reason);
        }
        transitions.onTransition(from, to, reason);
    }

    /**
     * The transitions of every frame, and those into and out of ERROR (one pair per attempt while the
     * source is away), are logged at debug level, so a run's log stays readable.
     */
    private static boolean loggedAtDebug(ClientState from, ClientState to) {
        return from == to || from == ClientState.ERROR || to == ClientState.ERROR
                || from == ClientState.PROCESS || from == ClientState.FUZZY || from == ClientState.SEND
                || (from == ClientState.CAPTURE && to == ClientState.PROCESS);
    }

    private void closeSource() {
        if (source != null) {
            source.close();
            source = null;
        }
    }
}
