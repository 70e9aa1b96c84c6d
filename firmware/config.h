/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * config.h - compile-time features of the glovearm firmware. Override with -D on the make line,
 * e.g. `make BAUD_RATE=115200`.
 */
#ifndef CONFIG_H
#define CONFIG_H

#define FIRMWARE_VERSION "0.1.0"

#ifndef F_CPU
#define F_CPU 16000000UL /* Arduino Uno class board */
#endif

/* The paper's link runs at 9600 bps 8N1; 115200 is the build option for faster hosts. */
#ifndef BAUD_RATE
#define BAUD_RATE 9600UL
#endif

/* Longest accepted line without its terminator: the longest command, the five-servo
 * (180,180,180,180,180). One CR before the LF is tolerated on top of this. */
#define LINE_MAX_CHARS 21

/* Receive ring: enough for a host that streams several lines ahead of the replies. */
#define RX_BUFFER_BYTES 128
/* Transmit ring: a full $$ listing does not fit and blocks briefly, which is fine. */
#define TX_BUFFER_BYTES 64

/* Servo frame: 50 Hz, the rate hobby servos expect. */
#define SERVO_FRAME_US 20000UL

/* AVR hardware watchdog: resets firmware that stops running its main loop. */
#define HW_WATCHDOG_TIMEOUT WDTO_500MS

#if F_CPU != 16000000UL
#error "servo timing assumes a 16 MHz clock (Timer1 at 1/16 us per tick)"
#endif
#if BAUD_RATE != 9600UL && BAUD_RATE != 115200UL
#error "BAUD_RATE must be 9600 or 115200"
#endif
#if RX_BUFFER_BYTES > 255 || TX_BUFFER_BYTES > 255
#error "ring indices are 8 bits"
#endif

#endif
