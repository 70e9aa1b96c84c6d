package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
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
                Thread.sleep(50);
            } catch (InterruptedException e) {
                return;
            }
            box.offerStream("a", bytes("late"), 0);
        }, "outbox-test-producer");
        producer.start();
        assertEquals(List.of("late"), texts(box.take()));
        producer.join();
    }
}
