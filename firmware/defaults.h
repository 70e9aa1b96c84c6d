/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * defaults.h - factory settings, in the units their names carry. They are written to EEPROM when
 * it holds no valid settings and by $RST; docs/protocol.md lists the matching $N settings.
 */
#ifndef DEFAULTS_H
#define DEFAULTS_H

#define SERVO_COUNT 5

/* Pulse range of every channel: the Arduino Servo library's 544..2400 us for 0..180 degrees. */
#define DEFAULT_PULSE_MIN_US 544
#define DEFAULT_PULSE_MAX_US 2400
#define DEFAULT_ANGLE_MIN_DEG 0
#define DEFAULT_ANGLE_MAX_DEG 180
/* Safe pose: base centred, shoulder and elbow folded up, wrist level, claw open. */
#define DEFAULT_SAFE_POSE_DEG { 90, 90, 90, 90, 90 }
/* Slew limit: an MG995 turns 60 degrees in about 0.2 s unloaded; 180 deg/s spares its gears. */
#define DEFAULT_SLEW_DEG_PER_S 180
/* No valid command for this long: the link is presumed lost. */
#define DEFAULT_COMMAND_TIMEOUT_MS 1000
/* What the timeout does: TIMEOUT_ACTION_SAFE_POSE or TIMEOUT_ACTION_HOLD (settings.h). */
#define DEFAULT_TIMEOUT_ACTION 1

/* Limits the settings are validated against. */
#define LIMIT_PULSE_MIN_US 400
#define LIMIT_PULSE_MAX_US 2600
#define LIMIT_PULSE_SPAN_MIN_US 100
#define LIMIT_ANGLE_MAX_DEG 180
#define LIMIT_SLEW_MIN_DEG_PER_S 1
#define LIMIT_SLEW_MAX_DEG_PER_S 1000
#define LIMIT_TIMEOUT_MIN_MS 100
#define LIMIT_TIMEOUT_MAX_MS 60000

#endif
