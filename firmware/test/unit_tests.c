/*
 * unit_tests.c - host tests of the firmware's pure logic (parser, settings, motion), built with
 * gcc and the address/undefined sanitizers by `make test`. Exit status 0 only when all pass.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "motion.h"
#include "nvm_fake.h"
#include "parser.h"
#include "codes.h"
#include "serial.h"
#include "serial_rx.h"
#include "settings.h"

static int failures;
static int checks;

#define CHECK_EQ(actual, expected)                                                                 \
    do {                                                                                           \
        long a_ = (long)(actual), e_ = (long)(expected);                                           \
        checks++;                                                                                  \
        if (a_ != e_) {                                                                            \
            failures++;                                                                            \
            fprintf(stderr, "%s:%d: %s = %ld, expected %ld\n", __FILE__, __LINE__, #actual, a_, e_); \
        }                                                                                          \
    } while (0)

static uint8_t parse(const char *text, command_t *cmd)
{
    return parser_parse_line(text, (uint8_t)strlen(text), cmd);
}

static void test_parser_accepts_moves(void)
{
    command_t cmd;
    CHECK_EQ(parse("(90,45,180)", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_MOVE);
    CHECK_EQ(cmd.arg[0], 90);
    CHECK_EQ(cmd.arg[1], 45);
    CHECK_EQ(cmd.arg[2], 180);
    CHECK_EQ(parse("(0,0,0)\r", &cmd), STATUS_OK);
    CHECK_EQ(parse("(180,180,180)", &cmd), STATUS_OK);
    CHECK_EQ(parse("(180,180,180)\r", &cmd), STATUS_OK);
    CHECK_EQ(parse("(007,010,000)", &cmd), STATUS_OK);
    CHECK_EQ(cmd.arg[0], 7);
    CHECK_EQ(cmd.count, 3);
}

static void test_parser_accepts_five_angle_moves(void)
{
    command_t cmd;
    CHECK_EQ(parse("(90,45,180,10,170)", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_MOVE);
    CHECK_EQ(cmd.count, 5);
    CHECK_EQ(cmd.arg[0], 90);
    CHECK_EQ(cmd.arg[1], 45);
    CHECK_EQ(cmd.arg[2], 180);
    CHECK_EQ(cmd.arg[3], 10);
    CHECK_EQ(cmd.arg[4], 170);
    CHECK_EQ(parse("(180,180,180,180,180)", &cmd), STATUS_OK);
    CHECK_EQ(parse("(180,180,180,180,180)\r", &cmd), STATUS_OK);
    CHECK_EQ(parse("(0,0,0,000,007)", &cmd), STATUS_OK);
    CHECK_EQ(cmd.arg[4], 7);
    CHECK_EQ(parse("(1,2,3,4)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,4,)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,,5)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,4,5", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,4,5,6)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,4,5))", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,4;5)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,1000,5)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3,181,5)", &cmd), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(parse("(1,2,3,4,999)", &cmd), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(parse("(1,2,3,181,x)", &cmd), ERROR_ANGLE_OUT_OF_RANGE); /* left to right */
    CHECK_EQ(parse("(1,2,3,x,181)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(180,180,180,180,180)x", &cmd), ERROR_LINE_TOO_LONG);
    CHECK_EQ(parse("(180,180,180,180,1800)", &cmd), ERROR_LINE_TOO_LONG);
}

/* The parser reads len bytes and never the one after them: the receive buffer holds whatever the
 * previous line left there, so every proper prefix of a good line, cut out of the whole line, is
 * still refused as the host codec refuses it. */
static void test_parser_reads_only_its_length(void)
{
    command_t cmd;
    static const char *const lines[] = { "(90,45,180)", "(1,2,3,4,5)" };
    for (unsigned i = 0; i < sizeof(lines) / sizeof(lines[0]); i++) {
        uint8_t full = (uint8_t)strlen(lines[i]);
        for (uint8_t len = 0; len < full; len++) {
            CHECK_EQ(parser_parse_line(lines[i], len, &cmd), ERROR_BAD_SYNTAX);
            /* In a buffer of exactly len bytes the sanitizer catches a read one byte past it. */
            char *exact = malloc(len > 0 ? len : 1);
            memcpy(exact, lines[i], len);
            CHECK_EQ(parser_parse_line(exact, len, &cmd), ERROR_BAD_SYNTAX);
            free(exact);
        }
        CHECK_EQ(parser_parse_line(lines[i], full, &cmd), STATUS_OK);
    }
}

static void test_parser_rejects_like_the_host_codec(void)
{
    command_t cmd;
    CHECK_EQ(parse("", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("\r", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("\r\r", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3))", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("( 1,2,3)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(-1,2,3)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(+1,2,3)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1234,2,3)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3)\r\r", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(181,2,3)", &cmd), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(parse("(1,999,3)", &cmd), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(parse("(1,999,x)", &cmd), ERROR_ANGLE_OUT_OF_RANGE); /* left to right */
    CHECK_EQ(parse("(1,x,999)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(180,180,180)x", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("(1,2,3)               ", &cmd), ERROR_LINE_TOO_LONG); /* 22 characters */
    CHECK_EQ(parse("(1,2,3)              ", &cmd), ERROR_BAD_SYNTAX);     /* 21 */
    const char nul_line[] = { '(', '1', ',', 0, ',', '3', ')' };
    CHECK_EQ(parser_parse_line(nul_line, sizeof(nul_line), &cmd), ERROR_BAD_SYNTAX);
}

static void test_parser_system_commands(void)
{
    command_t cmd;
    CHECK_EQ(parse("$", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_HELP);
    CHECK_EQ(parse("$$", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_LIST_SETTINGS);
    CHECK_EQ(parse("$C", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_TOGGLE_CHECK);
    CHECK_EQ(parse("$RST\r", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_RESTORE);
    CHECK_EQ(parse("$21=2400", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_SET_SETTING);
    CHECK_EQ(cmd.arg[0], 21);
    CHECK_EQ(cmd.arg[1], 2400);
    CHECK_EQ(parse("$0=65535", &cmd), STATUS_OK);
    CHECK_EQ(parse("$0=65536", &cmd), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(parse("$0=123456", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$123=1", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$1=", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$1", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$P4=30", &cmd), STATUS_OK);
    CHECK_EQ(cmd.type, CMD_SET_CHANNEL);
    CHECK_EQ(cmd.arg[0], 4);
    CHECK_EQ(cmd.arg[1], 30);
    CHECK_EQ(parse("$P5=30", &cmd), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(parse("$P4=180", &cmd), STATUS_OK); /* the range ends at 180 inclusive, as for moves */
    CHECK_EQ(cmd.arg[1], 180);
    CHECK_EQ(parse("$P4=181", &cmd), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(parse("$P9=181", &cmd), ERROR_ANGLE_OUT_OF_RANGE); /* the angle before the channel */
    CHECK_EQ(parse("$P9=181x", &cmd), ERROR_BAD_SYNTAX);        /* the grammar before the angle */
    CHECK_EQ(parse("$P4=181)", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$P10=1", &cmd), ERROR_BAD_SYNTAX);
    CHECK_EQ(parse("$X", &cmd), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(parse("$CC", &cmd), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(parse("$RS", &cmd), ERROR_UNKNOWN_COMMAND);
}

static void fresh_settings(settings_t *s)
{
    nvm_fake_erase();
    CHECK_EQ(settings_load(s), SETTINGS_RESTORED);
}

static void test_settings_defaults_and_persistence(void)
{
    settings_t s;
    fresh_settings(&s);
    CHECK_EQ(settings_valid(&s), 1);
    CHECK_EQ(s.pulse_min_us[0], 544);
    CHECK_EQ(s.pulse_max_us[4], 2400);
    CHECK_EQ(s.timeout_ms, 1000);
    CHECK_EQ(settings_set(&s, 21, 2300), STATUS_OK);
    CHECK_EQ(settings_set(&s, 0, 250), STATUS_OK);
    settings_t reloaded;
    CHECK_EQ(settings_load(&reloaded), SETTINGS_LOADED);
    CHECK_EQ(reloaded.pulse_max_us[1], 2300);
    CHECK_EQ(reloaded.timeout_ms, 250);
    unsigned long writes = nvm_fake_writes;
    CHECK_EQ(settings_set(&s, 0, 250), STATUS_OK);
    CHECK_EQ(nvm_fake_writes, writes); /* unchanged value: no EEPROM wear */
}

static void test_settings_reject_and_keep(void)
{
    settings_t s;
    fresh_settings(&s);
    settings_t before = s;
    CHECK_EQ(settings_set(&s, 99, 1), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(settings_set(&s, 15, 1000), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(settings_set(&s, 3, 1), ERROR_UNKNOWN_COMMAND);
    CHECK_EQ(settings_set(&s, 10, 399), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 20, 2601), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 10, 2350), ERROR_BAD_SETTING_VALUE); /* span under 100 us */
    CHECK_EQ(settings_set(&s, 0, 99), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 0, 60001), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 1, 2), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 2, 0), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 40, 181), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 40, 89), ERROR_BAD_SETTING_VALUE); /* below the safe angle 90 */
    CHECK_EQ(settings_set(&s, 30, 300), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(settings_set(&s, 50, 181), ERROR_BAD_SETTING_VALUE);
    CHECK_EQ(memcmp(&s, &before, sizeof(s)), 0);
    CHECK_EQ(settings_set(&s, 10, 2400), ERROR_BAD_SETTING_VALUE); /* equal ends: no span */
    CHECK_EQ(settings_set(&s, 10, 2500), STATUS_OK);               /* reversed direction */
    CHECK_EQ(settings_set(&s, 0, 0), STATUS_OK);                   /* timeout off */
}

static void test_settings_corrupt_eeprom_restores_defaults(void)
{
    settings_t s;
    fresh_settings(&s);
    CHECK_EQ(settings_set(&s, 2, 90), STATUS_OK);
    nvm_fake_bytes[5] ^= 0x10;
    CHECK_EQ(settings_load(&s), SETTINGS_RESTORED);
    CHECK_EQ(s.slew_deg_per_s, 180);
    nvm_fake_bytes[0] = 0x77; /* another layout version */
    CHECK_EQ(settings_load(&s), SETTINGS_RESTORED);
    CHECK_EQ(settings_load(&s), SETTINGS_LOADED);
}

static void test_motion_power_up_and_slew(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    CHECK_EQ(motion_pulses_on(&m), 0);
    CHECK_EQ(motion_step(&m, &s, 20), MOTION_EVENT_NONE);
    CHECK_EQ(motion_pulses_on(&m), 0);
    const uint16_t first[3] = { 0, 180, 45 };
    CHECK_EQ(motion_command_move(&m, &s, first, 3), STATUS_OK);
    CHECK_EQ(motion_pulses_on(&m), 1);
    CHECK_EQ(m.pos_cdeg[0], 0); /* no slew from an unknown position: straight to the first pose */
    CHECK_EQ(m.pos_cdeg[4], 9000);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 0, 2), 1088);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 1, 2), 4800);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 2, 2), 2016); /* 544 + 1856/4 = 1008 us */
    const uint16_t next[3] = { 180, 180, 45 };
    CHECK_EQ(motion_command_move(&m, &s, next, 3), STATUS_OK);
    motion_step(&m, &s, 20);
    CHECK_EQ(m.pos_cdeg[0], 360); /* 180 deg/s for 20 ms */
    for (int i = 0; i < 49; i++) {
        motion_step(&m, &s, 20);
    }
    CHECK_EQ(m.pos_cdeg[0], 18000);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 0, 2), 4800);
}

/* The five-angle line sets the wrist and the claw too, under the same slew limit; a three-angle
 * line after it leaves them where they are. */
static void test_motion_five_angle_move(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    const uint16_t first[5] = { 10, 20, 30, 0, 180 };
    CHECK_EQ(motion_command_move(&m, &s, first, 5), STATUS_OK);
    CHECK_EQ(m.pos_cdeg[3], 0); /* the first command: straight there, wrist and claw too */
    CHECK_EQ(m.pos_cdeg[4], 18000);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 3, 2), 1088);
    CHECK_EQ(motion_pulse_ticks(&m, &s, 4, 2), 4800);
    const uint16_t next[5] = { 10, 20, 30, 180, 0 };
    CHECK_EQ(motion_command_move(&m, &s, next, 5), STATUS_OK);
    motion_step(&m, &s, 20);
    CHECK_EQ(m.pos_cdeg[3], 360); /* 180 deg/s for 20 ms, as every channel */
    CHECK_EQ(m.pos_cdeg[4], 18000 - 360);
    const uint16_t paper[3] = { 90, 90, 90 };
    CHECK_EQ(motion_command_move(&m, &s, paper, 3), STATUS_OK);
    CHECK_EQ(m.target_cdeg[3], 18000); /* untouched by (x,y,z) */
    CHECK_EQ(m.target_cdeg[4], 0);
    CHECK_EQ(m.target_cdeg[0], 9000);
    /* A wrist or claw angle outside its limits refuses the whole line. */
    CHECK_EQ(settings_set(&s, 44, 100), STATUS_OK);
    const uint16_t wide[5] = { 1, 2, 3, 4, 101 };
    CHECK_EQ(motion_command_move(&m, &s, wide, 5), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(motion_check_move(&m, &s, wide, 5), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(m.target_cdeg[0], 9000);
    CHECK_EQ(motion_check_move(&m, &s, wide, 3), STATUS_OK); /* the same x,y,z alone is fine */
}

static void test_motion_limits_and_stop(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    CHECK_EQ(settings_set(&s, 30, 20), STATUS_OK);
    const uint16_t low[3] = { 10, 90, 90 };
    CHECK_EQ(motion_command_move(&m, &s, low, 3), ERROR_ANGLE_OUT_OF_RANGE);
    CHECK_EQ(motion_pulses_on(&m), 0);
    const uint16_t ok[3] = { 30, 90, 90 };
    CHECK_EQ(motion_command_move(&m, &s, ok, 3), STATUS_OK);
    CHECK_EQ(motion_command_channel(&m, &s, 4, 10), STATUS_OK);
    motion_step(&m, &s, 20);
    motion_stop(&m);
    CHECK_EQ(m.state, MOTION_STOPPED);
    CHECK_EQ(motion_command_move(&m, &s, ok, 3), ERROR_STOPPED);
    uint16_t frozen = m.pos_cdeg[4];
    motion_step(&m, &s, 20);
    CHECK_EQ(m.pos_cdeg[4], frozen);
    motion_resume(&m);
    CHECK_EQ(motion_command_move(&m, &s, ok, 3), STATUS_OK);
    CHECK_EQ(settings_set(&s, 30, 40), STATUS_OK);
    motion_apply_limits(&m, &s);
    CHECK_EQ(m.target_cdeg[0], 4000);
}

/* A stop before the first command holds until the resume byte, and starts no pulses. */
static void test_motion_stop_before_the_first_command(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    motion_stop(&m);
    CHECK_EQ(m.state, MOTION_OFF_STOPPED); /* reported as "stop" */
    CHECK_EQ(motion_pulses_on(&m), 0);
    const uint16_t pose[3] = { 10, 20, 30 };
    CHECK_EQ(motion_command_move(&m, &s, pose, 3), ERROR_STOPPED);
    CHECK_EQ(motion_check_move(&m, &s, pose, 3), ERROR_STOPPED);
    CHECK_EQ(motion_command_channel(&m, &s, 4, 30), ERROR_STOPPED);
    CHECK_EQ(motion_step(&m, &s, 20), MOTION_EVENT_NONE);
    motion_stop(&m);
    CHECK_EQ(motion_pulses_on(&m), 0); /* still no pulses from position 0 */
    CHECK_EQ(m.pos_cdeg[0], 0);
    motion_resume(&m);
    CHECK_EQ(m.state, MOTION_OFF);
    CHECK_EQ(motion_pulses_on(&m), 0);
    CHECK_EQ(motion_command_move(&m, &s, pose, 3), STATUS_OK);
    CHECK_EQ(m.pos_cdeg[0], 1000); /* still the first command: applied directly, no slew */
    CHECK_EQ(m.pos_cdeg[4], 9000);
}

/* A main loop that stalled for 8 frames (a $$ listing into the TX ring, EEPROM writes) gets all
 * of them at once: the servo moves by at most two frames of slew, never the 8 x 3.6 degrees. */
static void test_motion_stall_moves_at_most_two_frames(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    const uint16_t start[3] = { 0, 90, 90 };
    CHECK_EQ(motion_command_move(&m, &s, start, 3), STATUS_OK);
    const uint16_t far[3] = { 180, 90, 90 };
    CHECK_EQ(motion_command_move(&m, &s, far, 3), STATUS_OK);
    CHECK_EQ(motion_frames(&m, &s, 8, 20), MOTION_EVENT_NONE);
    CHECK_EQ(m.pos_cdeg[0], 2 * 360); /* 7.2 degrees, not 28.8 */
    CHECK_EQ(motion_frames(&m, &s, 255, 20), MOTION_EVENT_TIMEOUT); /* a 5 s stall */
    CHECK_EQ(m.pos_cdeg[0], 4 * 360);
    CHECK_EQ(motion_frames(&m, &s, 1, 20), MOTION_EVENT_NONE);
    CHECK_EQ(m.pos_cdeg[0], 5 * 360);
    CHECK_EQ(motion_frames(&m, &s, 0, 20), MOTION_EVENT_NONE);
    CHECK_EQ(m.pos_cdeg[0], 5 * 360);
    /* The command timeout still counts every frame: 1000 ms in one call fires it. */
    CHECK_EQ(motion_command_move(&m, &s, far, 3), STATUS_OK);
    CHECK_EQ(motion_frames(&m, &s, 49, 20), MOTION_EVENT_NONE);
    CHECK_EQ(motion_frames(&m, &s, 1, 20), MOTION_EVENT_TIMEOUT);
    CHECK_EQ(m.state, MOTION_TIMEOUT);
    motion_init(&m);
    CHECK_EQ(motion_frames(&m, &s, 8, 20), MOTION_EVENT_NONE); /* off: nothing */
    CHECK_EQ(motion_pulses_on(&m), 0);
}

static void test_motion_timeout(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    const uint16_t pose[3] = { 10, 20, 30 };
    CHECK_EQ(motion_command_move(&m, &s, pose, 3), STATUS_OK);
    int frames = 0;
    while (motion_step(&m, &s, 20) == MOTION_EVENT_NONE && frames < 1000) {
        frames++;
    }
    CHECK_EQ(frames, 49); /* fires on the 50th frame: 1000 ms */
    CHECK_EQ(m.state, MOTION_TIMEOUT);
    CHECK_EQ(m.target_cdeg[0], 9000);
    CHECK_EQ(motion_step(&m, &s, 20), MOTION_EVENT_NONE); /* reported once */
    CHECK_EQ(motion_command_move(&m, &s, pose, 3), STATUS_OK);
    CHECK_EQ(m.state, MOTION_RUN);
    CHECK_EQ(settings_set(&s, 1, TIMEOUT_ACTION_HOLD), STATUS_OK);
    for (int i = 0; i < 50; i++) {
        motion_step(&m, &s, 20);
    }
    CHECK_EQ(m.state, MOTION_TIMEOUT);
    CHECK_EQ(m.target_cdeg[0], 1000); /* held */
}

/* Real-time bytes that arrive within one main-loop pass, then run as protocol.c's run_realtime
 * runs them: stop first, then resume. Returns the motion state afterwards. */
static motion_state_t realtime_pass(motion_t *m, const char *bytes)
{
    uint8_t pending = 0;
    for (const char *b = bytes; *b != '\0'; b++) {
        uint8_t rt = serial_rx_realtime(pending, (uint8_t)*b);
        CHECK_EQ(rt != 0, 1);
        pending = rt;
    }
    if (pending & SERIAL_RT_STOP) {
        motion_stop(m);
    }
    if (pending & SERIAL_RT_RESUME) {
        motion_resume(m);
    }
    return m->state;
}

static void test_realtime_bytes_keep_their_order(void)
{
    settings_t s;
    motion_t m;
    fresh_settings(&s);
    motion_init(&m);
    const uint16_t pose[3] = { 10, 20, 30 };
    CHECK_EQ(motion_command_move(&m, &s, pose, 3), STATUS_OK);
    CHECK_EQ(realtime_pass(&m, "~!"), MOTION_STOPPED); /* the stop came last: stays stopped */
    CHECK_EQ(realtime_pass(&m, "!~"), MOTION_RUN);     /* stop, then resume */
    CHECK_EQ(realtime_pass(&m, "!~!"), MOTION_STOPPED);
    CHECK_EQ(realtime_pass(&m, "~!~"), MOTION_RUN);
    CHECK_EQ(realtime_pass(&m, "!?"), MOTION_STOPPED);
    CHECK_EQ(serial_rx_realtime(SERIAL_RT_RESUME, '?'), SERIAL_RT_RESUME | SERIAL_RT_STATUS);
    CHECK_EQ(serial_rx_realtime(SERIAL_RT_STATUS | SERIAL_RT_RESUME, '!'), SERIAL_RT_STATUS | SERIAL_RT_STOP);
    CHECK_EQ(serial_rx_realtime(0, 0x18), SERIAL_RT_RESET);
    CHECK_EQ(serial_rx_realtime(SERIAL_RT_STOP, 'x'), 0); /* not a real-time byte */
}

static void rx_put_text(serial_rx_ring_t *r, const char *text)
{
    while (*text != '\0') {
        serial_rx_put(r, (uint8_t)*text++);
    }
}

/* Overrunning the receive ring loses bytes, never an LF: each line sent still ends once. */
static void test_rx_overflow_keeps_one_reply_per_line(void)
{
    static serial_rx_ring_t r;
    memset(&r, 0, sizeof(r));
    for (int i = 0; i < 9; i++) {
        rx_put_text(&r, "(100,100,100)\n"); /* 9 x 14 = 126 bytes: the ring holds 127 */
    }
    for (int i = 0; i < 3; i++) {
        rx_put_text(&r, "(100,100,100)\n"); /* the ring is full: all but one byte dropped */
    }
    CHECK_EQ(serial_rx_has_data(&r), 1);
    int lines = 0, lost = 0, bytes = 0;
    uint16_t v;
    while ((v = serial_rx_get(&r)) != SERIAL_NO_DATA) {
        bytes++;
        if ((v & 0xff) == '\n') {
            lines++;
            lost += (v & SERIAL_LOST_BEFORE) != 0;
        }
    }
    CHECK_EQ(lines, 12); /* 9 ok, 3 error:7 */
    CHECK_EQ(lost, 3);
    CHECK_EQ(bytes, 127 + 3);
    CHECK_EQ(serial_rx_has_data(&r), 0);
    rx_put_text(&r, "(1,2,3)\n"); /* back to normal */
    CHECK_EQ(serial_rx_has_data(&r), 1); /* bytes waiting and no line lost: there is data */
    int again = 0;
    while ((v = serial_rx_get(&r)) != SERIAL_NO_DATA) {
        CHECK_EQ(v & SERIAL_LOST_BEFORE, 0);
        again++;
    }
    CHECK_EQ(again, 8);
}

/* A host far ahead of the reader, at random: every line sent gets exactly one LF, in order, and a
 * line without the lost mark arrives whole. */
static void test_rx_random_overruns_keep_lines_in_step(void)
{
    static serial_rx_ring_t r;
    memset(&r, 0, sizeof(r));
    static const char *const texts[] = { "(1,2,3)\n", "(180,180,180)\n", "$$\n", "\n", "(90,9,0)\r\n" };
    uint32_t seed = 12345;
    uint32_t sent = 0, answered = 0, mismatched = 0, lost = 0;
    char got[32];
    uint8_t got_len = 0;
    uint32_t queue[4096]; /* which text each sent line was */
    for (int step = 0; step < 200000; step++) {
        seed = seed * 1103515245u + 12345u;
        uint32_t pick = (seed >> 16) % 16;
        if (pick < 5 && sent - answered < 4096) {
            rx_put_text(&r, texts[pick]);
            queue[sent++ % 4096] = pick;
        } else if (pick < 12) {
            uint16_t v = serial_rx_get(&r);
            if (v == SERIAL_NO_DATA) {
                continue;
            }
            if ((v & 0xff) != '\n') {
                if (got_len < sizeof(got) - 1) {
                    got[got_len++] = (char)v;
                }
                continue;
            }
            const char *expected = texts[queue[answered++ % 4096]];
            if (v & SERIAL_LOST_BEFORE) {
                lost++;
            } else if (got_len != strlen(expected) - 1 || memcmp(got, expected, got_len) != 0) {
                mismatched++;
            }
            got_len = 0;
        }
    }
    uint16_t v;
    while ((v = serial_rx_get(&r)) != SERIAL_NO_DATA) {
        answered += (v & 0xff) == '\n';
    }
    CHECK_EQ(answered, sent);
    CHECK_EQ(mismatched, 0);
    CHECK_EQ(lost > 0, 1); /* the scenario did overrun */
    CHECK_EQ(lost < sent, 1);
}

int main(void)
{
    test_parser_accepts_moves();
    test_parser_accepts_five_angle_moves();
    test_parser_reads_only_its_length();
    test_parser_rejects_like_the_host_codec();
    test_parser_system_commands();
    test_settings_defaults_and_persistence();
    test_settings_reject_and_keep();
    test_settings_corrupt_eeprom_restores_defaults();
    test_motion_power_up_and_slew();
    test_motion_five_angle_move();
    test_motion_limits_and_stop();
    test_motion_stop_before_the_first_command();
    test_motion_stall_moves_at_most_two_frames();
    test_motion_timeout();
    test_realtime_bytes_keep_their_order();
    test_rx_overflow_keeps_one_reply_per_line();
    test_rx_random_overruns_keep_lines_in_step();
    printf("unit tests: %d checks, %d failed\n", checks, failures);
    return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
