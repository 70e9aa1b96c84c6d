// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.protocol.net;

/** A TCP protocol line that could not be decoded, or a request that must be refused. */
public final class NetProtocolException extends Exception {
    private final NetError error;

    public NetProtocolException(NetError error, String detail) {
        super(detail);
        this.error = error;
    }

    public NetError error() {
        return error;
    }
}
