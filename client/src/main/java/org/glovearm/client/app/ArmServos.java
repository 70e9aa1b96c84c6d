// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.app;

import org.glovearm.client.link.ArmLink;
import org.glovearm.client.link.LinkStats;
import org.glovearm.protocol.ArmCommand;

/**
 * How many of the arm's servos the client drives ({@code arm.servos}, {@code --servos}): 3, the
 * paper's {@code (x,y,z)} (the default), which leaves the wrist and the claw where {@code $P3=} /
 * {@code $P4=} put them; or 5, the line {@code (x,y,z,w,g)} (docs/protocol.md).
 */
final class ArmServos {
    static final int PAPER = 3;
    static final int ALL = 5;
    /** Wrist and claw angle while nothing measures them: mid travel, the firmware's safe angle. */
    static final int UNMEASURED_DEG = 90;

    private ArmServos() {
    }

    /**
     * What the glove client sends for the controller's {@code command}: the paper's three angles
     * for 3; for 5 the five-angle line, with the wrist and the claw at mid travel when the
     * controller gave none (so that every line of a five-servo run drives all five).
     */
    static ArmCommand toSend(ArmCommand command, int servos) {
        if (servos == PAPER) {
            return command.threeAngles();
        }
        return command.setsWristAndClaw() ? command : command.withWristAndClaw(UNMEASURED_DEG, UNMEASURED_DEG);
    }

    /**
     * The board's link for {@code follow}: with 3 servos a five-angle line from the server is sent
     * as its {@code (x,y,z)}; with 5 every line goes as it came (a three-angle one leaves the
     * wrist and the claw where they are, as it means on the board).
     */
    static ArmLink follower(ArmLink board, int servos) {
        if (servos == ALL) {
            return board;
        }
        return new ArmLink() {
            @Override
            public void submit(ArmCommand command) {
                board.submit(command.threeAngles());
            }

            @Override
            public boolean isIdle() {
                return board.isIdle();
            }

            @Override
            public void stop() {
                board.stop();
            }

            @Override
            public void resume() {
                board.resume();
            }

            @Override
            public LinkStats stats() {
                return board.stats();
            }

            @Override
            public void close() {
                board.close();
            }
        };
    }
}
