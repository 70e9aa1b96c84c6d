// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.PrintStream;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SerialPortOpener;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerFeed;

/**
 * The {@code follow} command: the Pi beside an arm that a glove elsewhere drives. It connects to
 * the server as an {@code arm} following one source and hands every routed command to the serial
 * link; the server's {@code stop} and {@code resume} (a controller's Stop) become the board's
 * real-time bytes ({@link ServerFeed#arm}). Both links reconnect by themselves with back-off. With
 * {@code --servos 3} (the default) a five-angle line is sent to the board as its {@code (x,y,z)};
 * with 5 every line goes as the glove sent it ({@link ArmServos#follower}).
 *
 * <p>While the server or the glove is away no command comes, and the board's own timeout (one
 * second, docs/protocol.md) moves the arm to its safe pose: nobody is steering it. A glove at
 * rest keeps its arm where it is, since the glove client re-sends its last command while it holds.
 * Runs until {@link #requestStop} (the shutdown hook: SIGTERM, Ctrl-C), then drains the last
 * command to the board and prints its counters.
 */
final class FollowRun {
    private final ClientConfig config;
    private final PrintStream out;
    private final CountDownLatch stop = new CountDownLatch(1);

    FollowRun(ClientConfig config, PrintStream out) {
        this.config = config.validate();
        this.out = out;
    }

    /** Checks the settings before the serial port opens (which resets an Arduino), then follows. */
    int execute() throws InterruptedException {
        String port = required("serial.port", "the arm's serial port: --serial PORT");
        String host = required("server.host", "the server: --server HOST:PORT");
        String token = required("server.token", "the server's arm token: --token T");
        String source = config.string("follow.source"); // a valid name: ClientConfig.validate
        if (source.equals(config.string("follow.name"))) {
            // Names are unique on the server: whichever of the two came second would be refused.
            throw new IllegalArgumentException("the arm's name '" + source + "' is that of the glove it follows:"
                    + " give the arm a name of its own with --name [follow.name]");
        }
        ServerEndpoint endpoint = ServerEndpoint.plain(host, config.integer("server.port"),
                config.string("follow.name"), token);
        int baud = config.integer("serial.baud");
        int servos = config.servos();
        try (GracefulStop onSigterm = GracefulStop.install(this::requestStop, true);
             SerialArmLink arm = new SerialArmLink(new SerialPortOpener(port, baud), SerialArmLink.Timing.DEFAULT)) {
            ServerFeed feed = ServerFeed.arm(endpoint, source, ArmServos.follower(arm, servos), ClientTiming.DEFAULT);
            try {
                out.println("client: following " + source + " through " + endpoint + "; the arm on " + port);
                stop.await();
            } finally {
                feed.close(); // no new command while the last one drains
            }
            arm.awaitIdle(Clock.SYSTEM, Clock.SYSTEM.nowNs() + TimeUnit.MILLISECONDS.toNanos(GracefulStop.DRAIN_MS));
            out.println("client: server: received " + feed.received() + ", errors " + feed.errors()
                    + ", reconnects " + feed.reconnects());
            out.println("client: serial: " + arm.stats().summary());
        }
        return 0;
    }

    /** Ends {@link #execute} at once; called from the shutdown hook. */
    void requestStop() {
        stop.countDown();
    }

    private String required(String key, String what) {
        if (!config.isSet(key)) {
            throw new IllegalArgumentException("follow needs " + what + " [" + key + "]");
        }
        return config.string(key);
    }
}
