// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.bridge;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;
import com.hivemq.client.mqtt.mqtt3.message.publish.Mqtt3Publish;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ProtocolException;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.server.hub.Hub;
import org.glovearm.server.recording.Replayer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Bridges the hub to an MQTT broker (MQTT 3.1.1, QoS 0: a stream of poses wants the newest, not
 * every one). Out: every source's commands, one publish in flight per source and the newest
 * waiting behind it, so a slow or absent broker costs one command per source and never blocks a
 * source's reader. In: commands for arms, delivered like a controller's. The client reconnects by
 * itself with back-off and re-subscribes.
 */
public final class MqttBridge implements Hub.StreamTap, AutoCloseable {
    /** The sender name arms see for commands that came from the broker. */
    static final String FROM = "mqtt";
    private static final Logger LOG = LoggerFactory.getLogger(MqttBridge.class);

    /**
     * One source's outbound slot: at most one publish in flight, the newest command waiting. A
     * slot lives while its source is connected; when the source leaves it goes at once if idle,
     * otherwise when its last publish completes (so a source that comes back at once cannot get a
     * second slot publishing beside the first, out of order).
     */
    private static final class Slot {
        final AtomicReference<ArmCommand> waiting = new AtomicReference<>();
        final AtomicBoolean inFlight = new AtomicBoolean();
        /** Set when the source left, cleared when it publishes again; read and written in the map's compute. */
        boolean left;

        boolean idle() {
            return !inFlight.get() && waiting.get() == null;
        }
    }

    private final MqttConfig config;
    private final Replayer.Target arms;
    private final Mqtt3AsyncClient client;
    private final Map<String, Slot> slots = new ConcurrentHashMap<>();
    private final AtomicLong published = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private final AtomicLong received = new AtomicLong();
    private final AtomicLong rejected = new AtomicLong();
    private volatile boolean subscribed;

    public MqttBridge(MqttConfig config, Replayer.Target arms) {
        this.config = config;
        this.arms = arms;
        this.client = MqttClient.builder().useMqttVersion3()
                .identifier(config.clientId())
                .serverHost(config.host()).serverPort(config.port())
                .automaticReconnect().initialDelay(100, TimeUnit.MILLISECONDS).maxDelay(5, TimeUnit.SECONDS)
                .applyAutomaticReconnect()
                .addConnectedListener(ctx -> onConnected())
                .addDisconnectedListener(ctx -> {
                    subscribed = false;
                    LOG.debug("MQTT bridge disconnected: {}", ctx.getCause().toString());
                })
                .buildAsync();
    }

    /** Connects in the background, retrying until the broker answers; subscribes on every connect. */
    public void start() {
        client.connectWith().cleanSession(true).keepAlive(30).send().whenComplete((ack, e) -> {
            if (e != null) {
                LOG.warn("MQTT bridge: first connect to {}:{} failed ({}); retrying", config.host(), config.port(), e.toString());
            }
        });
    }

    /** A clean session holds no subscription, so each (re)connect subscribes anew. */
    private void onConnected() {
        LOG.info("MQTT bridge connected to {}:{}", config.host(), config.port());
        client.subscribeWith().topicFilter(config.armCommandFilter()).qos(MqttQos.AT_MOST_ONCE)
                .callback(this::onBrokerMessage).send()
                .whenComplete((ack, e) -> {
                    if (e != null) {
                        LOG.warn("MQTT bridge: subscribing to {} failed: {}", config.armCommandFilter(), e.toString());
                    } else {
                        subscribed = true;
                    }
                });
    }

    public boolean isConnected() {
        return client.getState().isConnected();
    }

    /**
     * True once the broker acknowledged the arm-command subscription of the current connection:
     * a QoS 0 command published before that is lost, so a test waits for this, not for the connect.
     */
    public boolean isSubscribed() {
        return subscribed && isConnected();
    }

    public long published() {
        return published.get();
    }

    /** Source commands not published: replaced by a newer one while a publish was in flight, or broker away. */
    public long dropped() {
        return dropped.get();
    }

    /** Sources with an outbound slot, for tests: only connected ones, or ones with a publish still in flight. */
    public int slotCount() {
        return slots.size();
    }

    long received() {
        return received.get();
    }

    /** Broker messages refused: malformed payload, bad arm name, or no such arm connected. */
    public long rejected() {
        return rejected.get();
    }

    @Override
    public void onCommand(String source, ArmCommand command) {
        Slot slot = slots.compute(source, (k, s) -> {
            Slot live = s == null ? new Slot() : s;
            live.left = false;
            return live;
        });
        if (slot.waiting.getAndSet(command) != null) {
            dropped.incrementAndGet();
        }
        pump(source, slot);
    }

    @Override
    public void onSourceLeft(String source) {
        slots.computeIfPresent(source, (k, s) -> {
            s.left = true;
            return s.idle() ? null : s;
        });
    }

    /** Forgets the slot of a source that left once nothing is waiting or in flight in it. */
    private void retireIfLeft(String source, Slot slot) {
        slots.computeIfPresent(source, (k, s) -> s == slot && s.left && s.idle() ? null : s);
    }

    private void pump(String source, Slot slot) {
        if (!slot.inFlight.compareAndSet(false, true)) {
            return;
        }
        ArmCommand next = slot.waiting.getAndSet(null);
        if (next == null) {
            release(source, slot);
            return;
        }
        if (!isConnected()) {
            dropped.incrementAndGet();
            release(source, slot);
            return;
        }
        client.publishWith().topic(config.sourceTopic(source)).qos(MqttQos.AT_MOST_ONCE)
                .payload(ArmCommandCodec.format(next).getBytes(StandardCharsets.US_ASCII)).send()
                .whenComplete((p, e) -> {
                    if (e == null) {
                        published.incrementAndGet();
                    } else {
                        dropped.incrementAndGet();
                    }
                    release(source, slot);
                });
    }

    /**
     * Ends a publish turn: a command that came meanwhile is pumped, else the slot of a source that
     * left is forgotten.
     */
    private void release(String source, Slot slot) {
        slot.inFlight.set(false);
        if (slot.waiting.get() != null) {
            pump(source, slot);
        } else {
            retireIfLeft(source, slot);
        }
    }

    private void onBrokerMessage(Mqtt3Publish publish) {
        received.incrementAndGet();
        String arm = config.armOf(publish.getTopic().toString());
        byte[] payload = publish.getPayloadAsBytes();
        if (arm == null || !NetCodec.isValidName(arm) || payload.length > ArmCommandCodec.MAX_COMMAND_CHARS + 1) {
            rejected.incrementAndGet();
            return;
        }
        try {
            ArmCommand command = ArmCommandCodec.parse(new String(payload, StandardCharsets.ISO_8859_1));
            if (!arms.deliver(arm, FROM, command)) {
                rejected.incrementAndGet();
            }
        } catch (ProtocolException e) {
            rejected.incrementAndGet();
            LOG.debug("MQTT command for {} refused: {}", arm, e.getMessage());
        }
    }

    @Override
    public void close() {
        try {
            client.disconnect().get(2, TimeUnit.SECONDS);
        } catch (Exception notConnected) {
            // Disconnecting a client that never reached the broker fails; it is closed either way.
        }
    }
}
