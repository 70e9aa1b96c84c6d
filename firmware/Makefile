# SPDX-License-Identifier: GPL-3.0-or-later
# glovearm firmware for the ATmega328p (Arduino Uno, 16 MHz).
#   make            both ELFs, their sizes checked against the budget, host tests and fuzzer
#   make elf        build/glovearm.elf (the board), build/glovearm-simavr.elf (the emulator) and
#                   build/glovearm-simavr-faults.elf (the emulator with fault injection, tests only)
#   make flash      avrdude to an Uno's bootloader on PORT (default /dev/ttyACM0)
#   make BAUD_RATE=115200   the faster link
BUILD := build
BAUD_RATE ?= 9600
FUZZ_SEED ?= 20261213
FUZZ_SECONDS ?= 3
PORT ?= /dev/ttyACM0

# Budget from the issue: the firmware must leave room on an ATmega328p for growth.
FLASH_BUDGET_BYTES := 8192
RAM_BUDGET_BYTES := 1024

MCU := atmega328p
F_CPU := 16000000UL
AVR_CC := avr-gcc
AVR_CFLAGS := -mmcu=$(MCU) -DF_CPU=$(F_CPU) -DBAUD_RATE=$(BAUD_RATE)UL -Os -std=gnu11 \
  -Wall -Wextra -Werror -ffunction-sections -fdata-sections -flto
AVR_LDFLAGS := -Wl,--gc-sections -flto
SIMAVR_FLAGS := -DSIMAVR -I/usr/include/simavr/avr
SIMAVR_LDFLAGS := -Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

# The logic that also runs on the host; the rest touches registers.
LOGIC_SRC := parser.c settings.c motion.c serial_rx.c
AVR_SRC := $(LOGIC_SRC) main.c protocol.c report.c serial.c servo.c system.c nvm.c
HEADERS := $(wildcard *.h)

HOST_CC ?= gcc
HOST_CFLAGS := -std=gnu11 -O1 -g -Wall -Wextra -Werror -I. -fsanitize=address,undefined \
  -fno-sanitize-recover=all

.PHONY: all elf size test host-test fuzz flash clean

all: size test

elf: $(BUILD)/glovearm.elf $(BUILD)/glovearm-simavr.elf $(BUILD)/glovearm-simavr-faults.elf

$(BUILD)/glovearm.elf: $(AVR_SRC) $(HEADERS) | $(BUILD)
	$(AVR_CC) $(AVR_CFLAGS) $(AVR_LDFLAGS) -o $@ $(AVR_SRC)

# The .mmcu tags tell simavr the MCU and clock; LTO would drop them as unreferenced, so their
# file is compiled without it.
$(BUILD)/simavr_mcu.o: simavr_mcu.c | $(BUILD)
	$(AVR_CC) $(filter-out -flto,$(AVR_CFLAGS)) $(SIMAVR_FLAGS) -fno-lto -c -o $@ $<

$(BUILD)/glovearm-simavr.elf: $(AVR_SRC) $(HEADERS) $(BUILD)/simavr_mcu.o | $(BUILD)
	$(AVR_CC) $(AVR_CFLAGS) $(SIMAVR_FLAGS) $(AVR_LDFLAGS) $(SIMAVR_LDFLAGS) -o $@ $(AVR_SRC) $(BUILD)/simavr_mcu.o

# For tests only: the SIMAVR build plus fault injection (`$HANG`, see protocol.c).
$(BUILD)/glovearm-simavr-faults.elf: $(AVR_SRC) $(HEADERS) $(BUILD)/simavr_mcu.o | $(BUILD)
	$(AVR_CC) $(AVR_CFLAGS) $(SIMAVR_FLAGS) -DFAULT_INJECTION $(AVR_LDFLAGS) $(SIMAVR_LDFLAGS) -o $@ $(AVR_SRC) $(BUILD)/simavr_mcu.o

$(BUILD)/glovearm.hex: $(BUILD)/glovearm.elf
	avr-objcopy -O ihex -R .eeprom $< $@

# The 115200-bps build option must keep compiling and fitting too.
$(BUILD)/glovearm-115200.elf: $(AVR_SRC) $(HEADERS) | $(BUILD)
	$(AVR_CC) $(subst -DBAUD_RATE=$(BAUD_RATE)UL,-DBAUD_RATE=115200UL,$(AVR_CFLAGS)) $(AVR_LDFLAGS) -o $@ $(AVR_SRC)

size: elf $(BUILD)/glovearm-115200.elf
	avr-size --mcu=$(MCU) -C $(BUILD)/glovearm.elf
	./check-size.sh $(BUILD)/glovearm.elf $(FLASH_BUDGET_BYTES) $(RAM_BUDGET_BYTES)
	./check-size.sh $(BUILD)/glovearm-115200.elf $(FLASH_BUDGET_BYTES) $(RAM_BUDGET_BYTES)

test: host-test fuzz

$(BUILD)/unit-tests: test/unit_tests.c test/nvm_fake.c $(LOGIC_SRC) $(HEADERS) | $(BUILD)
	$(HOST_CC) $(HOST_CFLAGS) -o $@ test/unit_tests.c test/nvm_fake.c $(LOGIC_SRC)

$(BUILD)/fuzz: test/fuzz.c test/nvm_fake.c $(LOGIC_SRC) $(HEADERS) | $(BUILD)
	$(HOST_CC) $(HOST_CFLAGS) -o $@ test/fuzz.c test/nvm_fake.c $(LOGIC_SRC)

host-test: $(BUILD)/unit-tests
	$(BUILD)/unit-tests

fuzz: $(BUILD)/fuzz
	$(BUILD)/fuzz $(FUZZ_SEED) $(FUZZ_SECONDS)

flash: $(BUILD)/glovearm.hex
	@command -v avrdude >/dev/null || { echo "make flash needs avrdude, which writes the firmware to the board:" \
	  "sudo apt-get install avrdude" >&2; exit 1; }
	avrdude -p $(MCU) -c arduino -P $(PORT) -b 115200 -U flash:w:$<:i

$(BUILD):
	mkdir -p $@

clean:
	rm -rf $(BUILD)
