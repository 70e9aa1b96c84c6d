/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * fuzz.c - a seeded random and structured fuzzer of the parser, the settings and the motion
 * logic, built with the address/undefined sanitizers. Bounded by a time budget and an iteration
 * cap, reproducible from its seed: `fuzz SEED SECONDS`. Any broken invariant prints the input
 * and exits 1; a sanitizer report aborts.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "motion.h"
#include "nvm_fake.h"
#include "parser.h"
#include "codes.h"
#include "settings.h"

#define MAX_ITERATIONS 20000000UL
#define LINE_BYTES 32

static uint64_t rng_state;
/* Accepted move lines by their number of angles: the run must have covered both forms. */
static unsigned long moves_by_count[6];

static uint32_t rng_next(void)
{
    /* xorshift64*: small, fast, and reproducible on every host */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (uint32_t)((rng_state * 2685821657736338717ULL) >> 32);
}

static uint32_t rng_below(uint32_t n)
{
    return rng_next() % n;
}

static void fail(const char *what, const char *line, uint8_t len)
{
    fprintf(stderr, "fuzz: %s for line:", what);
    for (uint8_t i = 0; i < len; i++) {
        fprintf(stderr, " %02x", (unsigned char)line[i]);
    }
    fprintf(stderr, "\n");
    exit(1);
}

/* The grammar again, written differently (a table of expected separators), as an oracle for
 * the hand-written parser: 0 ok (and the angles, and their count in *count), else the code the
 * host codec gives. */
static uint8_t oracle_move(const char *line, uint8_t len, uint16_t out[5], uint8_t *count)
{
    if (len > 0 && line[len - 1] == '\r') {
        len--;
    }
    if (len > 21) {
        return ERROR_LINE_TOO_LONG;
    }
    /* The separator before each of the five fields, then the closing one. The three-angle line
     * closes where the five-angle one has its fourth ','. */
    static const char separators[] = "(,,,,)";
    uint8_t pos = 0;
    uint8_t field = 0;
    for (;;) {
        char wanted = separators[field];
        if (field == 3 && pos < len && line[pos] == ')') {
            *count = 3;
            wanted = ')';
            field = 5;
        }
        if (pos >= len || line[pos] != wanted) {
            return ERROR_BAD_SYNTAX;
        }
        pos++;
        if (field == 5) {
            break;
        }
        uint8_t digits = 0;
        uint32_t value = 0;
        while (pos < len && line[pos] >= '0' && line[pos] <= '9' && digits < 4) {
            value = value * 10 + (uint32_t)(line[pos] - '0');
            digits++;
            pos++;
        }
        if (digits == 0 || digits == 4) {
            return ERROR_BAD_SYNTAX;
        }
        if (value > 180) {
            return ERROR_ANGLE_OUT_OF_RANGE;
        }
        out[field] = (uint16_t)value;
        field++;
        if (field == 5) {
            *count = 5;
        }
    }
    return pos == len ? STATUS_OK : ERROR_BAD_SYNTAX;
}

static uint8_t random_line(char *line)
{
    static const char alphabet[] = "0123456789(),$=PCRST\r \n-+x?\x80\xff";
    uint8_t len;
    if (rng_below(4) == 0) {
        len = (uint8_t)rng_below(LINE_BYTES);
        for (uint8_t i = 0; i < len; i++) {
            line[i] = (char)rng_below(256);
        }
        return len;
    }
    /* structured: a valid-looking command, then a few mutations */
    int n;
    switch (rng_below(3)) {
    case 0: n = snprintf(line, LINE_BYTES, "$%u=%u", rng_below(60), rng_below(70000)); break;
    case 1: n = snprintf(line, LINE_BYTES, "(%u,%u,%u)", rng_below(200), rng_below(200), rng_below(1100)); break;
    default:
        n = snprintf(line, LINE_BYTES, "(%u,%u,%u,%u,%u)", rng_below(200), rng_below(200), rng_below(200),
                     rng_below(200), rng_below(1100));
        break;
    }
    len = (uint8_t)n;
    for (uint32_t m = rng_below(3); m > 0; m--) {
        uint8_t at = (uint8_t)rng_below(len + 1u);
        char c = alphabet[rng_below(sizeof(alphabet) - 1)];
        switch (rng_below(3)) {
        case 0: if (at < len) line[at] = c; break;
        case 1: if (len < LINE_BYTES) { memmove(line + at + 1, line + at, len - at); line[at] = c; len++; } break;
        default: if (at < len) { memmove(line + at, line + at + 1, len - at - 1); len--; } break;
        }
    }
    return len;
}

static void fuzz_parser_once(void)
{
    char line[LINE_BYTES];
    uint8_t len = random_line(line);
    command_t cmd;
    memset(&cmd, 0xa5, sizeof(cmd));
    uint8_t status = parser_parse_line(line, len, &cmd);
    if (status > ERROR_RX_OVERFLOW) {
        fail("unknown status", line, len);
    }
    if (len > 0 && line[0] == '$') {
        if (status == STATUS_OK && cmd.type == CMD_SET_CHANNEL && (cmd.arg[0] >= SERVO_COUNT || cmd.arg[1] > 180)) {
            fail("channel command out of range", line, len);
        }
        return;
    }
    uint16_t expected[5];
    uint8_t count = 0;
    uint8_t oracle = oracle_move(line, len, expected, &count);
    if (oracle != status) {
        fail("parser and oracle disagree", line, len);
    }
    if (status == STATUS_OK
        && (cmd.type != CMD_MOVE || cmd.count != count || memcmp(cmd.arg, expected, count * sizeof(expected[0])) != 0)) {
        fail("parsed values differ from the oracle", line, len);
    }
    if (status == STATUS_OK) {
        moves_by_count[count]++;
    }
}

static void check_settings_stored(const settings_t *s)
{
    settings_t reloaded;
    if (!settings_valid(s) || settings_load(&reloaded) != SETTINGS_LOADED
        || memcmp(&reloaded, s, sizeof(reloaded)) != 0) {
        fprintf(stderr, "fuzz: settings invalid or not stored\n");
        exit(1);
    }
}

static uint16_t random_setting_value(void)
{
    switch (rng_below(4)) {
    case 0: return (uint16_t)rng_below(65536);
    case 1: return (uint16_t)rng_below(200);
    case 2: return (uint16_t)(300 + rng_below(2500));
    default: return (uint16_t)rng_below(3);
    }
}

static void check_pulses(const motion_t *m, const settings_t *s)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        uint16_t lo = s->pulse_min_us[ch] < s->pulse_max_us[ch] ? s->pulse_min_us[ch] : s->pulse_max_us[ch];
        uint16_t hi = s->pulse_min_us[ch] ^ s->pulse_max_us[ch] ^ lo;
        uint16_t ticks = motion_pulse_ticks(m, s, ch, 2);
        if (m->pos_cdeg[ch] > 18000 || ticks < 2 * lo || ticks > 2 * hi) {
            fprintf(stderr, "fuzz: channel %u at %u cdeg gives %u ticks outside %u..%u us\n", ch,
                    m->pos_cdeg[ch], ticks, lo, hi);
            exit(1);
        }
    }
}

/* A random session: settings changes, commands, frames, EEPROM corruption and reloads. */
static void fuzz_session_once(settings_t *s, motion_t *m)
{
    switch (rng_below(6)) {
    case 0: {
        settings_t before = *s;
        uint8_t id = (uint8_t)rng_below(60);
        if (settings_set(s, id, random_setting_value()) != STATUS_OK) {
            if (memcmp(&before, s, sizeof(before)) != 0) {
                fprintf(stderr, "fuzz: rejected setting $%u changed the settings\n", id);
                exit(1);
            }
        }
        motion_apply_limits(m, s);
        check_settings_stored(s);
        break;
    }
    case 1: {
        const uint16_t deg[5] = { (uint16_t)rng_below(181), (uint16_t)rng_below(181), (uint16_t)rng_below(181),
                                  (uint16_t)rng_below(181), (uint16_t)rng_below(181) };
        motion_command_move(m, s, deg, rng_below(2) ? 3 : 5);
        break;
    }
    case 2:
        motion_command_channel(m, s, (uint8_t)rng_below(SERVO_COUNT), (uint16_t)rng_below(181));
        break;
    case 3:
        if (rng_below(2)) motion_stop(m); else motion_resume(m);
        break;
    case 4:
        if (rng_below(50) == 0) {
            nvm_fake_bytes[rng_below(48)] ^= (uint8_t)(1u << rng_below(8));
            settings_load(s);
            motion_apply_limits(m, s);
            check_settings_stored(s);
        }
        break;
    default: {
        /* frames begun since the last poll: one usually, many after a stall */
        uint8_t frames = (uint8_t)(rng_below(4) == 0 ? rng_below(256) : 1);
        uint16_t before[SERVO_COUNT];
        memcpy(before, m->pos_cdeg, sizeof(before));
        motion_frames(m, s, frames, 20);
        uint32_t bound = (uint32_t)MOTION_MAX_CATCH_UP_FRAMES * s->slew_deg_per_s * 100 * 20 / 1000;
        for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
            uint16_t moved = m->pos_cdeg[ch] > before[ch] ? m->pos_cdeg[ch] - before[ch] : before[ch] - m->pos_cdeg[ch];
            if (moved > bound) {
                fprintf(stderr, "fuzz: %u frames moved channel %u by %u cdeg, bound %u\n", frames, ch, moved,
                        (unsigned)bound);
                exit(1);
            }
        }
        break;
    }
    }
    check_pulses(m, s);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: fuzz SEED SECONDS\n");
        return 2;
    }
    rng_state = strtoull(argv[1], NULL, 10) | 1;
    double seconds = atof(argv[2]);
    settings_t s;
    motion_t m;
    nvm_fake_erase();
    settings_load(&s);
    motion_init(&m);
    clock_t start = clock();
    unsigned long i;
    for (i = 0; i < MAX_ITERATIONS; i++) {
        fuzz_parser_once();
        fuzz_session_once(&s, &m);
        if ((i & 0x3ff) == 0 && (double)(clock() - start) / CLOCKS_PER_SEC >= seconds) {
            break;
        }
    }
    if (moves_by_count[3] == 0 || moves_by_count[5] == 0) {
        fprintf(stderr, "fuzz: too short to accept both move forms (%lu three-angle, %lu five-angle)\n",
                moves_by_count[3], moves_by_count[5]);
        return 1;
    }
    printf("fuzz: seed %s, %lu iterations in %.1f s, no failure (%lu three-angle and %lu five-angle moves)\n",
           argv[1], i, (double)(clock() - start) / CLOCKS_PER_SEC, moves_by_count[3], moves_by_count[5]);
    return 0;
}
