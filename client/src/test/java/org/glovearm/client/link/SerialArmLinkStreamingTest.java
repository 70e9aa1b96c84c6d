// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Character counting: up to {@link SerialArmLink#MAX_LINES_IN_FLIGHT} lines in flight, written by
 * {@code submit} itself while the window has room, each reply answering the oldest line, and
 * every recovery with two lines in flight. The board is scripted by the test.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
@Timeout(30)
class SerialArmLinkStreamingTest {
    /** Generous: the test thread answers in time even on a loaded machine. */
    private static final SerialArmLink.Timing TIMING = new SerialArmLink.Timing(1_000, 10, 80, 2_000);
    private static final ArmCommand A = new ArmCommand(1, 1, 1);
    private static final ArmCommand B = new ArmCommand(2, 2, 2);
    private static final ArmCommand C = new ArmCommand(3, 3, 3);
    private static final ArmCommand D = new ArmCommand(4, 4, 4);
    private static final String STATUS = "<run|A:1,1,1,90,90|C:0>\n";

    private static SerialArmLink connected(ScriptedBoard board) throws InterruptedException {
        SerialArmLink link = new SerialArmLink(board, TIMING);
        await("connected", link::isConnected);
        return link;
    }

    @Test
    void theThreadSetupRunsFirstOnTheIoThreadAndOnEachConnectionsReader() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        java.util.Queue<String> setUp = new java.util.concurrent.ConcurrentLinkedQueue<>();
        try (SerialArmLink link = new SerialArmLink(board, TIMING, () -> setUp.add(Thread.currentThread().getName()))) {
            await("connected", link::isConnected);
            await("both threads set up", () -> setUp.size() == 2);
            assertEquals(java.util.Set.of("arm-link-io", "arm-link-reader"), java.util.Set.copyOf(setUp));
            board.vanish();
            await("the reader of the next connection set up too", () -> setUp.size() == 3);
            assertEquals("arm-link-reader", List.copyOf(setUp).get(2));
            assertEquals(2, board.opens());
        }
    }

    @Test
    void submitOnAnIdleLinkWritesOnTheCallersThreadBeforeReturning() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            link.submit(A);
            assertEquals("(1,1,1)\n", board.wire(), "the bytes were written before submit returned");
            assertEquals(new ScriptedBoard.Written("(1,1,1)", Thread.currentThread().getName()), board.nextWritten());
            assertEquals(1, link.stats().sent());
            assertEquals(List.of(A), link.linesInFlight());
        }
    }

    @Test
    void aThirdCommandWaitsIsReplacedByAFourthAndGoesOutWithTheFirstOk() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            String me = Thread.currentThread().getName();
            link.submit(A);
            link.submit(B);
            link.submit(C); // the window is full: C waits
            link.submit(D); // and D replaces it
            assertEquals("(1,1,1)\n(2,2,2)\n", board.wire(), "two lines at once, the third waits");
            assertEquals(new ScriptedBoard.Written("(1,1,1)", me), board.nextWritten());
            assertEquals(new ScriptedBoard.Written("(2,2,2)", me), board.nextWritten());
            assertEquals(1, link.stats().superseded());
            assertFalse(link.isIdle());
            board.say("ok\n");
            assertEquals(new ScriptedBoard.Written("(4,4,4)", "arm-link-io"), board.nextWritten(),
                    "the reply that freed room sent the newest command");
            assertEquals(List.of(B, D), link.linesInFlight());
            assertFalse(board.wire().contains("(3,3,3)"));
            board.say("ok\nok\n");
            await("all answered", () -> link.stats().acknowledged() == 3);
            assertTrue(link.isIdle());
            assertEquals(3, link.stats().sent());
        }
    }

    @Test
    void repliesInOrderAnswerTheOldestLineAndAnErrorOnTheSecondCountsAsRejected() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            link.submit(A);
            link.submit(B);
            board.say("ok\n");
            await("first ok", () -> link.stats().acknowledged() == 1);
            assertEquals(List.of(B), link.linesInFlight(), "the ok answered A");
            board.say("error:2\n");
            await("error on the second", () -> link.stats().rejected() == 1);
            assertEquals(List.of(), link.linesInFlight());
            assertEquals(1, link.stats().acknowledged());
            assertTrue(link.isIdle());
            assertEquals(0, link.strayReplies());
        }
    }

    @Test
    void aTimeoutWithTwoLinesInFlightResynchronisesOnceAndForgetsTheFifo() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            link.submit(A);
            link.submit(B);
            assertEquals("(1,1,1)", board.nextLine());
            assertEquals("(2,2,2)", board.nextLine());
            await("timeout", () -> link.stats().timeouts() == 1);
            await("status query", () -> board.statusQueries() == 1);
            link.submit(C); // the window is closed while the link resynchronises
            board.say("ok\n" + STATUS); // a late reply to A, then the report
            await("second status query", () -> board.statusQueries() == 2);
            board.say("ok\n" + STATUS); // the late reply to B came after the first report
            assertEquals("(3,3,3)", board.nextLine(), "C goes out once resynchronised");
            assertEquals(List.of(C), link.linesInFlight(), "A and B were forgotten");
            assertEquals(0, link.stats().acknowledged(), "no late ok was counted");
            board.say("ok\n");
            await("C answered", () -> link.stats().acknowledged() == 1);
            assertTrue(link.isIdle());
            assertEquals(1, link.stats().timeouts());
            assertEquals(2, board.statusQueries(), "one resynchronisation");
            assertEquals(0, link.stats().reconnects());
        }
    }

    @Test
    void aBannerWithTwoLinesInFlightResendsTheLastCommandOnce() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            link.submit(A);
            link.submit(B);
            assertEquals("(1,1,1)", board.nextLine());
            assertEquals("(2,2,2)", board.nextLine());
            board.say("glovearm 0.1.0 reset:watchdog\n");
            assertEquals(new ScriptedBoard.Written("(2,2,2)", "arm-link-io"), board.nextWritten());
            assertNull(board.lineWithin(200), "resent once");
            assertEquals(List.of(B), link.linesInFlight(), "the lines the reset lost were forgotten");
            assertEquals(1, link.boardResets());
            board.say("ok\n");
            await("the resend answered", () -> link.stats().acknowledged() == 1);
            assertTrue(link.isIdle());
            assertEquals(3, link.stats().sent());
            assertEquals(0, link.stats().timeouts());
        }
    }

    @Test
    void stopWithTwoLinesInFlightWritesTheStopAtOnceConsumesTheErrorsAndSendsNothingUntilResume() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = connected(board)) {
            link.submit(A);
            link.submit(B);
            link.stop();
            assertEquals("(1,1,1)\n(2,2,2)\n!", board.wire(), "the stop went out at once");
            assertEquals("(1,1,1)", board.nextLine());
            assertEquals("(2,2,2)", board.nextLine());
            board.say("error:6\nerror:6\n"); // the board completed both lines after the stop
            await("both refusals consumed", () -> link.stats().rejected() == 2);
            assertEquals(List.of(), link.linesInFlight());
            link.submit(C);
            assertNull(board.lineWithin(200), "nothing is written while stopped");
            assertEquals(1, link.droppedWhileStopped());
            assertTrue(link.isIdle());
            link.resume();
            assertTrue(board.wire().endsWith("!~"), board.wire());
            link.submit(D);
            assertEquals("(4,4,4)", board.nextLine());
            board.say("ok\n");
            await("D answered", () -> link.stats().acknowledged() == 1);
            assertEquals(0, link.stats().timeouts());
            assertEquals(0, link.strayReplies());
        }
    }
}
