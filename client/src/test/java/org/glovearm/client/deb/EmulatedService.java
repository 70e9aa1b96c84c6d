package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A service started and stopped in a {@link ThrowawayRoot} the way systemd would start and stop
 * it from its unit: this emulates systemd, it does not run systemd (which is not PID 1 here).
 *
 * <p>Start, as systemd.exec(5) describes: {@code StateDirectory=} made under /var/lib and owned by
 * {@code User=}/{@code Group=}; a clean environment of PATH, HOME, USER, LOGNAME, SHELL and
 * STATE_DIRECTORY, then {@code Environment=}, then {@code EnvironmentFile=} (which wins); the
 * user's own groups (initgroups) plus {@code SupplementaryGroups=}; {@code NoNewPrivileges=};
 * {@code WorkingDirectory=}; then {@code ExecStart=} with its variables expanded. The sandboxing
 * settings (ProtectSystem=, ProtectHome=) are not emulated; PrivateTmp= is approximated by the
 * root's fresh /tmp. Stop: {@code KillSignal=} to the main process, then at most
 * {@code TimeoutStopSec=} for it to exit with a status the unit counts as success.
 */
final class EmulatedService implements AutoCloseable {
    private final SystemdUnit unit;
    private final Process process;
    private final StringBuffer output = new StringBuffer();
    private final Thread reader;

    private EmulatedService(SystemdUnit unit, Process process, String name) {
        this.unit = unit;
        this.process = process;
        this.reader = new Thread(this::collectOutput, "service-output-" + name);
        reader.setDaemon(true);
        reader.start();
    }

    /** What a stop did: the exit status, how long the service took to exit, and all it printed. */
    record Stopped(int status, Duration took, String output) {}

    static EmulatedService start(ThrowawayRoot root, SystemdUnit unit, String name)
            throws IOException, InterruptedException {
        String user = unit.serviceValue("User", "root");
        String group = unit.serviceValue("Group", user);
        // getent passwd: name:x:uid:gid:gecos:home:shell
        String[] passwd = root.check("getent", "passwd", user).strip().split(":", -1);
        for (String dir : unit.serviceWords("StateDirectory")) {
            root.check("install", "-d", "-o", user, "-g", group, "-m", "0755", "/var/lib/" + dir);
        }
        Map<String, String> env = new LinkedHashMap<>();
        env.put("PATH", ThrowawayRoot.PATH);
        env.put("HOME", passwd[5]);
        env.put("USER", user);
        env.put("LOGNAME", user);
        env.put("SHELL", passwd[6]);
        if (!unit.serviceWords("StateDirectory").isEmpty()) {
            env.put("STATE_DIRECTORY", "/var/lib/" + unit.serviceWords("StateDirectory").get(0));
        }
        env.putAll(unit.environment());
        env.putAll(unit.environmentFiles(root::read));

        Set<String> groups = new LinkedHashSet<>(List.of(root.check("id", "-Gn", user).strip().split("\\s+")));
        groups.addAll(unit.serviceWords("SupplementaryGroups"));
        List<String> command = new ArrayList<>(List.of("setpriv", "--reuid=" + user, "--regid=" + group,
                "--groups=" + String.join(",", groups)));
        if (unit.serviceValue("NoNewPrivileges", "no").equals("yes")) {
            command.add("--no-new-privs");
        }
        command.addAll(List.of("--", "env", "-i", "--chdir=" + workingDirectory(unit, passwd[5])));
        env.forEach((k, v) -> command.add(k + "=" + v));
        List<String> argv = unit.execStart(env);
        assertTrue(!argv.isEmpty() && !argv.get(0).contains("="), "ExecStart names a program: " + argv);
        command.addAll(argv);
        return new EmulatedService(unit, root.start(command, Map.of("PATH", ThrowawayRoot.PATH)), name);
    }

    /** The first output line matching {@code pattern}, waiting at most {@code timeout} for it. */
    Matcher awaitLine(Pattern pattern, Duration timeout) throws InterruptedException {
        long deadlineNs = System.nanoTime() + timeout.toNanos();
        while (System.nanoTime() < deadlineNs) {
            for (String line : output.toString().split("\n")) {
                Matcher m = pattern.matcher(line);
                if (m.find()) {
                    return m;
                }
            }
            assertTrue(process.isAlive(), "the service exited (" + exitStatus() + ") before printing " + pattern
                    + ":\n" + output);
            Thread.sleep(50);
        }
        return fail("no line matching " + pattern + " within " + timeout + ":\n" + output);
    }

    /** Checks the running main process's real and effective ids and groups (/proc/PID/status). */
    void assertRunsAs(int uid, int gid, Set<Integer> supplementaryGids) throws IOException {
        String status = Files.readString(Path.of("/proc", Long.toString(process.pid()), "status"));
        assertEquals(idsLine("Uid", uid), line(status, "Uid:"), status);
        assertEquals(idsLine("Gid", gid), line(status, "Gid:"), status);
        Set<Integer> groups = new LinkedHashSet<>();
        for (String g : line(status, "Groups:").substring("Groups:".length()).strip().split("\\s+")) {
            groups.add(Integer.parseInt(g));
        }
        assertTrue(groups.containsAll(supplementaryGids), "groups " + groups + " include " + supplementaryGids);
        assertEquals("NoNewPrivs:\t1", line(status, "NoNewPrivs:"), status);
    }

    /** Stops the service as {@code systemctl stop} would; fails if it outlives TimeoutStopSec. */
    Stopped stop() throws IOException, InterruptedException {
        String signal = unit.serviceValue("KillSignal", "SIGTERM");
        long startNs = System.nanoTime();
        DebianPackage.run("kill", "-s", signal.replaceFirst("^SIG", ""), Long.toString(process.pid()));
        Duration timeout = unit.stopTimeout();
        assertTrue(process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS),
                "still running " + timeout + " after " + signal + " (systemd would now SIGKILL it):\n" + output);
        Duration took = Duration.ofNanos(System.nanoTime() - startNs);
        return new Stopped(process.exitValue(), took, collected());
    }

    /** Waits for a service that ends by itself (a finite recording); returns its status and output. */
    Stopped awaitExit(Duration timeout) throws InterruptedException {
        long startNs = System.nanoTime();
        assertTrue(process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS),
                "the service did not end within " + timeout + ":\n" + output);
        return new Stopped(process.exitValue(), Duration.ofNanos(System.nanoTime() - startNs), collected());
    }

    /** Kills a service a failed test left running, so that the root can be unmounted. */
    @Override
    public void close() throws InterruptedException {
        process.destroyForcibly();
        process.waitFor(10, TimeUnit.SECONDS);
        reader.join(TimeUnit.SECONDS.toMillis(5));
    }

    /** All output, once the process has exited (the reader ends at end of stream). */
    private String collected() throws InterruptedException {
        reader.join(TimeUnit.SECONDS.toMillis(5));
        return output.toString();
    }

    private void collectOutput() {
        try (BufferedReader in = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8))) {
            for (String line = in.readLine(); line != null; line = in.readLine()) {
                output.append(line).append('\n');
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private String exitStatus() {
        return process.isAlive() ? "running" : "status " + process.exitValue();
    }

    private static String workingDirectory(SystemdUnit unit, String home) {
        String dir = unit.serviceValue("WorkingDirectory", "/");
        dir = dir.startsWith("-") ? dir.substring(1) : dir;
        return dir.equals("~") ? home : dir;
    }

    /** /proc/PID/status's "Uid:" line form: real, effective, saved and file-system ids, all {@code id}. */
    private static String idsLine(String name, int id) {
        return name + ":\t" + id + "\t" + id + "\t" + id + "\t" + id;
    }

    private static String line(String status, String prefix) {
        return status.lines().filter(l -> l.startsWith(prefix)).findFirst().orElse(prefix + " missing");
    }
}
