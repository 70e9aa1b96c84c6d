package org.glovearm.server.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Base64;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.LineClient;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.openqa.selenium.By;
import org.openqa.selenium.JavascriptExecutor;
import org.openqa.selenium.Keys;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The web app in a real browser: Debian's headless Chromium, driven through its chromedriver by
 * path (Selenium Manager never runs), against the real server and web app on loopback. A TCP
 * source publishes the commands the client produced from a committed video; a TCP arm follows
 * it. The page must show the angles as they flow, and its slider must reach the arm; its Stop
 * must detach the arm from the still publishing source (and cut a replay short) until Resume.
 *
 * <p>Real time: a browser, the server and the recorded source all run on the real clock; the
 * recording must last long enough for the browser's round trips to end before its replay does.
 */
@Timeout(90)
class WebAppBrowserTest {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    private static final Path CHROMEDRIVER = Path.of("/usr/bin/chromedriver");
    private static final Duration WAIT = Duration.ofSeconds(15);
    private static final Pattern CMD = Pattern.compile("\\((\\d{1,3}),(\\d{1,3}),(\\d{1,3})(,\\d{1,3},\\d{1,3})?\\)");

    @TempDir
    Path dir;

    @Test
    void showsTheLiveStreamDrivesTheArmAndSaysWhenTheLinkDrops() throws Exception {
        Set<String> recorded = RecordedSource.load().stream()
                .map(s -> ArmCommandCodec.format(s.command())).collect(Collectors.toSet());
        try (WebTestServers servers = WebTestServers.start(dir);
                LineClient arm = LineClient.hello(servers.glove, Role.ARM, "arm1", "glove");
                RecordedSource source = RecordedSource.start(
                        LineClient.hello(servers.glove, Role.SOURCE, "glove", null), 60_000)) {
            WebDriver browser = chromium(dir.resolve("chromium-profile"));
            try {
                browser.get("http://127.0.0.1:" + servers.web.port() + "/#name=phone"
                        + "&observer=" + servers.glove.tokens().of(Role.OBSERVER)
                        + "&controller=" + servers.glove.tokens().of(Role.CONTROLLER));
                WebDriverWait wait = new WebDriverWait(browser, WAIT);
                wait.until(b -> text(b, "#link-state").equals("live"));
                assertEquals("", browser.getCurrentUrl().replaceAll("^[^#]*#?", ""), "tokens left the address bar");

                Set<String> seen = anglesSeen(browser, "#sources li[data-name=glove] .angles", 4);
                assertTrue(recorded.containsAll(seen), "page shows only recorded commands: " + seen);

                wait.until(b -> text(b, "#arms li[data-name=arm1] .meta").equals("follows glove"));
                assertTrue(recorded.containsAll(anglesSeen(browser, "#arms li[data-name=arm1] .angles", 2)));
                wait.until(b -> text(b, "#focus-angles").matches("\\(\\d+,\\d+,\\d+\\)"));
                wait.until(b -> !controlsDisabled(b));
                assertTrue(text(browser, "#control-state").startsWith("Controlling as phone-ctl"));

                checkTheDrawing(browser);
                aFiveServoSourceIsShownAndDrawnWithItsWristAndClaw(browser, servers);
                moveSlidersAndCheckTheArm(browser, arm);
                moveTheWristAndClawSliders(browser, arm);
                recentre(browser, arm);
                stopAndResume(browser, arm, source);
                recordReplayAndStopTheReplay(browser, arm);
                assertEquals(390L, ((JavascriptExecutor) browser).executeScript(
                        "return Math.max(document.documentElement.scrollWidth, innerWidth)"), "nothing wider than the phone");
                saveScreenshots(browser);

                dropAndRestoreTheWebApp(browser, servers);
            } finally {
                browser.quit();
            }
            assertTrue(source.published() > 0);
        }
    }

    /**
     * The drawing's geometry is the Mark II's (11 cm base, 40 cm lower arm, 20 cm upper arm) and
     * the side view is repainted as commands flow.
     */
    private static void checkTheDrawing(WebDriver browser) throws InterruptedException {
        JavascriptExecutor js = (JavascriptExecutor) browser;
        assertEquals(List.of(0L, 51L, 20L, 51L), js.executeScript("const p = ArmView.armPose(90, 90, 90);"
                + " return [p.elbow.reachCm, p.elbow.heightCm, p.wrist.reachCm, p.wrist.heightCm].map(Math.round)"));
        assertEquals(List.of(60L, 11L), js.executeScript("const p = ArmView.armPose(90, 0, 180);"
                + " return [p.wrist.reachCm, p.wrist.heightCm].map(Math.round)"));
        Set<Object> frames = new HashSet<>();
        for (int i = 0; i < 40 && frames.size() < 3; i++) {
            frames.add(js.executeScript("return document.getElementById('side-view').toDataURL()"));
            Thread.sleep(100);
        }
        assertTrue(frames.size() >= 3, "the side view changed as commands flowed: " + frames.size() + " pictures");
    }

    /**
     * The wrist and the claw in the drawing: the claw opens with g (0 closed, 180 fully open) and
     * rolls with w; a three-angle command draws them where the board holds them (w = g = 90).
     */
    private static void checkTheClaw(JavascriptExecutor js) {
        assertEquals(List.of(0L, 50L, 25L), js.executeScript("return [ArmView.armPose(90, 90, 90, 90, 0).clawOpenRad,"
                + " ArmView.armPose(90, 90, 90, 90, 180).clawOpenRad, ArmView.armPose(90, 90, 90).clawOpenRad]"
                + ".map(r => Math.round(r * 180 / Math.PI))"));
        assertEquals(List.of(-90L, 0L, 90L), js.executeScript("return [0, 90, 180].map(w =>"
                + " Math.round(ArmView.armPose(90, 90, 90, w, 90).rollRad * 180 / Math.PI))"));
        // Fingers 50 degrees either side of an axis pointing right, seen full width; and seen
        // edge-on (the roll turned them across the view), both along the axis.
        assertEquals(List.of(-50L, 50L, 0L, 0L), js.executeScript("return [...ArmView.fingerDirs(0, 50 * Math.PI / 180, 1),"
                + " ...ArmView.fingerDirs(0, 50 * Math.PI / 180, 0)].map(r => Math.round(r * 180 / Math.PI))"));
        Object side = js.executeScript("const c = document.createElement('canvas'); c.width = 360; c.height = 210;"
                + " const draw = (cmd) => { ArmView.drawSide(c, cmd); return c.toDataURL(); };"
                + " return [draw({x: 90, y: 60, z: 120, w: 90, g: 0}), draw({x: 90, y: 60, z: 120, w: 90, g: 180}),"
                + " draw({x: 90, y: 60, z: 120, w: 45, g: 180}), draw({x: 90, y: 60, z: 120})]");
        assertEquals(4, new HashSet<>((List<?>) side).size(), "closed, open, rolled and unset claws all differ");
        // Rolled a quarter turn, the open claw is edge-on in the side view (drawn as a closed one)
        // and opens in the top view instead.
        assertEquals(true, js.executeScript("const c = document.createElement('canvas'); c.width = 360; c.height = 210;"
                + " const draw = (view, cmd) => { view(c, cmd); return c.toDataURL(); };"
                + " const rolled = {x: 90, y: 60, z: 120, w: 0, g: 180}, closed = {x: 90, y: 60, z: 120, w: 0, g: 0};"
                + " return draw(ArmView.drawSide, rolled) === draw(ArmView.drawSide, closed)"
                + " && draw(ArmView.drawTop, rolled) !== draw(ArmView.drawTop, closed)"));
    }

    /** A source publishing (x,y,z,w,g): the page lists and draws its five angles. */
    private static void aFiveServoSourceIsShownAndDrawnWithItsWristAndClaw(WebDriver browser, WebTestServers servers)
            throws IOException, InterruptedException {
        checkTheClaw((JavascriptExecutor) browser);
        try (LineClient glove5 = LineClient.hello(servers.glove, Role.SOURCE, "glove5", null)) {
            WebDriverWait wait = new WebDriverWait(browser, WAIT);
            wait.withMessage(() -> "sources: " + text(browser, "#sources"));
            for (int i = 0; i < 100 && !text(browser, "#sources li[data-name=glove5] .angles").equals("(10,20,30,40,50)");
                    i++) {
                glove5.send("(10,20,30,40,50)");
                Thread.sleep(50);
            }
            wait.until(b -> text(b, "#sources li[data-name=glove5] .angles").equals("(10,20,30,40,50)"));
        }
        // Gone at the next status poll: wait for it, so that the list shrinking does not move the
        // controls under the next step's taps.
        new WebDriverWait(browser, WAIT).until(b -> text(b, "#sources li[data-name=glove5]").isEmpty());
    }

    /** "Wrist and claw" on: the sliders send the five-angle line; the wrist at 0, the claw at 180. */
    private static void moveTheWristAndClawSliders(WebDriver browser, LineClient arm) throws IOException {
        assertTrue(!browser.findElement(By.id("slider-w")).isEnabled(), "wrist and claw sliders are off by default");
        tap(browser, "five-servo");
        new WebDriverWait(browser, WAIT).withMessage(() -> "checked: " + ((JavascriptExecutor) browser).executeScript(
                "return document.getElementById('five-servo').checked")).until(b -> b.findElement(By.id("slider-w")).isEnabled());
        // All four sliders in one script, so in one tick of the page: after SLIDER_IDLE_MS (1.5 s)
        // untouched the page's sliders follow the arm again (here the glove's stream), and the
        // separate key presses this step made before took longer than that at a load average
        // near 30 (the line then carried the glove's base and shoulder).
        ((JavascriptExecutor) browser).executeScript("for (const [id, v] of"
                + " [['slider-x', 0], ['slider-y', 180], ['slider-w', 0], ['slider-g', 180]]) {"
                + " const s = document.getElementById(id); s.value = v; s.dispatchEvent(new Event('input')); }");
        String line = arm.awaitMatch(l -> l.matches("cmd phone-ctl \\(\\d+,\\d+,\\d+,0,180\\)"), 10_000);
        assertNotNull(line, "the arm got the five-angle line");
        assertTrue(line.startsWith("cmd phone-ctl (0,180,"), "base and shoulder as the script set them: " + line);
        assertEquals("0°", text(browser, "#out-w"));
        assertEquals("180°", text(browser, "#out-g"));
        tap(browser, "five-servo"); // off again: the paper's line, as the rest of the test expects
    }

    /** A wrong controller token: the page says so, stops retrying it, and stays a live viewer. */
    private static void refusedControllerTokenLeavesThePageReadOnly(WebDriver browser, WebTestServers servers,
            int port) {
        browser.get("http://127.0.0.1:" + port + "/#name=phone2"
                + "&observer=" + servers.glove.tokens().of(Role.OBSERVER) + "&controller=wrong-token");
        WebDriverWait wait = new WebDriverWait(browser, WAIT);
        wait.withMessage(() -> "banner: " + text(browser, "#banner") + "; state: " + text(browser, "#link-state"));
        wait.until(b -> text(b, "#link-state").equals("live"));
        wait.until(b -> text(b, "#banner").contains("controller: error:12 wrong token for role controller")
                && text(b, "#banner").contains("not retrying"));
        assertTrue(controlsDisabled(browser), "controls stay disabled");
        anglesSeen(browser, "#sources li[data-name=glove] .angles", 2);
    }

    /** HOME puts the base slider at 0, END the shoulder at 180: keys as a phone's user would. */
    private static void moveSlidersAndCheckTheArm(WebDriver browser, LineClient arm) throws IOException {
        browser.findElement(By.id("slider-x")).sendKeys(Keys.HOME);
        browser.findElement(By.id("slider-y")).sendKeys(Keys.END);
        String z = browser.findElement(By.id("slider-z")).getAttribute("value");
        String line = arm.awaitMatch(l -> l.startsWith("cmd phone-ctl (0,180,"), 10_000);
        assertNotNull(line, "the arm got the slider's command");
        assertEquals("cmd phone-ctl (0,180," + z + ")", line);
        assertEquals("0°", text(browser, "#out-x"));
        assertEquals("180°", text(browser, "#out-y"));
    }

    /** Stops the web app under the page, checks it says so, restarts it on the same port. */
    private static void dropAndRestoreTheWebApp(WebDriver browser, WebTestServers servers) throws IOException {
        int port = servers.web.port();
        servers.web.close();
        WebDriverWait wait = new WebDriverWait(browser, WAIT);
        wait.until(b -> text(b, "#link-state").equals("offline"));
        wait.until(b -> b.findElement(By.id("banner")).isDisplayed()
                && text(b, "#banner").contains("reconnecting in"));
        try (WebServer again = WebServer.start(servers.glove, WebConfig.of(InetAddress.getLoopbackAddress(), port))) {
            wait.until(b -> text(b, "#link-state").equals("live"));
            wait.until(b -> !b.findElement(By.id("banner")).isDisplayed());
            anglesSeen(browser, "#sources li[data-name=glove] .angles", 2);
            refusedControllerTokenLeavesThePageReadOnly(browser, servers, again.port());
        }
    }

    /** Waits until the element has shown {@code distinct} different commands; returns them. */
    private static Set<String> anglesSeen(WebDriver browser, String where, int distinct) {
        Set<String> seen = new HashSet<>();
        new WebDriverWait(browser, WAIT).pollingEvery(Duration.ofMillis(50)).until(b -> {
            String t = text(b, where);
            Matcher m = CMD.matcher(t);
            if (m.matches()) {
                seen.add(t);
            }
            return seen.size() >= distinct;
        });
        return seen;
    }

    /** Re-centre sends (90,90,90). */
    private static void recentre(WebDriver browser, LineClient arm) throws IOException {
        tap(browser, "recentre");
        assertTrue(arm.awaitLine("cmd phone-ctl (90,90,90)", 10_000), "re-centre reached the arm");
    }

    /** Reads the arm's lines up to {@code stop}; the ones before it. */
    private static List<String> linesUntilStop(LineClient arm) throws IOException {
        List<String> before = new ArrayList<>();
        assertNotNull(arm.awaitMatch(l -> l.equals("stop") || !before.add(l), 10_000), "the arm was told to stop");
        return before;
    }

    /**
     * Stop: the server tells the arm {@code stop} and routes it nothing while the source keeps
     * publishing; the page says "stopped" and shows the arm's angles from the server's
     * {@code arm arm1 FROM (x,y,z)} lines, so they hold at the last command the arm really got
     * while the source's go on. Resume: the arm follows the source again.
     */
    private static void stopAndResume(WebDriver browser, LineClient arm, RecordedSource source) throws IOException {
        WebDriverWait wait = new WebDriverWait(browser, WAIT);
        wait.withMessage(() -> "arm: " + text(browser, "#arms li[data-name=arm1]") + "; reply: " + text(browser, "#reply"));
        tap(browser, "stop");
        List<String> before = linesUntilStop(arm);
        wait.until(b -> text(b, "#reply").equals("ok stop arm1"));
        wait.until(b -> text(b, "#arms li[data-name=arm1] .meta").contains("stopped")
                && text(b, "#target-state").equals("stopped"));
        long published = source.published();
        assertNull(arm.poll(1_000), "a stopped arm is sent nothing");
        assertTrue(source.published() > published + 10, "while the source kept publishing");

        String lastCmd = before.stream().filter(l -> l.startsWith("cmd ")).reduce((a, b) -> b).orElseThrow();
        String held = lastCmd.substring(lastCmd.indexOf('('));
        wait.until(b -> text(b, "#arms li[data-name=arm1] .angles").equals(held));
        Set<String> sourceMoved = anglesSeen(browser, "#sources li[data-name=glove] .angles", 3);
        assertTrue(sourceMoved.size() >= 3);
        assertEquals(held, text(browser, "#arms li[data-name=arm1] .angles"),
                "the page shows what the arm was told, not the source's stream");

        tap(browser, "resume");
        assertTrue(arm.awaitLine("resume", 10_000), "the arm was told to resume");
        assertNotNull(arm.awaitMatch(l -> l.startsWith("cmd glove ("), 10_000), "it follows the source again");
        wait.until(b -> text(b, "#reply").equals("ok resume arm1"));
        wait.until(b -> !text(b, "#arms li[data-name=arm1] .meta").contains("stopped")
                && text(b, "#target-state").equals("running"));
        anglesSeen(browser, "#arms li[data-name=arm1] .angles", 2); // the arm's angles move again
    }

    /**
     * Teach and repeat from the page: record the source two seconds, stop, replay it to the arm;
     * then Stop cuts the replay short and Resume does not bring it back.
     */
    private static void recordReplayAndStopTheReplay(WebDriver browser, LineClient arm)
            throws IOException, InterruptedException {
        WebDriverWait wait = new WebDriverWait(browser, WAIT);
        wait.withMessage(() -> "page reply: " + text(browser, "#reply"));
        tap(browser, "record-start");
        wait.until(b -> text(b, "#reply").startsWith("ok record glove-"));
        String recording = text(browser, "#reply").substring("ok record ".length());
        // 5 s of the glove: the replay lasts as long, and the waits below, each a round trip
        // through the browser, must all end before it does for the stop to cut it short.
        Thread.sleep(5_000);
        tap(browser, "record-stop");
        wait.until(b -> text(b, "#reply").startsWith("ok record-stop " + recording + " lines="));
        wait.until(b -> String.valueOf(((JavascriptExecutor) b).executeScript(
                "return document.getElementById('recording').value")).equals(recording));
        tap(browser, "replay");
        wait.until(b -> text(b, "#reply").startsWith("ok replay " + recording + " arm1 lines="));
        int lines = Integer.parseInt(text(browser, "#reply").replaceAll(".* lines=(\\d+) .*", "$1"));
        assertNotNull(arm.awaitMatch(l -> l.startsWith("cmd " + recording + " ("), 10_000), "the replay reached the arm");
        wait.until(b -> text(b, "#arms li[data-name=arm1] .meta").contains("replaying " + recording));

        tap(browser, "stop");
        long replayed = 1 + linesUntilStop(arm).stream().filter(l -> l.startsWith("cmd " + recording + " (")).count();
        assertTrue(replayed < lines, "the stop cut the replay short: " + replayed + " of " + lines + " lines");
        wait.until(b -> !text(b, "#arms li[data-name=arm1] .meta").contains("replaying"));
        tap(browser, "resume");
        assertTrue(arm.awaitLine("resume", 10_000));
        String next = arm.awaitMatch(l -> l.startsWith("cmd "), 10_000);
        assertTrue(next != null && next.startsWith("cmd glove ("), "after resume the source, not the replay: " + next);
    }

    /** The phone-sized viewport at the top of the page, and the whole page, under server/target. */
    private static void saveScreenshots(WebDriver browser) throws IOException {
        Path target = Path.of(System.getProperty("glovearm.repo.root", "."), "server", "target");
        Files.createDirectories(target);
        ChromeDriver chrome = (ChromeDriver) browser;
        chrome.executeScript("window.scrollTo(0, 0); document.activeElement.blur();");
        byte[] png = chrome.getScreenshotAs(OutputType.BYTES);
        Files.write(target.resolve("web-app-390x844.png"), png);
        assertTrue(png.length > 10_000, "a real screenshot, " + png.length + " bytes");
        Map<String, Object> full = chrome.executeCdpCommand("Page.captureScreenshot",
                Map.of("format", "png", "captureBeyondViewport", true));
        Files.write(target.resolve("web-app-full-page.png"), Base64.getDecoder().decode((String) full.get("data")));
    }

    private static boolean controlsDisabled(WebDriver b) {
        return Boolean.TRUE.equals(((JavascriptExecutor) b).executeScript("return document.getElementById('controls').disabled"));
    }

    /** Scrolls the button to the middle of the phone's screen and taps it. */
    private static void tap(WebDriver browser, String id) {
        WebElement button = browser.findElement(By.id(id));
        ((JavascriptExecutor) browser).executeScript("arguments[0].scrollIntoView({block: 'center'});", button);
        button.click();
    }

    /** The element's text, read in one script call: the page rebuilds its lists as data flows. */
    private static String text(WebDriver b, String cssSelector) {
        Object t = ((JavascriptExecutor) b).executeScript(
                "const e = document.querySelector(arguments[0]); return e ? e.textContent : '';", cssSelector);
        return String.valueOf(t);
    }

    private static WebDriver chromium(Path profile) throws IOException {
        for (Path exe : List.of(CHROMIUM, CHROMEDRIVER)) {
            if (!Files.isExecutable(exe)) {
                throw new AssertionError(exe + " is missing: the web app's browser test needs Debian's chromium and"
                        + " chromium-driver (scripts/debian-packages.txt; run scripts/setup.sh)");
            }
        }
        Files.createDirectories(profile);
        ChromeDriverService service = new ChromeDriverService.Builder()
                .usingDriverExecutable(new File(CHROMEDRIVER.toString()))
                .usingAnyFreePort()
                .withLogFile(profile.resolveSibling("chromedriver.log").toFile())
                .build();
        ChromeOptions options = new ChromeOptions();
        options.setBinary(CHROMIUM.toFile());
        options.addArguments("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-dev-shm-usage",
                "--user-data-dir=" + profile);
        options.setExperimentalOption("mobileEmulation", Map.of("deviceMetrics",
                Map.of("width", 390, "height", 844, "pixelRatio", 2.0, "mobile", true, "touch", true)));
        return new ChromeDriver(service, options);
    }
}
