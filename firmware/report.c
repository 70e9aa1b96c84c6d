/* report.c - see report.h. */
#include "report.h"

#include "config.h"
#include "protocol.h"
#include "serial.h"

void report_status(uint8_t status)
{
    if (status == STATUS_OK) {
        serial_write_text("ok\n");
        return;
    }
    serial_write_text("error:");
    serial_write_uint(status);
    serial_write('\n');
}

void report_banner(reset_cause_t cause)
{
    serial_write_text("glovearm " FIRMWARE_VERSION " reset:");
    serial_write_text(system_reset_cause_name(cause));
    serial_write('\n');
}

void report_message(const char *text)
{
    serial_write_text("[MSG:");
    serial_write_text(text);
    serial_write_text("]\n");
}

static const char *state_name(motion_state_t state)
{
    switch (state) {
    case MOTION_OFF: return "off";
    case MOTION_RUN: return "run";
    case MOTION_TIMEOUT: return "timeout";
    default: return "stop";
    }
}

void report_state(const motion_t *m, uint8_t check_mode)
{
    serial_write('<');
    serial_write_text(state_name(m->state));
    serial_write_text("|A:");
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        if (ch > 0) {
            serial_write(',');
        }
        serial_write_uint((uint16_t)((m->pos_cdeg[ch] + 50) / 100));
    }
    serial_write_text("|C:");
    serial_write(check_mode ? '1' : '0');
    serial_write_text(">\n");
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
    serial_write_text("[HLP:(x,y,z) $$ $N=V $C $Pc=deg $RST ? ! ~ ^X]\n");
}
