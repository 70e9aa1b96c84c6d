// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.deb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Set;
import java.util.regex.Pattern;
import org.glovearm.client.deb.EmulatedService.Stopped;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Installs each Debian package the build made into a {@link ThrowawayRoot} (an overlay of this
 * machine, discarded afterwards) with {@code dpkg -i}, so its maintainer scripts really run; starts
 * and stops the service as its installed unit says; then {@code dpkg -r}, {@code dpkg -i} again and
 * {@code dpkg -P}.
 *
 * <p>systemd is not PID 1 on this machine, so {@code systemctl start} cannot work: the start and
 * stop here <b>emulate</b> systemd's ({@link EmulatedService}: the unit's user, groups, environment,
 * working and state directories, ProtectSystem/ProtectHome/PrivateTmp, ExecStart, KillSignal,
 * TimeoutStopSec, SuccessExitStatus); systemd itself never runs. That the maintainer scripts cope
 * with no running systemd, and still enable the unit for the next boot, is tested for real; what
 * they ask of a running systemd is checked against a recording stand-in for systemctl.
 *
 * <p>The service user is left on purge, as Debian does for system users (its files may live on
 * elsewhere, and a reused uid would inherit them); the test checks that decision.
 */
class InstalledPackageIT {
    private static final Duration START_TIMEOUT = Duration.ofSeconds(30);
    private static final Pattern CLIENT_WAITING = Pattern.compile("camera 0.*retrying in");
    private static final Pattern SERVER_PORT = Pattern.compile("glovearm server on port (\\d+)");
    private static final Pattern OBSERVER_TOKEN = Pattern.compile("^\\s+observer = (\\S+)$");
    private static final String WANTS = "/etc/systemd/system/multi-user.target.wants/";
    private static final String ENABLED = "/var/lib/systemd/deb-systemd-helper-enabled/";

    @TempDir
    Path tmp;

    @Test
    void theClientPackageInstallsRunsAsItsUnitSaysStopsOnSigtermAndPurges() throws Exception {
        DebianPackage deb = new DebianPackage("glovearm.deb");
        try (ThrowawayRoot root = ThrowawayRoot.open(tmp)) {
            assertFalse(root.exists("/run/systemd/system"), "no systemd running, as on this machine");
            install(root, deb, "glovearm-client");
            // The manual and bash's tab completion, as a user finds them after the install.
            String manual = root.check("env", "MANWIDTH=100", "man", "-P", "cat", "glovearm-client");
            assertTrue(manual.contains("glovearm-client - Track the IR glove") && manual.contains("--config"), manual);
            assertTrue(root.check("man", "-P", "cat", "glovearm-client-calibrate").contains("--save"));
            String completion = "source /usr/share/bash-completion/completions/glovearm-client 2>/dev/null;"
                    + " COMP_WORDS=(glovearm-client %s); COMP_CWORD=%d; _complete_glovearm-client 2>/dev/null;"
                    + " echo \"${COMPREPLY[*]}\"";
            assertEquals("doctor", root.check("bash", "-c", String.format(completion, "do", 1)).strip());
            assertEquals("--steady-frames", root.check("bash", "-c", String.format(completion, "calibrate --st", 2)).strip());
            String[] user = root.check("getent", "passwd", "glovearm").strip().split(":");
            assertEquals("/var/lib/glovearm-client", user[5]);
            assertEquals("/usr/sbin/nologin", user[6]);
            assertTrue(Integer.parseInt(user[2]) < 1000, "a system user: " + String.join(":", user));
            List<String> groups = List.of(root.check("id", "-Gn", "glovearm").strip().split(" "));
            assertTrue(groups.containsAll(List.of("glovearm", "video", "dialout")), groups.toString());
            // It may hold the server token: root and the group glovearm only.
            assertEquals("root:glovearm 640", stat(root, "/etc/glovearm/client.properties"));
            DebianPackage.Output stranger = root.run("setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups",
                    "/usr/bin/glovearm-client", "doctor");
            assertNotEquals(0, stranger.status(), stranger.text());
            assertTrue(stranger.text().contains("is not readable by this user")
                    && stranger.text().contains("adduser $USER glovearm"), stranger.text());
            assertEquals(Files.readString(Path.of("src/deb/client.properties")),
                    root.read("/etc/glovearm/client.properties"));
            assertEquals("root:root 755", stat(root, "/usr/bin/glovearm-client"));
            assertEquals("glovearm:glovearm 755", stat(root, "/var/lib/glovearm-client"));
            assertEnabled(root, "glovearm-client.service");

            SystemdUnit unit = SystemdUnit.parse(root.read("/lib/systemd/system/glovearm-client.service"));
            int uid = Integer.parseInt(user[2]);
            Set<Integer> videoAndDialout = Set.of(gid(root, "video"), gid(root, "dialout"));
            // As shipped, on a machine with no camera and no board: the service comes up, holds the
            // arm and retries, and stops on SIGTERM, draining its links, as `systemctl stop` would.
            try (EmulatedService client = EmulatedService.start(root, unit, "glovearm-client")) {
                client.awaitLine(CLIENT_WAITING, START_TIMEOUT);
                // The unit asks for a real-time capture thread; whether the kernel grants it
                // depends on LimitRTPRIO, which only a real systemd applies: either way the
                // client says what it got and runs on.
                client.awaitLine(Pattern.compile("client: capture thread at (real-time|normal) priority.*"),
                        START_TIMEOUT);
                client.assertRunsAs(uid, Integer.parseInt(user[3]), videoAndDialout);
                assertSandboxed(client, "/var/lib/glovearm-client");
                Stopped stopped = client.stop();
                assertCleanStop(unit, stopped);
                assertTrue(stopped.output().contains("\nclient: frames 0 "), "the run ended and reported: "
                        + stopped.output());
            }
            // Its config pointed at a recording, as an admin would edit the conffile: the service
            // tracks the glove in every frame as that user (OpenCV loaded with the unit's lean JVM).
            // No serial port: a replay whose link never got a command through ends with status 1.
            root.copyIn(Path.of("../test-videos/rest_640x480.avi"), "/var/lib/glovearm-client/rest.avi");
            root.check("sh", "-c", "printf 'video=/var/lib/glovearm-client/rest.avi\\nvideo.fast=true\\nserial.port=\\n'"
                    + " >> /etc/glovearm/client.properties");
            try (EmulatedService client = EmulatedService.start(root, unit, "glovearm-client-video")) {
                Stopped run = client.awaitExit(Duration.ofSeconds(60));
                assertEquals(0, run.status(), run.output());
                assertTrue(run.output().contains("client: frames 60 (ok 60,"), run.output());
            }
            removeReinstallAndPurge(root, "glovearm-client", "/etc/glovearm/client.properties",
                    "/var/lib/glovearm-client", List.of("/usr/bin/glovearm-client", "/usr/share/glovearm-client",
                            "/lib/systemd/system/glovearm-client.service", "/usr/share/doc/glovearm-client"));
            assertFalse(root.exists("/etc/glovearm"), "purge leaves no /etc/glovearm");
            assertEquals("", root.run("dpkg-statoverride", "--list", "/etc/glovearm/*").text(),
                    "purge drops the config's owner and mode override");
            assertEquals(String.join(":", user), root.check("getent", "passwd", "glovearm").strip(),
                    "the system user stays after purge");
        }
    }

    @Test
    void theServerPackageInstallsAnswersAHelloAsItsUserStopsOnSigtermAndPurges() throws Exception {
        DebianPackage deb = new DebianPackage("glovearm.server.deb");
        try (ThrowawayRoot root = ThrowawayRoot.open(tmp)) {
            assertFalse(root.exists("/run/systemd/system"), "no systemd running, as on this machine");
            install(root, deb, "glovearm-server");
            assertTrue(root.check("man", "-P", "cat", "glovearm-server").contains("--print-link"));
            String[] user = root.check("getent", "passwd", "glovearm-server").strip().split(":");
            assertEquals("/var/lib/glovearm-server", user[5]);
            assertTrue(Integer.parseInt(user[2]) < 1000, "a system user: " + String.join(":", user));
            assertEquals("root:root 644", stat(root, "/etc/glovearm/server.properties"));
            assertEquals(Files.readString(Path.of("../server/src/deb/server.properties")),
                    root.read("/etc/glovearm/server.properties"));
            assertEquals("root:root 755", stat(root, "/usr/bin/glovearm-server"));
            assertEnabled(root, "glovearm-server.service");

            // The admin's edit of the conffile the unit reads (--config): loopback only and any free
            // port, so the test talks to 127.0.0.1 alone and collides with nothing.
            root.check("sed", "-i", "s/^bind=.*/bind=127.0.0.1/; s/^port=.*/port=0/", "/etc/glovearm/server.properties");
            SystemdUnit unit = SystemdUnit.parse(root.read("/lib/systemd/system/glovearm-server.service"));
            try (EmulatedService server = EmulatedService.start(root, unit, "glovearm-server")) {
                int port = Integer.parseInt(server.awaitLine(SERVER_PORT, START_TIMEOUT).group(1));
                server.assertRunsAs(Integer.parseInt(user[2]), Integer.parseInt(user[3]), Set.of());
                assertSandboxed(server, "/var/lib/glovearm-server");
                String token = server.awaitLine(OBSERVER_TOKEN, START_TIMEOUT).group(1);
                assertEquals("glovearm-server:glovearm-server 600",
                        stat(root, "/var/lib/glovearm-server/tokens.properties"), "the service user wrote its tokens");
                String welcome = hello(port, token);
                assertTrue(welcome != null && welcome.startsWith("welcome v=1 name=package-test role=observer "),
                        welcome);
                assertCleanStop(unit, server.stop());
            }
            removeReinstallAndPurge(root, "glovearm-server", "/etc/glovearm/server.properties",
                    "/var/lib/glovearm-server", List.of("/usr/bin/glovearm-server", "/usr/share/glovearm-server",
                            "/lib/systemd/system/glovearm-server.service", "/usr/share/doc/glovearm-server"));
            assertEquals(String.join(":", user), root.check("getent", "passwd", "glovearm-server").strip(),
                    "the system user stays after purge");
        }
    }

    /**
     * With systemd running, the maintainer scripts start the service on install, stop it before an
     * upgrade and restart it after, and stop it before removal. "Running" is pretended: the root
     * gets /run/systemd/system and a systemctl that records its calls; the real deb-systemd-invoke
     * sits between the scripts and it. This machine's Docker-style policy-rc.d (which forbids every
     * start) is removed from the root, as a Raspberry Pi has none.
     */
    @Test
    void withSystemdRunningTheScriptsStartStopAndRestartTheServiceThroughSystemctl() throws Exception {
        for (String property : List.of("glovearm.deb", "glovearm.server.deb")) {
            DebianPackage deb = new DebianPackage(property);
            String name = deb.info().lines().filter(l -> l.startsWith(" Package: ")).findFirst().orElseThrow()
                    .substring(" Package: ".length());
            String unit = name + ".service";
            try (ThrowawayRoot root = ThrowawayRoot.open(Files.createDirectory(tmp.resolve(name)))) {
                root.copyIn(Path.of(ThrowawayRoot.class.getResource("recording-systemctl.sh").toURI()),
                        "/usr/bin/systemctl");
                root.check("sh", "-c", "chmod 755 /usr/bin/systemctl && rm -f /usr/sbin/policy-rc.d"
                        + " && mkdir -p /run/systemd/system");
                install(root, deb, name);
                assertEquals(List.of("--root=/ --system --preset-mode=enable-only preset " + unit,
                        "--quiet --system restart " + unit), actions(root),
                        "enabled (deb-systemd-helper asks systemctl), then started");
                dpkgInstall(root, name);
                assertEquals(List.of("stop " + unit, "--quiet --system restart " + unit), actions(root),
                        "an upgrade stops the old service before its jars are replaced, then restarts it");
                root.check("dpkg", "-r", name);
                assertEquals(List.of("stop " + unit), actions(root), "stopped before its files go");
                root.check("dpkg", "-P", name);
                assertEquals(List.of(), actions(root), "purge starts and stops nothing");
            }
        }
    }

    /**
     * The systemctl calls that act on a unit since the last call of this (not the queries, nor the
     * daemon-reloads that the scripts and deb-systemd-helper make around them); clears the log.
     */
    private static List<String> actions(ThrowawayRoot root) throws Exception {
        String log = root.read("/run/systemctl.log");
        root.check("rm", "-f", "/run/systemctl.log");
        return log == null ? List.of() : log.lines()
                .filter(l -> !l.matches(".*(--version|is-enabled|is-active|list-units|daemon-reload).*")).toList();
    }

    /** The first dpkg -i of the package as built, into a root where it has never been. */
    private static void install(ThrowawayRoot root, DebianPackage deb, String name) throws Exception {
        assertNotEquals(0, root.run("getent", "passwd", name.equals("glovearm-client") ? "glovearm" : name).status(),
                "no service user before the install");
        root.copyIn(deb.file, "/tmp/" + name + ".deb");
        dpkgInstall(root, name);
    }

    private static void dpkgInstall(ThrowawayRoot root, String name) throws Exception {
        String out = root.check("dpkg", "-i", "/tmp/" + name + ".deb");
        assertFalse(out.toLowerCase().contains("warning"), out);
        assertEquals("install ok installed", root.check("dpkg-query", "-W", "-f", "${Status}", name));
    }

    /** Enabled for the next boot, though no systemd runs: deb-systemd-helper's link and record. */
    private static void assertEnabled(ThrowawayRoot root, String unit) throws Exception {
        assertEquals("root:root 644", stat(root, "/lib/systemd/system/" + unit));
        assertEquals("/lib/systemd/system/" + unit, root.check("readlink", WANTS + unit).strip());
        // deb-systemd-helper refuses to run outside dpkg, so its record is read directly.
        assertEquals(WANTS + unit, root.read(ENABLED + unit + ".dsh-also").strip(), "deb-systemd-helper's record");
    }

    /** ProtectSystem=strict, ProtectHome=yes and PrivateTmp=yes, as the running service sees its mounts. */
    private static void assertSandboxed(EmulatedService service, String stateDir) throws Exception {
        assertTrue(service.mountOptions("/").startsWith("ro,"), "/ read-only: " + service.mountOptions("/"));
        assertTrue(service.mountOptions(stateDir).startsWith("rw,"), stateDir + ": " + service.mountOptions(stateDir));
        assertTrue(service.mountOptions("/home").startsWith("ro,"), "/home: " + service.mountOptions("/home"));
        assertTrue(service.mountOptions("/tmp").startsWith("rw,"), "/tmp: " + service.mountOptions("/tmp"));
    }

    /** Exited within TimeoutStopSec (stop() fails otherwise) with a status the unit counts as success. */
    private static void assertCleanStop(SystemdUnit unit, Stopped stopped) {
        assertTrue(unit.successExitStatuses().contains(stopped.status()),
                "exit status " + stopped.status() + " is a success for the unit " + unit.successExitStatuses() + ":\n"
                        + stopped.output());
        assertTrue(stopped.took().compareTo(unit.stopTimeout()) < 0, stopped.took().toString());
    }

    /**
     * dpkg -r (files gone, conffile kept, unit masked), dpkg -i again (unmasked and enabled again,
     * the admin's conffile edit kept), then dpkg -P (everything of the package gone).
     */
    private static void removeReinstallAndPurge(ThrowawayRoot root, String name, String conffile, String stateDir,
            List<String> files) throws Exception {
        String unit = name + ".service";
        String config = root.read(conffile);
        root.check("dpkg", "-r", name);
        for (String f : files) {
            assertFalse(root.exists(f), f + " is gone after remove");
        }
        assertEquals(config, root.read(conffile), "remove keeps the conffile " + conffile);
        assertEquals("deinstall ok config-files", root.check("dpkg-query", "-W", "-f", "${Status}", name));
        // Masked while only its config is left: its enable link now points at a unit that is gone.
        assertEquals("/dev/null", root.check("readlink", "/etc/systemd/system/" + unit).strip());
        assertTrue(root.exists(WANTS + unit), "the enable link stays until purge");

        dpkgInstall(root, name);
        assertFalse(root.exists("/etc/systemd/system/" + unit), "reinstalling unmasks " + unit);
        assertEnabled(root, unit);
        assertEquals(config, root.read(conffile), "reinstalling keeps the admin's " + conffile);

        root.check("dpkg", "-P", name);
        assertFalse(root.exists(conffile), "purge removes " + conffile);
        assertFalse(root.exists(stateDir), "purge removes " + stateDir);
        assertFalse(root.exists(WANTS + unit), "purge removes the enable link");
        assertFalse(root.exists("/etc/systemd/system/" + unit), "no mask left after purge");
        assertEquals("", root.check("find", "/var/lib/systemd", "-name", unit + "*"),
                "deb-systemd-helper keeps no record of " + unit);
        assertNotEquals(0, root.run("dpkg-query", "-W", name).status(), name + " is unknown to dpkg after purge");
    }

    /** The server's versioned handshake as an observer, from this JVM over loopback. */
    private static String hello(int port, String token) throws Exception {
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), port)) {
            s.setSoTimeout(5_000);
            PrintWriter out = new PrintWriter(s.getOutputStream(), true, StandardCharsets.UTF_8);
            BufferedReader in = new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.UTF_8));
            out.print("hello v=1 role=observer name=package-test token=" + token + "\n");
            out.flush();
            String welcome = in.readLine();
            out.print("bye\n");
            out.flush();
            return welcome;
        }
    }

    private static String stat(ThrowawayRoot root, String path) throws Exception {
        return root.check("stat", "-c", "%U:%G %a", path).strip();
    }

    private static int gid(ThrowawayRoot root, String group) throws Exception {
        return Integer.parseInt(root.check("getent", "group", group).split(":")[2]);
    }
}
