// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol;

/**
 * A line that could not be decoded. It carries the {@link ErrorCode} that a device answers with,
 * so the same failure reads the same on the host and on the firmware.
 */
public final class ProtocolException extends Exception {
    private final ErrorCode code;

    public ProtocolException(ErrorCode code, String detail) {
        super(code.description() + ": " + detail);
        this.code = code;
    }

    public ErrorCode code() {
        return code;
    }
}
