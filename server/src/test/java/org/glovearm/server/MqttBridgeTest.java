// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.glovearm.server.ServerTestSupport.await;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3BlockingClient;
import com.hivemq.client.mqtt.mqtt3.message.publish.Mqtt3Publish;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.bridge.MqttConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The bridge against a real Mosquitto on loopback, started and stopped by the test.
 *
 * <p>Real time: the broker and the HiveMQ client run on their own threads and the real clock;
 * the waits poll for what they do, bounded only to catch a hang.
 */
@Timeout(90)
class MqttBridgeTest {
    @TempDir
    Path dir;

    private static Mqtt3BlockingClient mqttClient(int port, String id) {
        Mqtt3BlockingClient c = MqttClient.builder().useMqttVersion3().identifier(id)
                .serverHost("127.0.0.1").serverPort(port).buildBlocking();
        c.connect();
        return c;
    }

    private GloveServer startServer(int brokerPort) throws Exception {
        return GloveServer.start(ServerTestSupport.config(dir)
                .mqtt(new MqttConfig("127.0.0.1", brokerPort, "glovearm", "bridge-under-test")).build());
    }

    @Test
    void sourcesGoOutPerTopicAndArmCommandsComeIn() throws Exception {
        assertTrue(MosquittoProcess.installed(), "mosquitto missing: run scripts/setup.sh");
        try (MosquittoProcess broker = MosquittoProcess.start(dir.resolve("mqtt"), 80);
             GloveServer server = startServer(broker.port());
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", null)) {
            // Subscribed, not only connected: a QoS 0 command published before the SUBACK is lost.
            await(() -> server.bridge().isSubscribed(), "bridge subscribed");
            Mqtt3BlockingClient sub = mqttClient(broker.port(), "test-sub");
            try (Mqtt3BlockingClient.Mqtt3Publishes publishes = sub.publishes(com.hivemq.client.mqtt.MqttGlobalPublishFilter.ALL)) {
                sub.subscribeWith().topicFilter("glovearm/source/#").qos(MqttQos.AT_MOST_ONCE).send();
                glove.send("(12,34,56)");
                Optional<Mqtt3Publish> got = publishes.receive(10, TimeUnit.SECONDS);
                assertTrue(got.isPresent(), "the source's command reached the broker");
                assertEquals("glovearm/source/glove-1", got.get().getTopic().toString());
                assertEquals("(12,34,56)", new String(got.get().getPayloadAsBytes(), StandardCharsets.US_ASCII));
                glove.send("(12,34,56,78,90)"); // the five-servo line goes out as it came
                got = publishes.receive(10, TimeUnit.SECONDS);
                assertTrue(got.isPresent(), "the five-angle command reached the broker");
                assertEquals("(12,34,56,78,90)", new String(got.get().getPayloadAsBytes(), StandardCharsets.US_ASCII));
            }

            Mqtt3BlockingClient pub = mqttClient(broker.port(), "test-pub");
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(1,2,3)".getBytes(StandardCharsets.US_ASCII)).send();
            assertEquals("cmd mqtt (1,2,3)", arm.read());
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(180,180,180,180,180)".getBytes(StandardCharsets.US_ASCII))
                    .send(); // the longest command, 21 bytes
            assertEquals("cmd mqtt (180,180,180,180,180)", arm.read());
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(1,2,3,4,5)\r".getBytes(StandardCharsets.US_ASCII)).send();
            assertEquals("cmd mqtt (1,2,3,4,5)", arm.read()); // a CR after it is tolerated, as on every wire

            long rejectedBefore = server.bridge().rejected();
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(1,2,999)".getBytes(StandardCharsets.US_ASCII)).send();
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload(new byte[100_000]).send();
            pub.publishWith().topic("glovearm/arm/nobody/cmd").payload("(1,2,3)".getBytes(StandardCharsets.US_ASCII)).send();
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(1,2,3,4)".getBytes(StandardCharsets.US_ASCII)).send();
            pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(1,2,3,4,181)".getBytes(StandardCharsets.US_ASCII)).send();
            await(() -> server.bridge().rejected() >= rejectedBefore + 5, "bad broker messages counted");
            assertNull(arm.poll(200), "bad broker messages reach no arm");

            try (LineClient ctl = LineClient.hello(server, Role.CONTROLLER, "panel", null)) {
                ctl.send("stop arm-1");
                assertEquals("ok stop arm-1", ctl.read());
                assertEquals("stop", arm.read());
                long beforeStopped = server.bridge().rejected();
                pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(4,5,6)".getBytes(StandardCharsets.US_ASCII)).send();
                await(() -> server.bridge().rejected() == beforeStopped + 1, "a command for a stopped arm is counted");
                assertNull(arm.poll(200), "and reaches no stopped arm");
                ctl.send("resume arm-1");
                assertEquals("ok resume arm-1", ctl.read());
                assertEquals("resume", arm.read());
                pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(7,8,9)".getBytes(StandardCharsets.US_ASCII)).send();
                assertEquals("cmd mqtt (7,8,9)", arm.read());
            }
            pub.disconnect();
            sub.disconnect();
        }
    }

    @Test
    void theServerOutlivesTheBrokerAndTheBridgeComesBackWithIt() throws Exception {
        assertTrue(MosquittoProcess.installed(), "mosquitto missing: run scripts/setup.sh");
        int port = MosquittoProcess.freePort();
        MosquittoProcess broker = MosquittoProcess.start(dir.resolve("mqtt"), port, 80);
        try (GloveServer server = startServer(port);
             LineClient glove = LineClient.hello(server, Role.SOURCE, "glove-1", null);
             LineClient arm = LineClient.hello(server, Role.ARM, "arm-1", "glove-1")) {
            await(() -> server.bridge().isConnected(), "bridge connected");
            broker.close();
            await(() -> !server.bridge().isConnected(), "bridge notices the broker is gone");
            long droppedBefore = server.bridge().dropped();
            for (int i = 0; i < 100; i++) {
                glove.send("(" + i + ",0,0)");
            }
            glove.send("(180,0,0)");
            String line;
            do {
                line = arm.read();
            } while (!line.equals("cmd glove-1 (180,0,0)"));
            assertTrue(server.bridge().dropped() >= droppedBefore + 100,
                    "with the broker away commands are dropped, not queued: " + server.bridge().dropped());
            broker = MosquittoProcess.start(dir.resolve("mqtt"), port, 80);
            await(() -> server.bridge().isSubscribed(), "bridge reconnected and subscribed again");
            Mqtt3BlockingClient pub = mqttClient(port, "test-pub-2");
            // The subscription is renewed on reconnect; retry until it is in place.
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            String got = null;
            while (got == null && System.nanoTime() < deadline) {
                pub.publishWith().topic("glovearm/arm/arm-1/cmd").payload("(4,5,6)".getBytes(StandardCharsets.US_ASCII)).send();
                got = arm.poll(200);
            }
            assertEquals("cmd mqtt (4,5,6)", got);
            pub.disconnect();
        } finally {
            broker.close();
        }
    }

    /**
     * The bridge keeps an outbound slot per connected source only: sources that come, publish and
     * go, with the broker up (publishes in flight) or away, leave no slot behind.
     */
    @Test
    void aSourceThatLeavesLeavesNoSlotInTheBridge() throws Exception {
        assertTrue(MosquittoProcess.installed(), "mosquitto missing: run scripts/setup.sh");
        int port = MosquittoProcess.freePort();
        try (GloveServer server = startServer(port)) {
            // No broker yet: every command is dropped at once.
            cycleSources(server, "away", 100);
            await(() -> server.bridge().slotCount() == 0, "no slot left with the broker away, " + server.bridge().slotCount());
            try (MosquittoProcess broker = MosquittoProcess.start(dir.resolve("mqtt"), port, 80)) {
                await(() -> server.bridge().isConnected(), "bridge connected");
                cycleSources(server, "up", 100);
                await(() -> server.bridge().slotCount() == 0, "no slot left with the broker up");
                assertTrue(server.bridge().published() > 0, "commands were published meanwhile");
            }
        }
    }

    private static void cycleSources(GloveServer server, String prefix, int count) throws Exception {
        for (int i = 0; i < count; i++) {
            try (LineClient source = LineClient.hello(server, Role.SOURCE, prefix + "-" + i, null)) {
                for (int j = 0; j < 5; j++) {
                    source.send("(" + j + ",0,0)");
                }
                source.send("bye");
                assertEquals("ok bye", source.read());
            }
        }
        for (int i = 0; i < 500 && server.status().size() > 0; i++) {
            Thread.sleep(10);
        }
        assertEquals(0, server.status().size(), "every source has left");
    }
}
