/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * settings.c - validation and storage of settings_t. EEPROM layout: [layout version]
 * [settings_t bytes][CRC-8 of the settings bytes]. A new layout gets a new version, so old
 * boards restore defaults instead of misreading.
 */
#include "settings.h"

#include <string.h>

#include "nvm.h"
#include "codes.h"

#define SETTINGS_LAYOUT_VERSION 1
#define NVM_ADDR_VERSION 0
#define NVM_ADDR_DATA 1

static const uint8_t setting_ids[] = {
    0, 1, 2,
    10, 11, 12, 13, 14,
    20, 21, 22, 23, 24,
    30, 31, 32, 33, 34,
    40, 41, 42, 43, 44,
    50, 51, 52, 53, 54,
};

static uint8_t crc8_update(uint8_t crc, uint8_t byte)
{
    /* CRC-8, polynomial 0x07: catches the torn write of a reset during storing. */
    crc ^= byte;
    for (uint8_t bit = 0; bit < 8; bit++) {
        crc = (crc & 0x80) ? (uint8_t)((crc << 1) ^ 0x07) : (uint8_t)(crc << 1);
    }
    return crc;
}

static void defaults_fill(settings_t *s)
{
    static const uint8_t safe[SERVO_COUNT] = DEFAULT_SAFE_POSE_DEG;
    s->timeout_ms = DEFAULT_COMMAND_TIMEOUT_MS;
    s->timeout_action = DEFAULT_TIMEOUT_ACTION;
    s->slew_deg_per_s = DEFAULT_SLEW_DEG_PER_S;
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        s->pulse_min_us[ch] = DEFAULT_PULSE_MIN_US;
        s->pulse_max_us[ch] = DEFAULT_PULSE_MAX_US;
        s->angle_min_deg[ch] = DEFAULT_ANGLE_MIN_DEG;
        s->angle_max_deg[ch] = DEFAULT_ANGLE_MAX_DEG;
        s->safe_deg[ch] = safe[ch];
    }
}

static void store(const settings_t *s)
{
    const uint8_t *bytes = (const uint8_t *)s;
    uint8_t crc = 0;
    nvm_update_byte(NVM_ADDR_VERSION, SETTINGS_LAYOUT_VERSION);
    for (uint16_t i = 0; i < sizeof(*s); i++) {
        nvm_update_byte(NVM_ADDR_DATA + i, bytes[i]);
        crc = crc8_update(crc, bytes[i]);
    }
    nvm_update_byte(NVM_ADDR_DATA + sizeof(*s), crc);
}

settings_load_t settings_load(settings_t *s)
{
    uint8_t *bytes = (uint8_t *)s;
    uint8_t crc = 0;
    for (uint16_t i = 0; i < sizeof(*s); i++) {
        bytes[i] = nvm_read_byte(NVM_ADDR_DATA + i);
        crc = crc8_update(crc, bytes[i]);
    }
    if (nvm_read_byte(NVM_ADDR_VERSION) == SETTINGS_LAYOUT_VERSION
        && nvm_read_byte(NVM_ADDR_DATA + sizeof(*s)) == crc && settings_valid(s)) {
        return SETTINGS_LOADED;
    }
    settings_restore(s);
    return SETTINGS_RESTORED;
}

void settings_restore(settings_t *s)
{
    memset(s, 0, sizeof(*s)); /* padding bytes too, so the stored image is deterministic */
    defaults_fill(s);
    store(s);
}

static uint8_t pulse_valid(uint16_t us)
{
    return us >= LIMIT_PULSE_MIN_US && us <= LIMIT_PULSE_MAX_US;
}

static uint8_t channel_valid(const settings_t *s, uint8_t ch)
{
    uint16_t lo = s->pulse_min_us[ch];
    uint16_t hi = s->pulse_max_us[ch];
    uint16_t span = lo < hi ? hi - lo : lo - hi;
    return pulse_valid(lo) && pulse_valid(hi) && span >= LIMIT_PULSE_SPAN_MIN_US
        && s->angle_min_deg[ch] <= s->angle_max_deg[ch]
        && s->angle_max_deg[ch] <= LIMIT_ANGLE_MAX_DEG
        && s->safe_deg[ch] >= s->angle_min_deg[ch] && s->safe_deg[ch] <= s->angle_max_deg[ch];
}

uint8_t settings_valid(const settings_t *s)
{
    if (s->timeout_ms != 0
        && (s->timeout_ms < LIMIT_TIMEOUT_MIN_MS || s->timeout_ms > LIMIT_TIMEOUT_MAX_MS)) {
        return 0;
    }
    if (s->timeout_action > TIMEOUT_ACTION_SAFE_POSE || s->slew_deg_per_s < LIMIT_SLEW_MIN_DEG_PER_S
        || s->slew_deg_per_s > LIMIT_SLEW_MAX_DEG_PER_S) {
        return 0;
    }
    for (uint8_t ch = 0; ch < SERVO_COUNT; ch++) {
        if (!channel_valid(s, ch)) {
            return 0;
        }
    }
    return 1;
}

/* Writes `value` into the field `id` names; returns 0 for an unknown id or a value too wide. */
static uint8_t field_write(settings_t *s, uint8_t id, uint16_t value)
{
    uint8_t ch = id % 10;
    uint8_t group = id - ch;
    if (id >= SETTING_PULSE_MIN_US_BASE && ch >= SERVO_COUNT) {
        return 0;
    }
    if (group >= SETTING_ANGLE_MIN_DEG_BASE && value > UINT8_MAX) {
        return 0;
    }
    switch (group) {
    case 0:
        if (id == SETTING_TIMEOUT_MS) {
            s->timeout_ms = value;
        } else if (id == SETTING_TIMEOUT_ACTION) {
            s->timeout_action = value > UINT8_MAX ? UINT8_MAX : (uint8_t)value;
        } else if (id == SETTING_SLEW_DEG_PER_S) {
            s->slew_deg_per_s = value;
        } else {
            return 0;
        }
        return 1;
    case SETTING_PULSE_MIN_US_BASE: s->pulse_min_us[ch] = value; return 1;
    case SETTING_PULSE_MAX_US_BASE: s->pulse_max_us[ch] = value; return 1;
    case SETTING_ANGLE_MIN_DEG_BASE: s->angle_min_deg[ch] = (uint8_t)value; return 1;
    case SETTING_ANGLE_MAX_DEG_BASE: s->angle_max_deg[ch] = (uint8_t)value; return 1;
    case SETTING_SAFE_DEG_BASE: s->safe_deg[ch] = (uint8_t)value; return 1;
    default: return 0;
    }
}

uint8_t settings_get(const settings_t *s, uint8_t id, uint16_t *value)
{
    uint8_t ch = id % 10;
    if (id >= SETTING_PULSE_MIN_US_BASE && ch >= SERVO_COUNT) {
        return 0;
    }
    switch (id - ch) {
    case 0:
        if (id == SETTING_TIMEOUT_MS) { *value = s->timeout_ms; return 1; }
        if (id == SETTING_TIMEOUT_ACTION) { *value = s->timeout_action; return 1; }
        if (id == SETTING_SLEW_DEG_PER_S) { *value = s->slew_deg_per_s; return 1; }
        return 0;
    case SETTING_PULSE_MIN_US_BASE: *value = s->pulse_min_us[ch]; return 1;
    case SETTING_PULSE_MAX_US_BASE: *value = s->pulse_max_us[ch]; return 1;
    case SETTING_ANGLE_MIN_DEG_BASE: *value = s->angle_min_deg[ch]; return 1;
    case SETTING_ANGLE_MAX_DEG_BASE: *value = s->angle_max_deg[ch]; return 1;
    case SETTING_SAFE_DEG_BASE: *value = s->safe_deg[ch]; return 1;
    default: return 0;
    }
}

uint8_t settings_set(settings_t *s, uint8_t id, uint16_t value)
{
    uint16_t unused;
    if (!settings_get(s, id, &unused)) {
        return ERROR_UNKNOWN_COMMAND;
    }
    settings_t candidate = *s;
    if (!field_write(&candidate, id, value) || !settings_valid(&candidate)) {
        return ERROR_BAD_SETTING_VALUE;
    }
    *s = candidate;
    store(s);
    return STATUS_OK;
}

const uint8_t *settings_ids(uint8_t *count)
{
    *count = sizeof(setting_ids);
    return setting_ids;
}
