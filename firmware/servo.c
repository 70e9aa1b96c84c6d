/* servo.c - see servo.h. Each compare interrupt is scheduled EDGE_LEAD_TICKS early and waits
 * for the exact tick of its edge, then ends one pulse and starts the next with a single port
 * write. So interrupt latency (another ISR running, a short cli) up to the lead changes no
 * width, and edge times advance by exact tick counts without drift. */
#include "servo.h"

#include <avr/interrupt.h>
#include <util/atomic.h>

#include "config.h"
#include "cpu_map.h"
#include "defaults.h"

#define FRAME_TICKS ((uint16_t)(SERVO_FRAME_US * SERVO_TICKS_PER_US))
#define EDGE_LEAD_TICKS (8 * SERVO_TICKS_PER_US)
#define IDLE_SLOT SERVO_COUNT

static volatile uint16_t pulse_ticks[SERVO_COUNT];
static volatile uint8_t pulses_on;
static volatile uint8_t frames_begun;
static uint8_t slot = IDLE_SLOT;
static uint16_t frame_start;
static uint16_t next_edge;

void servo_init(void)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        SERVO_PORT &= ~SERVO_PIN_MASK(ch);
        SERVO_DDR |= SERVO_PIN_MASK(ch);
        pulse_ticks[ch] = 1500 * SERVO_TICKS_PER_US;
    }
    TCCR1A = 0; /* normal mode: the counter runs freely, compare A schedules the edges */
    TCNT1 = 0;
    next_edge = FRAME_TICKS;
    OCR1A = next_edge - EDGE_LEAD_TICKS;
    TIFR1 = (1 << OCF1A);
    TIMSK1 = (1 << OCIE1A);
    TCCR1B = SERVO_TIMER_PRESCALE_BITS;
}

ISR(TIMER1_COMPA_vect)
{
    uint8_t fall = slot < SERVO_COUNT ? SERVO_PIN_MASK(slot) : 0;
    uint8_t next_slot = slot == IDLE_SLOT ? 0 : slot + 1;
    uint8_t rise = next_slot < SERVO_COUNT && pulses_on ? SERVO_PIN_MASK(next_slot) : 0;
    uint16_t edge = next_edge;
    while ((int16_t)(TCNT1 - edge) < 0) {
    }
    SERVO_PORT = (uint8_t)((SERVO_PORT & ~fall) | rise);
    slot = next_slot;
    if (slot == IDLE_SLOT) {
        next_edge = frame_start + FRAME_TICKS;
    } else {
        if (slot == 0) {
            frame_start = edge;
            frames_begun++;
        }
        next_edge = edge + pulse_ticks[slot];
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
