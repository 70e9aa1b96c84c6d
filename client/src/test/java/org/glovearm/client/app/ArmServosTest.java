// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.glovearm.client.base.TrackingStatus;
import org.glovearm.client.control.ArmController;
import org.glovearm.client.control.HandSample;
import org.glovearm.client.opencv.OpenCv;
import org.glovearm.client.testing.LinearArmController;
import org.glovearm.client.testing.RecordingLink;
import org.glovearm.client.testing.ScriptedDetector;
import org.glovearm.protocol.ArmCommand;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** --servos: the paper's three-angle line by default, the five-angle one when asked. */
class ArmServosTest {
    private static final HandSample MOVED = new HandSample(33, TrackingStatus.OK, 0.1, 0, 0);

    /** A controller that already drives the wrist and the claw (as the glove's roll and pinch will). */
    private static final ArmController FIVE = new ArmController() {
        @Override
        public Optional<ArmCommand> update(HandSample sample) {
            return Optional.of(new ArmCommand(10, 20, 30, 40, 50));
        }

        @Override
        public void recentre() {
        }
    };

    @BeforeAll
    static void loadOpenCv() {
        OpenCv.load(); // the scripted detector holds a Mat
    }

    @Test
    void theConfigSaysThreeUnlessAskedAndRefusesAnythingButThreeOrFive() {
        assertEquals(3, ClientConfig.defaults().servos());
        assertEquals(5, ClientConfig.defaults().override("arm.servos", 5).servos());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("arm.servos", 4).validate());
        assertEquals("config arm.servos = '4' (from command line) is not 3 (the paper's (x,y,z)) or 5 ((x,y,z,w,g))",
                e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> ClientConfig.defaults().override("arm.servos", "five").servos());
    }

    @Test
    void thePipelineSendsTheLineForTheArmsServos() {
        RecordingLink three = new RecordingLink();
        RecordingLink five = new RecordingLink();
        ClientPipeline paper = new ClientPipeline(new ScriptedDetector(), FIVE, List.of(three));
        ClientPipeline all = new ClientPipeline(new ScriptedDetector(), new LinearArmController(180), List.of(five),
                ArmServos.ALL);
        paper.control(MOVED).ifPresent(paper::send);
        all.control(MOVED).ifPresent(all::send);
        assertEquals(List.of(new ArmCommand(10, 20, 30)), three.submitted(), "cut to (x,y,z) by default");
        ArmCommand sent = five.submitted().get(0);
        assertEquals(5, sent.servoCount());
        assertEquals(90, sent.wDeg(), "wrist at mid travel while nothing measures it");
        assertEquals(90, sent.gDeg());
        assertTrue(sent.xDeg() != 90, "the base follows the hand: " + sent);
        ClientPipeline allFromFive = new ClientPipeline(new ScriptedDetector(), FIVE, List.of(), ArmServos.ALL);
        assertEquals(Optional.of(new ArmCommand(10, 20, 30, 40, 50)), allFromFive.control(MOVED));
        assertThrows(IllegalArgumentException.class, () -> new ClientPipeline(new ScriptedDetector(), FIVE,
                List.of(), 4));
    }

    @Test
    void aFollowerWithThreeServosSendsTheBoardTheThreeAnglesOfAFiveAngleLine() {
        RecordingLink board = new RecordingLink();
        assertSame(board, ArmServos.follower(board, ArmServos.ALL));
        try (var follower = ArmServos.follower(board, ArmServos.PAPER)) {
            follower.submit(new ArmCommand(1, 2, 3, 4, 5));
            follower.submit(new ArmCommand(6, 7, 8));
            follower.stop();
            follower.submit(new ArmCommand(9, 9, 9, 9, 9));
            assertTrue(board.stopped(), "stop reaches the board");
            follower.resume();
            assertTrue(!board.stopped(), "resume reaches the board");
            assertEquals(2, follower.stats().submitted(), "the board's counters");
        }
        assertTrue(board.closed(), "closing the follower closes the board's link");
        assertEquals(List.of(new ArmCommand(1, 2, 3), new ArmCommand(6, 7, 8)), board.submitted());
    }
}
