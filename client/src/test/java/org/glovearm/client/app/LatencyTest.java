// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalLong;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
import org.glovearm.client.link.server.ClientTiming;
import org.glovearm.client.link.server.ServerEndpoint;
import org.glovearm.client.link.server.ServerLink;
import org.glovearm.client.link.server.WriteListener;
import org.glovearm.client.testing.FakeClock;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LatencyTest {
    @TempDir
    Path dir;

    @Test
    void aWriteIsMatchedToTheFirstFrameOfItsCommandAtOrAfterItsTime() {
        FakeClock clock = new FakeClock();
        LatencyRecorder r = new LatencyRecorder(clock);
        ArmCommand c = new ArmCommand(10, 20, 30);
        byte[] line = ArmCommandCodec.encodeLine(c);
        r.written("serial", line, 0, line.length, 5_000);
        r.written("serial", "hello v=1\n".getBytes(StandardCharsets.US_ASCII), 0, 10, 6_000);
        r.written("serial", "(999,1,1)\n".getBytes(StandardCharsets.US_ASCII), 0, 10, 6_500);
        r.written("serial", line, 0, line.length, 9_000);

        assertEquals(OptionalLong.of(1_000), r.latencyNs("serial", c, 4_000));
        assertEquals(OptionalLong.of(3_000), r.latencyNs("serial", c, 6_000), "the earlier write is not this frame's");
        assertEquals(OptionalLong.empty(), r.latencyNs("serial", c, 9_001));
        assertEquals(OptionalLong.empty(), r.latencyNs("serial", new ArmCommand(1, 1, 1), 0));
        assertEquals(OptionalLong.empty(), r.latencyNs("server", c, 0), "an unknown link has no writes");
    }

    @Test
    void percentilesAreNearestRank() {
        long[] s = new long[100];
        for (int i = 0; i < 100; i++) {
            s[i] = 100 - i;
        }
        assertEquals(50, LatencyRecorder.percentile(s, 50));
        assertEquals(99, LatencyRecorder.percentile(s, 99));
        assertTrue(Double.isNaN(LatencyRecorder.percentile(new long[0], 50)));
    }

    @Test
    void aSummaryWithNothingMeasuredSaysSoNotNaN() {
        LatencyLog log = new LatencyLog(new LatencyRecorder(new FakeClock()), List.of("serial"), null, 3);
        assertEquals(List.of("frame ready to command ready (vision, controller): none measured",
                "the same, CPU time of the capture thread: none measured",
                "command ready to handed to every link: none measured",
                "command ready to bytes written on serial: none measured",
                "frame ready to bytes written on serial: none measured"), log.summary());
    }

    @Test
    void theServerHookStampsOnTheRecordersClockWhatTheKernelTook() {
        FakeClock clock = new FakeClock();
        LatencyRecorder r = new LatencyRecorder(clock);
        WriteListener hook = r.serverWrites("server");
        ArmCommand c = new ArmCommand(1, 2, 3);
        byte[] line = ArmCommandCodec.encodeLine(c);
        clock.advanceMs(7);
        long atNs = hook.nowNs();
        clock.advanceMs(1); // the write itself: not part of the latency
        hook.written(line, 0, line.length, atNs);
        hook.written("ping\n".getBytes(StandardCharsets.US_ASCII), 0, 5, hook.nowNs());

        assertEquals(7_000_000, atNs);
        assertEquals(OptionalLong.of(2_000_000), r.latencyNs("server", c, 5_000_000));
        assertEquals(OptionalLong.empty(), r.latencyNs("server", c, 7_000_001), "a ping is no command write");
        assertEquals(List.of("server"), List.copyOf(toList(r.links())));
    }

    private static List<String> toList(Iterable<String> names) {
        List<String> out = new java.util.ArrayList<>();
        names.forEach(out::add);
        return out;
    }

    /** A scripted server: welcomes the one client, then collects every line but pings. */
    private static void greetAndCollect(ServerSocket server, LinkedBlockingQueue<String> lines) {
        try (Socket s = server.accept(); BufferedReader in = new BufferedReader(
                new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII))) {
            String hello = in.readLine();
            if (hello == null || !hello.startsWith("hello v=1 role=source name=glove-1")) {
                lines.add("unexpected greeting: " + hello);
                return;
            }
            s.getOutputStream().write("welcome v=1 name=glove-1 role=source idle_ms=60000\n"
                    .getBytes(StandardCharsets.US_ASCII));
            for (String l = in.readLine(); l != null; l = in.readLine()) {
                if (!l.equals("ping")) {
                    lines.add(l);
                }
            }
        } catch (IOException e) {
            // The test closed the link.
        }
    }

    private static void awaitConnected(ServerLink link) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!link.isConnected()) {
            assertTrue(System.nanoTime() < deadline, "the link connected");
            Thread.sleep(5);
        }
    }

    @Test
    void aRealSerialLinkAndAServerLinkAreMeasuredIntoTheTrace() throws Exception {
        LatencyRecorder recorder = new LatencyRecorder(Clock.SYSTEM);
        SimulatedArmTwin arm = new SimulatedArmTwin();
        LinkedBlockingQueue<String> serverLines = new LinkedBlockingQueue<>();
        Path tracePath = dir.resolve("trace.csv");
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             SerialArmLink serial = new SerialArmLink(recorder.wrap("serial", arm), new SerialArmLink.Timing(500, 10, 50))) {
            Thread peer = new Thread(() -> greetAndCollect(server, serverLines), "test-server-peer");
            peer.setDaemon(true);
            peer.start();
            ServerEndpoint endpoint = ServerEndpoint.plain("127.0.0.1", server.getLocalPort(), "glove-1", null)
                    .withWrites(recorder.serverWrites("server"));
            try (ServerLink link = new ServerLink(endpoint, new ClientTiming(2_000, 20, 200));
                 TraceWriter trace = new TraceWriter(tracePath, LatencyLog.columns(List.of("serial", "server")))) {
                awaitConnected(link);
                LatencyLog log = new LatencyLog(recorder, List.of("serial", "server"), trace, 3);
                for (int k = 0; k < 5; k++) {
                    ArmCommand c = new ArmCommand(90 + k, 90, 90);
                    long readyNs = System.nanoTime();
                    long commandNs = System.nanoTime();
                    serial.submit(c);
                    link.submit(c);
                    long submittedNs = System.nanoTime();
                    OptionalLong serverNs = recorder.latencyNs("server", c, readyNs);
                    assertTrue(serverNs.isPresent() && readyNs + serverNs.getAsLong() <= submittedNs,
                            "the server link wrote on this thread before submit returned: " + serverNs);
                    SerialArmLinkAwait.acknowledged(serial, k + 1);
                    assertEquals(ArmCommandCodec.format(c), serverLines.poll(5, TimeUnit.SECONDS));
                    log.add(new FrameResult(k, k * 33L, HandDetection.lost(), c),
                            new FrameTiming(readyNs, commandNs, submittedNs, commandNs - readyNs));
                }
                log.finish();
                assertTrue(log.writePercentilesUs("serial")[1] > 0);
                assertTrue(log.summary().get(3).startsWith("command ready to bytes written on serial: p50 "),
                        log.summary().toString());
                assertTrue(log.summary().get(3).endsWith("over 5 frames"), log.summary().get(3));
            }
        }
        List<String> rows = Files.readAllLines(tracePath);
        assertEquals(TraceWriter.HEADER + ",process_us,process_cpu_us,submit_us,serial_write_us,server_write_us", rows.get(0));
        assertEquals(6, rows.size());
        for (String row : rows.subList(1, 6)) {
            String[] f = row.split(",", -1);
            assertEquals(15, f.length, row);
            for (int col = 10; col < 15; col++) {
                assertTrue(Double.parseDouble(f[col]) >= 0, row);
            }
        }
    }
}
