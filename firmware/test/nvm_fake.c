/* SPDX-License-Identifier: GPL-3.0-or-later */
/* nvm_fake.c - see nvm_fake.h. Out-of-range addresses abort: settings.c must stay inside. */
#include "nvm_fake.h"

#include <stdlib.h>
#include <string.h>

#include "nvm.h"

uint8_t nvm_fake_bytes[NVM_FAKE_BYTES];
unsigned long nvm_fake_writes;

void nvm_fake_erase(void)
{
    memset(nvm_fake_bytes, 0xff, sizeof(nvm_fake_bytes));
    nvm_fake_writes = 0;
}

uint8_t nvm_read_byte(uint16_t addr)
{
    if (addr >= NVM_FAKE_BYTES) {
        abort();
    }
    return nvm_fake_bytes[addr];
}

void nvm_update_byte(uint16_t addr, uint8_t value)
{
    if (addr >= NVM_FAKE_BYTES) {
        abort();
    }
    if (nvm_fake_bytes[addr] != value) {
        nvm_fake_bytes[addr] = value;
        nvm_fake_writes++;
    }
}
