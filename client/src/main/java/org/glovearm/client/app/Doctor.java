// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.ConnectException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.net.UnknownHostException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.glovearm.client.base.Clock;
import org.glovearm.client.capture.CameraSettings;
import org.glovearm.client.capture.Cameras;
import org.glovearm.client.capture.FrameSource;
import org.glovearm.client.capture.FrameSourceFactory;
import org.glovearm.client.capture.PiCameraNodes;
import org.glovearm.client.capture.RpicamSource;
import org.glovearm.client.capture.VideoFileSource;
import org.glovearm.client.capture.WebcamSource;
import org.glovearm.client.link.DeviceConnection;
import org.glovearm.client.link.SerialPortOpener;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.protocol.BoardReply;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.net.ClientMessage;
import org.glovearm.protocol.net.NetCodec;
import org.glovearm.protocol.net.Role;
import org.opencv.core.Core;
import org.opencv.core.Mat;

/**
 * The {@code doctor} command's checks: each looks at one part of the set-up and says in plain
 * words what it found and, when something is wrong, what to do. Nothing here moves the arm: the
 * serial check only listens for the firmware's banner (and asks for one with a soft reset).
 */
public final class Doctor {
    /** The outcome of one check. */
    public enum Verdict {
        OK("ok"), WARN("warn"), FAIL("FAIL"), SKIP("skip");

        private final String word;

        Verdict(String word) {
            this.word = word;
        }
    }

    /** One line of the report. */
    public record Finding(Verdict verdict, String words) {
        public String line() {
            return String.format(Locale.ROOT, "%-5s %s", verdict.word, words);
        }
    }

    /** How long each check waits; short in tests. */
    public record Timeouts(long connectMs, long bannerMs) {
        /** An Uno resets when its port opens and needs about 1.5 s to boot and print its banner. */
        public static final Timeouts DEFAULT = new Timeouts(2_000, 2_500);
    }

    /** The firmware's soft-reset byte (ctrl-x, docs/protocol.md): the board answers with its banner. */
    static final int SOFT_RESET = 0x18;

    private final Timeouts timeouts;
    private final Clock clock;

    public Doctor(Timeouts timeouts) {
        this(timeouts, Clock.SYSTEM);
    }

    /** As above; the banner's wait is measured on {@code clock}. */
    public Doctor(Timeouts timeouts, Clock clock) {
        this.timeouts = timeouts;
        this.clock = clock;
    }

    /** Every check {@code run} calls for, in the order a user would fix them. */
    public List<Finding> examine(ClientConfig config) {
        return examine(config, false);
    }

    /**
     * Every check {@code run} or, with {@code follow}, the {@code follow} command calls for: a
     * remote arm has no camera and says hello as an arm, with the arm token.
     */
    public List<Finding> examine(ClientConfig config, boolean follow) {
        List<Finding> report = new ArrayList<>();
        report.add(openCv());
        if (follow) {
            report.add(new Finding(Verdict.SKIP, "camera: not used, this arm follows " + config.string("follow.source")
                    + " through the server"));
        } else if (config.isSet("video")) {
            report.add(new Finding(Verdict.SKIP, "camera: not used, replaying " + config.string("video")));
            if (report.get(0).verdict() == Verdict.OK) {
                report.add(video(config.path("video")));
            }
        } else if (report.get(0).verdict() == Verdict.OK) {
            report.addAll(camera(config.camera()));
        }
        if (config.isSet("serial.port")) {
            report.addAll(serial(config.string("serial.port"), config.integer("serial.baud")));
        } else {
            report.add(new Finding(Verdict.SKIP, "serial: no serial.port configured, the arm is not driven directly"));
        }
        if (config.isSet("server.host")) {
            report.add(follow
                    ? server(config.string("server.host"), config.integer("server.port"), Role.ARM,
                            config.string("follow.name"), config.string("server.token"), config.string("follow.source"))
                    : server(config.string("server.host"), config.integer("server.port"), Role.SOURCE,
                            config.string("server.name"), config.string("server.token"), null));
        } else {
            report.add(new Finding(Verdict.SKIP, "server: no server.host configured, nothing is sent to a server"));
        }
        return report;
    }

    public static boolean healthy(List<Finding> report) {
        return report.stream().noneMatch(f -> f.verdict() == Verdict.FAIL);
    }

    Finding openCv() {
        try {
            OpenCv.load();
            return new Finding(Verdict.OK, "OpenCV native library found (OpenCV " + Core.VERSION + ")");
        } catch (IllegalStateException e) {
            return new Finding(Verdict.FAIL, e.getMessage());
        }
    }

    List<Finding> camera(CameraSettings settings) {
        return camera(settings, System.getenv("PATH"), PiCameraNodes.SYSFS);
    }

    /**
     * Opens the configured camera and reads one frame. For the Pi's camera module, first that
     * rpicam-vid is installed; for a V4L2 device, whether it is one of a camera module's nodes
     * (which OpenCV cannot read: the advice is {@code --camera rpicam}).
     */
    List<Finding> camera(CameraSettings settings, String pathEnv, Path sysfs) {
        List<Finding> found = new ArrayList<>();
        OpenCv.load();
        List<PiCameraNodes.Node> piNodes = PiCameraNodes.find(sysfs);
        if (settings.rpicam()) {
            Optional<Path> tool = RpicamSource.findTool(pathEnv);
            if (tool.isEmpty()) {
                found.add(new Finding(Verdict.FAIL, "camera rpicam: neither rpicam-vid nor libcamera-vid is installed"
                        + " (Raspberry Pi OS: apt install rpicam-apps)"));
                return found;
            }
            found.add(new Finding(Verdict.OK, "camera rpicam: " + tool.get() + " is installed"));
        } else if (!settings.gstreamer()) {
            String node = PiCameraNodes.nodeOf(settings);
            piNodes.stream().filter(n -> n.node().equals(node)).findFirst().ifPresent(n -> found.add(new Finding(
                    Verdict.FAIL, "camera " + settings.device() + " is a Raspberry Pi camera module's node (" + n.name()
                            + "): it gives raw sensor data through libcamera, not frames; use --camera rpicam")));
            if (!found.isEmpty()) {
                return found;
            }
        }
        Mat frame = new Mat();
        FrameSourceFactory factory = Cameras.factory(settings, clock);
        try (FrameSource cam = factory.open()) {
            cam.read(frame);
            found.add(new Finding(Verdict.OK, String.format(Locale.ROOT, "%s opens and delivers %dx%d frames",
                    factory.describe(), frame.cols(), frame.rows())));
            if (cam instanceof WebcamSource webcam) {
                webcam.mismatches().forEach(m -> found.add(new Finding(Verdict.WARN, m)));
            }
        } catch (IOException e) {
            String hint = settings.rpicam() || settings.gstreamer() ? "" : videoDevicesHint();
            if (!settings.rpicam()) {
                hint += piNodes.stream().filter(PiCameraNodes.Node::receiver).findFirst()
                        .map(n -> "; a Raspberry Pi camera module is attached (" + n.name() + "): use --camera rpicam")
                        .orElse("");
            }
            found.add(new Finding(Verdict.FAIL, e.getMessage() + hint));
        } finally {
            frame.release();
        }
        return found;
    }

    /** The recording a replay would read: present, and decoded by OpenCV. */
    Finding video(Path path) {
        try (VideoFileSource v = new VideoFileSource(path)) {
            return new Finding(Verdict.OK, String.format(Locale.ROOT, "video %s opens: %dx%d at %.1f fps",
                    path, v.widthPx(), v.heightPx(), v.fps()));
        } catch (IOException e) {
            return new Finding(Verdict.FAIL, e.getMessage());
        }
    }

    private static String videoDevicesHint() {
        try (var list = Files.list(Path.of("/dev"))) {
            List<String> cams = list.map(p -> p.getFileName().toString()).filter(n -> n.startsWith("video"))
                    .sorted().toList();
            return cams.isEmpty() ? "; no camera is plugged in (no /dev/video* device)"
                    : "; cameras present: " + String.join(", ", cams);
        } catch (IOException e) {
            return "";
        }
    }

    List<Finding> serial(String portPath, int baud) {
        Path port = Path.of(portPath);
        if (!Files.exists(port)) {
            return List.of(new Finding(Verdict.FAIL, "serial port " + portPath + " does not exist: is the board"
                    + " plugged in? Boards appear as /dev/ttyACM0 (Uno) or /dev/ttyUSB0 (FTDI/CH340)"));
        }
        if (!Files.isReadable(port) || !Files.isWritable(port)) {
            return List.of(new Finding(Verdict.FAIL, permissionAdvice(portPath, System.getProperty("user.name"),
                    PortAccess.of(port))));
        }
        List<Finding> found = new ArrayList<>();
        found.add(new Finding(Verdict.OK, "serial port " + portPath + " is present and writable"));
        found.add(banner(new SerialPortOpener(portPath, baud), portPath, baud));
        return found;
    }

    /**
     * Who may use a device: its group, whether this process holds that group now, and whether the
     * user is listed in it (/etc/group), which differ until the user logs in again.
     */
    record PortAccess(String group, boolean processHasGroup, boolean userListedInGroup) {
        static PortAccess of(Path port) {
            try {
                int gid = (Integer) Files.getAttribute(port, "unix:gid");
                String group = groupName(gid);
                String user = System.getProperty("user.name");
                return new PortAccess(group, processGroups().contains(gid), groupMembers(group).contains(user));
            } catch (IOException | UnsupportedOperationException | IllegalArgumentException e) {
                return new PortAccess("dialout", false, false);
            }
        }

        private static String groupName(int gid) throws IOException {
            for (String line : Files.readAllLines(Path.of("/etc/group"))) {
                String[] f = line.split(":", -1);
                if (f.length >= 3 && f[2].equals(Integer.toString(gid))) {
                    return f[0];
                }
            }
            return Integer.toString(gid);
        }

        private static List<String> groupMembers(String group) throws IOException {
            for (String line : Files.readAllLines(Path.of("/etc/group"))) {
                String[] f = line.split(":", -1);
                if (f.length >= 4 && f[0].equals(group)) {
                    return List.of(f[3].split(","));
                }
            }
            return List.of();
        }

        /** The groups this process runs with (Linux: the Groups line of /proc/self/status). */
        private static List<Integer> processGroups() throws IOException {
            for (String line : Files.readAllLines(Path.of("/proc/self/status"))) {
                if (line.startsWith("Groups:")) {
                    String ids = line.substring("Groups:".length()).trim();
                    return ids.isEmpty() ? List.of()
                            : java.util.Arrays.stream(ids.split("\\s+")).map(Integer::valueOf).toList();
                }
            }
            return List.of();
        }
    }

    /** What to do when the port exists but this user may not use it. */
    static String permissionAdvice(String portPath, String user, PortAccess access) {
        String start = "serial port " + portPath + " is not readable and writable by user " + user + ": ";
        if (access.processHasGroup()) {
            return start + "its permissions keep group " + access.group() + " out (ls -l " + portPath
                    + "); a udev rule or board driver may have changed them";
        }
        if (access.userListedInGroup()) {
            return start + user + " was added to group " + access.group() + " but this session started before"
                    + " that: log out and in again (or reboot)";
        }
        return start + "add the user to group " + access.group() + " (sudo usermod -aG " + access.group() + " "
                + user + ") and log in again";
    }

    /** Listens for the firmware's banner; asks for it with a soft reset when the board stays quiet. */
    Finding banner(DeviceConnection.Opener opener, String portPath, int baud) {
        try (DeviceConnection c = opener.open()) {
            BlockingQueue<String> lines = new LinkedBlockingQueue<>();
            Thread reader = new Thread(() -> readLines(c.input(), lines), "doctor-serial-reader");
            reader.setDaemon(true);
            reader.start();
            String banner = awaitBanner(lines);
            if (banner == null) {
                OutputStream out = c.output();
                out.write(SOFT_RESET);
                out.flush();
                banner = awaitBanner(lines);
            }
            if (banner == null) {
                return new Finding(Verdict.FAIL, "the board on " + portPath + " did not answer with the glovearm"
                        + " banner within " + 2 * timeouts.bannerMs() + " ms: check the speed (" + baud + " bps),"
                        + " that this is the arm's board, and that the glovearm firmware is flashed");
            }
            return new Finding(Verdict.OK, "firmware answers: " + banner);
        } catch (IOException e) {
            return new Finding(Verdict.FAIL, e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return new Finding(Verdict.FAIL, "interrupted while waiting for the firmware's banner");
        }
    }

    private String awaitBanner(BlockingQueue<String> lines) throws InterruptedException {
        long deadlineNs = clock.nowNs() + TimeUnit.MILLISECONDS.toNanos(timeouts.bannerMs());
        while (true) {
            String line = lines.poll(Math.max(0, deadlineNs - clock.nowNs()), TimeUnit.NANOSECONDS);
            if (line == null) {
                return null;
            }
            if (BoardReply.parse(line) instanceof BoardReply.Banner) {
                return line;
            }
        }
    }

    private static void readLines(InputStream in, BlockingQueue<String> lines) {
        LineFramer framer = new LineFramer(128);
        LineFramer.Sink sink = LineFramer.Sink.of(lines::add, dropped -> lines.add("(a " + dropped + "-byte line)"));
        try {
            framer.feedAll(in, sink);
        } catch (IOException e) {
            // The port was closed when the check ended, or the board vanished: either ends listening.
        }
    }

    /** Connects, says hello as a source and reads the server's verdict. */
    Finding server(String host, int port, String name, String token) {
        return server(host, port, Role.SOURCE, name, token, null);
    }

    /**
     * Connects, says hello as {@code role} ({@code follow}: the source an arm follows, else null)
     * and reads the server's verdict (docs/protocol.md, TCP).
     */
    Finding server(String host, int port, Role role, String name, String token, String follow) {
        String where = host + ":" + port;
        try (Socket s = new Socket()) {
            s.connect(new InetSocketAddress(host, port), (int) timeouts.connectMs());
            s.setSoTimeout((int) timeouts.connectMs());
            String hello = new ClientMessage.Hello(NetCodec.VERSION, role, name, token.isEmpty() ? null : token, follow)
                    .line() + "\n";
            s.getOutputStream().write(hello.getBytes(StandardCharsets.US_ASCII));
            s.getOutputStream().flush();
            String reply = firstLine(s.getInputStream());
            if (reply == null) {
                return new Finding(Verdict.FAIL, "server " + where + " closed the connection without answering");
            }
            Finding f = token.isEmpty() && reply.startsWith("error:12")
                    ? new Finding(Verdict.FAIL, "server " + where + " wants a token: set server.token (or --token) to"
                            + " the " + role.wireName() + "= line of the server's tokens.properties")
                    : verdictOn(where, role, name, reply);
            if (f.verdict() == Verdict.OK) {
                s.getOutputStream().write("bye\n".getBytes(StandardCharsets.US_ASCII));
            }
            return f;
        } catch (UnknownHostException e) {
            return new Finding(Verdict.FAIL, "server host " + host + " is unknown: check server.host");
        } catch (ConnectException e) {
            return new Finding(Verdict.FAIL, "nothing listens on " + where + ": is glovearm-server running there,"
                    + " and does a firewall let port " + port + " through?");
        } catch (SocketTimeoutException e) {
            return new Finding(Verdict.FAIL, "server " + where + " did not answer within " + timeouts.connectMs()
                    + " ms");
        } catch (IOException e) {
            return new Finding(Verdict.FAIL, "server " + where + ": " + e.getMessage());
        }
    }

    /** Turns the server's first reply into words; pure, so every reply is tested. */
    static Finding verdictOn(String where, Role role, String name, String reply) {
        if (reply.startsWith("welcome ")) {
            return new Finding(Verdict.OK, "server " + where + " accepted " + name + " as " + article(role) + " "
                    + role.wireName() + " (" + reply + ")");
        }
        if (reply.startsWith("error:12")) {
            return new Finding(Verdict.FAIL, "server " + where + " refused the token: set server.token to the"
                    + " server's " + role.wireName() + " token (the " + role.wireName() + "= line of its tokens.properties)");
        }
        if (reply.startsWith("error:13")) {
            return new Finding(Verdict.WARN, "server " + where + " is reachable and the token was not refused, but"
                    + " the name " + name + " is in use (another client running?)");
        }
        if (reply.startsWith("error:10")) {
            return new Finding(Verdict.FAIL, "server " + where + " speaks another protocol version: update client"
                    + " or server (" + reply + ")");
        }
        return new Finding(Verdict.FAIL, "server " + where + " answered '" + printable(reply) + "'");
    }

    private static String article(Role role) {
        return "aeiou".indexOf(role.wireName().charAt(0)) >= 0 ? "an" : "a";
    }

    private static final Set<Character> SAFE = Set.of(' ', ':', '=', '.', '_', '-', '(', ')', ',');

    private static String printable(String s) {
        StringBuilder b = new StringBuilder();
        for (char ch : s.substring(0, Math.min(80, s.length())).toCharArray()) {
            b.append(Character.isLetterOrDigit(ch) || SAFE.contains(ch) ? ch : '?');
        }
        return b.toString();
    }

    /** The first line, at most 512 bytes (the server's cap); null if the peer closed first. */
    private static String firstLine(InputStream in) throws IOException {
        StringBuilder b = new StringBuilder();
        int ch;
        while ((ch = in.read()) >= 0 && ch != '\n') {
            if (b.length() == 512) {
                return b.toString();
            }
            b.append((char) ch);
        }
        return ch < 0 && b.length() == 0 ? null : b.toString().stripTrailing();
    }
}
