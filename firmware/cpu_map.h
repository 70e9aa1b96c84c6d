/*
 * cpu_map.h - pins and timers of the ATmega328p (Arduino Uno). Only the *_init() functions and
 * the interrupt handlers use these names.
 */
#ifndef CPU_MAP_H
#define CPU_MAP_H

#include <avr/io.h>

/* Servo signal pins: Arduino D2..D6 = PD2..PD6 (PD0/PD1 are the UART). Channel order:
 * 0 base, 1 shoulder, 2 elbow, 3 wrist, 4 claw. */
#define SERVO_DDR DDRD
#define SERVO_PORT PORTD
#define SERVO_PIN_FIRST 2
#define SERVO_PIN_MASK(ch) (1u << (SERVO_PIN_FIRST + (ch)))

/* Timer1 counts at F_CPU/8 = 2 MHz (SERVO_TICKS_PER_US in servo.h); compare A times every
 * pulse edge. */
#define SERVO_TIMER_PRESCALE_BITS (1 << CS11)

/* UART0 at U2X speed, the setting with the smaller baud error at 16 MHz. */
#define UART_UBRR_VALUE ((F_CPU / (8UL * BAUD_RATE)) - 1)

#endif
