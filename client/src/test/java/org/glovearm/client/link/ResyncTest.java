// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.glovearm.protocol.BoardReply;
import org.junit.jupiter.api.Test;

/** The resynchronisation alone, on stepped time: two reports, a banner's shortcut, three silent queries. */
class ResyncTest {
    private static final long TIMEOUT_NS = 1_000;
    private static final byte[] QUERY = {'?'};
    private static final byte[] NOTHING = {};
    private static final BoardReply REPORT = BoardReply.parse("<run|A:90,90,90|C:0>");

    @Test
    void linesBeforeTheFirstReportAreDroppedAndTheSecondReportEndsIt() {
        Resync r = new Resync(TIMEOUT_NS);
        assertArrayEquals(QUERY, r.query(0));
        assertEquals(Resync.Step.DROPPED, r.onLine(BoardReply.parse("ok")));
        assertEquals(Resync.Step.DROPPED, r.onLine(BoardReply.parse("error:1")));
        assertEquals(Resync.Step.DROPPED, r.onLine(BoardReply.parse("[MSG:timeout: hold]")));
        assertEquals(Resync.Step.QUERY_AGAIN, r.onLine(REPORT));
        assertArrayEquals(QUERY, r.query(10));
        assertEquals(Resync.Step.DROPPED, r.onLine(BoardReply.parse("ok")), "a late reply after the first report");
        assertEquals(Resync.Step.DONE, r.onLine(REPORT));
    }

    @Test
    void aBannerEndsItAtOnceWhicheverReportItWaitsFor() {
        Resync first = new Resync(TIMEOUT_NS);
        first.query(0);
        assertEquals(Resync.Step.DONE, first.onLine(BoardReply.parse("glovearm 0.1.0 reset:watchdog")));
        Resync second = new Resync(TIMEOUT_NS);
        second.query(0);
        second.onLine(REPORT);
        second.query(1);
        assertEquals(Resync.Step.DONE, second.onLine(BoardReply.parse("glovearm 0.1.0 reset:power")));
    }

    @Test
    void aQueryIsRepeatedAfterItsTimeoutAndTheThirdSilentOneMeansGone() throws Exception {
        Resync r = new Resync(TIMEOUT_NS);
        r.query(0);
        assertArrayEquals(NOTHING, r.onTick(TIMEOUT_NS - 1));
        assertArrayEquals(QUERY, r.onTick(TIMEOUT_NS));
        assertEquals(2 * TIMEOUT_NS, r.deadlineNs());
        assertArrayEquals(QUERY, r.onTick(2 * TIMEOUT_NS));
        assertThrows(Resync.Silent.class, () -> r.onTick(3 * TIMEOUT_NS));
    }

    @Test
    void theFirstReportGivesTheSecondQueryItsOwnThreeTries() throws Exception {
        Resync r = new Resync(TIMEOUT_NS);
        r.query(0);
        r.onTick(TIMEOUT_NS);
        r.onTick(2 * TIMEOUT_NS); // the third query: one more silence would end it
        assertEquals(Resync.Step.QUERY_AGAIN, r.onLine(REPORT));
        r.query(2 * TIMEOUT_NS + 5);
        long t = 3 * TIMEOUT_NS + 5;
        assertArrayEquals(QUERY, r.onTick(t));
        assertArrayEquals(QUERY, r.onTick(t + TIMEOUT_NS));
        assertThrows(Resync.Silent.class, () -> r.onTick(t + 2 * TIMEOUT_NS));
    }
}
