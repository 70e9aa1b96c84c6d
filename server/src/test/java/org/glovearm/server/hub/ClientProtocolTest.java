// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.hub;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.time.Clock;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.recording.FileRecordingStore;
import org.glovearm.server.recording.RecordingDesk;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The hub's deadlines and strikes on a stepped clock, without a socket: the handshake and idle
 * deadlines count complete lines only, and the strike bucket forgives at its leak rate. The
 * transports' tests (RobustnessTest, TlsRobustnessTest) check the same over real sockets.
 */
class ClientProtocolTest {
    private static final long HANDSHAKE_MS = 500;
    private static final long IDLE_MS = 1_500;

    /** A transport that only records how the hub ended it. */
    private static final class RecordingPeer implements Peer {
        final List<String> lastLines = new ArrayList<>();

        @Override
        public void closeAfter(String lastLine) {
            lastLines.add(lastLine.strip());
        }

        @Override
        public String remoteAddress() {
            return "test";
        }
    }

    @TempDir
    Path dir;

    private long nowNanos = TimeUnit.SECONDS.toNanos(100);
    private final Tokens tokens = Tokens.generate(new SecureRandom());
    private final HubConfig config = new HubConfig(false, IDLE_MS, HANDSHAKE_MS, 8, 3, 1.0, () -> nowNanos,
            Clock.systemUTC());
    private RecordingDesk desk;
    private Hub hub;

    @BeforeEach
    void start() throws Exception {
        desk = new RecordingDesk(new FileRecordingStore(dir), 16);
        hub = new Hub(config, tokens, desk);
    }

    @AfterEach
    void stop() {
        desk.close();
    }

    private void stepMs(long ms) {
        nowNanos += TimeUnit.MILLISECONDS.toNanos(ms);
    }

    private record Client(ClientProtocol protocol, Outbox outbox, RecordingPeer peer) {
        /** The texts queued for the client, in order. */
        List<String> queued() {
            List<String> texts = new ArrayList<>();
            for (Outbox.Item item : outbox.poll()) {
                texts.add(new String(item.bytes(), StandardCharsets.US_ASCII).strip());
            }
            return texts;
        }
    }

    private Client connect() {
        Outbox outbox = new Outbox(64, 1);
        RecordingPeer peer = new RecordingPeer();
        return new Client(new ClientProtocol(hub, outbox, peer, () -> !peer.lastLines.isEmpty(), config),
                outbox, peer);
    }

    private Client welcomed(Role role, String name) {
        Client c = connect();
        c.protocol.onLine("hello v=1 role=" + role.wireName() + " name=" + name + " token=" + tokens.of(role));
        assertTrue(c.queued().get(0).startsWith("welcome v=1 name=" + name), "welcomed");
        return c;
    }

    @Test
    void aConnectionWithoutAHelloIsCutAtTheHandshakeDeadlineNotBefore() {
        Client c = connect();
        stepMs(HANDSHAKE_MS);
        assertFalse(c.protocol.checkDeadline(), "on the deadline is still in time");
        stepMs(1);
        assertTrue(c.protocol.checkDeadline());
        assertEquals(List.of("error:11 no complete line for 500 ms"), c.peer.lastLines);
        assertFalse(c.protocol.checkDeadline(), "a closing client is not kicked twice");
    }

    @Test
    void aWelcomedClientIsCutAfterTheIdleTimeAndEachLineRestartsIt() {
        Client c = welcomed(Role.OBSERVER, "phone");
        stepMs(IDLE_MS - 1);
        c.protocol.onLine("ping");
        assertEquals(List.of("pong"), c.queued());
        stepMs(IDLE_MS);
        assertFalse(c.protocol.checkDeadline(), "the ping restarted the idle time");
        assertFalse(c.protocol.isLate());
        stepMs(1);
        assertTrue(c.protocol.isLate());
        assertTrue(c.protocol.checkDeadline());
        assertEquals(List.of("error:17 no complete line for 1500 ms"), c.peer.lastLines);
    }

    @Test
    void badLinesAreForgivenAtTheLeakRateAndABurstIsCut() {
        Client patient = welcomed(Role.OBSERVER, "patient");
        for (int i = 0; i < 10; i++) {
            patient.protocol.onLine("nonsense");
            stepMs(1_000); // one strike a second leaks as fast as it comes
        }
        assertEquals(10, patient.queued().size(), "each bad line answered");
        assertTrue(patient.peer.lastLines.isEmpty(), "never cut");

        Client burst = welcomed(Role.OBSERVER, "burst");
        for (int i = 0; i < 4; i++) {
            burst.protocol.onLine("nonsense");
        }
        assertEquals(1, burst.peer.lastLines.size());
        assertTrue(burst.peer.lastLines.get(0).startsWith("error:18 too many bad lines"), burst.peer.lastLines.get(0));
    }

    @Test
    void beforeTheWelcomeABadOrOverlongLineEndsTheConnectionWithItsCode() {
        Client garbled = connect();
        garbled.protocol.onLine("(1,2");
        assertEquals(List.of("error:1"), codes(garbled.peer.lastLines));
        Client overlong = connect();
        overlong.protocol.onOverflow(1000);
        assertEquals(List.of("error:3 1000 bytes, at most 256"), overlong.peer.lastLines);
        Client early = connect();
        early.protocol.onLine("ping");
        assertEquals(List.of("error:11"), codes(early.peer.lastLines));
        assertNull(early.protocol.session());
        Client wrongToken = connect();
        wrongToken.protocol.onLine("hello v=1 role=arm name=a token=" + tokens.of(Role.SOURCE));
        assertEquals(List.of("error:12"), codes(wrongToken.peer.lastLines));
        assertNull(wrongToken.protocol.session());
    }

    @Test
    void afterTheWelcomeAnOverlongLineIsAnsweredAndTheConnectionStays() {
        Client c = welcomed(Role.OBSERVER, "phone");
        assertEquals("phone", c.protocol.session().name);
        c.protocol.onOverflow(300);
        assertEquals(List.of("error:3 300 bytes, at most 256"), c.queued());
        assertTrue(c.peer.lastLines.isEmpty());
    }

    @Test
    void aClosingConnectionIgnoresWhatStillArrives() {
        Client c = welcomed(Role.OBSERVER, "phone");
        c.peer.lastLines.add("closed by the transport");
        c.protocol.onLine("ping");
        c.protocol.onOverflow(300);
        assertEquals(List.of(), c.queued(), "nothing answered once closing");
    }

    private static List<String> codes(List<String> lines) {
        List<String> out = new ArrayList<>();
        for (String line : lines) {
            out.add(line.split(" ", 2)[0]);
        }
        return out;
    }

    @Test
    void aLeftClientIsForgotten() {
        Client c = welcomed(Role.SOURCE, "glove-1");
        c.protocol.ended();
        assertNull(hub.session("glove-1"));
    }
}
