// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VideoGeneratorTest {
    @TempDir
    Path dir;

    private static Path repoRoot() {
        return Path.of(System.getProperty("glovearm.repo.root", ".."));
    }

    @Test
    void theCommittedVideosAreExactlyWhatTheGeneratorWrites() throws IOException {
        // One command regenerates test-videos/: check it on the smallest two, byte for byte.
        for (String name : List.of("steps_320x240", "circle_640x480_occluded")) {
            GenerateVideos.write(VideoSet.named(name), dir);
            Path committed = repoRoot().resolve("test-videos");
            assertArrayEquals(Files.readAllBytes(committed.resolve(name + ".truth.csv")),
                    Files.readAllBytes(dir.resolve(name + ".truth.csv")), name + " truth differs: run make videos");
            assertArrayEquals(Files.readAllBytes(committed.resolve(name + ".avi")),
                    Files.readAllBytes(dir.resolve(name + ".avi")), name + " video differs: run make videos");
        }
    }

    @Test
    void committedSetStaysWithinItsBudgetAndCoversEveryTrajectory() throws IOException {
        long bytes = 0;
        for (SceneSpec s : VideoSet.committed()) {
            Path d = repoRoot().resolve("test-videos");
            bytes += Files.size(d.resolve(s.name() + ".avi")) + Files.size(d.resolve(s.name() + ".truth.csv"));
        }
        // 5 MB for the paper's set, and 0.5 MB for the three small videos of the wrist and claw (issue 15).
        assertTrue(bytes <= 5_500_000, "committed videos take " + bytes + " bytes");
        for (Trajectory t : Trajectory.values()) {
            assertTrue(VideoSet.committed().stream().anyMatch(s -> s.trajectory() == t), t + " has no video");
        }
        assertTrue(VideoSet.committed().stream().anyMatch(SceneSpec::straySpot));
        assertTrue(VideoSet.committed().stream().anyMatch(s -> s.occludedLed() >= 0));
        assertTrue(VideoSet.committed().stream().anyMatch(s -> s.exposureFraction() > 0));
        assertTrue(VideoSet.committed().stream().anyMatch(s -> s.flickerFraction() > 0 && s.gradientDn() > 0));
        assertEquals(3, VideoSet.committed().stream().mapToInt(SceneSpec::heightPx).distinct().count());
    }

    @Test
    void aviIsWellFormedMjpegWithOneIndexedFramePerTruthRow() throws IOException {
        SceneSpec spec = SceneSpec.of("tiny", Trajectory.CIRCLE, 160, 120, 7, 11);
        Path avi = GenerateVideos.write(spec, dir);
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(avi)).order(ByteOrder.LITTLE_ENDIAN);
        assertEquals("RIFF", fourcc(b, 0));
        assertEquals(b.capacity() - 8, b.getInt(4));
        assertEquals("AVI ", fourcc(b, 8));
        int avih = find(b, "avih");
        assertEquals(1_000_000 / 30, b.getInt(avih + 8));
        assertEquals(7, b.getInt(avih + 8 + 16), "total frames");
        assertEquals(160, b.getInt(avih + 8 + 32));
        assertEquals(120, b.getInt(avih + 8 + 36));
        int idx = find(b, "idx1");
        assertEquals(7 * 16, b.getInt(idx + 4));
        int movi = find(b, "movi");
        for (int i = 0; i < 7; i++) {
            int entry = idx + 8 + 16 * i;
            assertEquals("00dc", fourcc(b, entry));
            int chunk = movi + b.getInt(entry + 8);
            assertEquals("00dc", fourcc(b, chunk));
            assertEquals(b.getInt(entry + 12), b.getInt(chunk + 4));
            assertEquals(0xFF, b.get(chunk + 8) & 0xff, "JPEG SOI");
            assertEquals(0xD8, b.get(chunk + 9) & 0xff, "JPEG SOI");
        }
        assertEquals(7, TruthCsv.read(dir.resolve("tiny.truth.csv")).size());
    }

    @Test
    void sameSpecSameBytesAndOtherSeedOtherNoise() {
        SceneSpec spec = SceneSpec.of("a", Trajectory.SWEEP, 160, 120, 3, 5).withBlur(0.5).withStraySpot();
        byte[] one = new byte[160 * 120];
        byte[] two = new byte[160 * 120];
        new SceneRenderer(spec).render(2, one);
        new SceneRenderer(spec).render(2, two);
        assertArrayEquals(one, two);
        SceneSpec other = SceneSpec.of("a", Trajectory.SWEEP, 160, 120, 3, 6).withBlur(0.5).withStraySpot();
        new SceneRenderer(other).render(2, two);
        assertFalse(java.util.Arrays.equals(one, two));
    }

    @Test
    void truthHandCentreIsTheMidpointOfTheLedBoxAndZTheOrientationTerm() {
        SceneSpec spec = SceneSpec.of("r", Trajectory.ROTATION, 320, 240, 40, 1);
        byte[] gray = new byte[320 * 240];
        SceneRenderer renderer = new SceneRenderer(spec);
        FrameTruth upright = renderer.render(0, gray);
        FrameTruth rolled = renderer.render(22, gray); // near the peak of the +35 degree roll
        for (FrameTruth t : List.of(upright, rolled)) {
            double minX = Double.MAX_VALUE;
            double maxX = -Double.MAX_VALUE;
            double minY = Double.MAX_VALUE;
            double maxY = -Double.MAX_VALUE;
            double sum = 0;
            for (int i = 0; i < GloveModel.LEDS; i++) {
                minX = Math.min(minX, t.ledX()[i]);
                maxX = Math.max(maxX, t.ledX()[i]);
                minY = Math.min(minY, t.ledY()[i]);
                maxY = Math.max(maxY, t.ledY()[i]);
            }
            assertEquals((minX + maxX) / 2, t.handCxPx(), 1e-9);
            assertEquals((minY + maxY) / 2, t.handCyPx(), 1e-9);
            for (int i = 0; i < GloveModel.LEDS; i++) {
                sum += (t.ledX()[i] - t.handCxPx()) - (t.ledY()[i] - t.handCyPx());
            }
            assertEquals(sum / 5, t.z(), 1e-9);
        }
        assertTrue(Math.abs(rolled.rollDeg()) > 30);
        assertTrue(Math.abs(rolled.z() - upright.z()) > 0.05 * upright.spanPx(), "roll must show in z");
    }

    @Test
    void ledsAreSaturatedWhereTheTruthPutsThemAndTheOccludedOneIsDark() {
        SceneSpec spec = SceneSpec.of("o", Trajectory.REST, 640, 480, 30, 3).withOccludedLed(2);
        byte[] gray = new byte[640 * 480];
        FrameTruth t = new SceneRenderer(spec).render(15, gray);
        assertEquals(4, t.visibleLeds());
        for (int i = 0; i < GloveModel.LEDS; i++) {
            int v = gray[(int) Math.round(t.ledY()[i]) * 640 + (int) Math.round(t.ledX()[i])] & 0xff;
            if (i == 2) {
                assertTrue(v < 60, "hidden LED shows " + v);
            } else {
                assertEquals(255, v, "LED " + i);
            }
        }
    }

    @Test
    void malformedTruthFilesAreRejectedWithTheirLine() throws IOException {
        Path bad = dir.resolve("bad.csv");
        Files.writeString(bad, "frame,oops\n", StandardCharsets.US_ASCII);
        assertThrows(IOException.class, () -> TruthCsv.read(bad));
        Files.writeString(bad, TruthCsv.HEADER + "\n1,2,3\n", StandardCharsets.US_ASCII);
        IOException e = assertThrows(IOException.class, () -> TruthCsv.read(bad));
        assertTrue(e.getMessage().contains(":2:"), e.getMessage());
    }

    private static String fourcc(ByteBuffer b, int at) {
        byte[] four = new byte[4];
        for (int i = 0; i < 4; i++) {
            four[i] = b.get(at + i);
        }
        return new String(four, StandardCharsets.US_ASCII);
    }

    private static int find(ByteBuffer b, String code) {
        for (int i = 0; i + 4 <= b.capacity(); i++) {
            if (fourcc(b, i).equals(code)) {
                return i;
            }
        }
        throw new AssertionError(code + " not found");
    }
}
