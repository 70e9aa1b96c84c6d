// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.InputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import javax.net.ssl.SSLSocket;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.transport.TlsConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** TLS with a self-signed certificate made by the JDK's keytool, exactly as docs/protocol.md shows ({@link TlsTestSupport}). */
@Timeout(60)
class TlsTest {
    @TempDir
    Path dir;

    @Test
    void clientsSpeakTheSameProtocolOverTlsAndPlainTcpIsRefused() throws Exception {
        TlsTestSupport.Keys keys = TlsTestSupport.keys(dir);
        try (GloveServer server = GloveServer.start(TlsTestSupport.config(dir, keys).build())) {
            try (LineClient c = TlsTestSupport.connect(keys, server)) {
                c.send("hello v=1 role=observer name=phone token=" + server.tokens().of(Role.OBSERVER));
                assertEquals("welcome v=1 name=phone role=observer idle_ms=60000", c.read());
                c.send("status");
                assertEquals("begin status 1", c.read());
                assertEquals(List.of("TLSv1.3", "TLSv1.2").contains(((SSLSocket) c.socket).getSession().getProtocol()), true);
            }
            try (Socket plain = new Socket(InetAddress.getLoopbackAddress(), server.port())) {
                plain.setSoTimeout(5_000);
                plain.getOutputStream().write(("hello v=1 role=observer name=x token="
                        + server.tokens().of(Role.OBSERVER) + "\n").getBytes(StandardCharsets.US_ASCII));
                InputStream in = plain.getInputStream();
                byte[] buf = new byte[256];
                int n;
                StringBuilder got = new StringBuilder();
                try {
                    while ((n = in.read(buf)) > 0) {
                        got.append(new String(buf, 0, n, StandardCharsets.ISO_8859_1));
                    }
                } catch (IOException reset) {
                    // The TLS layer may answer plain text with an alert and a reset.
                }
                assertEquals(false, got.toString().contains("welcome"), "plain TCP gets no session: " + got);
            }
        }
    }

    @Test
    void aMissingOrWrongKeyStoreFailsAtStartWithItsPath() throws Exception {
        Path missing = dir.resolve("nope.p12");
        IOException e = assertThrows(IOException.class, () -> GloveServer.start(ServerTestSupport.config(dir)
                .tls(new TlsConfig(missing, TlsTestSupport.PASSWORD)).build()));
        assertEquals(true, e.getMessage().contains("nope.p12"), e.getMessage());
        Path ks = TlsTestSupport.keys(dir).keyStore();
        IOException wrong = assertThrows(IOException.class, () -> GloveServer.start(ServerTestSupport.config(dir)
                .tls(new TlsConfig(ks, "wrong".toCharArray())).build()));
        assertEquals(true, wrong.getMessage().contains("server.p12"), wrong.getMessage());
    }
}
