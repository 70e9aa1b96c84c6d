// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * The real firmware ELF running in the simavr harness {@code build/sim/glovearm_sim}, as a test
 * fixture: starts the harness on a pty reachable through a fixed symlink, and collects the pulse
 * widths it measures in emulated time (its stdout format is in docs/protocol.md, "Emulation
 * harness"). Both artefacts come from {@code make firmware}; when they are missing the test fails
 * and says so, it is never skipped.
 *
 * <p>Threads: {@code emulator-stdout} reads the harness's events.
 */
public final class EmulatedBoard implements AutoCloseable {
    /** One measured pulse width report; {@code widthUs} 0 means the channel stopped pulsing. */
    record Pulse(long seq, long tUs, int channel, double widthUs) {
    }

    private static final Duration START_TIMEOUT = Duration.ofSeconds(10);

    private final Process process;
    private final Path link;
    private final Thread reader;
    private final List<Pulse> pulses = new ArrayList<>();
    private final List<String> otherLines = new ArrayList<>();
    private boolean linkReady;
    private long seq;

    /**
     * @param link where the harness symlinks its pty (the link opens this path)
     * @param eeprom EEPROM image kept across restarts of the harness
     * @param speed emulated time per wall time; 0 for as fast as the host runs
     */
    public EmulatedBoard(Path link, Path eeprom, double speed) throws IOException, InterruptedException {
        this(link, eeprom, speed, 2);
    }

    /**
     * @param catchUpMs how much wall time the emulator may make up after a host stall; large
     *     keeps emulated time equal to wall time over a run (for rates), small keeps the line
     *     never faster than a real one (for timeouts)
     */
    public EmulatedBoard(Path link, Path eeprom, double speed, double catchUpMs)
            throws IOException, InterruptedException {
        this(link, eeprom, speed, catchUpMs, FIRMWARE);
    }

    /** The SIMAVR build of the firmware, the same code as the board's. */
    static final String FIRMWARE = "firmware/build/glovearm-simavr.elf";
    /** The same plus test-only fault injection ({@code $HANG}). */
    static final String FIRMWARE_WITH_FAULTS = "firmware/build/glovearm-simavr-faults.elf";

    EmulatedBoard(Path link, Path eeprom, double speed, double catchUpMs, String firmware)
            throws IOException, InterruptedException {
        this.link = link;
        Path harness = artefact("build/sim/glovearm_sim");
        Path elf = artefact(firmware);
        process = new ProcessBuilder(harness.toString(), "--speed", Double.toString(speed), "--catch-up-ms",
                Double.toString(catchUpMs), "--link", link.toString(), "--eeprom", eeprom.toString(),
                "--max-wall-s", "120", elf.toString())
                .redirectError(ProcessBuilder.Redirect.DISCARD)
                .start();
        reader = new Thread(this::readEvents, "emulator-stdout");
        reader.setDaemon(true);
        reader.start();
        awaitLink();
    }

    /** The repository file {@code relative}, failing the test when {@code make firmware} has not run. */
    static Path artefact(String relative) {
        String root = System.getProperty("glovearm.repo.root");
        if (root == null) {
            throw new AssertionError("system property glovearm.repo.root is not set (the root pom sets it)");
        }
        Path path = Path.of(root).resolve(relative);
        if (!Files.isRegularFile(path)) {
            throw new AssertionError(path + " is missing: run make firmware");
        }
        return path;
    }

    public Path link() {
        return link;
    }

    /** Ends the harness as a user would (SIGTERM): it saves the EEPROM and removes the link. */
    void stop() throws InterruptedException {
        process.destroy();
        if (!process.waitFor(5, TimeUnit.SECONDS)) {
            process.destroyForcibly().waitFor();
        }
        reader.join(2_000);
    }

    /** Kills the harness (SIGKILL), like pulling the board's USB cable: nothing is saved. */
    void kill() throws InterruptedException {
        process.destroyForcibly().waitFor();
        reader.join(2_000);
    }

    @Override
    public void close() throws InterruptedException {
        stop();
    }

    /** The last reported width of {@code channel} (0 when it is not pulsing). */
    synchronized double widthUs(int channel) {
        for (int i = pulses.size() - 1; i >= 0; i--) {
            if (pulses.get(i).channel() == channel) {
                return pulses.get(i).widthUs();
            }
        }
        return 0;
    }

    /** How many pulse reports have arrived so far; a mark for {@link #pulsesSince}. */
    synchronized long mark() {
        return seq;
    }

    synchronized List<Pulse> pulsesSince(long mark) {
        return pulses.stream().filter(p -> p.seq() >= mark).toList();
    }

    /**
     * The reports since {@code mark} of channels {@code 0..expectedUs.length-1} whose width is more
     * than {@code toleranceUs} from {@code expectedUs[channel]}: empty when those channels held
     * their pose. A tolerance rather than "no report" because a ramp's last step may land after a
     * wait within tolerance returned, and a width wobbles by a tick with its neighbour's edge.
     */
    synchronized List<Pulse> pulsesAwayFrom(long mark, double[] expectedUs, double toleranceUs) {
        return pulsesSince(mark).stream()
                .filter(p -> p.channel() < expectedUs.length)
                .filter(p -> Math.abs(p.widthUs() - expectedUs[p.channel()]) > toleranceUs)
                .toList();
    }

    /** Waits until {@code channel}'s width is within {@code toleranceUs} of {@code expectedUs}. */
    void awaitWidth(int channel, double expectedUs, double toleranceUs, Duration timeout)
            throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        synchronized (this) {
            while (Math.abs(widthUs(channel) - expectedUs) > toleranceUs) {
                long leftMs = TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime());
                if (leftMs <= 0 || !process.isAlive()) {
                    throw new AssertionError("channel " + channel + " width " + widthUs(channel)
                            + " us, expected " + expectedUs + " +- " + toleranceUs + " us");
                }
                wait(Math.min(leftMs, 50));
            }
        }
    }

    /** Emulated microseconds of the newest event, a clock for checks on emulated time. */
    synchronized long lastEventUs() {
        return pulses.isEmpty() ? 0 : pulses.get(pulses.size() - 1).tUs();
    }

    private void awaitLink() throws InterruptedException, IOException {
        long deadline = System.nanoTime() + START_TIMEOUT.toNanos();
        synchronized (this) {
            while (!linkReady) {
                long leftMs = TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime());
                if (leftMs <= 0 || !process.isAlive()) {
                    process.destroyForcibly();
                    throw new IOException("emulator did not start; its output: " + otherLines);
                }
                wait(Math.min(leftMs, 50));
            }
        }
    }

    private void readEvents() {
        try (BufferedReader in = new BufferedReader(
                new InputStreamReader(process.getInputStream(), StandardCharsets.US_ASCII))) {
            String line;
            while ((line = in.readLine()) != null) {
                onLine(line);
            }
        } catch (IOException e) {
            // the harness ended; waiters see !isAlive()
        }
        synchronized (this) {
            notifyAll();
        }
    }

    private synchronized void onLine(String line) {
        String[] f = line.split(" ");
        switch (f[0]) {
            case "pulse" -> pulses.add(new Pulse(seq++, longField(f[1], "t_us"), (int) longField(f[2], "ch"),
                    Double.parseDouble(value(f[3], "width_us"))));
            case "nopulse" -> pulses.add(new Pulse(seq++, longField(f[1], "t_us"), (int) longField(f[2], "ch"), 0));
            case "link" -> linkReady = true;
            default -> otherLines.add(line);
        }
        notifyAll();
    }

    private static long longField(String field, String key) {
        return Long.parseLong(value(field, key));
    }

    private static String value(String field, String key) {
        if (!field.startsWith(key + "=")) {
            throw new IllegalStateException("harness line field " + field + ", expected " + key);
        }
        return field.substring(key.length() + 1);
    }
}
