// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.BoardReply;
import org.junit.jupiter.api.Test;

/**
 * The serial link's logic without a thread, a device or a clock: each event comes in with its time
 * and each call returns the bytes to write, so every case is exact and takes no real time.
 */
class SerialStreamerTest {
    private static final long MS = 1_000_000L;
    private static final long REPLY_TIMEOUT_NS = 500 * MS;
    private static final long RESYNC_TIMEOUT_NS = 1_000 * MS;
    private static final ArmCommand A = new ArmCommand(1, 1, 1);
    private static final ArmCommand B = new ArmCommand(2, 2, 2);
    private static final ArmCommand C = new ArmCommand(3, 3, 3);
    private static final BoardReply OK = BoardReply.parse("ok");
    private static final BoardReply REPORT = BoardReply.parse("<run|A:1,1,1,90,90|C:0>");
    private static final BoardReply BANNER = BoardReply.parse("glovearm 0.1.0 reset:watchdog");

    private final SerialCounters counters = new SerialCounters();
    private final List<String> events = new ArrayList<>();
    private final SerialStreamer streamer = new SerialStreamer(REPLY_TIMEOUT_NS, RESYNC_TIMEOUT_NS, counters,
            new SerialStreamer.Events() {
                @Override
                public void rejected(ArmCommand command, BoardReply.Rejected reply) {
                    events.add("rejected " + command + " " + reply);
                }

                @Override
                public void stray(BoardReply reply) {
                    events.add("stray " + reply);
                }

                @Override
                public void timedOut(ArmCommand unanswered) {
                    events.add("timeout " + unanswered);
                }

                @Override
                public void boardReset(BoardReply.Banner banner, boolean beforeAnyReply) {
                    events.add("reset " + banner.cause() + (beforeAnyReply ? " at start" : ""));
                }

                @Override
                public void resynchronised(BoardReply last) {
                    events.add("resynchronised " + last);
                }
            });

    private static String text(SerialStreamer.Output out) {
        return new String(out.bytes(), StandardCharsets.US_ASCII);
    }

    @Test
    void nothingIsWrittenBeforeTheDeviceOpensThenTheNewestCommandGoesOut() {
        assertEquals("", text(streamer.submit(A, 0)));
        assertEquals("", text(streamer.submit(B, 1)));
        assertEquals(1, counters.superseded.get(), "B replaced A in the slot");
        SerialStreamer.Output out = streamer.connected(2);
        assertEquals("(2,2,2)\n", text(out));
        assertEquals(1, out.lines());
        assertEquals(List.of(B), streamer.linesInFlight());
    }

    @Test
    void twoLinesInFlightAtMostAndEachReplyAnswersTheHeadAndFreesRoom() {
        streamer.connected(0);
        assertEquals("(1,1,1)\n", text(streamer.submit(A, 0)));
        assertEquals("(2,2,2)\n", text(streamer.submit(B, 1)));
        assertEquals("", text(streamer.submit(C, 2)), "the window holds two lines");
        assertEquals(List.of(A, B), streamer.linesInFlight());
        assertFalse(streamer.isIdle());
        assertEquals("(3,3,3)\n", text(streamer.onLine(OK, 3)), "the ok for A lets C out");
        assertEquals(List.of(B, C), streamer.linesInFlight());
        assertEquals("", text(streamer.onLine(BoardReply.parse("error:2"), 4)));
        assertEquals(List.of("rejected " + B + " error:2"), events);
        streamer.onLine(OK, 5);
        assertTrue(streamer.isIdle());
        assertEquals(2, counters.acknowledged.get());
        assertEquals(1, counters.rejected.get());
        assertEquals(3, counters.submitted.get());
    }

    @Test
    void aReplyWithNothingInFlightIsStrayAndDropped() {
        streamer.connected(0);
        assertEquals("", text(streamer.onLine(OK, 1)));
        assertEquals(1, counters.strayReplies.get());
        assertEquals(List.of("stray ok"), events);
    }

    @Test
    void theHeadsDeadlineRunsFromWhenItBecameTheHead() throws Exception {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.submit(B, 100 * MS);
        assertEquals(500 * MS, streamer.nextDeadlineNs(100 * MS));
        streamer.onLine(OK, 400 * MS); // B is the head from now on
        assertEquals(900 * MS, streamer.nextDeadlineNs(400 * MS));
        assertTrue(streamer.onTick(899 * MS).isEmpty(), "not overdue yet");
        assertEquals(0, counters.timeouts.get());
    }

    @Test
    void anOverdueHeadStartsAResynchronisationThatDropsLateRepliesUpToTheSecondReport() throws Exception {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.submit(B, 0);
        assertEquals("?", text(streamer.onTick(500 * MS)), "first status query");
        assertEquals(1, counters.timeouts.get());
        assertEquals(List.of("timeout " + A), events);
        assertTrue(streamer.isResynchronising());
        assertEquals("", text(streamer.submit(C, 501 * MS)), "the window is closed while resynchronising");
        assertEquals("?", text(streamer.onLine(REPORT, 510 * MS)), "the first report asks again");
        assertEquals("", text(streamer.onLine(OK, 511 * MS)), "a late reply is dropped, not taken for C's");
        assertEquals(0, counters.acknowledged.get());
        assertEquals("(3,3,3)\n", text(streamer.onLine(REPORT, 520 * MS)), "after the second report C goes out");
        assertEquals(List.of(C), streamer.linesInFlight(), "A and B were forgotten");
        assertFalse(streamer.isResynchronising());
    }

    @Test
    void anUnansweredStatusQueryIsSentAgainAndThreeMeanTheBoardIsGone() throws Exception {
        streamer.connected(0);
        streamer.submit(A, 0);
        long t = 500 * MS;
        assertEquals("?", text(streamer.onTick(t)));
        assertEquals("", text(streamer.onTick(t + RESYNC_TIMEOUT_NS - 1)));
        assertEquals("?", text(streamer.onTick(t + RESYNC_TIMEOUT_NS)));
        assertEquals("?", text(streamer.onTick(t + 2 * RESYNC_TIMEOUT_NS)));
        assertEquals(t + 3 * RESYNC_TIMEOUT_NS, streamer.nextDeadlineNs(t + 2 * RESYNC_TIMEOUT_NS));
        Resync.Silent e = assertThrows(Resync.Silent.class, () -> streamer.onTick(t + 3 * RESYNC_TIMEOUT_NS));
        assertEquals("board answers no status query", e.getMessage());
    }

    @Test
    void aBannerEndsAResynchronisationAtOnceAndTheLastPoseGoesOutAgain() throws Exception {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.onLine(OK, 1);
        streamer.submit(B, 2);
        streamer.onTick(502 * MS);
        assertEquals("(2,2,2)\n", text(streamer.onLine(BANNER, 503 * MS)), "the reset board gets its pose at once");
        assertEquals(1, counters.boardResets.get());
        assertTrue(events.contains("reset watchdog"), events.toString());
        assertTrue(events.contains("resynchronised glovearm 0.1.0 reset:watchdog"), events.toString());
    }

    @Test
    void aBannerForgetsTheLinesInFlightAndResendsTheLastPoseUnlessANewerWaits() {
        streamer.connected(0);
        assertEquals(List.of("reset watchdog at start"), banner(1));
        streamer.submit(A, 2);
        streamer.submit(B, 3);
        streamer.submit(C, 4); // waits
        assertEquals("(3,3,3)\n", text(streamer.onLine(BANNER, 5)), "the waiting C, newer than B, goes");
        assertEquals(List.of(C), streamer.linesInFlight());
        streamer.onLine(OK, 6);
        assertEquals("(3,3,3)\n", text(streamer.onLine(BANNER, 7)), "nothing newer: C again");
    }

    private List<String> banner(long nowNs) {
        events.clear();
        streamer.onLine(BANNER, nowNs);
        return List.copyOf(events);
    }

    @Test
    void aBannerAfterAReplyIsAResetNotTheStart() {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.onLine(OK, 1);
        assertEquals(List.of("reset watchdog"), banner(2));
    }

    @Test
    void stopGoesOutAtOnceDropsTheWaitingCommandAndEveryCommandUntilResume() {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.submit(B, 0);
        streamer.submit(C, 0); // waits
        assertEquals("!", text(streamer.stop()));
        assertEquals(1, counters.droppedWhileStopped.get(), "the waiting C");
        assertEquals("", text(streamer.submit(A, 1)));
        assertEquals(2, counters.droppedWhileStopped.get());
        assertEquals("", text(streamer.onLine(OK, 2)), "a reply frees room but nothing goes while stopped");
        assertEquals("", text(streamer.onLine(BANNER, 3)), "no pose after a reset while stopped");
        assertEquals("~", text(streamer.resume()));
        assertEquals("(2,2,2)\n", text(streamer.submit(B, 4)));
    }

    @Test
    void aConnectionTellsTheBoardTheStopStateOnceTheLinkWasEverStopped() {
        assertEquals("", text(streamer.connected(0)), "never stopped: nothing to say");
        streamer.submit(A, 0);
        streamer.onLine(OK, 1);
        streamer.stop();
        streamer.disconnected();
        assertEquals("", text(streamer.stop()), "no device: it goes out on the next connection");
        assertEquals("!", text(streamer.connected(2)), "stopped: ! again and no pose");
        streamer.resume();
        streamer.disconnected();
        SerialStreamer.Output out = streamer.connected(3);
        assertEquals("~(1,1,1)\n", text(out), "resumed: ~ then the last pose");
        assertEquals(1, out.lines());
    }

    @Test
    void aLostDeviceKeepsItsUnansweredLinesUntilTheNextConnectionForgetsThem() {
        streamer.connected(0);
        streamer.submit(A, 0);
        streamer.disconnected();
        assertFalse(streamer.isIdle(), "A's reply never came");
        assertEquals("", text(streamer.submit(B, 1)));
        assertEquals("(2,2,2)\n", text(streamer.connected(2)), "the newer B, not A");
        assertEquals(List.of(B), streamer.linesInFlight());
    }

    @Test
    void otherLinesAreNeitherRepliesNorResets() {
        streamer.connected(0);
        streamer.submit(A, 0);
        for (String line : new String[] {"[MSG:timeout: hold]", "<run|A:1,1,1|C:0>", "OK", "", "glovearmX"}) {
            assertEquals("", text(streamer.onLine(BoardReply.parse(line), 1)), line);
        }
        assertEquals(List.of(A), streamer.linesInFlight());
        assertEquals(0, counters.strayReplies.get() + counters.boardResets.get() + counters.acknowledged.get());
    }
}
