/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * nvm.h - the byte store under the settings: the AVR's EEPROM in the firmware (nvm.c), an array
 * in the host tests. Only settings.c calls it.
 */
#ifndef NVM_H
#define NVM_H

#include <stdint.h>

uint8_t nvm_read_byte(uint16_t addr);
/* Writes only when the byte differs, to spare EEPROM cells. */
void nvm_update_byte(uint16_t addr, uint8_t value);

#endif
