package org.glovearm.client.link;

import static org.glovearm.client.link.SerialArmLinkTest.await;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;

/** The link against a board that talks nonsense: junk, oversized and split lines, a vanishing cable. */
class SerialArmLinkHostileBoardTest {
    private static final SerialArmLink.Timing FAST = new SerialArmLink.Timing(300, 10, 80, 300);

    /** A board the test speaks for: it sees each line the link writes and answers with any bytes. */
    private static final class ScriptedBoard implements DeviceConnection.Opener {
        final LinkedBlockingQueue<String> linesFromHost = new LinkedBlockingQueue<>();
        volatile PipedOutputStream toHost;
        volatile int opens;
        volatile int statusQueries;

        @Override
        public DeviceConnection open() throws IOException {
            opens++;
            PipedInputStream hostReads = new PipedInputStream(1 << 16);
            toHost = new PipedOutputStream(hostReads);
            StringBuilder line = new StringBuilder();
            OutputStream hostWrites = new OutputStream() {
                @Override
                public void write(int b) {
                    if (b == '?') {
                        statusQueries++; // a real-time byte, as on the board: never part of a line
                    } else if (b == '\n') {
                        linesFromHost.add(line.toString());
                        line.setLength(0);
                    } else {
                        line.append((char) b);
                    }
                }
            };
            return new DeviceConnection() {
                @Override
                public InputStream input() {
                    return hostReads;
                }

                @Override
                public OutputStream output() {
                    return hostWrites;
                }

                @Override
                public void close() throws IOException {
                    hostReads.close();
                }
            };
        }

        void say(String bytes) throws IOException {
            toHost.write(bytes.getBytes(StandardCharsets.ISO_8859_1));
            toHost.flush();
        }

        String nextLine() throws InterruptedException {
            String l = linesFromHost.poll(5, TimeUnit.SECONDS);
            if (l == null) {
                throw new AssertionError("the link sent nothing");
            }
            return l;
        }
    }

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
            board.toHost.close();
            assertEquals("(10,20,30)", board.nextLine()); // resent on the reopened port
            board.say("ok\n");
            await("ack after reopening", () -> link.stats().acknowledged() == 1);
            assertEquals(2, board.opens);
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
            board.say("ok\n"); // late, for (1,1,1); the link is waiting for its status query
            assertEquals(0, link.stats().acknowledged());
            await("status query sent", () -> board.statusQueries == 1);
            board.say("<run|A:1,1,1,90,90|C:0>\n");
            assertEquals("(2,2,2)", board.nextLine());
            assertEquals(0, link.stats().acknowledged(), "the late ok was not counted");
            board.say("error:1\n");
            await("the reply to (2,2,2)", () -> link.stats().rejected() == 1);
            assertEquals(0, link.stats().acknowledged());
        }
    }
}
