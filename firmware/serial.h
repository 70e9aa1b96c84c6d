/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * serial.h - UART0, 8N1, interrupt driven both ways. The receive interrupt picks the real-time
 * bytes of codes.h off the stream into flags; everything else goes to a ring buffer.
 */
#ifndef SERIAL_H
#define SERIAL_H

#include <stdint.h>

#define SERIAL_NO_DATA 0xffff
/* Set in serial_read's value on the LF of a line that lost bytes to a full receive ring. */
#define SERIAL_LOST_BEFORE 0x100

/* Real-time requests seen by the receive interrupt, as bits. */
#define SERIAL_RT_STATUS (1 << 0)
#define SERIAL_RT_STOP (1 << 1)
#define SERIAL_RT_RESUME (1 << 2)
#define SERIAL_RT_RESET (1 << 3)

void serial_init(void);
/* The next received byte (with SERIAL_LOST_BEFORE possibly set), or SERIAL_NO_DATA. */
uint16_t serial_read(void);
/* The pending real-time requests (SERIAL_RT_ bits); clears them. */
uint8_t serial_take_realtime(void);
/* Whether a byte or a real-time request waits: main sleeps only when not. */
uint8_t serial_has_work(void);
/* Queues one byte; waits for room when the ring is full. */
void serial_write(uint8_t byte);
/* Queues a string kept in flash (PSTR, PROGMEM): constant text costs no RAM. */
void serial_write_text_P(const char *text);
void serial_write_uint(uint16_t value);
/* Waits until every queued byte has left, e.g. before a reset. */
void serial_flush(void);

#endif
