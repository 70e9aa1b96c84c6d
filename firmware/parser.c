/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * parser.c - the line grammar of docs/protocol.md, hand-written so that it is small and exactly
 * equal to the host codec.
 */
#include "parser.h"

#include "config.h"
#include "defaults.h"
#include "codes.h"

#define ANGLE_MAX_DIGITS 3
#define VALUE_MAX_DIGITS 5

typedef struct {
    const char *text;
    uint8_t pos;
    uint8_t end;
} cursor_t;

static uint8_t cursor_expect(cursor_t *cur, char wanted)
{
    if (cur->pos >= cur->end || cur->text[cur->pos] != wanted) {
        return ERROR_BAD_SYNTAX;
    }
    cur->pos++;
    return STATUS_OK;
}

static uint8_t is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* Reads 1..max_digits digits. More digits than that is a syntax error, as in the host codec. */
static uint8_t cursor_number(cursor_t *cur, uint8_t max_digits, uint32_t *value)
{
    uint8_t start = cur->pos;
    uint32_t v = 0;
    while (cur->pos < cur->end && cur->pos - start <= max_digits && is_digit(cur->text[cur->pos])) {
        v = v * 10 + (uint8_t)(cur->text[cur->pos] - '0');
        cur->pos++;
    }
    uint8_t digits = cur->pos - start;
    if (digits == 0 || digits > max_digits) {
        return ERROR_BAD_SYNTAX;
    }
    *value = v;
    return STATUS_OK;
}

static uint8_t cursor_angle(cursor_t *cur, uint16_t *deg)
{
    uint32_t v;
    uint8_t status = cursor_number(cur, ANGLE_MAX_DIGITS, &v);
    if (status != STATUS_OK) {
        return status;
    }
    if (v > LIMIT_ANGLE_MAX_DEG) {
        return ERROR_ANGLE_OUT_OF_RANGE;
    }
    *deg = (uint16_t)v;
    return STATUS_OK;
}

static uint8_t cursor_at_end(const cursor_t *cur)
{
    return cur->pos == cur->end ? STATUS_OK : ERROR_BAD_SYNTAX;
}

/* (x,y,z) or (x,y,z,w,g); the first failing element decides the code, left to right, like the
 * host codec: a ',' after z asks for w and g, anything else there must be the ')'. */
static uint8_t parse_move(cursor_t *cur, command_t *out)
{
    uint8_t s;
    if ((s = cursor_expect(cur, '(')) || (s = cursor_angle(cur, &out->arg[0]))
        || (s = cursor_expect(cur, ',')) || (s = cursor_angle(cur, &out->arg[1]))
        || (s = cursor_expect(cur, ',')) || (s = cursor_angle(cur, &out->arg[2]))) {
        return s;
    }
    out->count = MOVE_ANGLES_PAPER;
    if (cur->pos < cur->end && cur->text[cur->pos] == ',') {
        cur->pos++;
        if ((s = cursor_angle(cur, &out->arg[3])) || (s = cursor_expect(cur, ','))
            || (s = cursor_angle(cur, &out->arg[4]))) {
            return s;
        }
        out->count = MOVE_ANGLES_ALL;
    }
    if ((s = cursor_expect(cur, ')')) || (s = cursor_at_end(cur))) {
        return s;
    }
    out->type = CMD_MOVE;
    return STATUS_OK;
}

/* $N=V */
static uint8_t parse_setting(cursor_t *cur, command_t *out)
{
    uint32_t id;
    uint32_t value;
    uint8_t s;
    if ((s = cursor_number(cur, 2, &id)) || (s = cursor_expect(cur, '='))
        || (s = cursor_number(cur, VALUE_MAX_DIGITS, &value)) || (s = cursor_at_end(cur))) {
        return s;
    }
    if (value > UINT16_MAX) {
        return ERROR_BAD_SETTING_VALUE;
    }
    out->type = CMD_SET_SETTING;
    out->arg[0] = (uint16_t)id;
    out->arg[1] = (uint16_t)value;
    return STATUS_OK;
}

/* $Pc=deg; as $N=V, the whole grammar first, then the angle, then the channel, so that
 * "$P9=181x" is error:1 (docs/protocol.md, "Order of the checks"). */
static uint8_t parse_channel(cursor_t *cur, command_t *out)
{
    uint32_t channel;
    uint32_t deg;
    uint8_t s;
    if ((s = cursor_number(cur, 1, &channel)) || (s = cursor_expect(cur, '='))
        || (s = cursor_number(cur, ANGLE_MAX_DIGITS, &deg)) || (s = cursor_at_end(cur))) {
        return s;
    }
    if (deg > LIMIT_ANGLE_MAX_DEG) {
        return ERROR_ANGLE_OUT_OF_RANGE;
    }
    if (channel >= SERVO_COUNT) {
        return ERROR_UNKNOWN_COMMAND;
    }
    out->type = CMD_SET_CHANNEL;
    out->arg[0] = (uint16_t)channel;
    out->arg[1] = (uint16_t)deg;
    return STATUS_OK;
}

static uint8_t matches_word(const cursor_t *cur, const char *word)
{
    uint8_t i = cur->pos;
    while (*word != '\0') {
        if (i >= cur->end || cur->text[i] != *word) {
            return 0;
        }
        i++;
        word++;
    }
    return i == cur->end;
}

static uint8_t parse_system(cursor_t *cur, command_t *out)
{
    cur->pos++; /* the '$' */
    if (cur->pos == cur->end) {
        out->type = CMD_HELP;
        return STATUS_OK;
    }
    char c = cur->text[cur->pos];
    if (is_digit(c)) {
        return parse_setting(cur, out);
    }
    if (matches_word(cur, "$")) {
        out->type = CMD_LIST_SETTINGS;
        return STATUS_OK;
    }
    if (matches_word(cur, "C")) {
        out->type = CMD_TOGGLE_CHECK;
        return STATUS_OK;
    }
    if (matches_word(cur, "RST")) {
        out->type = CMD_RESTORE;
        return STATUS_OK;
    }
    if (c == 'P') {
        cur->pos++;
        return parse_channel(cur, out);
    }
    return ERROR_UNKNOWN_COMMAND;
}

uint8_t parser_parse_line(const char *line, uint8_t len, command_t *out)
{
    if (len > 0 && line[len - 1] == '\r') {
        len--;
    }
    if (len > LINE_MAX_CHARS) {
        return ERROR_LINE_TOO_LONG;
    }
    cursor_t cur = { line, 0, len };
    if (len > 0 && line[0] == '$') {
        return parse_system(&cur, out);
    }
    return parse_move(&cur, out);
}
