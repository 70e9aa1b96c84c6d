// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.glovearm.client.vision.HandDetection;
import org.glovearm.protocol.ArmCommand;

/**
 * The {@code --trace} file: one CSV row per frame, frames numbered from 0 in file order. Columns
 * (docs/vision.md): frame, t_ms, leds, cx_px, cy_px, z, x_deg, y_deg, z_deg, status. Angle columns
 * are empty on frames where no command was sent; centre columns are empty when the hand was lost.
 */
public final class TraceWriter implements Closeable {
    public static final String HEADER = "frame,t_ms,leds,cx_px,cy_px,z,x_deg,y_deg,z_deg,status";

    /** Written after every other column when the wrist and the claw follow the hand (five servos). */
    public static final String POSE_COLUMNS = "roll_deg,grip,w_deg,g_deg";

    private final BufferedWriter out;
    private final int extraColumns;
    private final boolean poseColumns;

    public TraceWriter(Path path) throws IOException {
        this(path, List.of());
    }

    /** A trace with {@code extraColumns} after the standard ones (e.g. latencies, docs/benchmarks.md). */
    public TraceWriter(Path path, List<String> extraColumns) throws IOException {
        this(path, extraColumns, false);
    }

    /**
     * As {@link #TraceWriter(Path, List)}, with {@link #POSE_COLUMNS} last when {@code poseColumns}:
     * the hand's roll and grip, empty where not measured, and the wrist and claw angles sent, empty
     * when nothing was sent (like {@code x_deg}).
     */
    public TraceWriter(Path path, List<String> extraColumns, boolean poseColumns) throws IOException {
        this.extraColumns = extraColumns.size();
        this.poseColumns = poseColumns;
        out = Files.newBufferedWriter(path, StandardCharsets.US_ASCII);
        out.write(HEADER);
        for (String column : extraColumns) {
            out.write(',');
            out.write(column);
        }
        if (poseColumns) {
            out.write(',');
            out.write(POSE_COLUMNS);
        }
        out.write('\n');
    }

    public void write(FrameResult r) throws IOException {
        write(r, List.of());
    }

    /** One row; {@code extras} fill the extra columns in order, missing ones are left empty. */
    public void write(FrameResult r, List<String> extras) throws IOException {
        HandDetection d = r.detection();
        ArmCommand c = r.command();
        StringBuilder b = new StringBuilder(96);
        b.append(r.frame()).append(',').append(r.tMs()).append(',').append(d.leds().size()).append(',')
                .append(num(d.cxPx())).append(',').append(num(d.cyPx())).append(',').append(num(d.z())).append(',');
        if (c != null) {
            b.append(c.xDeg()).append(',').append(c.yDeg()).append(',').append(c.zDeg());
        } else {
            b.append(",,");
        }
        b.append(',').append(d.status().word());
        for (int i = 0; i < extraColumns; i++) {
            b.append(',').append(i < extras.size() ? extras.get(i) : "");
        }
        if (poseColumns) {
            b.append(',').append(num(r.pose().rollDeg())).append(',').append(num(r.pose().grip())).append(',');
            if (c != null && c.setsWristAndClaw()) {
                b.append(c.wDeg()).append(',').append(c.gDeg());
            } else {
                b.append(',');
            }
        }
        b.append('\n');
        out.write(b.toString());
    }

    private static String num(double v) {
        return Double.isNaN(v) ? "" : String.format(Locale.ROOT, "%.3f", v);
    }

    @Override
    public void close() throws IOException {
        out.close();
    }
}
