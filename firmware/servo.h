/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * servo.h - five servo signals from Timer1 compare A: within each 20 ms frame the channels are
 * pulsed one after another, each edge timed by one compare interrupt (the Arduino Servo
 * library's technique) and written on its exact CPU cycle, so every width is exact to the timer's
 * tick, 1/16 us.
 */
#ifndef SERVO_H
#define SERVO_H

#include <stdint.h>

/* Timer1 runs at F_CPU (one tick a CPU cycle): the unit of servo_set_ticks. */
#define SERVO_TICKS_PER_US 16

void servo_init(void);
/* Pulse width of channel `ch` from the next frame on, in 1/16 us ticks (at most 65535: 4 ms). */
void servo_set_ticks(uint8_t ch, uint16_t ticks);
/* Switches all pulses on or off (off: the pins stay low, the servos go limp). */
void servo_enable(uint8_t on);
/* Starts no new pulse and returns once the one under way has ended at its own edge (within one
 * pulse width; needs interrupts on): a reset that follows then cuts no pulse short and holds none
 * high. Pulses stay off until servo_enable(1). */
void servo_quiesce(void);
/* Frames begun since the last call; each one is 20 ms. */
uint8_t servo_take_frames(void);
uint8_t servo_has_work(void);

#endif
