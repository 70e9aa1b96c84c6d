// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class LineFramerTest {
    /** Records lines as themselves and overflows as "!N". */
    private static final class Recorder implements LineFramer.Sink {
        final List<String> events = new ArrayList<>();

        @Override
        public void onLine(String line) {
            events.add(line);
        }

        @Override
        public void onOverflow(long droppedBytes) {
            events.add("!" + droppedBytes);
        }
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.ISO_8859_1);
    }

    @Test
    void aSinkOfTwoCallbacksGetsTheLinesAndTheOverflowsInOrder() {
        List<String> seen = new ArrayList<>();
        LineFramer framer = new LineFramer(4);
        byte[] in = "ab\nabcdefgh\ncd\n".getBytes(StandardCharsets.US_ASCII);
        framer.feed(in, 0, in.length, LineFramer.Sink.of(seen::add, dropped -> seen.add("overflow " + dropped)));
        assertEquals(List.of("ab", "overflow 8", "cd"), seen);
    }

    @Test
    void splitReadsAndManyLinesPerReadGiveTheSameLines() {
        String stream = "(1,2,3)\n(90,90,90)\r\n\n(180,0,7)\n";
        List<String> expected = List.of("(1,2,3)", "(90,90,90)", "", "(180,0,7)");
        Random random = new Random(42);
        for (int trial = 0; trial < 200; trial++) {
            LineFramer framer = new LineFramer(32);
            Recorder r = new Recorder();
            byte[] bytes = ascii(stream);
            int pos = 0;
            while (pos < bytes.length) {
                int n = Math.min(bytes.length - pos, 1 + random.nextInt(6));
                framer.feed(bytes, pos, n, r);
                pos += n;
            }
            assertEquals(expected, r.events);
        }
    }

    @Test
    void missingNewlineKeepsThePartialLinePending() {
        LineFramer framer = new LineFramer(32);
        Recorder r = new Recorder();
        framer.feed(ascii("(1,2,3)"), 0, 7, r);
        assertEquals(List.of(), r.events);
        assertEquals(7, framer.pendingBytes());
        framer.reset();
        framer.feed(ascii("(4,5,6)\n"), 0, 8, r);
        assertEquals(List.of("(4,5,6)"), r.events);
    }

    @Test
    void lineAtTheLimitPassesAndOneByteMoreOverflows() {
        LineFramer framer = new LineFramer(5);
        Recorder r = new Recorder();
        byte[] b = ascii("12345\n12345\r\n123456\n1234567\r\nok\n");
        framer.feed(b, 0, b.length, r);
        assertEquals(List.of("12345", "12345", "!6", "!8", "ok"), r.events);
    }

    @Test
    void hugeLineIsDroppedWithoutBufferingAndTheNextLineSurvives() {
        LineFramer framer = new LineFramer(16);
        Recorder r = new Recorder();
        byte[] junk = new byte[1 << 16];
        new Random(7).nextBytes(junk);
        for (int i = 0; i < junk.length; i++) {
            if (junk[i] == '\n') {
                junk[i] = 'x';
            }
        }
        for (int i = 0; i < 64; i++) { // 4 MiB of hostile input in 64 KiB reads
            framer.feed(junk, 0, junk.length, r);
        }
        assertEquals(List.of(), r.events);
        framer.feed(ascii("\n(1,1,1)\n"), 0, 9, r);
        assertEquals(List.of("!" + (64L << 16), "(1,1,1)"), r.events);
    }

    @Test
    void nonAsciiBytesArriveUnchangedForTheCodecToReject() {
        LineFramer framer = new LineFramer(16);
        Recorder r = new Recorder();
        byte[] b = {(byte) 0xff, 0, (byte) 0x80, '\n'};
        framer.feed(b, 0, b.length, r);
        assertEquals(1, r.events.size());
        assertEquals("\u00ff\u0000\u0080", r.events.get(0));
        assertEquals(ErrorCode.BAD_SYNTAX,
                assertThrows(ProtocolException.class, () -> ArmCommandCodec.parse(r.events.get(0))).code());
    }

    @Test
    void feedAllReadsAStreamToItsEndInWhateverChunksItGives() throws Exception {
        byte[] bytes = ascii("(1,2,3)\n" + "x".repeat(1000) + "\n(4,5,6)\npartial");
        // A stream that hands out one to seven bytes a read, as a serial port does.
        java.io.InputStream trickle = new java.io.ByteArrayInputStream(bytes) {
            private final Random random = new Random(5);

            @Override
            public synchronized int read(byte[] b, int off, int len) {
                return super.read(b, off, Math.min(len, 1 + random.nextInt(7)));
            }
        };
        LineFramer framer = new LineFramer(16);
        Recorder r = new Recorder();
        framer.feedAll(trickle, r);
        assertEquals(List.of("(1,2,3)", "!1000", "(4,5,6)"), r.events);
        assertEquals(7, framer.pendingBytes(), "the unterminated tail stays pending");
    }

    @Test
    void refusesANonPositiveLimit() {
        assertThrows(IllegalArgumentException.class, () -> new LineFramer(0));
        assertThrows(IllegalArgumentException.class, () -> new LineFramer(-1));
    }

    @Test
    void aLimitOfOneByteIsTheSmallestThatWorks() {
        LineFramer framer = new LineFramer(1);
        Recorder r = new Recorder();
        byte[] stream = ascii("a\nbc\n\nd\r\n");
        framer.feed(stream, 0, stream.length, r);
        assertEquals(List.of("a", "!2", "", "d"), r.events);
    }

    @Test
    void aReadOfNoBytesIsNotTheEndOfTheStream() throws Exception {
        // InputStream.read promises -1 at the end; a stream that hands out 0 bytes now and then
        // (as some adapters do) has not ended, and what follows must still be read.
        java.io.InputStream stuttering = new java.io.ByteArrayInputStream(ascii("(1,2,3)\n(4,5,6)\n")) {
            private boolean empty = true;

            @Override
            public synchronized int read(byte[] b, int off, int len) {
                empty = !empty;
                return empty ? 0 : super.read(b, off, Math.min(len, 3));
            }
        };
        Recorder r = new Recorder();
        new LineFramer(16).feedAll(stuttering, r);
        assertEquals(List.of("(1,2,3)", "(4,5,6)"), r.events);
    }
}
