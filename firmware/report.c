/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report.c - see report.h. */
#include "report.h"

#include <avr/pgmspace.h>

#include "config.h"
#include "codes.h"
#include "serial.h"

void report_status(uint8_t status)
{
    if (status == STATUS_OK) {
        serial_write_text_P(PSTR("ok\n"));
        return;
    }
    serial_write_text_P(PSTR("error:"));
    serial_write_uint(status);
    serial_write('\n');
}

void report_banner(reset_cause_t cause)
{
    serial_write_text_P(PSTR("glovearm " FIRMWARE_VERSION " reset:"));
    serial_write_text_P(system_reset_cause_name(cause));
    serial_write('\n');
}

void report_message_P(const char *text)
{
    serial_write_text_P(PSTR("[MSG:"));
    serial_write_text_P(text);
    serial_write_text_P(PSTR("]\n"));
}

static const char *state_name(motion_state_t state)
{
    switch (state) {
    case MOTION_OFF: return PSTR("off");
    case MOTION_RUN: return PSTR("run");
    case MOTION_TIMEOUT: return PSTR("timeout");
    default: return PSTR("stop"); /* MOTION_STOPPED, MOTION_OFF_STOPPED */
    }
}

void report_state(const motion_t *m, uint8_t check_mode)
{
    serial_write('<');
    serial_write_text_P(state_name(m->state));
    serial_write_text_P(PSTR("|A:"));
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        if (ch > 0) {
            serial_write(',');
        }
        serial_write_uint((uint16_t)((m->pos_cdeg[ch] + 50) / 100));
    }
    serial_write_text_P(PSTR("|C:"));
    serial_write(check_mode ? '1' : '0');
    serial_write_text_P(PSTR(">\n"));
}

void report_settings(const settings_t *s)
{
    uint8_t count;
    const uint8_t *ids = settings_ids(&count);
    for (uint8_t i = 0; i < count; i++) {
        uint16_t value = 0;
        settings_get(s, ids[i], &value);
        serial_write('$');
        serial_write_uint(ids[i]);
        serial_write('=');
        serial_write_uint(value);
        serial_write('\n');
    }
}

void report_help(void)
{
    serial_write_text_P(PSTR("[HLP:(x,y,z) (x,y,z,w,g) $$ $N=V $C $Pc=deg $RST ? ! ~ ^X]\n"));
}
