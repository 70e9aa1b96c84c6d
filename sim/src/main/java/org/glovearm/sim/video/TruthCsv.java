// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.sim.video;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The ground-truth file beside each video, one row per frame (columns in test-videos/README.md):
 * {@code frame,t_ms,hand_cx,hand_cy,z,span_px,roll_deg,visible,led0_x,led0_y,led0_vis,...,led4_vis}.
 */
public final class TruthCsv implements Closeable {
    public static final String HEADER;

    static {
        StringBuilder b = new StringBuilder("frame,t_ms,hand_cx,hand_cy,z,span_px,roll_deg,visible");
        for (int i = 0; i < GloveModel.LEDS; i++) {
            b.append(",led").append(i).append("_x,led").append(i).append("_y,led").append(i).append("_vis");
        }
        HEADER = b.toString();
    }

    private final BufferedWriter out;

    public TruthCsv(Path path) throws IOException {
        out = Files.newBufferedWriter(path, StandardCharsets.US_ASCII);
        out.write(HEADER);
        out.write('\n');
    }

    public void write(FrameTruth t) throws IOException {
        StringBuilder b = new StringBuilder(200);
        b.append(t.frame()).append(',').append(fmt(t.tMs())).append(',').append(fmt(t.handCxPx())).append(',')
                .append(fmt(t.handCyPx())).append(',').append(fmt(t.z())).append(',').append(fmt(t.spanPx()))
                .append(',').append(fmt(t.rollDeg())).append(',').append(t.visibleLeds());
        for (int i = 0; i < GloveModel.LEDS; i++) {
            b.append(',').append(fmt(t.ledX()[i])).append(',').append(fmt(t.ledY()[i])).append(',')
                    .append(t.ledVisible()[i] ? 1 : 0);
        }
        out.write(b.append('\n').toString());
    }

    /** Reads a truth file back; malformed rows fail with the line number. */
    public static List<FrameTruth> read(Path path) throws IOException {
        List<String> lines = Files.readAllLines(path, StandardCharsets.US_ASCII);
        if (lines.isEmpty() || !lines.get(0).equals(HEADER)) {
            throw new IOException(path + ": not a glovearm truth file (header differs)");
        }
        List<FrameTruth> rows = new ArrayList<>(lines.size() - 1);
        for (int n = 1; n < lines.size(); n++) {
            String[] f = lines.get(n).split(",", -1);
            if (f.length != 8 + 3 * GloveModel.LEDS) {
                throw new IOException(path + ":" + (n + 1) + ": expected " + (8 + 3 * GloveModel.LEDS)
                        + " fields, found " + f.length);
            }
            try {
                double[] xs = new double[GloveModel.LEDS];
                double[] ys = new double[GloveModel.LEDS];
                boolean[] vis = new boolean[GloveModel.LEDS];
                for (int i = 0; i < GloveModel.LEDS; i++) {
                    xs[i] = Double.parseDouble(f[8 + 3 * i]);
                    ys[i] = Double.parseDouble(f[9 + 3 * i]);
                    vis[i] = f[10 + 3 * i].equals("1");
                }
                rows.add(new FrameTruth(Integer.parseInt(f[0]), Double.parseDouble(f[1]), xs, ys, vis,
                        Double.parseDouble(f[2]), Double.parseDouble(f[3]), Double.parseDouble(f[4]),
                        Double.parseDouble(f[5]), Double.parseDouble(f[6])));
            } catch (NumberFormatException e) {
                throw new IOException(path + ":" + (n + 1) + ": " + e.getMessage(), e);
            }
        }
        return rows;
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.4f", v);
    }

    @Override
    public void close() throws IOException {
        out.close();
    }
}
