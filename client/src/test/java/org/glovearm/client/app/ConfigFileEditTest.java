// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.StringReader;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Properties;
import org.junit.jupiter.api.Test;

class ConfigFileEditTest {
    private static Map<String, String> of(String... kv) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return m;
    }

    private static Properties read(String text) throws IOException {
        Properties p = new Properties();
        p.load(new StringReader(text));
        return p;
    }

    @Test
    void aKeyInTheFileChangesOnItsOwnLineWithItsOwnSeparator() {
        String text = "# note\ncamera.fps : 30\n  camera.width=640\n#camera.fps=15\n";
        assertEquals("# note\ncamera.fps : 25\n  camera.width=640\n#camera.fps=15\n",
                ConfigFileEdit.apply(text, of("camera.fps", "25")));
    }

    @Test
    void theLastLineOfARepeatedKeyIsTheOneChangedAsPropertiesReadsIt() throws IOException {
        String out = ConfigFileEdit.apply("calibration.leds=3\ncalibration.leds=4\n", of("calibration.leds", "5"));
        assertEquals("calibration.leds=3\ncalibration.leds=5\n", out);
        assertEquals("5", read(out).getProperty("calibration.leds"));
    }

    @Test
    void aMissingKeyGoesAfterItsGroupOrAtTheEndWithAComment() {
        String text = "camera.width=640\ncamera.height=480\nserial.port=/dev/ttyACM0\n";
        assertEquals("camera.width=640\ncamera.height=480\ncamera.exposure=12\nserial.port=/dev/ttyACM0\n"
                        + ConfigFileEdit.NEW_GROUP_COMMENT + "\ncalibration.leds=5\ncalibration.range=3..250\n",
                ConfigFileEdit.apply(text, of("camera.exposure", "12", "calibration.leds", "5",
                        "calibration.range", "3..250")));
    }

    @Test
    void aFileWithoutAFinalNewlineOrWithCrLfKeepsItsEndings() {
        assertEquals("a.b=1\r\ncalibration.leds=5\r\n", ConfigFileEdit.apply("a.b=1\r\ncalibration.leds=2\r\n",
                of("calibration.leds", "5")));
        assertEquals("serial.port=x\n" + ConfigFileEdit.NEW_GROUP_COMMENT + "\ncalibration.leds=5\n",
                ConfigFileEdit.apply("serial.port=x", of("calibration.leds", "5")));
        assertEquals(ConfigFileEdit.NEW_GROUP_COMMENT + "\ncalibration.leds=5\n",
                ConfigFileEdit.apply("", of("calibration.leds", "5")));
    }

    @Test
    void continuedLinesAndKeysWithoutValueAreWholeLines() throws IOException {
        String text = "server.token=abc\\\n    def\ncalibration.leds\nx=1\n";
        String out = ConfigFileEdit.apply(text, of("server.token", "t0k", "calibration.leds", "5"));
        assertEquals("server.token=t0k\ncalibration.leds=5\nx=1\n", out);
        // A comment ending in a backslash does not swallow the next line (Properties does not either).
        assertEquals("# c:\\\ncalibration.leds=5\n", ConfigFileEdit.apply("# c:\\\ncalibration.leds=1\n",
                of("calibration.leds", "5")));
    }

    @Test
    void valuesThatPropertiesWouldReadDifferentlyAreEscaped() throws IOException {
        String value = " C:\\cam #1=a";
        String out = ConfigFileEdit.apply("camera.device=0\n", of("camera.device", value));
        assertEquals(value, read(out).getProperty("camera.device"));
    }
}
