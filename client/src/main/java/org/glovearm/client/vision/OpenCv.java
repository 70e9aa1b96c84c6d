package org.glovearm.client.vision;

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
        try {
            System.loadLibrary(Core.NATIVE_LIBRARY_NAME);
        } catch (UnsatisfiedLinkError notOnPath) {
            try {
                System.load(DEBIAN_JNI);
            } catch (UnsatisfiedLinkError missing) {
                throw new IllegalStateException("OpenCV's native library " + Core.NATIVE_LIBRARY_NAME
                        + " was not found on java.library.path nor at " + DEBIAN_JNI
                        + ". Install it with: sudo apt-get install libopencv-java", missing);
            }
        }
        loaded = true;
    }
}
