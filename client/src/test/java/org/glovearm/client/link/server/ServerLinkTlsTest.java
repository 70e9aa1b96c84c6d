// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.security.SecureRandom;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CopyOnWriteArraySet;
import java.util.concurrent.TimeUnit;
import javax.net.SocketFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.TrustManagerFactory;
import org.glovearm.protocol.ArmCommand;
import org.glovearm.protocol.net.Role;
import org.glovearm.server.GloveServer;
import org.glovearm.server.ServerConfig;
import org.glovearm.server.auth.Tokens;
import org.glovearm.server.transport.TlsConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The client classes over TLS, trusting the server's self-signed certificate (docs/protocol.md).
 *
 * <p>Real time on purpose: real sockets on loopback and the link's own threads, whose reads wait
 * in the kernel; the reconnect policy itself is tested on stepped time in ReconnectLoopTest.
 */
@Timeout(60)
class ServerLinkTlsTest {
    private static final char[] PASSWORD = "changeit-test".toCharArray();
    private static final ClientTiming FAST = new ClientTiming(3_000, 20, 200);

    @TempDir
    Path dir;

    private Path keyStore() throws Exception {
        return keyStore("ip:127.0.0.1");
    }

    /** A self-signed server key issued to {@code san} (keytool's SAN syntax). */
    private Path keyStore(String san) throws Exception {
        Path ks = dir.resolve("server-" + san.replace(':', '-') + ".p12");
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "keytool").toString(),
                "-genkeypair", "-alias", "glovearm", "-keyalg", "EC", "-groupname", "secp256r1", "-validity", "30",
                "-dname", "CN=localhost", "-ext", "SAN=" + san, "-storetype", "PKCS12",
                "-keystore", ks.toString(), "-storepass", new String(PASSWORD)).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(30, TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException("keytool failed: " + out);
        }
        return ks;
    }

    private static SSLContext trusting(Path ks) throws Exception {
        KeyStore trust = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(ks)) {
            trust.load(in, PASSWORD);
        }
        TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
        tmf.init(trust);
        SSLContext ctx = SSLContext.getInstance("TLS");
        ctx.init(null, tmf.getTrustManagers(), null);
        return ctx;
    }

    /** Records which threads hand lines to the socket. */
    private static WriteListener byThread(Set<String> writers) {
        return new WriteListener() {
            @Override
            public long nowNs() {
                return System.nanoTime();
            }

            @Override
            public void written(byte[] line, int offset, int length, long atNs) {
                writers.add(Thread.currentThread().getName());
            }
        };
    }

    @Test
    void gloveAndArmTalkOverTlsAndAPlainClientGetsNowhere() throws Exception {
        Path ks = keyStore();
        Tokens tokens = Tokens.generate(new SecureRandom());
        SocketFactory tls = trusting(ks).getSocketFactory();
        List<ArmCommand> got = new CopyOnWriteArrayList<>();
        Set<String> writers = new CopyOnWriteArraySet<>();
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).tokens(tokens)
                .tls(new TlsConfig(ks, PASSWORD)).handshakeTimeoutMs(1_000)
                .announce(new PrintStream(new ByteArrayOutputStream())).build());
             ServerFeed arm = ServerFeed.observer(new ServerEndpoint("127.0.0.1", server.port(), "phone",
                     tokens.of(Role.OBSERVER), tls), (from, c) -> got.add(c), FAST);
             ServerLink glove = new ServerLink(new ServerEndpoint("127.0.0.1", server.port(), "glove-1",
                     tokens.of(Role.SOURCE), tls).withWrites(byThread(writers)), FAST);
             ServerLink plain = new ServerLink(ServerEndpoint.plain("127.0.0.1", server.port(), "glove-2",
                     tokens.of(Role.SOURCE)), FAST)) {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
            while (!got.contains(new ArmCommand(7, 8, 9)) && System.nanoTime() < deadline) {
                glove.submit(new ArmCommand(7, 8, 9));
                Thread.sleep(50);
            }
            assertEquals(new ArmCommand(7, 8, 9), got.get(got.size() - 1));
            assertEquals(Set.of("server-link-glove-1"), writers, "over TLS only the link's thread writes");
            assertFalse(plain.isConnected(), "plain TCP never gets a session on a TLS port");
            assertEquals(0, plain.stats().sent());
        }
    }

    @Test
    void aTrustedCertificateIssuedToAnotherHostIsRefused() throws Exception {
        Path ks = keyStore("dns:elsewhere.example");
        Tokens tokens = Tokens.generate(new SecureRandom());
        try (GloveServer server = GloveServer.start(ServerConfig.builder(dir).tokens(tokens)
                .tls(new TlsConfig(ks, PASSWORD)).handshakeTimeoutMs(1_000)
                .announce(new PrintStream(new ByteArrayOutputStream())).build());
             ServerLink glove = new ServerLink(new ServerEndpoint("127.0.0.1", server.port(), "glove-1",
                     tokens.of(Role.SOURCE), trusting(ks).getSocketFactory()), FAST)) {
            glove.submit(new ArmCommand(7, 8, 9));
            // Several connection attempts at this timing's back-off; none may get a session.
            long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(1_500);
            while (System.nanoTime() < deadline) {
                assertFalse(glove.isConnected(), "a certificate for elsewhere.example is not one for 127.0.0.1");
                Thread.sleep(20);
            }
            assertEquals(0, glove.stats().sent());
            // The certificate itself is trusted: a socket that skips the name check gets through,
            // so what refused the link was the check of the name.
            try (SSLSocket unchecked = (SSLSocket) trusting(ks).getSocketFactory().createSocket("127.0.0.1",
                    server.port())) {
                unchecked.startHandshake();
                assertTrue(unchecked.getSession().getProtocol().startsWith("TLS"), unchecked.getSession().getProtocol());
            }
        }
    }
}
