// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.EnumSet;
import java.util.Set;
import org.glovearm.protocol.ErrorCode;
import org.junit.jupiter.api.Test;

/** The TCP table's codes 1..4 are the serial line's: same number, same words (the one source is ErrorCode). */
class NetErrorTest {
    private static final Set<ErrorCode> SHARED = EnumSet.of(ErrorCode.BAD_SYNTAX, ErrorCode.ANGLE_OUT_OF_RANGE,
            ErrorCode.LINE_TOO_LONG, ErrorCode.UNKNOWN_COMMAND);

    @Test
    void theSharedCodesCarryTheSerialNumberAndWords() {
        for (ErrorCode serial : SHARED) {
            NetError net = NetError.of(serial);
            assertEquals(serial.name(), net.name());
            assertEquals(serial.code(), net.code(), serial.name());
            assertEquals(serial.description(), net.description(), serial.name());
            assertSame(net, NetError.ofCode(serial.code()));
        }
        assertEquals("unknown command or setting", NetError.UNKNOWN_COMMAND.description(), "the drifted text is one again");
    }

    @Test
    void theBoardsOwnCodesHaveNoTwinAndReadAsBadSyntax() {
        for (ErrorCode serial : EnumSet.complementOf(EnumSet.copyOf(SHARED))) {
            assertSame(NetError.BAD_SYNTAX, NetError.of(serial), serial.name());
        }
        for (NetError net : NetError.values()) {
            if (net.code() >= 10) {
                assertNull(sharedTwin(net), net + " is the server's own");
            }
        }
    }

    private static ErrorCode sharedTwin(NetError net) {
        for (ErrorCode serial : SHARED) {
            if (serial.code() == net.code()) {
                return serial;
            }
        }
        return null;
    }
}
