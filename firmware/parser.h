/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * parser.h - turns one received line into a command. Pure logic: no I/O, compiled for the AVR and
 * for host tests. For every line that does not start with '$' the verdict equals that of the
 * host's org.glovearm.protocol.ArmCommandCodec.parse (same codes, same accepted lines).
 */
#ifndef PARSER_H
#define PARSER_H

#include <stdint.h>

typedef enum {
    CMD_MOVE,          /* (x,y,z): base, shoulder, elbow; (x,y,z,w,g): and wrist, claw */
    CMD_HELP,          /* $ */
    CMD_LIST_SETTINGS, /* $$ */
    CMD_SET_SETTING,   /* $N=V */
    CMD_TOGGLE_CHECK,  /* $C */
    CMD_SET_CHANNEL,   /* $Pc=deg: one channel, e.g. the wrist or the claw */
    CMD_RESTORE,       /* $RST: factory settings */
} command_type_t;

/* Angles on a move line: the paper's three, or five with the wrist and the claw. */
#define MOVE_ANGLES_PAPER 3
#define MOVE_ANGLES_ALL 5

typedef struct {
    command_type_t type;
    uint8_t count; /* CMD_MOVE: angles on the line, MOVE_ANGLES_PAPER or MOVE_ANGLES_ALL */
    /* CMD_MOVE: the angles, channel 0 (base) first; CMD_SET_SETTING: setting id, value;
     * CMD_SET_CHANNEL: channel, angle */
    uint16_t arg[MOVE_ANGLES_ALL];
} command_t;

/* Parses `len` bytes of `line` (terminator removed, one trailing CR tolerated). Returns
 * STATUS_OK and fills `out`, or an ERROR_ code from codes.h. */
uint8_t parser_parse_line(const char *line, uint8_t len, command_t *out);

#endif
