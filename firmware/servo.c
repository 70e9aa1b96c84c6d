/* servo.c - see servo.h. Compare times advance by exact tick counts (OCR1A += width), so ISR
 * latency shifts both edges of a pulse alike and never lengthens or shortens it. */
#include "servo.h"

#include <avr/interrupt.h>
#include <util/atomic.h>

#include "config.h"
#include "cpu_map.h"
#include "defaults.h"

#define FRAME_TICKS ((uint16_t)(SERVO_FRAME_US * SERVO_TICKS_PER_US))
#define IDLE_SLOT SERVO_COUNT

static volatile uint16_t pulse_ticks[SERVO_COUNT];
static volatile uint8_t pulses_on;
static volatile uint8_t frames_begun;
static uint8_t slot = IDLE_SLOT;
static uint16_t frame_start;

void servo_init(void)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        SERVO_PORT &= ~SERVO_PIN_MASK(ch);
        SERVO_DDR |= SERVO_PIN_MASK(ch);
        pulse_ticks[ch] = 1500 * SERVO_TICKS_PER_US;
    }
    TCCR1A = 0; /* normal mode: the counter runs freely, compare A schedules the edges */
    TCNT1 = 0;
    OCR1A = FRAME_TICKS;
    frame_start = 0;
    TIFR1 = (1 << OCF1A);
    TIMSK1 = (1 << OCIE1A);
    TCCR1B = SERVO_TIMER_PRESCALE_BITS;
}

ISR(TIMER1_COMPA_vect)
{
    if (slot < SERVO_COUNT) {
        SERVO_PORT &= ~SERVO_PIN_MASK(slot);
    }
    slot = slot == IDLE_SLOT ? 0 : slot + 1;
    if (slot == IDLE_SLOT) {
        OCR1A = frame_start + FRAME_TICKS;
        return;
    }
    if (slot == 0) {
        frame_start = OCR1A;
        frames_begun++;
    }
    if (pulses_on) {
        SERVO_PORT |= SERVO_PIN_MASK(slot);
    }
    OCR1A += pulse_ticks[slot];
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
