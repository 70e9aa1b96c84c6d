package org.glovearm.server.transport;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.GeneralSecurityException;
import java.security.KeyStore;
import javax.net.ssl.KeyManagerFactory;

/**
 * The server's TLS identity: a PKCS#12 key store holding its key and certificate
 * (docs/protocol.md shows how to make a self-signed one with keytool).
 */
public record TlsConfig(Path keyStore, char[] password) {
    /** The key store's key managers; fails with the key store's path in the message. */
    public KeyManagerFactory keyManagers() throws IOException {
        try (InputStream in = Files.newInputStream(keyStore)) {
            KeyStore ks = KeyStore.getInstance("PKCS12");
            ks.load(in, password);
            KeyManagerFactory kmf = KeyManagerFactory.getInstance(KeyManagerFactory.getDefaultAlgorithm());
            kmf.init(ks, password);
            return kmf;
        } catch (GeneralSecurityException | IOException e) {
            throw new IOException("TLS key store " + keyStore + ": " + e.getMessage(), e);
        }
    }
}
