/*
 * parser.h - turns one received line into a command. Pure logic: no I/O, compiled for the AVR and
 * for host tests. For every line that does not start with '$' the verdict equals that of the
 * host's org.glovearm.protocol.ArmCommandCodec.parse (same codes, same accepted lines).
 */
#ifndef PARSER_H
#define PARSER_H

#include <stdint.h>

typedef enum {
    CMD_MOVE,          /* (x,y,z): base, shoulder, elbow angles */
    CMD_HELP,          /* $ */
    CMD_LIST_SETTINGS, /* $$ */
    CMD_SET_SETTING,   /* $N=V */
    CMD_TOGGLE_CHECK,  /* $C */
    CMD_SET_CHANNEL,   /* $Pc=deg: one channel, e.g. the wrist or the claw */
    CMD_RESTORE,       /* $RST: factory settings */
} command_type_t;

typedef struct {
    command_type_t type;
    uint16_t a; /* CMD_MOVE: x; CMD_SET_SETTING: setting id; CMD_SET_CHANNEL: channel */
    uint16_t b; /* CMD_MOVE: y; CMD_SET_SETTING: value; CMD_SET_CHANNEL: angle */
    uint16_t c; /* CMD_MOVE: z */
} command_t;

/* Parses `len` bytes of `line` (terminator removed, one trailing CR tolerated). Returns
 * STATUS_OK and fills `out`, or an ERROR_ code from protocol.h. */
uint8_t parser_parse_line(const char *line, uint8_t len, command_t *out);

#endif
