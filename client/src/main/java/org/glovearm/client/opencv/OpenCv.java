// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.opencv;

import org.opencv.core.Core;

/**
 * Loads OpenCV's JNI library once per process. The library comes from Debian's (and Raspberry Pi
 * OS's) {@code libopencv-java} package at /usr/lib/jni; the client never bundles natives, so the
 * same jar runs on x86 and ARM.
 */
public final class OpenCv {
    /** Where Debian puts {@code libopencv_java460.so}; tried when java.library.path lacks it. */
    private static final String DEBIAN_JNI = "/usr/lib/jni/lib" + Core.NATIVE_LIBRARY_NAME + ".so";
    private static boolean loaded;

    private OpenCv() {
    }

    /**
     * Loads the library if it is not loaded yet.
     *
     * @throws IllegalStateException naming the Debian package when the library cannot be found
     */
    public static synchronized void load() {
        if (loaded) {
            return;
        }
        loadFrom(Core.NATIVE_LIBRARY_NAME, DEBIAN_JNI);
        loaded = true;
    }

    /** Tries {@code name} on java.library.path, then the file {@code fallbackPath}. */
    static void loadFrom(String name, String fallbackPath) {
        try {
            System.loadLibrary(name);
        } catch (UnsatisfiedLinkError notOnPath) {
            try {
                System.load(fallbackPath);
            } catch (UnsatisfiedLinkError missing) {
                throw new IllegalStateException("OpenCV's native library " + name
                        + " was not found on java.library.path nor at " + fallbackPath
                        + ". Install it with: sudo apt-get install libopencv-java", missing);
            }
        }
    }
}
