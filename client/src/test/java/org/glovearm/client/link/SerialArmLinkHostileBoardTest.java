// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/**
 * The link against a board that talks nonsense: junk, oversized and split lines, a vanishing
 * cable.
 *
 * <p>Real time on purpose: this is the shell (its threads, a device, the reply timeout as the io
 * thread waits it); the window, FIFO and resynchronisation logic is tested on stepped time in
 * SerialStreamerTest and ResyncTest.
 */
class SerialArmLinkHostileBoardTest {
    /** A reply timeout of 1 s: the test thread plays the board, and a stall of the shared machine must not read as a silent board. */
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(1_000, 10, 80, 1_000);

    @Test
    void junkOversizedAndSplitRepliesDoNotConfuseTheLink() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            link.submit(new ArmCommand(1, 2, 3));
            assertEquals("(1,2,3)", board.nextLine());
            board.say("\u0000\u00ff junk \r\n");
            board.say("x".repeat(10_000) + "\n"); // far over the reply limit: dropped, not buffered
            board.say("[MSG:chatter]\n<run|A:1,2,3,90,90|C:0>\n");
            board.say("o");
            board.say("k\r\n");
            await("ack through the junk", () -> link.stats().acknowledged() == 1);
            link.submit(new ArmCommand(4, 5, 6));
            assertEquals("(4,5,6)", board.nextLine());
            board.say("error:2\n");
            await("rejection counted", () -> link.stats().rejected() == 1);
            link.submit(new ArmCommand(7, 8, 9));
            assertEquals("(7,8,9)", board.nextLine());
            board.say("error:99 whatever\n"); // an unknown code is still a rejection, not a hang
            await("unknown code counted", () -> link.stats().rejected() == 2);
            assertEquals(0, link.stats().timeouts());
        }
    }

    @Test
    void aBoardVanishingMidReplyIsReopenedAndGetsThePoseAgain() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            link.submit(new ArmCommand(10, 20, 30));
            assertEquals("(10,20,30)", board.nextLine());
            board.say("ok"); // no LF: the cable is pulled mid-line
            board.vanish();
            assertEquals("(10,20,30)", board.nextLine()); // resent on the reopened port
            board.say("ok\n");
            await("ack after reopening", () -> link.stats().acknowledged() == 1);
            assertEquals(2, board.opens());
            assertTrue(link.stats().reconnects() >= 1);
        }
    }

    @Test
    void aLateReplyAfterATimeoutIsNotTakenForTheNextCommand() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            link.submit(new ArmCommand(1, 1, 1));
            assertEquals("(1,1,1)", board.nextLine());
            await("timeout", () -> link.stats().timeouts() == 1); // the board says nothing in time
            link.submit(new ArmCommand(2, 2, 2));
            board.say("ok\n"); // late, for (1,1,1); the link is waiting for its status report
            assertEquals(0, link.stats().acknowledged());
            await("status query sent", () -> board.statusQueries() == 1);
            board.say("<run|A:1,1,1,90,90|C:0>\n");
            // A second query: the firmware answers lines complete in its ring after the first
            // report, so only the second one proves every late reply has come.
            await("second status query sent", () -> board.statusQueries() == 2);
            board.say("ok\n<run|A:1,1,1,90,90|C:0>\n");
            assertEquals("(2,2,2)", board.nextLine());
            assertEquals(0, link.stats().reconnects(), "resynchronised without reopening");
            assertEquals(0, link.stats().acknowledged(), "the late ok was not counted");
            board.say("error:1\n");
            await("the reply to (2,2,2)", () -> link.stats().rejected() == 1);
            assertEquals(0, link.stats().acknowledged());
        }
    }

    @Test
    void repliesWithNoLineInFlightAreDroppedAndCountNothing() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            await("connected", link::isConnected);
            board.say("ok\nerror:1\nok\n"); // nothing was written: these answer no line
            await("stray replies dropped", () -> link.strayReplies() == 3);
            link.submit(new ArmCommand(1, 2, 3));
            assertEquals("(1,2,3)", board.nextLine());
            assertEquals(List.of(new ArmCommand(1, 2, 3)), link.linesInFlight(), "it awaits its own reply");
            assertEquals(0, link.stats().acknowledged());
            assertEquals(0, link.stats().rejected());
            board.say("ok\n");
            await("its own reply", () -> link.stats().acknowledged() == 1);
            assertTrue(link.isIdle());
            assertEquals(0, link.stats().timeouts());
        }
    }

    @Test
    void overlongGarbageBetweenTwoRepliesLeavesTheFifoInStep() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            await("connected", link::isConnected);
            link.submit(new ArmCommand(1, 1, 1));
            link.submit(new ArmCommand(2, 2, 2));
            board.say("\u00ff".repeat(5_000) + "ok\n"); // one overlong line: dropped whole, its ok too
            board.say("x".repeat(300) + "\r\n[MSG:noise]\nok\n");
            await("one reply counted", () -> link.stats().acknowledged() == 1);
            assertEquals(List.of(new ArmCommand(2, 2, 2)), link.linesInFlight(), "the ok answered the head");
            board.say("error:3\n");
            await("the second line's reply", () -> link.stats().rejected() == 1);
            assertTrue(link.isIdle());
        }
    }

    @Test
    void aBoardVanishingMidReplyWithTwoLinesInFlightGetsTheNewestPoseOnce() throws Exception {
        ScriptedBoard board = new ScriptedBoard();
        try (SerialArmLink link = new SerialArmLink(board, FAST)) {
            await("connected", link::isConnected);
            link.submit(new ArmCommand(1, 1, 1));
            link.submit(new ArmCommand(2, 2, 2));
            assertEquals("(1,1,1)", board.nextLine());
            assertEquals("(2,2,2)", board.nextLine());
            board.say("ok\ner"); // the cable is pulled in the middle of the second reply
            board.vanish();
            assertEquals("(2,2,2)", board.nextLine(), "the newest pose, on the reopened port");
            assertNull(board.lineWithin(100), "and only once");
            board.say("ok\n");
            await("ack after reopening", () -> link.stats().acknowledged() == 2);
            assertEquals(2, board.opens());
            assertTrue(link.isIdle());
            assertEquals(0, link.stats().rejected());
        }
    }
}
