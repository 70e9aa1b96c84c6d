// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.LineFramer;
import org.junit.jupiter.api.Test;

class NetCodecTest {
    private static final ArmCommand CMD = new ArmCommand(10, 90, 180);

    /** Frames a byte stream as the server does and parses each line; errors become "!CODE". */
    private static List<String> decodeClientStream(byte[] bytes, Random chunking) {
        List<String> out = new ArrayList<>();
        LineFramer framer = new LineFramer(NetCodec.MAX_CLIENT_LINE_BYTES);
        LineFramer.Sink sink = new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                try {
                    out.add(NetCodec.parseClient(line).line());
                } catch (NetProtocolException e) {
                    out.add("!" + e.error().code());
                }
            }

            @Override
            public void onOverflow(long droppedBytes) {
                out.add("!" + NetError.LINE_TOO_LONG.code());
            }
        };
        int pos = 0;
        while (pos < bytes.length) {
            int n = Math.min(bytes.length - pos, 1 + chunking.nextInt(9));
            framer.feed(bytes, pos, n, sink);
            pos += n;
        }
        return out;
    }

    @Test
    void everyClientMessageRoundTrips() throws Exception {
        List<ClientMessage> all = List.of(
                new ClientMessage.Hello(1, Role.SOURCE, "glove-1", "abc_DEF-123", null),
                new ClientMessage.Hello(1, Role.ARM, "arm.left", "t", "glove-1"),
                new ClientMessage.Hello(1, Role.OBSERVER, "phone", null, null),
                new ClientMessage.Publish(CMD),
                new ClientMessage.Send("arm-1", CMD),
                new ClientMessage.Follow("glove-2"),
                new ClientMessage.RecordStart("glove-1", null),
                new ClientMessage.RecordStart("glove-1", "wave"),
                new ClientMessage.RecordStop("glove-1"),
                new ClientMessage.Replay("wave", "arm-1"),
                new ClientMessage.Stop("arm-1"),
                new ClientMessage.Resume("arm-1"),
                new ClientMessage.Ping(),
                new ClientMessage.Status(),
                new ClientMessage.Recordings(),
                new ClientMessage.Bye());
        for (ClientMessage m : all) {
            assertEquals(m, NetCodec.parseClient(m.line()), m.line());
        }
    }

    @Test
    void everyServerMessageRoundTrips() throws Exception {
        List<ServerMessage> all = List.of(
                new ServerMessage.Welcome(1, "glove-1", Role.SOURCE, 60000),
                new ServerMessage.Deliver("glove-1", CMD),
                new ServerMessage.Pong(),
                new ServerMessage.Ok("follow", "glove-2"),
                new ServerMessage.Ok("bye", ""),
                new ServerMessage.Error(NetError.AUTH_FAILED, "token refused for role arm"),
                new ServerMessage.Error(99, ""),
                new ServerMessage.Begin("status", 2),
                new ServerMessage.ClientEntry(new ClientStatus("a", Role.ARM, "glove-1", 1, 2, 3, 4, 5, 6, true)),
                new ServerMessage.ClientEntry(new ClientStatus("g", Role.SOURCE, "-", 0, 0, 0, 0, 0, 0, false)),
                new ServerMessage.Halt(true),
                new ServerMessage.Halt(false),
                new ServerMessage.ArmCommandSent("arm-1", "glove-1", CMD),
                new ServerMessage.ArmState("arm-1", true),
                new ServerMessage.ArmState("arm-1", false),
                new ServerMessage.RecordingEntry("wave", 300, 10000),
                new ServerMessage.RecordingEntry("torn", 299, 9990, 1, 301, "torn"),
                new ServerMessage.Refused(3, 1, 4, 1, 5, 9),
                new ServerMessage.End("status"));
        for (ServerMessage m : all) {
            assertEquals(m, NetCodec.parseServer(m.line()), m.line());
        }
        assertNull(((ServerMessage.Error) NetCodec.parseServer("error:99")).error());
    }

    @Test
    void splitReadsAndManyLinesPerReadDecodeTheSame() {
        String stream = "hello v=1 role=source name=g token=x\r\n(1,2,3)\n(4,5,6)\nping\nstatus\n";
        List<String> expected = List.of("hello v=1 role=source name=g token=x", "(1,2,3)", "(4,5,6)", "ping", "status");
        Random random = new Random(7);
        for (int trial = 0; trial < 100; trial++) {
            assertEquals(expected, decodeClientStream(stream.getBytes(StandardCharsets.US_ASCII), random));
        }
    }

    @Test
    void malformedLinesGiveTheirCodeAndTheStreamGoesOn() {
        String stream = String.join("\n",
                "(1,2,3",            // truncated command
                "(1,2,999)",         // angle out of range
                "(1,2,3) ",          // trailing space
                "launch missiles",   // unknown verb
                "",                  // empty line
                "ping  ",            // double space
                "hello v=1 role=god name=x",
                "hello v=1 role=arm name=x name=y",
                "hello v=1 role=source name=x follow=y",
                "hello v=x role=arm name=x",
                "hello role=arm name=x",
                "hello v=1 role=arm name=a/b",
                "hello v=1 role=arm name=x colour=red",
                "send arm-1",
                "record pause g",
                "stop",              // no arm
                "stop arm-1 now",    // one argument too many
                "resume a/b",        // not a name
                "ping") + "\n";
        List<String> got = decodeClientStream(stream.getBytes(StandardCharsets.ISO_8859_1), new Random(1));
        assertEquals(List.of("!1", "!2", "!1", "!4", "!1", "!1", "!1", "!1", "!1", "!1", "!1", "!1", "!1", "!1", "!1",
                "!1", "!1", "!1", "ping"), got);
    }

    /**
     * The TCP grammar is the serial one's: one optional CR before the LF, and error:3 on TCP
     * means over 256 bytes (docs/protocol.md); a command too long for the grammar but within
     * the cap does not match it (error:1), as does a second CR.
     */
    @Test
    void commandsFollowTheDocumentedGrammarAndCodesOnTcp() {
        String stream = "(1,2,3)\r\n(1,2,3)\r\r\nsend arm-1 (1,2,3)\r\r\n(0001,2,3)\n(1,2,3,4,5,6,7,8)\n"
                + "send arm-1 (100,100,100,100)\n(" + "1".repeat(300) + ")\n(1,2,3,4,5)\nsend arm-1 (180,180,180,180,180)\n"
                + "(1,2,3,4,181)\nsend arm-1 (1,2,3,4,5,6)\nping\n";
        List<String> got = decodeClientStream(stream.getBytes(StandardCharsets.ISO_8859_1), new Random(3));
        assertEquals(List.of("(1,2,3)", "!1", "!1", "!1", "!1", "!1", "!3", "(1,2,3,4,5)",
                "send arm-1 (180,180,180,180,180)", "!2", "!1", "ping"), got);
    }

    @Test
    void hugeAndHostileLinesAreCappedAndControlBytesEscaped() {
        byte[] huge = new byte[100_000];
        java.util.Arrays.fill(huge, (byte) 'A');
        huge[huge.length - 1] = '\n';
        byte[] tail = "ping\n".getBytes(StandardCharsets.US_ASCII);
        byte[] all = new byte[huge.length + tail.length];
        System.arraycopy(huge, 0, all, 0, huge.length);
        System.arraycopy(tail, 0, all, huge.length, tail.length);
        assertEquals(List.of("!3", "ping"), decodeClientStream(all, new Random(3)));

        NetProtocolException e = assertThrows(NetProtocolException.class,
                () -> NetCodec.parseClient("\u0000\u001b[2J"));
        assertEquals(NetError.UNKNOWN_COMMAND, e.error());
        assertTrue(e.getMessage().contains("\\x00\\x1b[2J"), e.getMessage());
        String longName = "n".repeat(NetCodec.MAX_NAME_CHARS + 1);
        assertThrows(NetProtocolException.class, () -> NetCodec.parseClient("follow " + longName));
        assertThrows(NetProtocolException.class,
                () -> NetCodec.parseClient("x".repeat(NetCodec.MAX_CLIENT_LINE_BYTES + 1)));
    }

    @Test
    void namesAndTokensFollowTheirAlphabets() {
        assertTrue(NetCodec.isValidName("arm-1.left_2"));
        assertTrue(!NetCodec.isValidName(".hidden"));
        assertTrue(!NetCodec.isValidName("a b"));
        assertTrue(!NetCodec.isValidName(""));
        assertTrue(NetCodec.isValidToken("Zx_-09"));
        assertTrue(!NetCodec.isValidToken("a.b"));
    }

    @Test
    void serverRepliesThatDoNotParseAreRefused() {
        for (String bad : List.of("cmd g (1,2)", "welcome v=1 name=x", "begin status x", "error:abc",
                "client name=a", "recording name=a lines=1", "ok", "surprise", "stop now", "resume x",
                "arm a", "arm a paused", "arm a g (1,2,999)", "arm a/b running",
                "client name=a role=arm follow=- in=0 out=0 drops=0 p50_us=0 p99_us=0 max_us=0 stopped=2")) {
            assertThrows(NetProtocolException.class, () -> NetCodec.parseServer(bad), bad);
        }
    }

    @Test
    void serialCodesKeepTheirNumbers() {
        for (org.glovearm.protocol.ErrorCode serial : org.glovearm.protocol.ErrorCode.values()) {
            NetError net = NetError.of(serial);
            // Settings, stop and receive-buffer codes exist on the board's serial line only.
            if (!java.util.EnumSet.of(org.glovearm.protocol.ErrorCode.BAD_SETTING_VALUE,
                    org.glovearm.protocol.ErrorCode.STOPPED, org.glovearm.protocol.ErrorCode.RX_OVERFLOW)
                    .contains(serial)) {
                assertEquals(serial.code(), net.code(), serial.name());
            }
        }
    }

    @Test
    void aDamagedRecordingEntryCarriesAllThreeDamageKeys() {
        NetProtocolException e = assertThrows(NetProtocolException.class,
                () -> NetCodec.parseServer("recording name=a lines=1 duration_ms=0 damaged=1"));
        assertEquals("'recording' takes 3 arguments, got 4", e.getMessage());
        e = assertThrows(NetProtocolException.class,
                () -> NetCodec.parseServer("recording name=a lines=1 duration_ms=0 damaged=1 first_bad=2 lines=3"));
        assertEquals("key 'lines' given twice", e.getMessage());
    }
}
