package org.glovearm.server.web;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Map;
import org.glovearm.server.transport.WebListener;

/**
 * The page's few files from {@code src/main/resources/web/}, read once at start. Only the listed
 * paths exist: no directory listing, no path resolution, so no traversal to worry about. The
 * content security policy lets the page run its own scripts and talk to its own origin only.
 */
final class StaticPages {
    private static final String CSP = "default-src 'none'; script-src 'self'; style-src 'self'; "
            + "img-src 'self' data:; connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

    /** Sent with every page. */
    static final Map<String, String> HEADERS = Map.of(
            "Cache-Control", "no-cache",
            "X-Content-Type-Options", "nosniff",
            "Content-Security-Policy", CSP);

    private StaticPages() {
    }

    static Map<String, WebListener.Page> load() {
        WebListener.Page index = load("index.html", "text/html; charset=utf-8");
        return Map.of(
                "/", index,
                "/index.html", index,
                "/style.css", load("style.css", "text/css; charset=utf-8"),
                "/arm-view.js", load("arm-view.js", "text/javascript; charset=utf-8"),
                "/app.js", load("app.js", "text/javascript; charset=utf-8"));
    }

    private static WebListener.Page load(String file, String contentType) {
        try (InputStream in = StaticPages.class.getResourceAsStream("/web/" + file)) {
            if (in == null) {
                throw new IllegalStateException("web/" + file + " missing from the server jar");
            }
            return new WebListener.Page(in.readAllBytes(), contentType);
        } catch (IOException e) {
            throw new UncheckedIOException("reading web/" + file, e);
        }
    }
}
