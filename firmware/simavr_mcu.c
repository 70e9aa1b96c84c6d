/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * simavr_mcu.c - only in the SIMAVR build (build/glovearm-simavr.elf): the .mmcu section that
 * tells the emulator the MCU and its clock. The board build never links this file.
 */
#include "config.h"

#ifndef SIMAVR
#error "simavr_mcu.c belongs to the SIMAVR build only"
#endif

#include <avr_mcu_section.h>

AVR_MCU(F_CPU, "atmega328p");
