// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class BoardReplyTest {
    @Test
    void okAndErrorsAnswerALine() {
        assertSame(BoardReply.Ok.INSTANCE, BoardReply.parse("ok"));
        BoardReply.Rejected r = assertInstanceOf(BoardReply.Rejected.class, BoardReply.parse("error:6"));
        assertEquals(6, r.code());
        assertEquals(ErrorCode.STOPPED, r.known());
        assertTrue(r.answersALine());
        assertTrue(BoardReply.Ok.INSTANCE.answersALine());
        assertEquals(BoardReply.Rejected.of(ErrorCode.BAD_SYNTAX), BoardReply.parse("error:1"));
        assertEquals("error:1", BoardReply.Rejected.of(ErrorCode.BAD_SYNTAX).line());
    }

    @ParameterizedTest
    @ValueSource(strings = {"error:", "error:x", "error:-1", "error:99999999999999", "error:1 2"})
    void anErrorWithoutANumberStillAnswersTheLine(String line) {
        BoardReply.Rejected r = assertInstanceOf(BoardReply.Rejected.class, BoardReply.parse(line));
        assertEquals(-1, r.code());
        assertNull(r.known());
        assertEquals(line, r.line());
    }

    @Test
    void anErrorNumberOutsideTheTableIsKeptButNotKnown() {
        BoardReply.Rejected r = assertInstanceOf(BoardReply.Rejected.class, BoardReply.parse("error:99"));
        assertEquals(99, r.code());
        assertNull(r.known());
    }

    @Test
    void bannersCarryVersionAndCause() {
        BoardReply.Banner b = assertInstanceOf(BoardReply.Banner.class, BoardReply.parse("glovearm 0.1.0 reset:brownout"));
        assertEquals("0.1.0", b.version());
        assertEquals("brownout", b.cause());
        assertEquals("glovearm 0.1.0 reset:brownout", b.line());
        assertEquals(new BoardReply.Banner("0.1.0", ""), BoardReply.parse("glovearm 0.1.0"));
        assertEquals("glovearm 0.1.0", new BoardReply.Banner("0.1.0", "").line());
        assertFalse(b.answersALine());
    }

    @Test
    void statusReportsAreReadFieldByField() {
        BoardReply.Status s = assertInstanceOf(BoardReply.Status.class,
                BoardReply.parse("<run|A:90,45,180,90,90|C:1>"));
        assertEquals("run", s.state());
        assertEquals(List.of(90, 45, 180, 90, 90), s.anglesDeg());
        assertTrue(s.checkMode());
        assertEquals("<run|A:90,45,180,90,90|C:1>", s.line());
        assertEquals(s, BoardReply.Status.of("run", List.of(90, 45, 180, 90, 90), true));
        assertEquals("<off|A:0,0,0|C:0>", BoardReply.Status.of("off", List.of(0, 0, 0), false).line());
    }

    @ParameterizedTest
    @ValueSource(strings = {"<", "<run", "<run|A:9", "<run|A:1,,2|C:0>", "<run|A:x|C:0>", "<|>", "<run|A:1234|C:0>"})
    void aTruncatedOrGarbledReportIsStillAReportWithNoAngles(String line) {
        BoardReply.Status s = assertInstanceOf(BoardReply.Status.class, BoardReply.parse(line));
        assertTrue(s.anglesDeg().isEmpty() || line.equals("<run|A:9"), line);
        assertFalse(s.checkMode());
    }

    @Test
    void messagesAndEverythingElse() {
        assertEquals(new BoardReply.Message("timeout: safe pose"), BoardReply.parse("[MSG:timeout: safe pose]"));
        assertEquals("[MSG:x]", new BoardReply.Message("x").line());
        for (String line : new String[] {"", "OK", "ok ", " ok", "glovearm", "[MSG:no end", "$0=544", "\u0000\u00ff",
                "x".repeat(10_000)}) {
            BoardReply r = BoardReply.parse(line);
            assertInstanceOf(BoardReply.Other.class, r, line);
            assertEquals(line, r.line());
            assertFalse(r.answersALine());
        }
    }

    @Test
    void everyKindRoundTrips() {
        for (String line : new String[] {"ok", "error:4", "glovearm 0.1.0 reset:watchdog", "<stop|A:1,2,3,4,5|C:0>",
                "[MSG:settings restored to defaults]", "hello"}) {
            assertEquals(line, BoardReply.parse(line).line());
        }
    }

    @Test
    void anErrorNumberIsNineDigitsAtMostAndMayContainEveryDigit() {
        // Nine digits always fit an int; a tenth could overflow, so such a reply still answers the
        // line but carries no code.
        assertEquals(123456789, ((BoardReply.Rejected) BoardReply.parse("error:123456789")).code());
        assertEquals(-1, ((BoardReply.Rejected) BoardReply.parse("error:1234567890")).code());
        assertEquals(0, ((BoardReply.Rejected) BoardReply.parse("error:0")).code());
        assertEquals(9, ((BoardReply.Rejected) BoardReply.parse("error:9")).code());
        assertEquals(-1, ((BoardReply.Rejected) BoardReply.parse("error:/")).code());
        assertEquals(-1, ((BoardReply.Rejected) BoardReply.parse("error::")).code());
    }

    @Test
    void aBannerWithAnEmptyVersionStillHasItsCause() {
        // "glovearm " then " reset:x": the cause marker right at the start of what follows the prefix.
        BoardReply.Banner b = assertInstanceOf(BoardReply.Banner.class, BoardReply.parse("glovearm  reset:por"));
        assertEquals("", b.version());
        assertEquals("por", b.cause());
        assertEquals("glovearm  reset:por", b.line());
        // The last " reset:" is the cause marker; a version cannot hide a second one.
        assertEquals(new BoardReply.Banner("1 reset:a", "b"), BoardReply.parse("glovearm 1 reset:a reset:b"));
    }

    @Test
    void aReportWithNoStateWordHasAnEmptyState() {
        assertEquals("", ((BoardReply.Status) BoardReply.parse("<|A:1,2|C:1>")).state());
        assertEquals(List.of(1, 2), ((BoardReply.Status) BoardReply.parse("<|A:1,2|C:1>")).anglesDeg());
        assertEquals("run", ((BoardReply.Status) BoardReply.parse("<run>")).state());
        assertEquals("run", ((BoardReply.Status) BoardReply.parse("<run")).state(), "a report cut short");
        assertEquals("", ((BoardReply.Status) BoardReply.parse("<")).state());
        assertEquals(List.of(), ((BoardReply.Status) BoardReply.parse("<run|C:1>")).anglesDeg(), "no A: field");
        assertTrue(((BoardReply.Status) BoardReply.parse("<run|C:1>")).checkMode());
        assertFalse(((BoardReply.Status) BoardReply.parse("<run|C:2>")).checkMode());
        assertEquals(List.of(0, 9, 180), ((BoardReply.Status) BoardReply.parse("<run|A:0,9,180>")).anglesDeg());
    }

    @Test
    void anOversizedLineIsKeptWhole() {
        // A board that floods one line: nothing of it is dropped, whatever kind it parses to.
        String angles = "1,".repeat(5_000) + "1";
        BoardReply.Status s = assertInstanceOf(BoardReply.Status.class, BoardReply.parse("<run|A:" + angles + "|C:0>"));
        assertEquals(5_001, s.anglesDeg().size());
        String msg = "[MSG:" + "m".repeat(10_000) + "]";
        assertEquals(msg, BoardReply.parse(msg).line());
        String err = "error:" + "7".repeat(10_000);
        assertEquals(err, BoardReply.parse(err).line());
        assertEquals(-1, ((BoardReply.Rejected) BoardReply.parse(err)).code());
    }

    @Test
    void eachReplyPrintsAsItsWireLine() {
        // Logs and doctor print replies with toString(); what they print must be what the board sent.
        for (String line : new String[] {"ok", "error:4", "error:zz", "glovearm 0.1.0 reset:watchdog", "glovearm 0.0.9",
                "<stop|A:1,2,3,4,5|C:0>", "[MSG:settings restored to defaults]", "hello", ""}) {
            BoardReply r = BoardReply.parse(line);
            assertEquals(line, r.toString(), line);
            assertEquals(r.line(), r.toString(), line);
        }
        assertEquals("error:1", BoardReply.Rejected.of(ErrorCode.BAD_SYNTAX).toString());
    }
}
