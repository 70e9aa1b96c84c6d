/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * protocol.c - assembles received bytes into lines, answers each one, and runs the real-time
 * requests and the 20 ms motion frames. Called from main's loop only.
 */
#define GLOVEARM_EXECUTOR /* protocol.h is ours */
#include "protocol.h"

#include <avr/pgmspace.h>
#include <string.h>

#include "config.h"
#include "motion.h"
#include "parser.h"
#include "report.h"
#include "serial.h"
#include "servo.h"
#include "settings.h"
#include "system.h"

#define FRAME_MS ((uint16_t)(SERVO_FRAME_US / 1000))

/* One CR before the LF is tolerated on top of the limit. */
#define LINE_BUFFER_CHARS (LINE_MAX_CHARS + 1)

typedef struct {
    char text[LINE_BUFFER_CHARS];
    uint8_t len;
    uint8_t too_long;
    uint8_t lost_bytes;
} line_t;

static line_t line;
static settings_t settings;
static motion_t motion;
static uint8_t check_mode;

static void servos_update(void)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        servo_set_ticks(ch, motion_pulse_ticks(&motion, &settings, ch, SERVO_TICKS_PER_US));
    }
    servo_enable(motion_pulses_on(&motion));
}

static uint8_t execute_move(const command_t *cmd)
{
    if (check_mode) {
        return motion_check_move(&motion, &settings, cmd->arg, cmd->count);
    }
    uint8_t status = motion_command_move(&motion, &settings, cmd->arg, cmd->count);
    servos_update();
    return status;
}

static uint8_t execute_channel(const command_t *cmd)
{
    if (check_mode) {
        return motion_check_channel(&motion, &settings, (uint8_t)cmd->arg[0], cmd->arg[1]);
    }
    uint8_t status = motion_command_channel(&motion, &settings, (uint8_t)cmd->arg[0], cmd->arg[1]);
    servos_update();
    return status;
}

static uint8_t execute_setting(const command_t *cmd)
{
    uint8_t status = settings_set(&settings, (uint8_t)cmd->arg[0], cmd->arg[1]);
    if (status == STATUS_OK) {
        motion_apply_limits(&motion, &settings);
    }
    return status;
}

static uint8_t execute(const command_t *cmd)
{
    switch (cmd->type) {
    case CMD_MOVE: return execute_move(cmd);
    case CMD_SET_CHANNEL: return execute_channel(cmd);
    case CMD_SET_SETTING: return execute_setting(cmd);
    case CMD_LIST_SETTINGS: report_settings(&settings); return STATUS_OK;
    case CMD_TOGGLE_CHECK: check_mode = !check_mode; return STATUS_OK;
    case CMD_HELP: report_help(); return STATUS_OK;
    case CMD_RESTORE:
        settings_restore(&settings);
        motion_apply_limits(&motion, &settings);
        return STATUS_OK;
    default: return ERROR_UNKNOWN_COMMAND;
    }
}

#ifdef FAULT_INJECTION
/* Test builds only (build/glovearm-simavr-faults.elf): `$HANG` stops the main loop with the
 * interrupts still running, so a test can see the hardware watchdog reset a hung firmware. */
static void fault_hang_if_asked(void)
{
    static const char hang[] = "$HANG";
    if (line.len == sizeof(hang) - 1 && memcmp(line.text, hang, line.len) == 0) {
        for (;;) {
        }
    }
}
#endif

static void line_finish(void)
{
    uint8_t status;
    command_t cmd;
#ifdef FAULT_INJECTION
    fault_hang_if_asked();
#endif
    if (line.lost_bytes) {
        status = ERROR_RX_OVERFLOW;
    } else if (line.too_long) {
        status = ERROR_LINE_TOO_LONG;
    } else {
        status = parser_parse_line(line.text, line.len, &cmd);
        if (status == STATUS_OK) {
            status = execute(&cmd);
        }
    }
    report_status(status);
    line.len = 0;
    line.too_long = 0;
    line.lost_bytes = 0;
}

/* Adds a received byte to the line; returns 1 when it ended the line (which is then answered). */
static uint8_t line_add(uint8_t byte)
{
    if (byte == '\n') {
        line_finish();
        return 1;
    }
    if (line.len < LINE_BUFFER_CHARS) {
        line.text[line.len++] = (char)byte;
    } else {
        line.too_long = 1;
    }
    return 0;
}

static void run_realtime(void)
{
    uint8_t requests = serial_take_realtime();
    if (requests & SERIAL_RT_RESET) {
        serial_flush();
        /* With interrupts off until the watchdog fires, a pulse under way would stay high (on
         * the chip 15 ms, a servo's "far beyond 180"): end it at its own edge first. */
        servo_quiesce();
        system_soft_reset();
    }
    if (requests & SERIAL_RT_STOP) {
        motion_stop(&motion);
        servos_update();
    }
    if (requests & SERIAL_RT_RESUME) {
        motion_resume(&motion);
    }
    if (requests & SERIAL_RT_STATUS) {
        report_state(&motion, check_mode);
    }
}

static void run_frames(void)
{
    uint8_t frames = servo_take_frames();
    if (frames == 0) {
        return;
    }
    if (motion_frames(&motion, &settings, frames, FRAME_MS) == MOTION_EVENT_TIMEOUT) {
        report_message_P(settings.timeout_action == TIMEOUT_ACTION_SAFE_POSE
                             ? PSTR("timeout: safe pose") : PSTR("timeout: hold"));
    }
    servos_update();
}

/* One line at most per poll: a host flooding short bad lines, each answered with a longer
 * error that waits for room in the TX ring, would otherwise keep the main loop here, with
 * '!' and the servo frames waiting behind it. The bytes left stay in the ring for the next poll. */
static void run_lines(void)
{
    uint16_t byte;
    while ((byte = serial_read()) != SERIAL_NO_DATA) {
        if (byte & SERIAL_LOST_BEFORE) {
            line.lost_bytes = 1; /* this LF ends a line that lost bytes: error:7 */
        }
        if (line_add((uint8_t)byte)) {
            return;
        }
    }
}

void protocol_init(void)
{
    if (settings_load(&settings) == SETTINGS_RESTORED) {
        report_message_P(PSTR("settings restored to defaults"));
    }
    motion_init(&motion);
    servos_update();
}

void protocol_poll(void)
{
    run_realtime();
    run_lines();
    run_frames();
}
