package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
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
import org.glovearm.client.capture.Clock;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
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
    void aRealSerialLinkAndALoopbackSocketAreMeasuredIntoTheTrace() throws Exception {
        LatencyRecorder recorder = new LatencyRecorder(Clock.SYSTEM);
        SimulatedArmTwin arm = new SimulatedArmTwin();
        LinkedBlockingQueue<String> serverLines = new LinkedBlockingQueue<>();
        Path tracePath = dir.resolve("trace.csv");
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
             SerialArmLink serial = new SerialArmLink(recorder.wrap("serial", arm), new SerialArmLink.Timing(500, 10, 50))) {
            Thread peer = new Thread(() -> {
                try (Socket s = server.accept(); BufferedReader in = new BufferedReader(
                        new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII))) {
                    String l;
                    while ((l = in.readLine()) != null) {
                        serverLines.add(l);
                    }
                } catch (java.io.IOException e) {
                    // The test closed the socket.
                }
            }, "test-server-peer");
            peer.setDaemon(true);
            peer.start();
            try (Socket client = recorder.plainSockets("server").createSocket("127.0.0.1", server.getLocalPort());
                 TraceWriter trace = new TraceWriter(tracePath, LatencyLog.columns(List.of("serial", "server")))) {
                LatencyLog log = new LatencyLog(recorder, List.of("serial", "server"), trace, 3);
                for (int k = 0; k < 5; k++) {
                    ArmCommand c = new ArmCommand(90 + k, 90, 90);
                    long readyNs = System.nanoTime();
                    long commandNs = System.nanoTime();
                    serial.submit(c);
                    client.getOutputStream().write(ArmCommandCodec.encodeLine(c));
                    long submittedNs = System.nanoTime();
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
