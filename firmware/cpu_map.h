/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * cpu_map.h - pins and timers of the ATmega328p (Arduino Uno). Only the *_init() functions and
 * the interrupt handlers use these names.
 */
#ifndef CPU_MAP_H
#define CPU_MAP_H

#include <avr/io.h>

/* Servo signal pins: Arduino A0..A4 = PC0..PC4, used as digital outputs. Channel order:
 * 0 base, 1 shoulder, 2 elbow, 3 wrist, 4 claw. This leaves D2/D3 (INT0/INT1) free for a stop
 * button and D11..D13 free for the ISP programmer; it also keeps simavr fast, which polls
 * INT0/INT1 every cycle while they are low in level-trigger mode. */
#define SERVO_DDR DDRC
#define SERVO_PORT PORTC
#define SERVO_PIN_FIRST 0
#define SERVO_PIN_MASK(ch) (1u << (SERVO_PIN_FIRST + (ch)))

/* Timer1 counts at F_CPU = 16 MHz, every CPU cycle (SERVO_TICKS_PER_US in servo.h), so that
 * servo.c can write each pulse edge on its exact cycle; compare A times every edge. */
#define SERVO_TIMER_PRESCALE_BITS (1 << CS10)

/* UART0 divider. At 9600 bps the normal mode (UBRR 103, +0.2%) is as exact as double speed;
 * 115200 needs double speed (U2X, UBRR 16, +2.1%; normal mode would be -3.5%). simavr 1.6
 * ignores U2X, so only the 9600 build runs at its true rate in the emulator. */
#if BAUD_RATE > 57600UL
#define UART_DOUBLE_SPEED 1
#define UART_UBRR_VALUE ((F_CPU / (8UL * BAUD_RATE)) - 1)
#else
#define UART_DOUBLE_SPEED 0
#define UART_UBRR_VALUE ((F_CPU / (16UL * BAUD_RATE)) - 1)
#endif

#endif
