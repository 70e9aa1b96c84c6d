/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * codes.h - the codes of the serial protocol: the reply codes (ok, error:N) and the real-time
 * bytes. A leaf header, so that the pure modules (parser, settings, motion, serial_rx, report)
 * take their codes from here and never see the executor's protocol.h (GRBL keeps its codes in
 * report.h the same way). docs/protocol.md ("Serial line (firmware)") describes every line.
 *
 * The ERROR_ table below is mirrored by the Java enum org.glovearm.protocol.ErrorCode; the test
 * ErrorCodeTableTest reads this file and fails when the two differ (numbers, names, and the text
 * in each comment). Keep one define per line in the form
 *   #define ERROR_<NAME> <number> // <description>
 * Numbers are never reused: a retired code keeps its slot.
 */
#ifndef CODES_H
#define CODES_H

#define STATUS_OK 0
#define ERROR_BAD_SYNTAX 1 // line does not match the grammar
#define ERROR_ANGLE_OUT_OF_RANGE 2 // angle out of range
#define ERROR_LINE_TOO_LONG 3 // line too long
#define ERROR_UNKNOWN_COMMAND 4 // unknown command or setting
#define ERROR_BAD_SETTING_VALUE 5 // setting value rejected
#define ERROR_STOPPED 6 // motion refused while stopped
#define ERROR_RX_OVERFLOW 7 // receive buffer overflowed

/* Real-time bytes: acted on the moment the receive interrupt sees them, wherever they appear in
 * the stream, and never part of a line (GRBL's model). */
#define RT_STATUS_QUERY '?'
#define RT_STOP '!'
#define RT_RESUME '~'
#define RT_SOFT_RESET 0x18 /* ctrl-x */

#endif
