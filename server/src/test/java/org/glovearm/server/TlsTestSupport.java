// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server;

import java.io.IOException;
import java.io.InputStream;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.util.concurrent.TimeUnit;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.transport.TlsConfig;

/**
 * The TLS tests' one set-up: a self-signed key store made by the JDK's keytool exactly as
 * docs/protocol.md shows, a client context that trusts it, a server configured with it, and
 * line clients over TLS.
 */
public final class TlsTestSupport {
    public static final char[] PASSWORD = "changeit-test".toCharArray();

    /** The key store {@link #selfSigned} made, and a client context that trusts exactly it. */
    public record Keys(Path keyStore, SSLContext trusting) {
        public TlsConfig serverTls() {
            return new TlsConfig(keyStore, PASSWORD);
        }
    }

    private TlsTestSupport() {
    }

    /** Makes a key store in {@code dir} and a context trusting it. */
    public static Keys keys(Path dir) throws Exception {
        Path ks = selfSigned(dir);
        return new Keys(ks, trusting(ks));
    }

    /** A test server's configuration (see {@link ServerTestSupport#config}) listening with TLS. */
    public static ServerConfig.Builder config(Path dir, Keys keys) {
        return ServerTestSupport.config(dir).tls(keys.serverTls());
    }

    /** A TLS connection that completes a hello; fails unless the server welcomes it. */
    public static LineClient hello(Keys keys, GloveServer server, Role role, String name) throws IOException {
        return LineClient.hello(connect(keys, server), server, role, name, null);
    }

    /** A TLS connection, not greeted. */
    public static LineClient connect(Keys keys, GloveServer server) throws IOException {
        return new LineClient(keys.trusting().getSocketFactory().createSocket(InetAddress.getLoopbackAddress(),
                server.port()));
    }

    /** The key store keytool made for the first test of this JVM; each test gets its own copy. */
    private static byte[] generated;

    /**
     * A PKCS#12 key store in {@code dir}, made by keytool -genkeypair as documented: once per
     * test JVM (a keytool run costs seconds on a loaded machine), copied for every later test.
     */
    static synchronized Path selfSigned(Path dir) throws Exception {
        Path ks = dir.resolve("server.p12");
        if (generated == null) {
            Path fresh = Files.createTempDirectory("glovearm-tls");
            generated = Files.readAllBytes(runKeytool(fresh.resolve("server.p12")));
            Files.delete(fresh.resolve("server.p12"));
            Files.delete(fresh);
        }
        return Files.write(ks, generated);
    }

    private static Path runKeytool(Path ks) throws Exception {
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
}
