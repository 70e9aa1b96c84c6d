package org.glovearm.server.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.glovearm.protocol.net.Role;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The WebSocket cap is exact when upgrades race: 24 upgrades released at once against a cap of
 * 8, five rounds, give exactly 8 open WebSockets each time (the others are refused 503), and
 * the 8 work. With the cap checked after the upgrade instead, racing upgrades passed it.
 */
@Timeout(60)
class WebSocketCapTest {
    private static final int CAP = 8;
    private static final int RACERS = 24;

    @TempDir
    Path dir;

    @Test
    void racingUpgradesNeverPassTheCap() throws Exception {
        ExecutorService pool = Executors.newFixedThreadPool(RACERS, r -> new Thread(r, "upgrade-racer"));
        try (WebTestServers s = WebTestServers.start(dir, b -> b, w -> w.withMaxClients(CAP))) {
            for (int round = 0; round < 5; round++) {
                CyclicBarrier start = new CyclicBarrier(RACERS);
                List<Future<RawWs>> racers = new ArrayList<>();
                for (int i = 0; i < RACERS; i++) {
                    racers.add(pool.submit(() -> {
                        start.await();
                        try {
                            return RawWs.connect(s.web.port());
                        } catch (IOException refused) {
                            assertTrue(refused.getMessage().contains("503"), refused.getMessage());
                            return null;
                        }
                    }));
                }
                List<RawWs> open = new ArrayList<>();
                for (Future<RawWs> f : racers) {
                    RawWs ws = f.get();
                    if (ws != null) {
                        open.add(ws);
                    }
                }
                try {
                    assertEquals(CAP, open.size(), "round " + round + ": upgrades that got 101");
                    assertEquals(CAP, s.web.openWebSockets());
                    for (int i = 0; i < open.size(); i++) {
                        open.get(i).text("hello v=1 role=observer name=racer" + i + " token="
                                + s.glove.tokens().of(Role.OBSERVER));
                        assertTrue(open.get(i).read().text().startsWith("welcome "));
                    }
                } finally {
                    for (RawWs ws : open) {
                        ws.close();
                    }
                }
                for (int i = 0; i < 250 && s.web.openWebSockets() > 0; i++) {
                    Thread.sleep(20);
                }
                assertEquals(0, s.web.openWebSockets(), "every slot is free again");
            }
        } finally {
            pool.shutdownNow();
        }
    }
}
