// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import java.io.Closeable;
import java.io.InputStream;
import java.io.OutputStream;

/**
 * An open byte connection to a device: a serial port, a pty, or in tests a pair of pipes.
 * {@link #input()} returns -1 or throws once the device is gone.
 */
public interface DeviceConnection extends Closeable {
    InputStream input();

    OutputStream output();

    /** Opens a connection; called again after a connection is lost. */
    @FunctionalInterface
    interface Opener {
        DeviceConnection open() throws java.io.IOException;

        /** Where the opener connects, for messages, e.g. the port path. */
        default String describe() {
            return toString();
        }
    }
}
