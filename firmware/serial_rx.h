/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * serial_rx.h - the receive side's logic, without registers (serial.c's receive interrupt feeds
 * it, and host tests run it): the real-time requests picked off the stream, and the receive
 * ring for everything else.
 */
#ifndef SERIAL_RX_H
#define SERIAL_RX_H

#include <stdint.h>

#include "config.h"

/* The pending real-time requests (SERIAL_RT_ bits of serial.h) after the byte `byte` arrived,
 * or 0 when `byte` is not a real-time byte. The main loop runs a stop before a resume, so a
 * stop clears a resume still pending: "~!" ends stopped, "!~" stops and then resumes. */
uint8_t serial_rx_realtime(uint8_t pending, uint8_t byte);

/* Single producer (the receive interrupt: serial_rx_put) and single consumer (the main loop:
 * serial_rx_get), holding RX_BUFFER_BYTES - 1 bytes.
 *
 * Every LF that arrives ends exactly one line, so every line gets exactly one reply, even when
 * the host overruns the ring: once a byte finds no room, the receiver drops bytes, but counts
 * each LF it drops in lost_lines instead of dropping it, and stores nothing more until the
 * reader has read the ring empty and taken those LFs (marked SERIAL_LOST_BEFORE: error:7), so
 * they come in their place in the stream. */
typedef struct {
    uint8_t buffer[RX_BUFFER_BYTES];
    volatile uint8_t head;       /* written by the receiver */
    volatile uint8_t tail;       /* written by the reader */
    volatile uint8_t discarding; /* the line arriving has lost bytes: drop up to its LF */
    volatile uint8_t lost_lines; /* LFs of lines that lost bytes, owed to the reader */
} serial_rx_ring_t;

/* The receiver: one byte that is not a real-time byte. */
void serial_rx_put(serial_rx_ring_t *r, uint8_t byte);
/* The reader: the next byte (an LF possibly with SERIAL_LOST_BEFORE set), or SERIAL_NO_DATA.
 * It updates lost_lines, which the receiver also writes: on the AVR, call it with interrupts off. */
uint16_t serial_rx_get(serial_rx_ring_t *r);
/* Whether serial_rx_get has something to return. */
uint8_t serial_rx_has_data(const serial_rx_ring_t *r);

#endif
