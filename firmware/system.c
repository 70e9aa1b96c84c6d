/* SPDX-License-Identifier: GPL-3.0-or-later */
/* system.c - see system.h. */
#include "system.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "config.h"

#define SOFT_RESET_MAGIC 0x5afe

static uint8_t mcusr_at_boot __attribute__((section(".noinit")));
/* Survives the reset it announces: tells a deliberate watchdog reset from a hang. */
static uint16_t soft_reset_marker __attribute__((section(".noinit")));

/* Runs before main: after a watchdog reset the watchdog stays armed at its shortest period, so it
 * must be stopped before the C runtime spends time initialising memory. */
void system_early_init(void) __attribute__((naked, used, section(".init3")));
void system_early_init(void)
{
    mcusr_at_boot = MCUSR;
    MCUSR = 0;
    wdt_disable();
}

reset_cause_t system_reset_cause(void)
{
    reset_cause_t cause = RESET_UNKNOWN;
    if (mcusr_at_boot & (1 << WDRF)) {
        cause = soft_reset_marker == SOFT_RESET_MAGIC ? RESET_SOFT : RESET_WATCHDOG;
    } else if (mcusr_at_boot & (1 << BORF)) {
        cause = RESET_BROWNOUT;
    } else if (mcusr_at_boot & (1 << EXTRF)) {
        cause = RESET_EXTERNAL;
    } else if (mcusr_at_boot & (1 << PORF)) {
        cause = RESET_POWER;
    }
    soft_reset_marker = 0;
    return cause;
}

const char *system_reset_cause_name(reset_cause_t cause)
{
    switch (cause) {
    case RESET_POWER: return PSTR("power");
    case RESET_EXTERNAL: return PSTR("external");
    case RESET_BROWNOUT: return PSTR("brownout");
    case RESET_WATCHDOG: return PSTR("watchdog");
    case RESET_SOFT: return PSTR("soft");
    default: return PSTR("unknown");
    }
}

void system_watchdog_start(void)
{
    wdt_enable(HW_WATCHDOG_TIMEOUT);
}

void system_soft_reset(void)
{
    soft_reset_marker = SOFT_RESET_MAGIC;
    cli();
    wdt_enable(WDTO_15MS);
    for (;;) {
    }
}

void system_idle(uint8_t (*has_work)(void))
{
    set_sleep_mode(SLEEP_MODE_IDLE);
    cli();
    if (!has_work()) {
        sleep_enable();
        sei();
        sleep_cpu();
        sleep_disable();
    }
    sei();
}
