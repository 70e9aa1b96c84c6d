// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.deb.DebianPackage.Output;

/**
 * A throw-away copy of this system to install packages into: an overlay of / whose writes all go
 * to a tmpfs, with fresh /proc and /tmp and this machine's /dev and /sys, set up by
 * {@code throwaway-root.sh} in a mount namespace of its own. Commands run in it through
 * {@code nsenter} into that namespace and {@code chroot}. Nothing is ever mounted in the test
 * JVM's own namespace, so nothing can be left mounted: {@link #close()} ends the script, which
 * unmounts; if the JVM dies instead, the script sees its input close and does the same.
 *
 * <p>Needs root with CAP_SYS_ADMIN and the kernel's overlay file system; without any of these, the
 * calling test is skipped (not passed) and says why.
 */
final class ThrowawayRoot implements AutoCloseable {
    /** Bounds every command run in the root (dpkg -i of the client package takes about a second). */
    private static final long COMMAND_TIMEOUT_S = 60;
    /** Bounds the mounting (a few milliseconds here). */
    private static final long MOUNT_TIMEOUT_MS = 30_000;
    /** A plain root PATH: dpkg wants the sbin directories (ldconfig, start-stop-daemon). */
    static final String PATH = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin";

    private final Process keeper;
    private final String mountNamespacePid;
    /** The root's directory as seen inside the namespace. */
    private final String root;

    private ThrowawayRoot(Process keeper, String root) {
        this.keeper = keeper;
        this.mountNamespacePid = Long.toString(keeper.pid());
        this.root = root;
    }

    /** Mounts the root under the empty directory {@code dir}, or skips the test if this machine cannot. */
    static ThrowawayRoot open(Path dir) throws IOException, InterruptedException {
        assumeTrue(((Integer) Files.getAttribute(Path.of("/proc/self"), "unix:uid")) == 0,
                "installing packages into a throw-away root needs root (to mount and chroot); not root here");
        assumeTrue(hasCapSysAdmin(),
                "mounting needs CAP_SYS_ADMIN, which this root lacks (an unprivileged container?)");
        assumeTrue(Files.readString(Path.of("/proc/filesystems")).contains("\toverlay\n"),
                "the kernel has no overlay file system (/proc/filesystems), so there is no throw-away root");
        ProcessBuilder pb = new ProcessBuilder("unshare", "--mount", "--propagation", "private", "sh", script(),
                dir.toString()).redirectErrorStream(true);
        pb.environment().put("PATH", PATH);
        Process keeper = pb.start();
        BufferedReader out = new BufferedReader(new InputStreamReader(keeper.getInputStream(), StandardCharsets.UTF_8));
        long deadlineNs = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(MOUNT_TIMEOUT_MS);
        while (!out.ready() && keeper.isAlive() && System.nanoTime() < deadlineNs) {
            Thread.sleep(10);
        }
        String ready = out.ready() || !keeper.isAlive() ? out.readLine() : null;
        if (ready == null || !ready.startsWith("ready ")) {
            keeper.destroyForcibly();
            keeper.waitFor(10, TimeUnit.SECONDS);
            throw new AssertionError("throwaway-root.sh did not mount the root within " + MOUNT_TIMEOUT_MS + " ms: "
                    + ready + "\n" + readRest(out));
        }
        return new ThrowawayRoot(keeper, ready.substring("ready ".length()));
    }

    /** Runs a command as root inside the root, for at most a minute, whatever its status. */
    Output run(String... command) throws IOException, InterruptedException {
        Process p = start(List.of(command), Map.of());
        try {
            assertTrue(p.waitFor(COMMAND_TIMEOUT_S, TimeUnit.SECONDS), String.join(" ", command) + " did not finish");
            return new Output(p.exitValue(), new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8));
        } finally {
            p.destroyForcibly();
        }
    }

    /** Runs a command inside the root; returns its output, failing on a non-zero status. */
    String check(String... command) throws IOException, InterruptedException {
        Output out = run(command);
        assertEquals(0, out.status(), String.join(" ", command) + ":\n" + out.text());
        return out.text();
    }

    /** A file's text inside the root, or null if there is no such file. */
    String read(String path) {
        try {
            Output out = run("cat", path);
            return out.status() == 0 ? out.text() : null;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    boolean exists(String path) throws IOException, InterruptedException {
        return run("test", "-e", path, "-o", "-L", path).status() == 0;
    }

    /** Copies a file of this machine into the root (the build's files need not be under /). */
    void copyIn(Path file, String path) throws IOException, InterruptedException {
        Output out = DebianPackage.output("nsenter", "--target", mountNamespacePid, "--mount", "--", "cp",
                file.toAbsolutePath().toString(), root + path);
        assertEquals(0, out.status(), "copy " + file + " to " + path + ":\n" + out.text());
    }

    /**
     * Starts a command inside the root with exactly the environment {@code env} (plus a root PATH
     * when {@code env} is empty), output and errors merged. {@code nsenter} (into a mount namespace
     * only) and {@code chroot} exec rather than fork, so the process is the command itself.
     */
    Process start(List<String> command, Map<String, String> env) throws IOException {
        List<String> argv = new ArrayList<>(List.of("nsenter", "--target", mountNamespacePid, "--mount", "--",
                "chroot", root));
        argv.addAll(command);
        ProcessBuilder pb = new ProcessBuilder(argv).redirectErrorStream(true);
        pb.environment().clear();
        if (env.isEmpty()) {
            pb.environment().putAll(Map.of("PATH", PATH, "LC_ALL", "C"));
        } else {
            pb.environment().putAll(env);
        }
        return pb.start();
    }

    /** Ends the script, which unmounts everything; the upper layer on tmpfs goes with it. */
    @Override
    public void close() throws IOException, InterruptedException {
        keeper.getOutputStream().close();
        boolean ended = keeper.waitFor(20, TimeUnit.SECONDS);
        String rest = new String(keeper.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        keeper.destroyForcibly();
        assertTrue(ended && keeper.exitValue() == 0, "throwaway-root.sh unmounted the root:\n" + rest);
    }

    /** CAP_SYS_ADMIN (capability 21) in this process's effective set, from /proc/self/status. */
    private static boolean hasCapSysAdmin() throws IOException {
        String capEff = Files.readAllLines(Path.of("/proc/self/status")).stream().filter(l -> l.startsWith("CapEff:"))
                .findFirst().orElseThrow().substring("CapEff:".length()).strip();
        return (Long.parseUnsignedLong(capEff, 16) & (1L << 21)) != 0;
    }

    private static String script() {
        try {
            return Path.of(ThrowawayRoot.class.getResource("throwaway-root.sh").toURI()).toString();
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private static String readRest(BufferedReader out) throws IOException {
        StringBuilder text = new StringBuilder();
        for (String line = out.readLine(); line != null; line = out.readLine()) {
            text.append(line).append('\n');
        }
        return text.toString();
    }
}
