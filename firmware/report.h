/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * report.h - every line the firmware sends, in one place (docs/protocol.md lists them).
 */
#ifndef REPORT_H
#define REPORT_H

#include <stdint.h>

#include "motion.h"
#include "settings.h"
#include "system.h"

/* ok or error:N */
void report_status(uint8_t status);
/* glovearm <version> reset:<cause> */
void report_banner(reset_cause_t cause);
/* [MSG:<text>]: not a reply; sent unprompted. `text` is in flash (PSTR). */
void report_message_P(const char *text);
/* <state|A:b,s,e,w,c|C:check> */
void report_state(const motion_t *m, uint8_t check_mode);
/* $N=V lines, one per setting */
void report_settings(const settings_t *s);
void report_help(void);

#endif
