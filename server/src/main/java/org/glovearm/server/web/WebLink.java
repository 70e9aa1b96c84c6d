// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.web;

import java.net.Inet4Address;
import java.net.Inet6Address;
import java.net.InetAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.util.Collections;

/**
 * The web app's ready link: the page's address with the tokens in its fragment
 * ({@code http://HOST:PORT/#observer=TOKEN[&controller=TOKEN]}, docs/protocol.md "The page"), which
 * a phone opens as it is: a fragment never reaches the server or its logs.
 */
public final class WebLink {
    private WebLink() {
    }

    /** The link for {@code host}; with a controller token (not null), the controls too. Pure. */
    public static String of(String scheme, String host, int port, String observerToken, String controllerToken) {
        String h = host.contains(":") && !host.startsWith("[") ? "[" + host + "]" : host;
        return scheme + "://" + h + ":" + port + "/#observer=" + observerToken
                + (controllerToken != null ? "&controller=" + controllerToken : "");
    }

    /**
     * The address a phone on the same network reaches this machine at: the bound address itself,
     * or for a wildcard bind the first up, non-loopback site-local IPv4 address of an interface
     * (a LAN address such as 192.168.1.20); loopback when there is none.
     */
    public static String hostFor(InetAddress bound) {
        if (!bound.isAnyLocalAddress()) {
            return bound.getHostAddress();
        }
        try {
            for (NetworkInterface nic : Collections.list(NetworkInterface.getNetworkInterfaces())) {
                if (!nic.isUp() || nic.isLoopback()) {
                    continue;
                }
                for (InetAddress a : Collections.list(nic.getInetAddresses())) {
                    if (a instanceof Inet4Address && a.isSiteLocalAddress()) {
                        return a.getHostAddress();
                    }
                }
            }
        } catch (SocketException e) {
            // no interface list: loopback below
        }
        return bound instanceof Inet6Address ? "::1" : "127.0.0.1";
    }
}
