#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when the firmware exceeds its budget. Flash = code + initialised data (.text + .data);
# static RAM = .data + .bss + .noinit. Usage: check-size.sh ELF FLASH_BYTES RAM_BYTES
set -euo pipefail
elf=$1 flash_budget=$2 ram_budget=$3
read -r flash ram < <(avr-size -A "$elf" | awk '
  $1 == ".text" || $1 == ".data" { flash += $2 }
  $1 == ".data" || $1 == ".bss" || $1 == ".noinit" { ram += $2 }
  END { print flash + 0, ram + 0 }')
echo "firmware size: flash ${flash}/${flash_budget} bytes, static RAM ${ram}/${ram_budget} bytes"
if [ "$flash" -gt "$flash_budget" ] || [ "$ram" -gt "$ram_budget" ]; then
  echo "firmware size: over budget" >&2
  exit 1
fi
