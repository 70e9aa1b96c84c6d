// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.lang.reflect.InvocationTargetException;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JFrame;
import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import org.opencv.core.Mat;

/**
 * A Swing window showing the preview image (Fig. 2 beside Fig. 3). The capture thread hands over
 * a copy of each frame and returns at once; the window paints the newest one, and a frame the
 * window had no time for is skipped (the window never slows the capture loop). Closing the window
 * only hides it.
 */
public final class PreviewWindow implements AutoCloseable {
    private final JFrame frame;
    private final Panel panel = new Panel();
    private final AtomicReference<BufferedImage> next = new AtomicReference<>();
    private final AtomicLong painted = new AtomicLong();

    public PreviewWindow(String title, int widthPx, int heightPx) {
        frame = onEdt(() -> {
            JFrame f = new JFrame(title);
            f.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
            panel.setPreferredSize(new Dimension(widthPx, heightPx));
            f.setContentPane(panel);
            f.pack();
            f.setLocation(0, 0);
            f.setVisible(true);
            return f;
        });
    }

    /** Shows {@code bgr} (8-bit, 3 channels) unless the window has not yet painted the previous image. */
    public void show(Mat bgr) {
        if (next.get() != null) {
            return;
        }
        BufferedImage image = new BufferedImage(bgr.cols(), bgr.rows(), BufferedImage.TYPE_3BYTE_BGR);
        bgr.get(0, 0, ((DataBufferByte) image.getRaster().getDataBuffer()).getData());
        next.set(image);
        panel.repaint();
    }

    /** Images painted so far. */
    public long painted() {
        return painted.get();
    }

    /** Where the picture is on the screen, for a screenshot. */
    public Rectangle screenBounds() {
        return onEdt(() -> new Rectangle(panel.getLocationOnScreen(), panel.getSize()));
    }

    @Override
    public void close() {
        onEdt(() -> {
            frame.dispose();
            return null;
        });
    }

    private final class Panel extends JPanel {
        private BufferedImage shown;

        @Override
        protected void paintComponent(Graphics g) {
            super.paintComponent(g);
            BufferedImage fresh = next.getAndSet(null);
            if (fresh != null) {
                shown = fresh;
            }
            if (shown != null) {
                g.drawImage(shown, 0, 0, null);
                if (fresh != null) {
                    painted.incrementAndGet();
                }
            }
        }
    }

    private static <T> T onEdt(java.util.function.Supplier<T> work) {
        if (SwingUtilities.isEventDispatchThread()) {
            return work.get();
        }
        AtomicReference<T> result = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> result.set(work.get()));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("preview window failed", e.getCause());
        }
        return result.get();
    }
}
