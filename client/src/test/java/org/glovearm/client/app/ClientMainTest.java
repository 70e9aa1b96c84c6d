// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.glovearm.client.link.PtyPair;
import org.glovearm.sim.arm.SimulatedArm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line end to end, in-process: real videos, a real pty, real files. */
class ClientMainTest {
    private static final Path ROOT = Path.of(System.getProperty("glovearm.repo.root", ".."));

    @TempDir
    Path dir;

    record Outcome(int status, String out, String err) {
    }

    static Outcome run(String... args) {
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            var cl = ClientMain.commandLine();
            cl.setOut(new PrintWriter(System.out, true));
            cl.setErr(new PrintWriter(System.err, true));
            int status = cl.execute(args);
            return new Outcome(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
        }
    }

    @Test
    void versionAndHelpNameTheProgramAndItsSubCommands() {
        Outcome v = run("--version");
        assertEquals(0, v.status());
        assertTrue(v.out().startsWith("glovearm client "), v.out());
        Outcome h = run("--help");
        assertTrue(h.out().contains("calibrate") && h.out().contains("doctor") && h.out().contains("follow")
                && h.out().contains("[camera.fps"), h.out());
    }

    /** Checked before the serial port opens (which resets an Arduino) and before any connection. */
    @Test
    void followSaysWhatItStillNeedsInOnePlainLine() {
        Outcome none = run("follow");
        assertEquals(2, none.status(), none.err());
        assertEquals("glovearm-client: follow needs the arm's serial port: --serial PORT [serial.port]",
                none.err().strip());
        Outcome noToken = run("follow", "--serial", "/dev/ttyACM-absent", "--server", "127.0.0.1:7077");
        assertEquals(2, noToken.status(), noToken.err());
        assertEquals("glovearm-client: follow needs the server's arm token: --token T [server.token]",
                noToken.err().strip());
        Outcome badSource = run("follow", "--serial", "/dev/ttyACM-absent", "--server", "127.0.0.1:7077",
                "--token", "abc", "--source", "two words");
        assertEquals(2, badSource.status(), badSource.err());
        assertEquals("glovearm-client: config follow.source = 'two words' (from command line) is not a client name: 1..48"
                + " characters of A-Z a-z 0-9 . _ -, not starting with '.'", badSource.err().strip());
        Outcome itself = run("follow", "--serial", "/dev/ttyACM-absent", "--server", "127.0.0.1:7077",
                "--token", "abc", "--source", "glove", "--name", "glove");
        assertEquals(2, itself.status(), itself.err());
        assertEquals("glovearm-client: the arm's name 'glove' is that of the glove it follows: give the arm a name of"
                + " its own with --name [follow.name]", itself.err().strip());
    }

    /** The board's end of the pty: answers every line with ok, like the firmware. */
    private static void answerOk(Path end) {
        try (InputStream in = new FileInputStream(end.toFile()); OutputStream out = new FileOutputStream(end.toFile())) {
            int b;
            while ((b = in.read()) >= 0) {
                if (b == '\n') {
                    out.write("ok\n".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                }
            }
        } catch (IOException e) {
            // The pty closed at the end of the test.
        }
    }

    @Test
    void aReplayFromAConfigFileDrivesASerialPtyAndTracesLatencies() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            Thread board = new Thread(() -> answerOk(pty.b), "test-board-twin");
            board.setDaemon(true);
            board.start();
            Path config = dir.resolve("client.properties");
            Path trace = dir.resolve("trace.csv");
            Files.writeString(config, "video=" + ROOT.resolve("test-videos/circle_640x480_ambient.avi") + "\n"
                    + "video.fast=true\nserial.port=" + pty.a + "\ntrace=/nonexistent/overridden.csv\n");

            Outcome o = run("run", "--config", config.toString(), "--trace", trace.toString(), "--quiet");

            assertEquals(0, o.status(), o.err());
            // The fuzzy controller sends only on a change of at least 1 degree (plus hold repeats).
            assertTrue(o.out().matches("(?s).*client: serial: submitted [1-9][0-9]*, sent [1-9].*"), o.out());
            assertTrue(o.out().contains("command ready to bytes written on serial: p50"), o.out());
            assertTrue(o.err().contains("100%  60/60 frames"), "progress bar on stderr: " + o.err());
            List<String> rows = Files.readAllLines(trace);
            assertEquals(61, rows.size());
            assertTrue(rows.get(0).endsWith(",process_us,process_cpu_us,submit_us,serial_write_us"), rows.get(0));
            // How many commands the link had time to send depends on the machine's speed (latest
            // value wins); every one that was sent is timed, in the trace and in the summary alike.
            long written = rows.stream().skip(1).filter(r -> !r.endsWith(",")).count();
            assertTrue(written > 0, "bytes written and timed");
            assertTrue(o.out().matches("(?s).*command ready to bytes written on serial: p50 [0-9.]+ us, p99 [0-9.]+ us"
                    + " over " + written + " frames.*"), o.out());
        }
    }

    /** --servos 5: every line the board gets is (x,y,z,w,g); anything but 3 or 5 is one plain line. */
    @Test
    void aFiveServoReplaySendsTheBoardTheFiveAngleLine() throws Exception {
        try (PtyPair pty = new PtyPair(dir)) {
            SimulatedArm board = new SimulatedArm(System::currentTimeMillis);
            pty.serve(board);
            String video = ROOT.resolve("test-videos/circle_640x480_ambient.avi").toString();
            Outcome o = run("run", "--video", video, "--fast", "--warmup-frames", "0", "--serial", pty.a.toString(),
                    "--servos", "5");
            assertEquals(0, o.status(), o.err());
            assertTrue(o.out().matches("(?s).*\\(\\d+,\\d+,\\d+,90,90\\).*"), "printed commands: " + o.out());
            List<SimulatedArm.Received> got = board.received();
            assertTrue(!got.isEmpty(), o.out());
            assertTrue(got.stream().allMatch(r -> r.command().servoCount() == 5), got.toString());
            assertEquals(0, board.errors());
        }
        Outcome four = run("run", "--video", ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast",
                "--warmup-frames", "0", "--quiet", "--servos", "4");
        assertEquals(2, four.status(), four.err());
        assertTrue(four.err().contains("config arm.servos = '4' (from command line) is not 3"), four.err());
    }

    @Test
    void aReplayAsFastAsPossibleKeepsNormalPriorityWhateverIsAsked() {
        Outcome o = run("run", "--video", ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast",
                "--realtime-priority", "10", "--quiet");

        assertEquals(0, o.status(), o.err());
        assertTrue(o.err().contains("client: capture thread at normal priority: a replay as fast as possible"),
                o.err());
        assertTrue(o.out().contains("client: frames 60 "), o.out());
        assertTrue(!o.err().contains("START -> CONNECT"), "--quiet: no info line over the progress bar: " + o.err());
        assertTrue(o.err().matches("(?s).*client: warmed up on 300 synthetic 640x480 frames in [0-9]+ ms"
                + " \\(the glove found in 288\\).*"), o.err());
    }

    @Test
    void noWarmUpWhenAskedForNoneAndANegativeCountIsRefused() {
        Outcome none = run("run", "--video", ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast",
                "--warmup-frames", "0", "--quiet");
        assertEquals(0, none.status(), none.err());
        assertTrue(!none.err().contains("warmed up"), none.err());
        Outcome negative = run("run", "--video", ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast",
                "--warmup-frames", "-1", "--quiet");
        assertEquals(2, negative.status(), negative.err());
        assertTrue(negative.err().contains("config warmup.frames = '-1' (from command line) is not a whole number of 0"
                + " or more"), negative.err());
    }

    @Test
    void aTypoInTheConfigFileIsOnePlainLine() throws IOException {
        Path config = dir.resolve("bad.properties");
        Files.writeString(config, "camera.fsp=30\n");
        Outcome o = run("doctor", "-c", config.toString());
        assertEquals(2, o.status());
        assertTrue(o.err().startsWith("glovearm-client: config file " + config + ": unknown key 'camera.fsp'"), o.err());
    }

    @Test
    void aMissingFileIsNamedWithWhatIsWrongWithIt() {
        String video = ROOT.resolve("test-videos/rest_640x480.avi").toString();
        Path rules = dir.resolve("my.fcl");
        Outcome noRules = run("run", "--video", video, "--fast", "--warmup-frames", "0", "--quiet", "--rules",
                rules.toString());
        assertEquals(2, noRules.status(), noRules.err());
        assertEquals("glovearm-client: " + rules + ": no such file or folder", noRules.err().strip());
        Path trace = dir.resolve("no-such-folder/trace.csv");
        Outcome noFolder = run("run", "--video", video, "--fast", "--warmup-frames", "0", "--quiet", "--trace",
                trace.toString());
        assertEquals(2, noFolder.status(), noFolder.err());
        assertTrue(noFolder.err().contains("glovearm-client: " + trace + ": no such file or folder"), noFolder.err());
    }

    @Test
    void aReplayIntoAPortThatIsNotThereFails() {
        Path port = dir.resolve("ttyACM0");
        Outcome o = run("run", "--video", ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast",
                "--warmup-frames", "0", "--quiet", "--serial", port.toString());
        assertEquals(1, o.status(), o.err());
        assertTrue(o.err().contains("serial port " + port + " is not there"), o.err());
        assertTrue(o.err().contains("client: nothing reached the serial link: it never got through"), o.err());
    }

    /**
     * On the shipped file with a user's note added: only calibration.* and the camera option given
     * change, every other byte stays, and the file as it was is kept beside it.
     */
    @Test
    void calibrateSavesItsResultIntoTheConfigFileKeepingEveryOtherLine() throws IOException {
        Path config = dir.resolve("client.properties");
        String shipped = Files.readString(ROOT.resolve("client/src/deb/client.properties"));
        String mine = shipped.replace("serial.port=/dev/ttyACM0\n",
                "# my note: the Uno on the left USB port\nserial.port=/dev/ttyACM0\n");
        assertTrue(!mine.equals(shipped) && mine.contains("camera.exposure") == false, "the note went in");
        Files.writeString(config, mine);
        Outcome o = run("calibrate", "-c", config.toString(), "--video",
                ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast", "--fps", "25", "--steady-frames",
                "10", "--save");
        assertEquals(0, o.status(), o.out() + o.err());
        assertTrue(o.out().contains("all five LEDs found steadily"), o.out());
        assertTrue(o.out().contains("calibrate: saved camera.fps, calibration.leds"), o.out());

        assertEquals(mine, Files.readString(dir.resolve("client.properties.bak")), "the backup is the file as it was");
        String after = Files.readString(config);
        List<String> changed = after.lines().filter(l -> !mine.lines().toList().contains(l))
                .filter(l -> !l.equals(ConfigFileEdit.NEW_GROUP_COMMENT)).toList();
        assertEquals(5, changed.size(), after);
        assertTrue(changed.contains("camera.fps=25"), changed.toString());
        assertTrue(changed.stream().skip(1).allMatch(l -> l.startsWith("calibration.")), changed.toString());
        String withoutNew = after.lines().filter(l -> !changed.contains(l))
                .filter(l -> !l.equals(ConfigFileEdit.NEW_GROUP_COMMENT)).map(l -> l + "\n")
                .reduce("", String::concat);
        assertEquals(mine.replace("camera.fps=30\n", ""), withoutNew, "every other line stays, in its order");

        ClientConfig saved = ClientConfig.load(config).validate();
        assertEquals(5, saved.integer("calibration.leds"));
        assertEquals("/dev/ttyACM0", saved.string("serial.port"));
        for (String key : List.of("video", "video.fast")) {
            assertEquals("default", saved.origin(key), key + " is this session's, not a setting to save");
        }
        // A second calibration changes the same lines in place, adding none.
        Outcome again = run("calibrate", "-c", config.toString(), "--video",
                ROOT.resolve("test-videos/rest_640x480.avi").toString(), "--fast", "--steady-frames", "10", "--save");
        assertEquals(0, again.status(), again.out() + again.err());
        assertEquals(after.lines().count(), Files.readString(config).lines().count());
    }

    /** Every value is checked at start, also one this run never reads (a camera setting in a replay). */
    @Test
    void aBadValueIsRefusedAtStartWhateverTheRunUses() throws IOException {
        String video = ROOT.resolve("test-videos/rest_640x480.avi").toString();
        for (String line : List.of("camera.width=banana", "serial.baud=fast", "camera.fps=-5", "server.port=0",
                "calibration.range=wide")) {
            Path config = dir.resolve("bad.properties");
            Files.writeString(config, line + "\n");
            Outcome o = run("run", "-c", config.toString(), "--video", video, "--fast", "--quiet");
            assertEquals(2, o.status(), line + ": " + o.out() + o.err());
            String key = line.substring(0, line.indexOf('='));
            assertTrue(o.err().startsWith("glovearm-client: config " + key + " = '"), o.err());
            assertTrue(o.err().contains("(from " + config + ")"), o.err());
            assertTrue(o.out().isEmpty(), "refused before the first frame: " + o.out());
        }
        Outcome baud = run("follow", "--serial", "/dev/ttyACM-absent", "--baud", "12345");
        assertEquals(2, baud.status(), baud.err());
        assertEquals("glovearm-client: config serial.baud = '12345' (from command line) is not a speed the firmware"
                + " supports: 9600 (its default) or 115200 (firmware built with BAUD_RATE=115200)", baud.err().strip());
        assertEquals(0, run("run", "--video", video, "--fast", "--quiet", "--warmup-frames", "0", "--baud", "115200")
                .status());
    }

    /** doctor --follow takes follow's own options, --source included, so a user checks what follow will run. */
    @Test
    void doctorFollowTakesTheSourceAsFollowDoes() {
        Outcome o = run("doctor", "--follow", "--source", "glove-2", "--name", "arm-2");
        assertTrue(o.out().contains("camera: not used, this arm follows glove-2 through the server"), o.out() + o.err());
    }

    @Test
    void doctorOnThisMachineReportsTheMissingCameraAndFails() {
        // A device no machine has, so that the test holds on a Pi with its camera plugged in.
        Outcome o = run("doctor", "--camera", "/dev/video-absent");
        assertEquals(1, o.status());
        assertTrue(o.out().contains("ok    OpenCV native library found"), o.out());
        assertTrue(o.out().contains("FAIL  camera /dev/video-absent does not exist"), o.out());
    }

    @Test
    void anOptionBeforeTheSubcommandIsRefusedNotDropped() throws IOException {
        Path config = dir.resolve("client.properties");
        Files.writeString(config, "camera.device=/dev/video7\n");
        Outcome o = run("--config", config.toString(), "doctor");
        assertEquals(2, o.status(), o.out() + o.err());
        assertTrue(o.err().contains("--config must come after the sub-command: glovearm-client doctor --config"),
                o.err());
        assertEquals("", o.out(), "nothing ran");
    }
}
