/* SPDX-License-Identifier: GPL-3.0-or-later */
/* motion.c - see motion.h. Angles are kept in centidegrees so slow slew rates still move. */
#include "motion.h"

#include "codes.h"

#define CDEG_PER_DEG 100
#define CDEG_FULL_SCALE (180L * CDEG_PER_DEG)

void motion_init(motion_t *m)
{
    m->state = MOTION_OFF;
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        m->pos_cdeg[ch] = 0;
        m->target_cdeg[ch] = 0;
    }
    m->quiet_ms = 0;
}

static uint8_t angle_allowed(const settings_t *s, uint8_t ch, uint16_t deg)
{
    return deg >= s->angle_min_deg[ch] && deg <= s->angle_max_deg[ch];
}

static uint8_t stopped(const motion_t *m)
{
    return m->state == MOTION_STOPPED || m->state == MOTION_OFF_STOPPED;
}

uint8_t motion_check_move(const motion_t *m, const settings_t *s, const uint16_t *deg, uint8_t count)
{
    if (stopped(m)) {
        return ERROR_STOPPED;
    }
    for (uint8_t ch = 0; ch < count; ch++) {
        if (!angle_allowed(s, ch, deg[ch])) {
            return ERROR_ANGLE_OUT_OF_RANGE;
        }
    }
    return STATUS_OK;
}

uint8_t motion_check_channel(const motion_t *m, const settings_t *s, uint8_t ch, uint16_t deg)
{
    if (stopped(m)) {
        return ERROR_STOPPED;
    }
    return angle_allowed(s, ch, deg) ? STATUS_OK : ERROR_ANGLE_OUT_OF_RANGE;
}

/* The first command: the servo positions are unknown, so each channel starts at its first
 * commanded angle (or its safe angle) rather than slewing from a guess. */
static void switch_on(motion_t *m, const settings_t *s)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        m->target_cdeg[ch] = s->safe_deg[ch] * CDEG_PER_DEG;
    }
}

static void accept_command(motion_t *m)
{
    uint8_t first = m->state == MOTION_OFF;
    m->state = MOTION_RUN;
    m->quiet_ms = 0;
    if (first) {
        for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
            m->pos_cdeg[ch] = m->target_cdeg[ch];
        }
    }
}

uint8_t motion_command_move(motion_t *m, const settings_t *s, const uint16_t *deg, uint8_t count)
{
    uint8_t status = motion_check_move(m, s, deg, count);
    if (status != STATUS_OK) {
        return status;
    }
    if (m->state == MOTION_OFF) {
        switch_on(m, s);
    }
    for (uint8_t ch = 0; ch < count; ch++) {
        m->target_cdeg[ch] = deg[ch] * CDEG_PER_DEG;
    }
    accept_command(m);
    return STATUS_OK;
}

uint8_t motion_command_channel(motion_t *m, const settings_t *s, uint8_t ch, uint16_t deg)
{
    uint8_t status = motion_check_channel(m, s, ch, deg);
    if (status != STATUS_OK) {
        return status;
    }
    if (m->state == MOTION_OFF) {
        switch_on(m, s);
    }
    m->target_cdeg[ch] = deg * CDEG_PER_DEG;
    accept_command(m);
    return STATUS_OK;
}

void motion_stop(motion_t *m)
{
    if (m->state == MOTION_OFF || m->state == MOTION_OFF_STOPPED) {
        /* No pulses yet and the positions are unknown: nothing to freeze, but the stop holds. */
        m->state = MOTION_OFF_STOPPED;
        return;
    }
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        m->target_cdeg[ch] = m->pos_cdeg[ch];
    }
    m->state = MOTION_STOPPED;
}

void motion_resume(motion_t *m)
{
    if (m->state == MOTION_OFF_STOPPED) {
        m->state = MOTION_OFF; /* the next command is still the first one */
    } else if (m->state == MOTION_STOPPED) {
        m->state = MOTION_RUN;
        m->quiet_ms = 0;
    }
}

static uint16_t clamp_cdeg(uint16_t cdeg, uint8_t min_deg, uint8_t max_deg)
{
    uint16_t lo = min_deg * CDEG_PER_DEG;
    uint16_t hi = max_deg * CDEG_PER_DEG;
    return cdeg < lo ? lo : (cdeg > hi ? hi : cdeg);
}

void motion_apply_limits(motion_t *m, const settings_t *s)
{
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        m->target_cdeg[ch] = clamp_cdeg(m->target_cdeg[ch], s->angle_min_deg[ch], s->angle_max_deg[ch]);
    }
}

static uint16_t slew_toward(uint16_t pos, uint16_t target, uint16_t step)
{
    if (pos < target) {
        return (uint16_t)(target - pos > step ? pos + step : target);
    }
    return (uint16_t)(pos - target > step ? pos - step : target);
}

static motion_event_t run_timeout(motion_t *m, const settings_t *s, uint16_t frame_ms)
{
    if (m->state != MOTION_RUN || s->timeout_ms == 0) {
        return MOTION_EVENT_NONE;
    }
    m->quiet_ms += frame_ms;
    if (m->quiet_ms < s->timeout_ms) {
        return MOTION_EVENT_NONE;
    }
    m->state = MOTION_TIMEOUT;
    if (s->timeout_action == TIMEOUT_ACTION_SAFE_POSE) {
        for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
            m->target_cdeg[ch] = s->safe_deg[ch] * CDEG_PER_DEG;
        }
    }
    return MOTION_EVENT_TIMEOUT;
}

static void slew(motion_t *m, const settings_t *s, uint16_t frame_ms)
{
    uint32_t step = (uint32_t)s->slew_deg_per_s * CDEG_PER_DEG * frame_ms / 1000;
    uint16_t step_cdeg = step > CDEG_FULL_SCALE ? CDEG_FULL_SCALE : (uint16_t)step;
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        m->pos_cdeg[ch] = slew_toward(m->pos_cdeg[ch], m->target_cdeg[ch], step_cdeg);
    }
}

motion_event_t motion_step(motion_t *m, const settings_t *s, uint16_t frame_ms)
{
    return motion_frames(m, s, 1, frame_ms);
}

motion_event_t motion_frames(motion_t *m, const settings_t *s, uint8_t frames, uint16_t frame_ms)
{
    motion_event_t event = MOTION_EVENT_NONE;
    if (!motion_pulses_on(m)) {
        return event;
    }
    for (uint8_t i = 0; i < frames; i++) {
        /* Frames missed while the main loop stalled are lost to the slew: one pulse update
         * moves no servo more than MOTION_MAX_CATCH_UP_FRAMES frames' worth. */
        if (i < MOTION_MAX_CATCH_UP_FRAMES) {
            slew(m, s, frame_ms);
        }
        if (run_timeout(m, s, frame_ms) == MOTION_EVENT_TIMEOUT) {
            event = MOTION_EVENT_TIMEOUT;
        }
    }
    return event;
}

uint16_t motion_pulse_ticks(const motion_t *m, const settings_t *s, uint8_t ch, uint8_t ticks_per_us)
{
    /* Linear map of 0..180 degrees onto pulse_min_us..pulse_max_us (either direction), rounded
     * to the nearest tick. */
    int32_t lo = (int32_t)s->pulse_min_us[ch] * ticks_per_us;
    int32_t span = ((int32_t)s->pulse_max_us[ch] - s->pulse_min_us[ch]) * ticks_per_us;
    int32_t scaled = span * (int32_t)m->pos_cdeg[ch];
    int32_t offset = scaled >= 0 ? (scaled + CDEG_FULL_SCALE / 2) / CDEG_FULL_SCALE
                                 : -((-scaled + CDEG_FULL_SCALE / 2) / CDEG_FULL_SCALE);
    return (uint16_t)(lo + offset);
}

uint8_t motion_pulses_on(const motion_t *m)
{
    return m->state != MOTION_OFF && m->state != MOTION_OFF_STOPPED;
}
