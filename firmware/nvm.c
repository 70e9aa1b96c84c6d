/* SPDX-License-Identifier: GPL-3.0-or-later */
/* nvm.c - EEPROM access for settings.c. */
#include "nvm.h"

#include <avr/eeprom.h>
#include <avr/wdt.h>

uint8_t nvm_read_byte(uint16_t addr)
{
    return eeprom_read_byte((const uint8_t *)(uintptr_t)addr);
}

void nvm_update_byte(uint16_t addr, uint8_t value)
{
    /* A byte write takes 3.4 ms; a full settings block must not trip the hardware watchdog. */
    wdt_reset();
    eeprom_update_byte((uint8_t *)(uintptr_t)addr, value);
}
