/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * main.c - glovearm firmware for the ATmega328p: receives (x,y,z) and (x,y,z,w,g) lines over the
 * UART and drives five hobby servos. Start-up order matters: the banner goes out before any
 * pulse, and no pulse at all until the first motion command (docs/protocol.md, "Power-up").
 */
#include <avr/interrupt.h>
#include <avr/wdt.h>

#include "config.h"
#define GLOVEARM_EXECUTOR /* protocol.h is ours */
#include "protocol.h"
#include "report.h"
#include "serial.h"
#include "servo.h"
#include "system.h"

static uint8_t has_work(void)
{
    return serial_has_work() || servo_has_work();
}

int main(void)
{
    reset_cause_t cause = system_reset_cause();
    serial_init();
    servo_init();
    sei();
    report_banner(cause);
    protocol_init();
    system_watchdog_start();
    for (;;) {
        wdt_reset();
        protocol_poll();
        system_idle(has_work);
    }
}
