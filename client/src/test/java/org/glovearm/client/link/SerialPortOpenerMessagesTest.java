// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.link;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What a user reads when the serial port does not open: what is wrong and what to do. */
class SerialPortOpenerMessagesTest {
    @TempDir
    Path dir;

    @Test
    void anAbsentPortAsksWhetherTheBoardIsPluggedIn() {
        String path = dir.resolve("ttyACM0").toString();
        IOException e = assertThrows(IOException.class, () -> new SerialPortOpener(path, 9600).open().close());
        assertTrue(e.getMessage().startsWith("serial port " + path + " ") && e.getMessage().contains("plugged in?"),
                e.getMessage());
    }

    @Test
    void theCommonErrnosSayWhatToDo() {
        assertTrue(SerialPortOpener.openFailure("/dev/ttyACM0", 13).contains("sudo usermod -aG dialout $USER"));
        assertTrue(SerialPortOpener.openFailure("/dev/ttyACM0", 16).contains("sudo systemctl stop glovearm-client"));
        assertTrue(SerialPortOpener.openFailure("/dev/ttyACM0", 2).contains("does not exist"));
        assertTrue(SerialPortOpener.openFailure("/dev/ttyACM0", 5).contains("error 5"));
    }
}
