/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * protocol.h - the line executor of the glovearm firmware: it assembles lines, answers each one
 * and runs the real-time requests and the servo frames. Its codes are in codes.h. Only main.c and
 * protocol.c include this header, each defining GLOVEARM_EXECUTOR first (as GLib guards its
 * private headers): any other module that includes it, pure or not, fails to compile, so none
 * comes to depend on the executor.
 */
#ifndef PROTOCOL_H
#define PROTOCOL_H

#ifndef GLOVEARM_EXECUTOR
#error "protocol.h is the executor's (AVR only): a pure module takes its codes from codes.h"
#endif

#include "codes.h"

/* Loads the settings (reporting when the defaults had to be restored); before the first poll. */
void protocol_init(void);
/* Called by main's loop: executes real-time requests and every complete received line. */
void protocol_poll(void);

#endif
