// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.glovearm.protocol.net.NetError;
import org.glovearm.protocol.net.ServerMessage;
import org.junit.jupiter.api.Test;

class RefusalsTest {
    private static final long SECOND_NS = 1_000_000_000L;

    @Test
    void aFloodIsCountedInFullButLoggedOnlyAtTheBucketsRate() {
        Refusals r = new Refusals(3, 1);
        long now = 5 * SECOND_NS;
        int logged = 0;
        for (int i = 0; i < 10_000; i++) {
            if (r.refuse(NetError.AUTH_FAILED, now) >= 0) {
                logged++;
            }
        }
        assertEquals(3, logged, "a burst of 3, then nothing within the same instant");
        // One second later one more line is allowed, and it tells what was held back.
        assertEquals(10_000 - 3, r.refuse(NetError.AUTH_FAILED, now + SECOND_NS));
        assertEquals(-1, r.refuse(NetError.AUTH_FAILED, now + SECOND_NS));
        // A long quiet time refills only up to the burst.
        long later = now + 3600 * SECOND_NS;
        assertEquals(1, r.refuse(NetError.UNSUPPORTED_VERSION, later));
        assertEquals(0, r.refuse(NetError.BAD_SYNTAX, later));
        assertEquals(0, r.refuse(NetError.NAME_IN_USE, later));
        assertEquals(-1, r.refuse(NetError.HANDSHAKE_REQUIRED, later));
        assertEquals(new ServerMessage.Refused(10_002, 1, 1, 1, 1, 0), r.status());
    }

    @Test
    void eachErrorCountsUnderItsKind() {
        Refusals r = new Refusals(1, 1);
        r.refuse(NetError.LINE_TOO_LONG, 0);
        r.refuse(NetError.UNKNOWN_COMMAND, 0);
        r.refuse(NetError.SERVER_FULL, 0);
        assertEquals(new ServerMessage.Refused(0, 0, 2, 0, 0, 1), r.status());
    }
}
