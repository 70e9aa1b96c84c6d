/* SPDX-License-Identifier: GPL-3.0-or-later */
/* servo.c - see servo.h. Timer1 counts CPU cycles (clk/1). Each compare interrupt is scheduled
 * EDGE_LEAD_TICKS early, waits in write_port_at() for the exact cycle of its edge, then ends one
 * pulse and starts the next with a single port write. So interrupt latency (another ISR running,
 * a short cli) up to the lead changes no width, and edge times advance by exact tick counts
 * without drift. A 20 ms frame is 320000 ticks, more than the 16-bit counter holds: the idle gap
 * after the last pulse is crossed in waypoints of at most IDLE_STEP_TICKS, interrupts that move
 * no pin. */
#include "servo.h"

#include <avr/interrupt.h>
#include <util/atomic.h>

#include "config.h"
#include "cpu_map.h"
#include "defaults.h"

#define FRAME_TICKS ((uint32_t)SERVO_FRAME_US * SERVO_TICKS_PER_US)
/* The interrupt's entry, register saves and pin masks take about 100 cycles before its wait:
 * 20 us (320 cycles) leaves the rest for another interrupt's latency. */
#define EDGE_LEAD_TICKS (20 * SERVO_TICKS_PER_US)
/* The coarse 16-bit wait stops this many ticks before the edge; the last stretch is timed to the
 * cycle on the counter's low byte (write_port_at). */
#define FINE_WAIT_TICKS 32
#define IDLE_STEP_TICKS 50000U
#define IDLE_SLOT SERVO_COUNT

static volatile uint16_t pulse_ticks[SERVO_COUNT];
static volatile uint8_t pulses_on;
static volatile uint8_t frames_begun;
static uint8_t slot = IDLE_SLOT;
static uint16_t next_edge;   /* counter value of the next edge or idle waypoint */
static uint32_t frame_ticks; /* from the frame's first edge to next_edge */
static uint32_t idle_left;   /* idle slot: ticks still to cross after next_edge */

void servo_init(void)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        SERVO_PORT &= ~SERVO_PIN_MASK(ch);
        SERVO_DDR |= SERVO_PIN_MASK(ch);
        pulse_ticks[ch] = 1500 * SERVO_TICKS_PER_US;
    }
    TCCR1A = 0; /* normal mode: the counter runs freely, compare A schedules the edges */
    TCNT1 = 0;
    next_edge = 4 * EDGE_LEAD_TICKS; /* the first frame starts at once */
    OCR1A = next_edge - EDGE_LEAD_TICKS;
    TIFR1 = (1 << OCF1A);
    TIMSK1 = (1 << OCIE1A);
    TCCR1B = SERVO_TIMER_PRESCALE_BITS;
}

/* Writes `value` to the servo port on the cycle the counter reaches `edge` (plus a constant that
 * is the same for every edge, so widths are exact). Interrupts are off (an ISR). The low-byte loop
 * takes 5 cycles, so it sees the target 0..4 cycles late, read back as t; the jump into the row
 * of nops then waits 4 - t cycles more. An edge the interrupt reached too late (longer latency
 * than EDGE_LEAD_TICKS) is written at once. */
static inline void write_port_at(uint16_t edge, uint8_t value)
{
    uint16_t near = edge - FINE_WAIT_TICKS;
    while ((int16_t)(TCNT1 - near) < 0) {
    }
    if ((int16_t)(TCNT1 - edge) >= 0) {
        SERVO_PORT = value;
        return;
    }
    uint8_t t;
    __asm__ __volatile__(
        "1:  lds  %[t], %[tcnt_lo]   \n\t" /* 2 cycles */
        "    sub  %[t], %[target]    \n\t" /* 1 */
        "    brmi 1b                 \n\t" /* 2 taken, 1 on: t = 0..4 cycles past */
        "    cpi  %[t], 5            \n\t" /* 1 */
        "    brsh 3f                 \n\t" /* 1 (never taken but in a late pass) */
        "    ldi  r30, pm_lo8(2f)    \n\t" /* 1 */
        "    ldi  r31, pm_hi8(2f)    \n\t" /* 1 */
        "    add  r30, %[t]          \n\t" /* 1 */
        "    adc  r31, __zero_reg__  \n\t" /* 1 */
        "    ijmp                    \n\t" /* 2, to the (4 - t)th nop before the write */
        "2:  nop                     \n\t"
        "    nop                     \n\t"
        "    nop                     \n\t"
        "    nop                     \n\t"
        "3:  out  %[port], %[value]  \n\t"
        : [t] "=&d"(t)
        : [tcnt_lo] "i"(_SFR_MEM_ADDR(TCNT1L)), [target] "r"((uint8_t)edge),
          [port] "I"(_SFR_IO_ADDR(SERVO_PORT)), [value] "r"(value)
        : "r30", "r31");
}

ISR(TIMER1_COMPA_vect)
{
    if (idle_left != 0) { /* a waypoint in the idle gap: no pin moves */
        uint16_t step = idle_left > IDLE_STEP_TICKS ? IDLE_STEP_TICKS : (uint16_t)idle_left;
        idle_left -= step;
        next_edge += step;
        OCR1A = next_edge - EDGE_LEAD_TICKS;
        return;
    }
    uint8_t fall = slot < SERVO_COUNT ? SERVO_PIN_MASK(slot) : 0;
    uint8_t next_slot = slot == IDLE_SLOT ? 0 : slot + 1;
    uint8_t rise = next_slot < SERVO_COUNT && pulses_on ? SERVO_PIN_MASK(next_slot) : 0;
    uint16_t edge = next_edge;
    write_port_at(edge, (uint8_t)((SERVO_PORT & ~fall) | rise));
    slot = next_slot;
    if (slot == IDLE_SLOT) {
        uint32_t gap = FRAME_TICKS - frame_ticks;
        uint16_t step = gap > IDLE_STEP_TICKS ? IDLE_STEP_TICKS : (uint16_t)gap;
        idle_left = gap - step;
        next_edge = edge + step;
    } else {
        if (slot == 0) {
            frame_ticks = 0;
            frames_begun++;
        }
        uint16_t width = pulse_ticks[slot];
        frame_ticks += width;
        next_edge = edge + width;
    }
    OCR1A = next_edge - EDGE_LEAD_TICKS;
}

void servo_set_ticks(uint8_t ch, uint16_t ticks)
{
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        pulse_ticks[ch] = ticks;
    }
}

void servo_enable(uint8_t on)
{
    pulses_on = on;
}

void servo_quiesce(void)
{
    uint8_t all = 0;
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        all |= SERVO_PIN_MASK(ch);
    }
    pulses_on = 0;
    while (SERVO_PORT & all) {
    }
}

uint8_t servo_take_frames(void)
{
    uint8_t frames;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        frames = frames_begun;
        frames_begun = 0;
    }
    return frames;
}

uint8_t servo_has_work(void)
{
    return frames_begun != 0;
}
