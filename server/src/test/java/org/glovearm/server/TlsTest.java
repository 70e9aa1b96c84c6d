package org.glovearm.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.TrustManagerFactory;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.transport.TlsConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** TLS with a self-signed certificate made by the JDK's keytool, exactly as docs/protocol.md shows. */
@Timeout(60)
class TlsTest {
    static final char[] PASSWORD = "changeit-test".toCharArray();

    @TempDir
    Path dir;

    /** Runs keytool -genkeypair as documented; returns the PKCS#12 key store. */
    static Path selfSigned(Path dir) throws Exception {
        Path ks = dir.resolve("server.p12");
        Path keytool = Path.of(System.getProperty("java.home"), "bin", "keytool");
        Process p = new ProcessBuilder(keytool.toString(), "-genkeypair", "-alias", "glovearm", "-keyalg", "EC",
                "-groupname", "secp256r1", "-validity", "3650", "-dname", "CN=localhost",
                "-ext", "SAN=ip:127.0.0.1,dns:localhost", "-storetype", "PKCS12",
                "-keystore", ks.toString(), "-storepass", new String(PASSWORD))
                .redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(30, TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException("keytool failed: " + out);
        }
        return ks;
    }

    /** A client context that trusts exactly the server's self-signed certificate. */
    static SSLContext trusting(Path keyStore) throws Exception {
        KeyStore trust = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(keyStore)) {
            trust.load(in, PASSWORD);
        }
        TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
        tmf.init(trust);
        SSLContext ctx = SSLContext.getInstance("TLS");
        ctx.init(null, tmf.getTrustManagers(), null);
        return ctx;
    }

    @Test
    void clientsSpeakTheSameProtocolOverTlsAndPlainTcpIsRefused() throws Exception {
        Path ks = selfSigned(dir);
        try (GloveServer server = GloveServer.start(ServerTestSupport.config(dir)
                .tls(new TlsConfig(ks, PASSWORD)).handshakeTimeoutMs(1_000).build())) {
            SSLContext ctx = trusting(ks);
            try (SSLSocket s = (SSLSocket) ctx.getSocketFactory().createSocket(InetAddress.getLoopbackAddress(), server.port())) {
                s.setSoTimeout(5_000);
                OutputStream out = s.getOutputStream();
                BufferedReader in = new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII));
                out.write(("hello v=1 role=observer name=phone token=" + server.tokens().of(Role.OBSERVER) + "\n")
                        .getBytes(StandardCharsets.US_ASCII));
                out.flush();
                assertEquals("welcome v=1 name=phone role=observer idle_ms=60000", in.readLine());
                out.write("status\n".getBytes(StandardCharsets.US_ASCII));
                out.flush();
                assertEquals("begin status 1", in.readLine());
                assertEquals(List.of("TLSv1.3", "TLSv1.2").contains(s.getSession().getProtocol()), true);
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
                .tls(new TlsConfig(missing, PASSWORD)).build()));
        assertEquals(true, e.getMessage().contains("nope.p12"), e.getMessage());
        Path ks = selfSigned(dir);
        IOException wrong = assertThrows(IOException.class, () -> GloveServer.start(ServerTestSupport.config(dir)
                .tls(new TlsConfig(ks, "wrong".toCharArray())).build()));
        assertEquals(true, wrong.getMessage().contains("server.p12"), wrong.getMessage());
    }
}
