package org.glovearm.sim.arm;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.function.LongSupplier;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.ArmCommandCodec;
import org.glovearm.protocol.ErrorCode;
import org.glovearm.protocol.LineFramer;
import org.glovearm.protocol.ProtocolException;

/**
 * A pure-Java twin of the arm's firmware, seen from its serial line: it takes bytes as they
 * arrive, answers every line with {@code ok} or {@code error:N} exactly as docs/protocol.md says,
 * and records each command it accepted with the time it arrived. Malformed input never changes
 * the pose, as on the board.
 *
 * <p>Used by unit tests (wired to a link through in-memory streams) and by the demo, where
 * {@link SimulatedArmMain} puts it behind a pseudo-terminal. Thread-safe: bytes may be fed from
 * one thread while another reads the record.
 */
public final class SimulatedArm {
    /** The firmware's hard line limit, terminator excluded. */
    public static final int MAX_LINE_BYTES = 32;

    /** A command as the arm received it. */
    public record Received(long tMs, ArmCommand command) {
    }

    private final LongSupplier clockMs;
    private final LineFramer framer = new LineFramer(MAX_LINE_BYTES);
    private final List<Received> received = new ArrayList<>();
    private ArmCommand pose;
    private long errors;

    /** @param clockMs the time stamped on received commands */
    public SimulatedArm(LongSupplier clockMs) {
        this.clockMs = clockMs;
    }

    /**
     * Feeds bytes that arrived on the serial line; the replies are written to {@code replies}
     * (the same line, back to the host) before it returns.
     */
    public synchronized void receive(byte[] bytes, int offset, int count, OutputStream replies)
            throws IOException {
        IOException[] failure = new IOException[1];
        framer.feed(bytes, offset, count, new LineFramer.Sink() {
            @Override
            public void onLine(String line) {
                reply(replies, handle(line), failure);
            }

            @Override
            public void onOverflow(long droppedBytes) {
                errors++;
                reply(replies, ErrorCode.LINE_TOO_LONG.replyLine(), failure);
            }
        });
        if (failure[0] != null) {
            throw failure[0];
        }
    }

    /** The pose last commanded, or null before the first valid command (no pulses yet). */
    public synchronized ArmCommand pose() {
        return pose;
    }

    /** Every accepted command, oldest first. */
    public synchronized List<Received> received() {
        return List.copyOf(received);
    }

    /** Lines answered with {@code error:N}. */
    public synchronized long errors() {
        return errors;
    }

    private String handle(String line) {
        try {
            ArmCommand command = ArmCommandCodec.parse(line);
            pose = command;
            received.add(new Received(clockMs.getAsLong(), command));
            return "ok";
        } catch (ProtocolException e) {
            errors++;
            return e.code().replyLine();
        }
    }

    private static void reply(OutputStream replies, String line, IOException[] failure) {
        if (failure[0] != null) {
            return;
        }
        try {
            replies.write((line + "\n").getBytes(StandardCharsets.US_ASCII));
            replies.flush();
        } catch (IOException e) {
            failure[0] = e;
        }
    }
}
