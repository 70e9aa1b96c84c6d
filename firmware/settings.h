/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * settings.h - the persistent settings ($N=V), validated before they are stored, kept in EEPROM
 * with a layout version and a checksum. Pure logic over nvm.h: host-testable.
 */
#ifndef SETTINGS_H
#define SETTINGS_H

#include <stdint.h>

#include "defaults.h"

#define TIMEOUT_ACTION_HOLD 0
#define TIMEOUT_ACTION_SAFE_POSE 1

/* Setting numbers on the wire; per-channel settings are BASE + channel. */
#define SETTING_TIMEOUT_MS 0
#define SETTING_TIMEOUT_ACTION 1
#define SETTING_SLEW_DEG_PER_S 2
#define SETTING_PULSE_MIN_US_BASE 10
#define SETTING_PULSE_MAX_US_BASE 20
#define SETTING_ANGLE_MIN_DEG_BASE 30
#define SETTING_ANGLE_MAX_DEG_BASE 40
#define SETTING_SAFE_DEG_BASE 50

typedef struct {
    uint16_t timeout_ms; /* 0 disables the command timeout */
    uint8_t timeout_action;
    uint16_t slew_deg_per_s;
    uint16_t pulse_min_us[SERVO_COUNT]; /* pulse at 0 degrees; above pulse_max_us reverses */
    uint16_t pulse_max_us[SERVO_COUNT]; /* pulse at 180 degrees */
    uint8_t angle_min_deg[SERVO_COUNT];
    uint8_t angle_max_deg[SERVO_COUNT];
    uint8_t safe_deg[SERVO_COUNT];
} settings_t;

typedef enum { SETTINGS_LOADED, SETTINGS_RESTORED } settings_load_t;

/* Reads EEPROM into `s`; factory defaults (also written back) when it holds nothing valid. */
settings_load_t settings_load(settings_t *s);
/* Factory defaults into `s` and EEPROM. */
void settings_restore(settings_t *s);
/* Checks, applies and stores one setting; nothing changes unless STATUS_OK is returned. */
uint8_t settings_set(settings_t *s, uint8_t id, uint16_t value);
/* The value of setting `id`; returns 0 when `id` does not exist. */
uint8_t settings_get(const settings_t *s, uint8_t id, uint16_t *value);
/* Whether every field and every cross-field rule (min < max, safe pose inside limits) holds. */
uint8_t settings_valid(const settings_t *s);
/* The setting numbers in listing order; *count receives how many. */
const uint8_t *settings_ids(uint8_t *count);

#endif
