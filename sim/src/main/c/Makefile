# SPDX-License-Identifier: GPL-3.0-or-later
# The firmware emulation harness (glovearm_sim.c over Debian's libsimavr). Output goes to
# build/sim/ at the repository root (git-ignored). Used by `make firmware` at the top.
OUT ?= ../../../../build/sim
CC ?= gcc
# pkg-config simavr fails on Debian (missing libelf.pc): flags spelled out (platform-notes.md).
CFLAGS := -std=gnu11 -O2 -g -Wall -Wextra -Werror -I/usr/include/simavr -I/usr/include/simavr/parts
LDLIBS := -lsimavr -lsimavrparts -lpthread -lutil -lm

.PHONY: all clean
all: $(OUT)/glovearm_sim

$(OUT)/glovearm_sim: glovearm_sim.c
	mkdir -p $(OUT)
	$(CC) $(CFLAGS) -o $@ $< $(LDLIBS)

clean:
	rm -f $(OUT)/glovearm_sim
