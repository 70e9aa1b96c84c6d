/* SPDX-License-Identifier: GPL-3.0-or-later */
/* nvm_fake.h - the host tests' EEPROM: an array, erased to 0xff like a new chip. */
#ifndef NVM_FAKE_H
#define NVM_FAKE_H

#include <stdint.h>

#define NVM_FAKE_BYTES 1024

extern uint8_t nvm_fake_bytes[NVM_FAKE_BYTES];
extern unsigned long nvm_fake_writes;

void nvm_fake_erase(void);

#endif
