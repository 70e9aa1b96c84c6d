// SPDX-License-Identifier: GPL-3.0-or-later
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
 * {@code WorkingDirectory=}; then {@code ExecStart=} with its variables expanded. The service gets
 * a mount namespace of its own for {@code ProtectSystem=} (strict: all read-only but /dev, /proc,
 * /sys, the state directory and {@code ReadWritePaths=}), {@code ProtectHome=yes} (/home, /root
 * and /run/user empty and inaccessible) and {@code PrivateTmp=yes} (a fresh /tmp); other
 * sandboxing settings are not emulated. Stop: {@code KillSignal=} to the main process, then at
 * most {@code TimeoutStopSec=} for it to exit with a status the unit counts as success.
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
        List<String> command = new ArrayList<>(sandbox(unit));
        command.addAll(credentials(root, unit, user, group));
        command.addAll(List.of("--", "env", "-i", "--chdir=" + workingDirectory(unit, passwd[5])));
        Map<String, String> env = environment(root, unit, passwd);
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

    /**
     * The mount options ("rw", "ro", ...) of the mount at {@code path} as the running service sees
     * it (/proc/PID/mountinfo: mount points relative to its root; the last of stacked mounts wins).
     */
    String mountOptions(String path) throws IOException {
        String options = null;
        for (String line : Files.readAllLines(Path.of("/proc", Long.toString(process.pid()), "mountinfo"))) {
            String[] f = line.split(" ");
            if (f[4].equals(path)) {
                options = f[5];
            }
        }
        return options;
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

    /** systemd's base environment for a service with User=, then the unit's own variables. */
    private static Map<String, String> environment(ThrowawayRoot root, SystemdUnit unit, String[] passwd) {
        Map<String, String> env = new LinkedHashMap<>();
        env.put("PATH", ThrowawayRoot.PATH);
        env.put("HOME", passwd[5]);
        env.put("USER", passwd[0]);
        env.put("LOGNAME", passwd[0]);
        env.put("SHELL", passwd[6]);
        List<String> stateDirs = unit.serviceWords("StateDirectory");
        if (!stateDirs.isEmpty()) {
            env.put("STATE_DIRECTORY", "/var/lib/" + stateDirs.get(0));
        }
        env.putAll(unit.environment());
        env.putAll(unit.environmentFiles(root::read));
        return env;
    }

    /** setpriv to the unit's user and group, the user's own groups plus SupplementaryGroups=. */
    private static List<String> credentials(ThrowawayRoot root, SystemdUnit unit, String user, String group)
            throws IOException, InterruptedException {
        Set<String> groups = new LinkedHashSet<>(List.of(root.check("id", "-Gn", user).strip().split("\\s+")));
        groups.addAll(unit.serviceWords("SupplementaryGroups"));
        // The parent-death signal: if the test JVM dies, the service dies with it and the root can go.
        List<String> setpriv = new ArrayList<>(List.of("setpriv", "--reuid=" + user, "--regid=" + group,
                "--groups=" + String.join(",", groups), "--pdeathsig=KILL"));
        if (unit.serviceValue("NoNewPrivileges", "no").equals("yes")) {
            setpriv.add("--no-new-privs");
        }
        return setpriv;
    }

    /**
     * A prefix that gives the command its own mount namespace set up as the unit's sandboxing
     * settings say, then execs the command (so the service keeps the process id).
     */
    private static List<String> sandbox(SystemdUnit unit) {
        List<String> writable = new ArrayList<>();
        unit.serviceWords("StateDirectory").forEach(d -> writable.add("/var/lib/" + d));
        writable.addAll(unit.serviceWords("ReadWritePaths"));
        String protectSystem = unit.serviceValue("ProtectSystem", "no");
        List<String> readOnly = switch (protectSystem) {
            case "strict" -> List.of("/");
            case "full" -> List.of("/usr", "/boot", "/etc");
            case "yes", "true" -> List.of("/usr", "/boot");
            case "no", "false" -> List.of();
            default -> throw new IllegalArgumentException("ProtectSystem=" + protectSystem + " is not emulated");
        };
        StringBuilder script = new StringBuilder("set -e\n");
        // Writable paths become mounts of their own first, so that the read-only remounts skip them.
        for (String p : writable) {
            if (p.contains("'")) {
                throw new IllegalArgumentException("a path with a quote: " + p);
            }
            script.append(String.format("mount --bind '%s' '%s'%n", p, p));
        }
        for (String p : readOnly) {
            if (p.contains("'")) {
                throw new IllegalArgumentException("a path with a quote: " + p);
            }
            // A bind mount over the root itself would lie above the chroot, out of the service's sight:
            // a path that is a mount point already (the root is) has its own flags changed instead.
            script.append(String.format("if [ -d '%s' ]; then%n"
                    + "    mountpoint -q '%s' || mount --bind '%s' '%s'%n"
                    + "    mount -o remount,bind,ro '%s'%n"
                    + "fi%n", p, p, p, p, p));
        }
        String protectHome = unit.serviceValue("ProtectHome", "no");
        if (protectHome.equals("yes") || protectHome.equals("true")) {
            script.append("for d in /home /root /run/user; do\n"
                    + "    if [ -d $d ]; then mount -t tmpfs -o ro,mode=000 tmpfs $d; fi\n"
                    + "done\n");
        } else if (!protectHome.equals("no") && !protectHome.equals("false")) {
            throw new IllegalArgumentException("ProtectHome=" + protectHome + " is not emulated");
        }
        if (unit.serviceValue("PrivateTmp", "no").equals("yes")) {
            script.append("mount -t tmpfs -o mode=1777 tmpfs /tmp\n");
        }
        script.append("exec \"$@\"\n");
        return List.of("unshare", "--mount", "--propagation", "private", "sh", "-c", script.toString(), "sandbox");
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
