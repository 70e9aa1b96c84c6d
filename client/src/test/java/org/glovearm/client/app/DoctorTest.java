// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.SecureRandom;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import org.glovearm.client.app.Doctor.Finding;
import org.glovearm.client.app.Doctor.Verdict;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.link.PtyPair;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DoctorTest {
    /** Generous where a peer must answer (a loaded machine delays threads), short where none will. */
    private final Doctor doctor = new Doctor(new Doctor.Timeouts(5_000, 2_000));
    private final Doctor impatient = new Doctor(new Doctor.Timeouts(5_000, 300));

    @TempDir
    Path dir;

    @Test
    void openCvIsFoundOnThisMachine() {
        Finding f = doctor.openCv();
        assertEquals(Verdict.OK, f.verdict(), f.line());
        assertTrue(f.line().startsWith("ok    OpenCV native library found (OpenCV 4.6"), f.line());
    }

    @Test
    void noCameraOnThisMachineIsSaidPlainly() {
        // A device no machine has, so that the test holds on a Pi with its camera plugged in.
        List<Finding> f = doctor.camera(new CameraSettings("/dev/video-absent", 640, 480, 30, "MJPG", Double.NaN));
        assertEquals(1, f.size());
        assertEquals(Verdict.FAIL, f.get(0).verdict());
        String hint = hasVideoDevices() ? "cameras present: video" : "no camera is plugged in";
        assertTrue(f.get(0).words().contains("camera /dev/video-absent does not exist")
                && f.get(0).words().contains(hint), f.get(0).words());
    }

    @Test
    void anAbsentSerialPortIsNamedWithWhereBoardsAppear() {
        List<Finding> f = doctor.serial("/dev/ttyACM9", 9600);
        assertEquals(Verdict.FAIL, f.get(0).verdict());
        assertTrue(f.get(0).words().contains("/dev/ttyACM9 does not exist"), f.get(0).words());
    }

    @Test
    void thePermissionAdviceSaysWhichOfThreeThingsIsWrong() {
        String notInGroup = Doctor.permissionAdvice("/dev/ttyACM0", "pi", new Doctor.PortAccess("dialout", false, false));
        assertTrue(notInGroup.contains("add the user to group dialout (sudo usermod -aG dialout pi)"), notInGroup);
        String notYet = Doctor.permissionAdvice("/dev/ttyACM0", "pi", new Doctor.PortAccess("dialout", false, true));
        assertTrue(notYet.contains("log out and in again"), notYet);
        String modes = Doctor.permissionAdvice("/dev/ttyUSB0", "pi", new Doctor.PortAccess("uucp", true, true));
        assertTrue(modes.contains("its permissions keep group uucp out (ls -l /dev/ttyUSB0)"), modes);
    }

    @Test
    void aPortsGroupIsReadFromTheSystem() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            Path device = pty.a.toRealPath();
            Process stat = new ProcessBuilder("stat", "-c", "%G", device.toString()).start();
            String group = new String(stat.getInputStream().readAllBytes(), StandardCharsets.US_ASCII).trim();
            assertEquals(0, stat.waitFor());
            assertEquals(group, Doctor.PortAccess.of(device).group(), "the group stat(1) names");
        }
    }

    /** The far end of a pty answers like the firmware: its banner after a soft reset only. */
    @Test
    void theFirmwareBannerIsFoundOverAPtyAfterASoftReset() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            Thread board = new Thread(() -> answerSoftReset(pty.b), "test-board-twin");
            board.setDaemon(true);
            board.start();
            List<Finding> f = doctor.serial(pty.a.toString(), 9600);
            assertEquals(2, f.size(), f.toString());
            assertEquals(Verdict.OK, f.get(0).verdict(), f.get(0).line());
            assertEquals(Verdict.OK, f.get(1).verdict(), f.get(1).line());
            assertEquals("firmware answers: glovearm 0.1.0 reset:soft", f.get(1).words());
        }
    }

    private static void answerSoftReset(Path end) {
        try (InputStream in = new FileInputStream(end.toFile()); OutputStream out = new FileOutputStream(end.toFile())) {
            out.write("noise from a previous session\n".getBytes(StandardCharsets.US_ASCII));
            out.flush();
            int b;
            while ((b = in.read()) >= 0) {
                if (b == Doctor.SOFT_RESET) {
                    out.write("glovearm 0.1.0 reset:soft\n".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                }
            }
        } catch (IOException e) {
            // The pty closed at the end of the test.
        }
    }

    @Test
    void aSilentBoardIsReportedWithWhatToCheck() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            List<Finding> f = impatient.serial(pty.a.toString(), 9600);
            assertEquals(Verdict.FAIL, f.get(1).verdict(), f.toString());
            assertTrue(f.get(1).words().contains("did not answer with the glovearm banner within 600 ms"),
                    f.get(1).words());
        }
    }

    /** A loopback server twin that reads the hello line and answers {@code reply}. */
    private static Finding askServer(Doctor doctor, String reply, AtomicReference<String> hello) throws Exception {
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            Thread t = new Thread(() -> {
                try (Socket s = server.accept()) {
                    BufferedReader r = new BufferedReader(new InputStreamReader(s.getInputStream(),
                            StandardCharsets.US_ASCII));
                    hello.set(r.readLine());
                    if (reply != null) {
                        s.getOutputStream().write((reply + "\n").getBytes(StandardCharsets.US_ASCII));
                        s.getOutputStream().flush();
                        r.readLine();
                    }
                } catch (IOException e) {
                    // The doctor hung up.
                }
            }, "test-server-twin");
            t.setDaemon(true);
            t.start();
            Finding f = doctor.server("127.0.0.1", server.getLocalPort(), "glove", "s3cret");
            t.join(2_000);
            return f;
        }
    }

    @Test
    void anAcceptedTokenIsOk() throws Exception {
        AtomicReference<String> hello = new AtomicReference<>();
        Finding f = askServer(doctor, "welcome v=1 name=glove role=source", hello);
        assertEquals(Verdict.OK, f.verdict(), f.line());
        assertEquals("hello v=1 role=source name=glove token=s3cret", hello.get());
    }

    @Test
    void aRefusedTokenSaysWhichSettingToFix() throws Exception {
        Finding f = askServer(doctor, "error:12 token refused", new AtomicReference<>());
        assertEquals(Verdict.FAIL, f.verdict());
        assertTrue(f.words().contains("refused the token: set server.token"), f.words());
    }

    @Test
    void aServerThatHangsUpOrIsAbsentIsReported() throws Exception {
        Finding f = askServer(doctor, null, new AtomicReference<>());
        assertEquals(Verdict.FAIL, f.verdict());
        assertTrue(f.words().contains("closed the connection without answering"), f.words());

        int freePort;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            freePort = s.getLocalPort();
        }
        f = doctor.server("127.0.0.1", freePort, "glove", "");
        assertTrue(f.words().contains("nothing listens on 127.0.0.1:" + freePort), f.words());
    }

    @Test
    void theRealServerAcceptsItsSourceTokenAndRefusesAnother() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir.resolve("server")).port(0).tokens(tokens)
                .announce(new PrintStream(OutputStream.nullOutputStream())).build())) {
            Finding ok = doctor.server("127.0.0.1", server.port(), "glove", tokens.of(Role.SOURCE));
            assertEquals(Verdict.OK, ok.verdict(), ok.line());
            assertTrue(ok.words().contains("accepted glove as a source (welcome "), ok.words());

            Finding refused = doctor.server("127.0.0.1", server.port(), "glove", tokens.of(Role.ARM));
            assertEquals(Verdict.FAIL, refused.verdict(), refused.line());
            assertTrue(refused.words().contains("refused the token"), refused.words());

            Finding none = doctor.server("127.0.0.1", server.port(), "glove", "");
            assertEquals(Verdict.FAIL, none.verdict(), none.line());
            assertEquals("server 127.0.0.1:" + server.port() + " wants a token: set server.token (or --token) to the"
                    + " source= line of the server's tokens.properties", none.words());
        }
    }

    /** {@code doctor --follow}: a remote arm says hello as an arm, following its glove, with the arm token. */
    @Test
    void theRealServerAcceptsAnArmsTokenForFollowAndRefusesTheSourceToken() throws Exception {
        Tokens tokens = Tokens.generate(new SecureRandom());
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir.resolve("server")).port(0).tokens(tokens)
                .announce(new PrintStream(OutputStream.nullOutputStream())).build())) {
            ClientConfig arm = ClientConfig.defaults().override("server.host", "127.0.0.1")
                    .override("server.port", server.port()).override("server.token", tokens.of(Role.ARM))
                    .override("follow.name", "arm-2").override("follow.source", "glove-1");
            List<Finding> report = doctor.examine(arm, true);
            assertEquals(Verdict.SKIP, report.get(1).verdict(), report.toString());
            assertTrue(report.get(1).words().contains("this arm follows glove-1"), report.toString());
            Finding ok = report.get(report.size() - 1);
            assertEquals(Verdict.OK, ok.verdict(), ok.line());
            assertTrue(ok.words().contains("accepted arm-2 as an arm (welcome "), ok.words());

            Finding refused = doctor.server("127.0.0.1", server.port(), Role.ARM, "arm-2", tokens.of(Role.SOURCE),
                    "glove-1");
            assertEquals(Verdict.FAIL, refused.verdict(), refused.line());
            assertTrue(refused.words().contains("set server.token to the server's arm token (the arm= line"),
                    refused.words());
        }
    }

    @Test
    void otherRepliesAreNamedAndHostileTextIsDefused() {
        assertEquals(Verdict.WARN, Doctor.verdictOn("h:1", Role.SOURCE, "glove", "error:13 name in use").verdict());
        assertTrue(Doctor.verdictOn("h:1", Role.SOURCE, "g", "error:10 v").words().contains("another protocol version"));
        Finding f = Doctor.verdictOn("h:1", Role.SOURCE, "g", "\u001b[2Jgarbage\u0007");
        assertEquals(Verdict.FAIL, f.verdict());
        assertEquals("server h:1 answered '??2Jgarbage?'", f.words());
    }

    @Test
    void aReplaysVideoIsCheckedInsteadOfTheCamera() throws IOException {
        Path missing = dir.resolve("glove.avi");
        List<Finding> absent = doctor.examine(ClientConfig.defaults().override("video", missing));
        assertEquals(List.of(Verdict.OK, Verdict.SKIP, Verdict.FAIL, Verdict.SKIP, Verdict.SKIP),
                absent.stream().map(Finding::verdict).toList(), absent.toString());
        assertEquals("video " + missing + " does not exist or is not readable", absent.get(2).words());
        java.nio.file.Files.writeString(missing, "not a video");
        assertTrue(doctor.video(missing).words().startsWith("video " + missing + " is not a video file: its first"
                + " bytes are none of a known container's (AVI, "), doctor.video(missing).words());
        Finding good = doctor.video(Path.of(System.getProperty("glovearm.repo.root", "..")).resolve("test-videos/rest_640x480.avi"));
        assertEquals(Verdict.OK, good.verdict(), good.line());
        assertTrue(good.words().endsWith("opens: 640x480 at 30.0 fps"), good.words());
    }

    private static boolean hasVideoDevices() {
        try (var list = java.nio.file.Files.list(Path.of("/dev"))) {
            return list.anyMatch(p -> p.getFileName().toString().startsWith("video"));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    @Test
    void theDefaultSetUpOnThisMachineIsUnhealthyOnlyForTheMissingCamera() {
        List<Finding> report = doctor.examine(ClientConfig.defaults().override("camera.device", "/dev/video-absent"));
        assertEquals(List.of(Verdict.OK, Verdict.FAIL, Verdict.SKIP, Verdict.SKIP),
                report.stream().map(Finding::verdict).toList(), report.toString());
        assertFalse(Doctor.healthy(report));
    }
}
