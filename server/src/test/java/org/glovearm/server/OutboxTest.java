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
    private static List<String> texts(List<Outbox.Item> items) {
        return items.stream().map(Outbox.Item::text).collect(Collectors.toList());
    }

    @Test
    void latestValueWinsPerSenderAndDropsAreCounted() throws Exception {
        Outbox box = new Outbox(4);
        for (int i = 0; i < 1000; i++) {
            box.offerStream("a", "a" + i, i);
            box.offerStream("b", "b" + i, i);
        }
        assertEquals(List.of("a999", "b999"), texts(box.take()));
        assertEquals(2 * 999, box.drops());
    }

    @Test
    void repliesComeFirstAndTheirQueueIsBounded() throws Exception {
        Outbox box = new Outbox(2);
        box.offerStream("a", "cmd", 0);
        assertTrue(box.offerReply("r1"));
        assertTrue(box.offerReply("r2"));
        assertFalse(box.offerReply("r3"), "a full reply queue reports the client as not reading");
        assertEquals(List.of("r1", "r2", "cmd"), texts(box.take()));
    }

    @Test
    void finishDrainsTheLastLineThenEnds() throws Exception {
        Outbox box = new Outbox(1);
        box.offerReply("r1");
        box.offerStream("a", "dropped on finish", 0);
        box.finish("bye");
        box.offerStream("a", "too late", 0);
        assertEquals(List.of("r1", "bye"), texts(box.take()));
        assertTrue(box.take().isEmpty());
    }

    @Test
    void takeWaitsForAProducer() throws Exception {
        Outbox box = new Outbox(1);
        Thread producer = new Thread(() -> {
            try {
                Thread.sleep(50);
            } catch (InterruptedException e) {
                return;
            }
            box.offerStream("a", "late", 0);
        }, "outbox-test-producer");
        producer.start();
        assertEquals(List.of("late"), texts(box.take()));
        producer.join();
    }
}
