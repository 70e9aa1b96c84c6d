// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import com.fazecast.jSerialComm.SerialPort;
import com.fazecast.jSerialComm.SerialPortInvalidPortException;
import com.fazecast.jSerialComm.SerialPortTimeoutException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.function.IntSupplier;

/**
 * Opens a serial device by path with jSerialComm, 8N1, and turns its boolean results into one
 * exception that names the port. Works on ptys too (where the baud rate is ignored and
 * {@code getLastErrorCode()} reads ENOTTY after a successful open, which is harmless).
 */
public final class SerialPortOpener implements DeviceConnection.Opener {
    /** How long one read waits before the stream reports "no data yet" (it is then retried). */
    private static final int READ_TIMEOUT_MS = 200;
    /**
     * Bytes that may still wait in the driver's output queue when a write starts. The link keeps
     * at most its window (100 bytes) plus a few real-time bytes unanswered, so a longer queue
     * means the line is not moving (a stalled adapter, flow control held): the write fails and
     * the link reopens the port, where a blocking write would stall the caller once the driver's
     * buffer filled.
     */
    static final int MAX_QUEUED_OUTPUT_BYTES = 512;

    private final String path;
    private final int baud;

    public SerialPortOpener(String path, int baud) {
        this.path = path;
        this.baud = baud;
    }

    /** Why the port did not open, from the errno jSerialComm reports, with what to do. */
    static String openFailure(String path, int errno) {
        return switch (errno) {
            case 2 -> "serial port " + path + " does not exist (is the board plugged in? `glovearm-client doctor`"
                    + " checks it)";
            case 13 -> "no permission to open serial port " + path + " (add the user to its group, usually"
                    + " dialout: sudo usermod -aG dialout $USER, then log in again)";
            case 16 -> "serial port " + path + " is busy: another program holds it (the glovearm-client"
                    + " service? sudo systemctl stop glovearm-client)";
            default -> "cannot open serial port " + path + " (error " + errno
                    + "; is the device there, and are you in the dialout group?)";
        };
    }

    @Override
    public DeviceConnection open() throws IOException {
        SerialPort port;
        try {
            port = SerialPort.getCommPort(path);
        } catch (SerialPortInvalidPortException e) {
            // A vanished USB port (or a pty whose emulator died) is an I/O condition to retry, not
            // a programming error: it must not end the link's thread.
            throw new IOException("serial port " + path + " is not there (is the board plugged in?"
                    + " `glovearm-client doctor` checks it)", e);
        }
        port.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        // No TIMEOUT_WRITE_BLOCKING: in jSerialComm 2.11.4 on Linux that mode calls tcdrain() after
        // every write, so a write returns only once its bytes have left the UART (14.6 ms for a
        // 14-byte line at 9600 bps, and the lines queued before it), and its write timeout is never
        // applied. Without it write() returns once the kernel holds the bytes; the fd is blocking
        // (semi-blocking reads), and MAX_QUEUED_OUTPUT_BYTES keeps a write from ever waiting on it.
        port.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING, READ_TIMEOUT_MS, 0);
        if (!port.openPort()) {
            throw new IOException(openFailure(path, port.getLastErrorCode()));
        }
        return new Connection(port, path);
    }

    /**
     * Runs {@code hook} at JVM shutdown before jSerialComm closes the ports still open (its own
     * shutdown hook runs the hooks registered here first, then closes them), so a stopping command
     * can drain its last line and close its port itself.
     */
    public static void runAtShutdownBeforePortsClose(Thread hook) {
        SerialPort.addShutdownHook(hook);
    }

    @Override
    public String describe() {
        return path;
    }

    /**
     * Refuses a write while more than {@link #MAX_QUEUED_OUTPUT_BYTES} are still queued in the
     * driver ({@code TIOCOUTQ}, jSerialComm's {@code bytesAwaitingWrite}). A pty reports 0 there:
     * the guard acts on real serial ports only.
     */
    static final class StallGuard extends OutputStream {
        private final OutputStream out;
        private final IntSupplier queuedBytes;
        private final String path;

        StallGuard(OutputStream out, IntSupplier queuedBytes, String path) {
            this.out = out;
            this.queuedBytes = queuedBytes;
            this.path = path;
        }

        @Override
        public void write(int b) throws IOException {
            write(new byte[] {(byte) b}, 0, 1);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            int queued = queuedBytes.getAsInt();
            if (queued > MAX_QUEUED_OUTPUT_BYTES) {
                throw new IOException("serial port " + path + " is not sending: " + queued + " bytes still queued");
            }
            out.write(b, off, len);
        }

        @Override
        public void flush() throws IOException {
            out.flush();
        }
    }

    /** jSerialComm's stream throws on a read timeout; here a timeout just means "read again". */
    private static final class Connection implements DeviceConnection {
        private final SerialPort port;
        private final InputStream input;
        private final OutputStream output;

        Connection(SerialPort port, String path) {
            this.port = port;
            InputStream raw = port.getInputStream();
            this.output = new StallGuard(port.getOutputStream(), port::bytesAwaitingWrite, path);
            this.input = new InputStream() {
                @Override
                public int read() throws IOException {
                    byte[] one = new byte[1];
                    return read(one, 0, 1) < 0 ? -1 : one[0] & 0xff;
                }

                @Override
                public int read(byte[] b, int off, int len) throws IOException {
                    while (true) {
                        if (!port.isOpen()) {
                            return -1;
                        }
                        try {
                            return raw.read(b, off, len);
                        } catch (SerialPortTimeoutException e) {
                            // No byte within READ_TIMEOUT_MS: the line is quiet, keep waiting.
                        }
                    }
                }
            };
        }

        @Override
        public InputStream input() {
            return input;
        }

        @Override
        public OutputStream output() {
            return output;
        }

        @Override
        public void close() {
            port.closePort();
        }
    }
}
