/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * system.h - reset cause, the AVR hardware watchdog, soft reset and idle sleep.
 */
#ifndef SYSTEM_H
#define SYSTEM_H

#include <stdint.h>

typedef enum {
    RESET_UNKNOWN, /* MCUSR was cleared before us, e.g. by a bootloader */
    RESET_POWER,
    RESET_EXTERNAL,
    RESET_BROWNOUT,
    RESET_WATCHDOG, /* the hardware watchdog caught a hung main loop */
    RESET_SOFT,     /* ctrl-x, through the watchdog on purpose */
} reset_cause_t;

/* Why the chip last reset; read once at start-up. */
reset_cause_t system_reset_cause(void);
/* The cause's name for the banner, in flash (for serial_write_text_P). */
const char *system_reset_cause_name(reset_cause_t cause);
/* Arms the hardware watchdog; main's loop calls wdt_reset() on every pass. */
void system_watchdog_start(void);
/* Resets the chip through the watchdog; never returns. */
void system_soft_reset(void) __attribute__((noreturn));
/* Sleeps (idle mode, timers and UART keep running) unless `has_work` reports work; the check and
 * the sleep are atomic, so a wake-up interrupt cannot slip in between. */
void system_idle(uint8_t (*has_work)(void));

#endif
