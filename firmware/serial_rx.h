/*
 * serial_rx.h - the receive side's logic, without registers (serial.c's receive interrupt feeds
 * it, and host tests run it): the real-time requests picked off the stream.
 */
#ifndef SERIAL_RX_H
#define SERIAL_RX_H

#include <stdint.h>

/* The pending real-time requests (SERIAL_RT_ bits of serial.h) after the byte `byte` arrived,
 * or 0 when `byte` is not a real-time byte. The main loop runs a stop before a resume, so a
 * stop clears a resume still pending: "~!" ends stopped, "!~" stops and then resumes. */
uint8_t serial_rx_realtime(uint8_t pending, uint8_t byte);

#endif
