// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.bench;

import java.util.concurrent.TimeUnit;
import org.glovearm.client.app.LatencyRecorder;
import org.glovearm.client.base.Clock;
import org.glovearm.client.link.SerialArmLink;
import org.glovearm.client.link.SimulatedArmTwin;
import org.glovearm.protocol.ArmCommand;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * What the capture loop pays in SEND: submitting a command to a live serial link to a simulated
 * board, with the latency recorder's stamping stream in between as in the client. The link writes
 * the line on the caller's thread while its window has room (the simulated board answers inside
 * that write), else leaves it waiting for its I/O thread. Sample mode gives the percentiles. Run
 * with scripts/client-jmh.sh (docs/benchmarks.md).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgs = "-Xmx64m")
public class LinkHandOverBench {
    private SerialArmLink link;
    private final ArmCommand[] commands = new ArmCommand[181];
    private int k;

    @Setup(Level.Trial)
    public void open() {
        LatencyRecorder recorder = new LatencyRecorder(Clock.SYSTEM);
        link = new SerialArmLink(recorder.wrap("serial", new SimulatedArmTwin()), SerialArmLink.Timing.DEFAULT);
        for (int i = 0; i <= 180; i++) {
            commands[i] = new ArmCommand(i, 180 - i, 90);
        }
    }

    @Benchmark
    public void submit() {
        link.submit(commands[k]);
        k = k == 180 ? 0 : k + 1;
    }

    @TearDown(Level.Trial)
    public void close() {
        link.close();
    }
}
