package org.glovearm.server.hub;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

@Timeout(10)
class OutboxTest {
    private static byte[] bytes(String s) {
        return s.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
    }

    private static List<String> texts(List<Outbox.Item> items) {
        return items.stream().map(Outbox.Item::text).collect(Collectors.toList());
    }

    @Test
    void latestValueWinsPerSenderAndDropsAreCounted() throws Exception {
        Outbox box = new Outbox(4, 1);
        for (int i = 0; i < 1000; i++) {
            box.offerStream("a", bytes("a" + i), i);
            box.offerStream("b", bytes("b" + i), i);
        }
        assertEquals(List.of("a999", "b999"), texts(box.take()));
        assertEquals(2 * 999, box.drops());
    }

    @Test
    void aDeeperSlotKeepsTheNewestFewInOrder() throws Exception {
        Outbox box = new Outbox(4, 3);
        for (int i = 0; i < 10; i++) {
            box.offerStream("a", bytes("a" + i), i);
        }
        box.offerStream("b", bytes("b0"), 0);
        assertEquals(List.of("a7", "a8", "a9", "b0"), texts(box.take()));
        assertEquals(7, box.drops());
    }

    @Test
    void repliesComeFirstAndTheirQueueIsBounded() throws Exception {
        Outbox box = new Outbox(2, 1);
        box.offerStream("a", bytes("cmd"), 0);
        assertTrue(box.offerReply("r1"));
        assertTrue(box.offerReply("r2"));
        assertFalse(box.offerReply("r3"), "a full reply queue reports the client as not reading");
        assertEquals(List.of("r1", "r2", "cmd"), texts(box.take()));
    }

    @Test
    void theReplyQueueHoldsExactlyItsCapacityAndTakesMoreOnceRead() {
        for (int capacity : new int[] {1, 3}) {
            Outbox box = new Outbox(capacity, 1);
            for (int i = 0; i < capacity; i++) {
                assertTrue(box.offerReply("r" + i), "reply " + i + " of " + capacity);
            }
            assertEquals(capacity, box.queuedReplies());
            assertFalse(box.offerReply("one too many"));
            assertEquals(capacity, box.poll().size());
            assertTrue(box.offerReply("after the client read"), "the bound is on unread replies, not on all");
        }
    }

    @Test
    void holdNamesTheLastStreamLineSentNeverAReplyTakenAfterIt() {
        Outbox box = new Outbox(4, 1);
        box.offerStream("g", bytes("cmd g (1,2,3)\n"), 0);
        box.poll();
        box.offerReply("pong\n");
        assertEquals(List.of("pong\n"), texts(box.poll()));
        Outbox.Held held = box.hold("ok stop arm\n");
        assertEquals("cmd g (1,2,3)\n", new String(held.lastSent(), java.nio.charset.StandardCharsets.US_ASCII));
        assertFalse(held.droppedUnsent(), "nothing was waiting");
        assertTrue(held.replied());
        Outbox fresh = new Outbox(4, 1);
        fresh.offerReply("pong\n");
        fresh.poll();
        assertEquals(null, fresh.hold("ok stop arm\n").lastSent(), "only replies were ever sent");
    }

    @Test
    void aReplyAloneWakesTheSelector() {
        int[] signals = new int[1];
        Outbox box = new Outbox(4, 1, () -> signals[0]++);
        assertTrue(box.offerReply("pong\n"));
        assertEquals(1, signals[0], "a reply on an empty box must be written without waiting for a stream line");
    }

    @Test
    void holdAndReleaseSayWhetherTheirReplyWasQueued() {
        Outbox box = new Outbox(1, 1);
        assertFalse(box.held());
        assertTrue(box.offerReply("r"));
        Outbox.Held held = box.hold("ok stop\n");
        assertFalse(held.replied(), "the reply queue was full: the client does not read");
        assertTrue(box.held());
        assertFalse(box.release("ok resume\n"), "still full: the client does not read");
        assertFalse(box.held());
        assertFalse(box.offerList("status", "begin status 0\nend status\n"), "a list is refused like any reply");
        box.poll();
        assertTrue(box.offerList("status", "begin status 0\nend status\n"));
    }

    @Test
    void repliesFillTheByteBoundExactly() {
        Outbox box = new Outbox(64, 1);
        String half = "x".repeat(Outbox.MAX_REPLY_BYTES / 2);
        assertTrue(box.offerReply(half));
        assertTrue(box.offerReply(half), "exactly MAX_REPLY_BYTES unsent is still within the bound");
        assertFalse(box.offerReply("x"), "one byte more is not");
    }

    @Test
    void afterFinishRepliesAreSwallowedNotCountedAsAClientThatDoesNotRead() {
        Outbox box = new Outbox(1, 1);
        box.finish("error:19 server shutting down\n");
        assertTrue(box.offerReply("pong\n"), "the connection is closing anyway: no second kick");
        assertEquals(List.of("error:19 server shutting down\n"), texts(box.poll()));
    }

    @Test
    void aStreamDepthBelowOneIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Outbox(4, 0));
        new Outbox(4, 1).streamDepth(1);
    }

    @Test
    void finishDrainsTheLastLineThenEnds() throws Exception {
        Outbox box = new Outbox(1, 1);
        box.offerReply("r1");
        box.offerStream("a", bytes("dropped on finish"), 0);
        box.finish("bye");
        box.offerStream("a", bytes("too late"), 0);
        assertEquals(List.of("r1", "bye"), texts(box.take()));
        assertTrue(box.take().isEmpty());
    }

    @Test
    void aSelectorIsToldOncePerEmptyToNonEmptyTurnAndPollsWithoutWaiting() {
        int[] signals = new int[1];
        Outbox box = new Outbox(4, 2, () -> signals[0]++);
        assertEquals(List.of(), box.poll());
        box.offerStream("a", bytes("1"), 0);
        box.offerStream("a", bytes("2"), 0);
        box.offerReply("r");
        assertEquals(1, signals[0], "one wake-up for a burst");
        assertEquals(List.of("r", "1", "2"), texts(box.poll()));
        box.offerStream("b", bytes("3"), 0);
        assertEquals(2, signals[0]);
        assertFalse(box.drained());
        box.finish("bye");
        assertEquals(3, signals[0], "finishing always wakes the consumer");
        assertEquals(List.of("bye"), texts(box.poll()));
        assertTrue(box.drained());
    }

    @Test
    void takeWaitsForAProducer() throws Exception {
        Outbox box = new Outbox(1, 1);
        Thread producer = new Thread(() -> {
            try {
                Thread.sleep(50); // real time: take() must be seen waiting on a thread that has not offered yet
            } catch (InterruptedException e) {
                return;
            }
            box.offerStream("a", bytes("late"), 0);
        }, "outbox-test-producer");
        producer.start();
        assertEquals(List.of("late"), texts(box.take()));
        producer.join();
    }

    @Test
    void aHeldStreamDropsWhatWaitsAndRefusesNewLinesUntilReleased() throws Exception {
        Outbox box = new Outbox(4, 2);
        box.offerStream("a", bytes("a1"), 0);
        Outbox.Held held = box.hold("stop\n");
        assertTrue(held.replied());
        assertTrue(held.droppedUnsent());
        assertEquals(null, held.lastSent(), "nothing was ever sent");
        assertFalse(box.offerStream("a", bytes("a2"), 0), "nothing is queued while held");
        assertTrue(box.held());
        assertEquals(List.of("stop\n"), texts(box.take()), "the queued line never follows the stop");
        assertTrue(box.release("resume\n"));
        assertTrue(box.offerStream("a", bytes("a3"), 0));
        assertEquals(List.of("resume\n", "a3"), texts(box.take()));
        assertEquals(0, box.drops(), "held lines are not slow-reader drops");
        for (int i = 0; i < 4; i++) {
            box.offerReply("r" + i);
        }
        assertFalse(box.hold("stop\n").replied(), "a full reply queue is reported");
        assertTrue(box.held(), "yet the stream is held");
    }

    @Test
    void holdReportsTheLineLastSentWhenItDropsANewerUnsentOne() throws Exception {
        Outbox box = new Outbox(4, 1);
        box.offerStream("a", bytes("cmd a (1,1,1)\n"), 0);
        box.offerStream("b", bytes("cmd b (2,2,2)\n"), 0);
        assertEquals(2, box.take().size());
        box.offerStream("a", bytes("cmd a (3,3,3)\n"), 0);
        Outbox.Held held = box.hold("stop\n");
        assertTrue(held.droppedUnsent());
        assertEquals("cmd b (2,2,2)\n", new String(held.lastSent(), java.nio.charset.StandardCharsets.US_ASCII));
        assertEquals(List.of("stop\n"), texts(box.take()));
        box.release("resume\n");
        assertFalse(box.hold("stop\n").droppedUnsent(), "nothing was waiting this time");
    }

    /**
     * The writer gets stream lines in the order they arrived, across senders: the glove's A, the
     * controller's B, then the glove's C replacing A must be written B then C, so the arm ends on
     * the newest command (C), as the observers were told, not on B.
     */
    @Test
    void streamLinesOfSeveralSendersAreWrittenInArrivalOrder() throws Exception {
        Outbox box = new Outbox(4, 1);
        box.offerStream("glove", bytes("A"), 1);
        box.offerStream("panel", bytes("B"), 2);
        box.offerStream("glove", bytes("C"), 3);
        assertEquals(List.of("B", "C"), texts(box.poll()));
        assertEquals("C", new String(box.hold("stop").lastSent(), java.nio.charset.StandardCharsets.US_ASCII),
                "the line the arm was really sent last is the newest");

        Outbox observer = new Outbox(4, 3);
        observer.offerStream("glove", bytes("g1"), 1);
        observer.offerStream("arm a", bytes("a1"), 2);
        observer.offerStream("glove", bytes("g2"), 3);
        observer.offerStream("state a", bytes("s1"), 4);
        observer.offerStream("arm a", bytes("a2"), 5);
        observer.offerStream("glove", bytes("g3"), 6);
        observer.offerStream("glove", bytes("g4"), 7);
        assertEquals(List.of("a1", "g2", "s1", "a2", "g3", "g4"), texts(observer.take()),
                "merged by arrival; the full slot lost its oldest");
    }

    @Test
    void aListFoldsOnlyWhileItIsTheNewestReplyAndRepliesAreBoundedInBytes() throws Exception {
        Outbox box = new Outbox(64, 1);
        assertFalse(box.listIsNewestReply("status"));
        assertTrue(box.offerList("status", "begin status 0\nend status\n"));
        assertTrue(box.listIsNewestReply("status"), "a second status now is answered by the unsent one");
        assertFalse(box.listIsNewestReply("recordings"));
        assertTrue(box.offerReply("pong\n"));
        assertFalse(box.listIsNewestReply("status"), "a reply after the list: a new list is built");
        box.poll();
        assertFalse(box.listIsNewestReply("status"), "a written list answers nothing more");

        String big = "x".repeat(Outbox.MAX_REPLY_BYTES / 2);
        assertTrue(box.offerReply(big));
        assertFalse(box.offerReply(big + big), "over the byte bound the client counts as not reading");
        box.poll();
        assertTrue(box.offerReply(big + big + big), "one reply is always taken, however long");
    }
}
