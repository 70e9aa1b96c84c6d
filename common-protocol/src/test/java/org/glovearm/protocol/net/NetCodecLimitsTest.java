// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Every limit of the TCP grammar at its edge (the last value taken, the first refused) and every
 * refusal by the code and the words a peer sees: a check that is deleted or off by one shows here,
 * not only as "some exception".
 */
class NetCodecLimitsTest {
    private static NetProtocolException client(String line) {
        return assertThrows(NetProtocolException.class, () -> NetCodec.parseClient(line), line);
    }

    private static NetProtocolException server(String line) {
        return assertThrows(NetProtocolException.class, () -> NetCodec.parseServer(line), line);
    }

    @Test
    void aClientLineOfTheCapIsReadAndOneByteMoreIsLineTooLong() throws Exception {
        // 256 bytes: a hello padded with a long token is still a hello.
        String prefix = "hello v=1 role=source name=g token=";
        String atCap = prefix + "t".repeat(NetCodec.MAX_CLIENT_LINE_BYTES - prefix.length());
        assertEquals(NetCodec.MAX_CLIENT_LINE_BYTES, atCap.length());
        // 128 is the token's own limit, so this one is refused for the token, not the length.
        assertEquals(NetError.BAD_SYNTAX, client(atCap).error());
        // A line over the cap is error 3 whatever it says: the cap is checked before the verb.
        NetProtocolException tooLong = client("ping" + " ".repeat(NetCodec.MAX_CLIENT_LINE_BYTES - 3));
        assertEquals(NetError.LINE_TOO_LONG, tooLong.error());
        assertEquals("257 characters, at most 256", tooLong.getMessage());
        assertEquals(NetError.LINE_TOO_LONG, client("x".repeat(NetCodec.MAX_CLIENT_LINE_BYTES + 1)).error());
        assertEquals(NetError.UNKNOWN_COMMAND, client("x".repeat(NetCodec.MAX_CLIENT_LINE_BYTES)).error());
    }

    @Test
    void aServerLineOfTheCapIsReadAndOneByteMoreIsLineTooLong() throws Exception {
        String detail = "d".repeat(NetCodec.MAX_SERVER_LINE_BYTES - "ok status ".length());
        ServerMessage ok = NetCodec.parseServer("ok status " + detail);
        assertEquals(new ServerMessage.Ok("status", detail), ok);
        assertEquals(NetError.LINE_TOO_LONG, server("ok status " + detail + "d").error());
        // 513 bytes of an unknown reply: line too long, not "unknown reply".
        assertEquals(NetError.LINE_TOO_LONG, server("x".repeat(NetCodec.MAX_SERVER_LINE_BYTES + 1)).error());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "ping extra                         | 'ping' takes 0 arguments, got 1",
        "status now                         | 'status' takes 0 arguments, got 1",
        "recordings all                     | 'recordings' takes 0 arguments, got 1",
        "bye now                            | 'bye' takes 0 arguments, got 1",
        "follow                             | 'follow' takes 1 arguments, got 0",
        "follow a b                         | 'follow' takes 1 arguments, got 2",
        "send arm-1 (1,2,3) (4,5,6)         | 'send' takes 2 arguments, got 3",
        "stop arm-1 now                     | 'stop' takes 1 arguments, got 2",
        "resume arm-1 now                   | 'resume' takes 1 arguments, got 2",
        "replay wave                        | 'replay' takes 2 arguments, got 1",
        "replay wave arm-1 twice            | 'replay' takes 2 arguments, got 3",
        "record start glove-1 wave extra    | 'record' takes 2..3 arguments, got 4",
    })
    void aVerbWithTooManyOrTooFewArgumentsSaysHowManyItTakes(String line, String message) {
        NetProtocolException e = client(line);
        assertEquals(NetError.BAD_SYNTAX, e.error());
        assertEquals(message, e.getMessage(), line);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "pong now                                   | 'pong' takes 0 arguments, got 1",
        "stop now                                   | 'stop' takes 0 arguments, got 1",
        "resume now                                 | 'resume' takes 0 arguments, got 1",
        "cmd glove-1 (1,2,3) x                      | 'cmd' takes 2 arguments, got 3",
        "begin status 2 x                           | 'begin' takes 2 arguments, got 3",
        "end status x                               | 'end' takes 1 arguments, got 2",
        "welcome v=1 name=g role=source idle_ms=1 v=1 | 'welcome' takes 4 arguments, got 5",
        "recording name=a lines=1 duration_ms=1 lines=2 | 'recording' takes 3 arguments, got 4",
        "client name=a role=arm follow=- in=0 out=0 drops=0 p50_us=0 p99_us=0 max_us=0 stopped=0 in=1 | 'client' takes 10 arguments, got 11",
    })
    void aServerReplyWithTheWrongArityIsRefusedForIt(String line, String message) {
        NetProtocolException e = server(line);
        assertEquals(NetError.BAD_SYNTAX, e.error());
        assertEquals(message, e.getMessage(), line);
    }

    @Test
    void namesAndTokensHaveTheirLengthLimitsExactly() throws Exception {
        String name48 = "n".repeat(NetCodec.MAX_NAME_CHARS);
        assertTrue(NetCodec.isValidName(name48));
        assertFalse(NetCodec.isValidName(name48 + "n"));
        assertEquals(new ClientMessage.Follow(name48), NetCodec.parseClient("follow " + name48));
        assertEquals(NetError.BAD_SYNTAX, client("follow " + name48 + "n").error());
        String token128 = "t".repeat(NetCodec.MAX_TOKEN_CHARS);
        assertTrue(NetCodec.isValidToken(token128));
        assertFalse(NetCodec.isValidToken(token128 + "t"));
        assertFalse(NetCodec.isValidToken(""));
        assertFalse(NetCodec.isValidToken(null));
        assertFalse(NetCodec.isValidName(null));
    }

    @Test
    void theAlphabetsEndExactlyWhereTheyShould() {
        // The first and last character of each range is in; its neighbours in ASCII are out.
        for (String in : List.of("a", "z", "A", "Z", "0", "9", "_", "-")) {
            assertTrue(NetCodec.isValidName("x" + in), in);
            assertTrue(NetCodec.isValidToken("x" + in), in);
        }
        for (String out : List.of("`", "{", "@", "[", "/", ":", " ", "\u00e9")) {
            assertFalse(NetCodec.isValidName("x" + out), out);
            assertFalse(NetCodec.isValidToken("x" + out), out);
        }
        assertTrue(NetCodec.isValidName("a.b"));
        assertFalse(NetCodec.isValidToken("a.b"));
    }

    @Test
    void numbersHaveEighteenDigitsAndIntegersStopAtTheirMaximum() throws Exception {
        String eighteen = "9".repeat(18);
        assertEquals(new ServerMessage.RecordingEntry("a", Long.parseLong(eighteen), 0),
                NetCodec.parseServer("recording name=a lines=" + eighteen + " duration_ms=0"));
        assertEquals(NetError.BAD_SYNTAX, server("recording name=a lines=1" + eighteen + " duration_ms=0").error());
        assertEquals(new ServerMessage.Begin("status", Integer.MAX_VALUE),
                NetCodec.parseServer("begin status " + Integer.MAX_VALUE));
        NetProtocolException tooLarge = server("begin status " + (Integer.MAX_VALUE + 1L));
        assertTrue(tooLarge.getMessage().contains("number too large: 2147483648"), tooLarge.getMessage());
    }

    @Test
    void aCommandOfTwentyOneCharactersIsTheLongestTaken() throws Exception {
        assertEquals(new ClientMessage.Publish(new ArmCommand(180, 180, 180)), NetCodec.parseClient("(180,180,180)"));
        assertEquals(new ClientMessage.Publish(new ArmCommand(180, 180, 180, 180, 180)),
                NetCodec.parseClient("(180,180,180,180,180)"));
        NetProtocolException e = client("(180,180,180,180,180,)");
        assertEquals(NetError.BAD_SYNTAX, e.error());
        assertTrue(e.getMessage().contains("a command is at most 21 characters, found 22"), e.getMessage());
        NetProtocolException fourteen = client("(180,180,180,)");
        assertEquals(NetError.BAD_SYNTAX, fourteen.error());
        assertTrue(fourteen.getMessage().contains("w angle expected at column 14"), fourteen.getMessage());
    }

    @Test
    void aCarriageReturnInsideACommandIsNamedAsSuch() {
        // Wherever the CR is, even first: the words say what the peer got wrong.
        for (String line : List.of("send arm-1 \r(1,2,3)", "send arm-1 (1,2,3)\r", "(1,2\r,3)")) {
            NetProtocolException e = client(line);
            assertEquals(NetError.BAD_SYNTAX, e.error());
            assertTrue(e.getMessage().contains("a CR is allowed only right before the LF"), e.getMessage());
        }
    }

    @Test
    void emptyFieldsAndHalfKeyValuesAreNamed() {
        assertTrue(client("ping  ").getMessage().contains("fields are separated by exactly one space"));
        assertTrue(client(" ping").getMessage().contains("fields are separated by exactly one space"));
        assertTrue(client("hello v= role=arm name=x").getMessage().contains("expected key=value, found 'v='"));
        assertTrue(client("hello =1 role=arm name=x").getMessage().contains("expected key=value, found '=1'"));
        assertTrue(client("hello v=1 role=arm name=x name=y").getMessage().contains("key 'name' given twice"));
    }

    @Test
    void recordTakesAStartWithAnOptionalNameOrAStop() throws Exception {
        assertEquals(new ClientMessage.RecordStart("g", "w"), NetCodec.parseClient("record start g w"));
        assertEquals(new ClientMessage.RecordStop("g"), NetCodec.parseClient("record stop g"));
        for (String line : List.of("record stop g w", "record stop", "record", "record pause g")) {
            assertTrue(client(line).getMessage().contains("expected 'record start SOURCE [NAME]' or 'record stop SOURCE'"), line);
        }
    }

    @Test
    void aClientEntryChecksTheNameItFollows() throws Exception {
        String entry = "client name=a role=arm follow=%s in=0 out=0 drops=0 p50_us=0 p99_us=0 max_us=0 stopped=0";
        ServerMessage.ClientEntry following = (ServerMessage.ClientEntry) NetCodec.parseServer(String.format(entry, "glove-1"));
        assertEquals("glove-1", following.status().follow());
        assertEquals("-", ((ServerMessage.ClientEntry) NetCodec.parseServer(String.format(entry, "-"))).status().follow());
        assertTrue(server(String.format(entry, "a/b")).getMessage().contains("'a/b' is not a name"));
    }

    @Test
    void everyKnownErrorCodeIsReadBackAsItself() throws Exception {
        Set<String> descriptions = new HashSet<>();
        for (NetError error : NetError.values()) {
            ServerMessage.Error read = (ServerMessage.Error) NetCodec.parseServer("error:" + error.code() + " why");
            assertEquals(error, read.error());
            assertEquals("why", read.detail());
            assertEquals(error, NetError.ofCode(error.code()));
            // Each refusal reads as its own words, so a client can say which it was.
            assertFalse(error.description().isBlank(), error.name());
            assertTrue(descriptions.add(error.description()), "description used twice: " + error.description());
        }
        assertNull(NetError.ofCode(0));
        assertEquals(new ServerMessage.Error(NetError.TOO_SLOW, ""), NetCodec.parseServer("error:21"));
    }

    @Test
    void echoedTextIsCutAtFortyCharactersAndOnlyPrintableAsciiShowsAsItself() {
        String forty = "p".repeat(40);
        assertEquals(forty, NetCodec.printable(forty));
        assertEquals(forty + "...", NetCodec.printable(forty + "q"));
        assertEquals("a b~\\x7f\\x1f", NetCodec.printable("a b~\u007f\u001f"));
        // The cut counts what is shown: escapes use up the forty characters too.
        assertEquals("\\x00".repeat(10) + "...", NetCodec.printable("\u0000".repeat(41)));
    }
}
