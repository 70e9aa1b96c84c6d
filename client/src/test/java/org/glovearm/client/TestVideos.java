// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client;

import java.nio.file.Files;
import java.nio.file.Path;

/** Finds the repository's committed test videos from tests, wherever Maven runs them. */
public final class TestVideos {
    private TestVideos() {
    }

    public static Path repoRoot() {
        String root = System.getProperty("glovearm.repo.root");
        Path p = root != null ? Path.of(root) : Path.of("..").toAbsolutePath().normalize();
        if (!Files.isDirectory(p.resolve("test-videos"))) {
            throw new IllegalStateException("test-videos/ not found under " + p);
        }
        return p;
    }

    public static Path video(String name) {
        return repoRoot().resolve("test-videos").resolve(name + ".avi");
    }

    public static Path truth(String name) {
        return repoRoot().resolve("test-videos").resolve(name + ".truth.csv");
    }
}
