// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.glovearm.client.app.ClientState.CAPTURE;
import static org.glovearm.client.app.ClientState.CONNECT;
import static org.glovearm.client.app.ClientState.ERROR;
import static org.glovearm.client.app.ClientState.FUZZY;
import static org.glovearm.client.app.ClientState.PROCESS;
import static org.glovearm.client.app.ClientState.SEND;
import static org.glovearm.client.app.ClientState.START;
import static org.glovearm.client.app.ClientState.STOPPED;
import static org.glovearm.client.app.ClientState.TAKE_REFERENCE;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.client.base.Backoff;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.testing.LinearArmController;
import org.glovearm.client.testing.RecordingLink;
import org.glovearm.client.testing.ScriptedDetector;
import org.glovearm.client.testing.ScriptedSource;
import org.glovearm.client.testing.ScriptedSources;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.client.vision.HandDetector;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

class ClientStateMachineTest {
    private final FakeClock clock = new FakeClock();
    private final RecordingLink link = new RecordingLink();
    private final ScriptedDetector detector = new ScriptedDetector();
    private final List<String> transitions = new ArrayList<>();
    private final List<FrameResult> frames = new ArrayList<>();
    private final List<FrameTiming> timings = new ArrayList<>();

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load();
    }

    private ClientStateMachine machine(ScriptedSources sources) {
        return machine(sources, new Backoff(100, 400));
    }

    private ClientStateMachine machine(ScriptedSources sources, Backoff backoff) {
        ClientPipeline pipeline = new ClientPipeline(detector, new LinearArmController(180), List.of(link));
        return new ClientStateMachine(sources, pipeline, clock, backoff,
                (from, to, why) -> transitions.add(from + ">" + to),
                (gray, r, t) -> {
                    frames.add(r);
                    timings.add(t);
                    clock.advanceMs(33);
                });
    }

    private static String path(ClientState... states) {
        List<String> steps = new ArrayList<>();
        for (int i = 1; i < states.length; i++) {
            steps.add(states[i - 1] + ">" + states[i]);
        }
        return String.join(" ", steps);
    }

    @Test
    void aRecordingGoesThroughEveryStateOfFig9AndEndsCleanly() throws Exception {
        ScriptedSource video = new ScriptedSource(3, false, 30);
        ScriptedSources sources = new ScriptedSources(false).then(video);
        detector.then(ScriptedDetector.hand(100, 100)).then(ScriptedDetector.hand(124, 100))
                .then(ScriptedDetector.hand(100, 88));
        ClientStateMachine m = machine(sources);

        assertTrue(m.run());

        assertEquals(path(START, CONNECT, TAKE_REFERENCE, CAPTURE, PROCESS, FUZZY, SEND, CAPTURE, PROCESS, FUZZY,
                SEND, CAPTURE, STOPPED), String.join(" ", transitions));
        // Frame heights are 4 px: 24 px right is 6 heights, clamped at 180; 12 px up raises y to 180.
        assertEquals(List.of(new ArmCommand(180, 90, 90), new ArmCommand(90, 180, 90)), link.submitted());
        assertEquals(List.of(0L, 33L, 67L), frames.stream().map(FrameResult::tMs).toList(),
                "recorded frames are stamped with video time");
        assertFalse(timings.get(0).submitted(), "the reference frame sends nothing");
        assertTrue(timings.get(1).submitted());
        assertTrue(video.closed());
        assertNull(m.failure());
    }

    @Test
    void eachSentFrameCarriesItsWallAndCpuTimeSoWaitingForACoreIsToldFromWorking() throws Exception {
        ScriptedSources sources = new ScriptedSources(false).then(new ScriptedSource(2, false, 30));
        detector.then(ScriptedDetector.hand(100, 100)).then(ScriptedDetector.hand(124, 100));
        HandDetector slow = new HandDetector() {
            @Override
            public HandDetection detect(Mat gray) {
                clock.advanceMs(2); // working
                clock.sleepNs(3_000_000); // waiting for a core
                return detector.detect(gray);
            }

            @Override
            public Mat lastBinary() {
                return detector.lastBinary();
            }

            @Override
            public void close() {
                detector.close();
            }
        };
        ClientPipeline pipeline = new ClientPipeline(slow, new LinearArmController(180), List.of(link));
        ClientStateMachine m = new ClientStateMachine(sources, pipeline, clock, new Backoff(100, 400),
                (from, to, why) -> { }, (gray, r, t) -> timings.add(t));

        assertTrue(m.run());

        FrameTiming sent = timings.get(1);
        assertTrue(sent.submitted());
        assertEquals(5_000_000, sent.commandNs() - sent.readyNs(), "frame ready to command ready, wall");
        assertEquals(2_000_000, sent.processCpuNs(), "the same interval, the capture thread's CPU time");
        assertEquals(FrameTiming.NOT_SUBMITTED, timings.get(0).processCpuNs(), "the reference frame sends nothing");
    }

    @Test
    void noReferenceIsTakenUntilAllFiveLedsAreSeenAndNothingIsSentMeanwhile() throws Exception {
        ScriptedSources sources = new ScriptedSources(false).then(new ScriptedSource(3, false, 30));
        detector.then(HandDetection.lost()).then(HandDetection.lost()).then(ScriptedDetector.hand(50, 50));
        ClientStateMachine m = machine(sources);

        assertTrue(m.run());

        assertEquals(path(START, CONNECT, TAKE_REFERENCE, TAKE_REFERENCE, TAKE_REFERENCE, CAPTURE, STOPPED),
                String.join(" ", transitions));
        assertEquals(List.of(), link.submitted());
        assertEquals(3, frames.size(), "every frame is reported, also those before the reference");
    }

    @Test
    void aLostHandHoldsTheArmWithoutSending() throws Exception {
        ScriptedSources sources = new ScriptedSources(false).then(new ScriptedSource(2, false, 30));
        detector.then(ScriptedDetector.hand(50, 50)).then(HandDetection.lost());
        ClientStateMachine m = machine(sources);

        assertTrue(m.run());

        assertTrue(String.join(" ", transitions).contains(path(CAPTURE, PROCESS, FUZZY, CAPTURE)));
        assertFalse(transitions.contains(FUZZY + ">" + SEND));
        assertEquals(List.of(), link.submitted());
    }

    @Test
    void whileTheControllerHoldsTheLastCommandIsRepeatedForTheFirmwaresLinkTimeout() throws Exception {
        int lostFrames = 20; // 20 frames 33 ms apart: 660 ms without a new command
        ScriptedSources sources = new ScriptedSources(false).then(new ScriptedSource(2 + lostFrames, false, 30));
        detector.then(ScriptedDetector.hand(100, 100)).then(ScriptedDetector.hand(124, 100));
        for (int i = 0; i < lostFrames; i++) {
            detector.then(HandDetection.lost());
        }
        ClientStateMachine m = machine(sources);

        assertTrue(m.run());

        ArmCommand held = new ArmCommand(180, 90, 90);
        // Sent once on its frame, then again at 264 and 528 ms of holding (every >= 250 ms).
        assertEquals(List.of(held, held, held), link.submitted());
        assertEquals(1, frames.stream().filter(r -> r.command() != null).count(),
                "repeats are not new commands in the trace");
    }

    @Test
    void aCameraThatDisappearsIsRetriedWithBackoffWhileTheArmHolds() throws Exception {
        ScriptedSource first = new ScriptedSource(2, true, 30);
        ScriptedSource second = new ScriptedSource(1, true, 30);
        ScriptedSources camera = new ScriptedSources(true).then(first).thenMissing().thenMissing().thenMissing()
                .then(second);
        detector.then(ScriptedDetector.hand(100, 100)).then(ScriptedDetector.hand(101, 100))
                .then(ScriptedDetector.hand(108, 100));
        ClientStateMachine m = machine(camera);

        // Run until the second camera has failed too: 1 + 3 + 1 opens, then stop.
        for (int guard = 0; guard < 200 && !(camera.opens() == 5 && m.state() == ERROR); guard++) {
            m.step();
        }
        assertEquals(ERROR, m.state());
        m.requestStop();
        assertTrue(m.run(), "a stop request is not a failure");

        String all = String.join(" ", transitions);
        assertTrue(all.contains(path(CAPTURE, ERROR, CONNECT, ERROR, CONNECT, ERROR, CONNECT, ERROR, CONNECT,
                CAPTURE, PROCESS)), all);
        assertEquals(1, all.split(TAKE_REFERENCE + ">").length - 1, "the reference survives a camera failure");
        // Back-off doubles (100, 200, 400) up to its 400 ms cap, waited in steps of the hold period.
        assertEquals(List.of(100L, 200L, 250L, 150L, 250L, 150L), clock.sleepsMs());
        // Frame 1 was sent, then held (re-sent at each step) while the camera was away, then the
        // frame after recovery moved on; no new command came from the outage itself.
        ArmCommand held = new ArmCommand(135, 90, 90);
        assertEquals(List.of(held, held, held, held, held, held, held, new ArmCommand(180, 90, 90)), link.submitted());
        assertTrue(frames.get(2).tMs() >= frames.get(1).tMs() + 1100, "camera frames carry clock time");
        assertTrue(first.closed() && second.closed());
        assertEquals(5, m.errors());
        assertEquals(STOPPED, m.state());
    }

    /**
     * A camera away for an hour must not write a warning every back-off period (720 at 5 s): as
     * the links do ({@code Outage}), one warning when it goes, one more for a new reason, and one
     * line when it delivers frames again; each attempt's own lines are debug.
     */
    @Test
    void aCameraAwayIsOneWarningPerReasonAndOneLineWhenItIsBack() throws Exception {
        PrintStream oldErr = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
        ScriptedSources camera = new ScriptedSources(true).then(new ScriptedSource(2, true, 30)).thenMissing()
                .thenMissing().thenMissing().thenMissing().then(new ScriptedSource(3, true, 30));
        detector.then(ScriptedDetector.hand(100, 100)).then(ScriptedDetector.hand(101, 100))
                .then(ScriptedDetector.hand(108, 100)).then(ScriptedDetector.hand(108, 100));
        try {
            ClientStateMachine m = machine(camera);
            for (int guard = 0; guard < 200 && !(camera.opens() == 6 && m.state() == PROCESS); guard++) {
                m.step();
            }
            assertEquals(5, m.errors(), "the camera failed five times: unplugged, then four opens");
        } finally {
            System.setErr(oldErr);
        }
        List<String> lines = err.toString(StandardCharsets.UTF_8).lines().filter(l -> !l.contains(": debug: ")).toList();
        List<String> warnings = lines.stream().filter(l -> l.startsWith("client: warning: ")).toList();
        assertEquals(2, warnings.size(), lines.toString());
        assertTrue(warnings.get(0).endsWith("camera twin failed: device unplugged; the arm holds, retrying in 100 ms, then at"
                + " most 400 ms apart, until it is back"), warnings.get(0));
        assertTrue(warnings.get(1).endsWith("cannot open camera twin: no such device; the arm holds, retrying in 200 ms,"
                + " then at most 400 ms apart, until it is back"), warnings.get(1));
        assertEquals(1, lines.stream().filter(l -> l.startsWith("client: camera twin is back, ")
                && l.contains(" ms after it went away")).count(), lines.toString());
        assertTrue(lines.stream().noneMatch(l -> l.contains("ERROR")), "no per-attempt transition lines: " + lines);
    }

    @Test
    void aRecordingThatCannotBeOpenedEndsTheRunWithItsReason() throws Exception {
        ClientStateMachine m = machine(new ScriptedSources(false).thenMissing());

        assertFalse(m.run());

        assertEquals(path(START, CONNECT, ERROR, STOPPED), String.join(" ", transitions));
        assertEquals("cannot open recording twin: no such device", m.failure());
        assertEquals(List.of(), clock.sleepsMs(), "a broken file is not retried");
    }

    @Test
    void aStopRequestEndsTheRunAtTheNextStepAndClosesTheSource() throws Exception {
        ScriptedSource camera = new ScriptedSource(1000, true, 30);
        detector.then(ScriptedDetector.hand(10, 10));
        ClientStateMachine m = machine(new ScriptedSources(true).then(camera));
        while (m.state() != CAPTURE) {
            m.step();
        }
        m.requestStop();

        assertTrue(m.run());

        assertEquals(CAPTURE + ">" + STOPPED, transitions.get(transitions.size() - 1));
        assertTrue(camera.closed());
    }

    @Test
    void aStopDuringTheCameraBackoffEndsTheWaitAtTheNextHoldStep() throws Exception {
        ClientStateMachine m = machine(new ScriptedSources(true).thenMissing(), new Backoff(5_000, 5_000));
        clock.afterEachSleep(m::requestStop); // SIGTERM arrives during the first hold step

        assertTrue(m.run(), "a stop request is not a failure");

        assertEquals(List.of(250L), clock.sleepsMs(), "one hold step of the 5 s back-off, not all of it");
        assertEquals(STOPPED, m.state());
    }
}
