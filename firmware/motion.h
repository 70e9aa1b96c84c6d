/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * motion.h - where each servo is and where it is going: targets, the slew-rate limit, the angle
 * limits and the command timeout, stepped once per 20 ms servo frame. Pure logic: the caller
 * (protocol.c) feeds it commands and frames, servo.c receives the pulse widths it computes.
 */
#ifndef MOTION_H
#define MOTION_H

#include <stdint.h>

#include "defaults.h"
#include "settings.h"

typedef enum {
    MOTION_OFF,     /* power-up: no pulses until the first motion command */
    MOTION_RUN,     /* following commands */
    MOTION_TIMEOUT, /* no valid command for timeout_ms: holding or going to the safe pose */
    MOTION_STOPPED, /* frozen by the stop byte until the resume byte */
    MOTION_OFF_STOPPED, /* the stop byte came before the first command: still no pulses, and
                         * motion is refused until the resume byte, which returns to MOTION_OFF */
} motion_state_t;

typedef struct {
    motion_state_t state;
    uint16_t pos_cdeg[SERVO_COUNT];    /* current angle, hundredths of a degree */
    uint16_t target_cdeg[SERVO_COUNT];
    uint32_t quiet_ms;                 /* time since the last valid motion command */
} motion_t;

/* What one frame step asks the caller to do. */
typedef enum { MOTION_EVENT_NONE, MOTION_EVENT_TIMEOUT } motion_event_t;

void motion_init(motion_t *m);
/* A move: `count` angles for channels 0.. (3: the paper's (x,y,z), base, shoulder, elbow; 5:
 * (x,y,z,w,g), and wrist and claw). Channels not given keep their targets. Checks the channel
 * limits first; on an error nothing changes. The first command switches the pulses on (a channel
 * not given at its safe angle). */
uint8_t motion_command_move(motion_t *m, const settings_t *s, const uint16_t *deg, uint8_t count);
/* One channel (e.g. the claw), same rules. */
uint8_t motion_command_channel(motion_t *m, const settings_t *s, uint8_t ch, uint16_t deg);
/* Checks a move against the limits without changing anything: check mode. */
uint8_t motion_check_move(const motion_t *m, const settings_t *s, const uint16_t *deg, uint8_t count);
uint8_t motion_check_channel(const motion_t *m, const settings_t *s, uint8_t ch, uint16_t deg);
/* Freezes every channel where it is now; before the first command it only refuses motion. */
void motion_stop(motion_t *m);
void motion_resume(motion_t *m);
/* Re-clamps the targets after the angle limits changed. */
void motion_apply_limits(motion_t *m, const settings_t *s);
/* Advances one frame of frame_ms: slews toward the targets and runs the command timeout. */
motion_event_t motion_step(motion_t *m, const settings_t *s, uint16_t frame_ms);
/* At most this many frames of slew per motion_frames call: after a stall of the main loop the
 * servos do not jump to where the missed frames would have taken them. */
#define MOTION_MAX_CATCH_UP_FRAMES 2
/* Advances `frames` frames at once (those begun since the last call): the command timeout counts
 * all of them, the slew at most MOTION_MAX_CATCH_UP_FRAMES (the rest is lost time). */
motion_event_t motion_frames(motion_t *m, const settings_t *s, uint8_t frames, uint16_t frame_ms);
/* Pulse width of channel `ch` at its current angle, in Timer1 ticks of 1/ticks_per_us us. */
uint16_t motion_pulse_ticks(const motion_t *m, const settings_t *s, uint8_t ch, uint8_t ticks_per_us);
/* Whether pulses are sent at all. */
uint8_t motion_pulses_on(const motion_t *m);

#endif
