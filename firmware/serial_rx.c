/* SPDX-License-Identifier: GPL-3.0-or-later */
/* serial_rx.c - see serial_rx.h. */
#include "serial_rx.h"

#include "codes.h"
#include "serial.h"

uint8_t serial_rx_realtime(uint8_t pending, uint8_t byte)
{
    switch (byte) {
    case RT_STATUS_QUERY: return pending | SERIAL_RT_STATUS;
    case RT_STOP: return (uint8_t)((pending & ~SERIAL_RT_RESUME) | SERIAL_RT_STOP);
    case RT_RESUME: return pending | SERIAL_RT_RESUME;
    case RT_SOFT_RESET: return pending | SERIAL_RT_RESET;
    default: return 0;
    }
}

void serial_rx_put(serial_rx_ring_t *r, uint8_t byte)
{
    uint8_t next = (uint8_t)((r->head + 1) % RX_BUFFER_BYTES);
    if (!r->discarding && r->lost_lines == 0 && next != r->tail) {
        r->buffer[r->head] = byte;
        r->head = next;
        return;
    }
    /* No room, or owed LFs still wait behind the ring's bytes: this byte is lost, and so is the
     * rest of its line, whose LF is owed to the reader. */
    if (byte == '\n') {
        if (r->lost_lines < UINT8_MAX) {
            r->lost_lines++;
        }
        r->discarding = 0;
    } else {
        r->discarding = 1;
    }
}

uint16_t serial_rx_get(serial_rx_ring_t *r)
{
    uint8_t tail = r->tail;
    if (tail != r->head) {
        uint8_t byte = r->buffer[tail];
        r->tail = (uint8_t)((tail + 1) % RX_BUFFER_BYTES);
        return byte;
    }
    if (r->lost_lines != 0) {
        r->lost_lines--;
        return '\n' | SERIAL_LOST_BEFORE;
    }
    return SERIAL_NO_DATA;
}

uint8_t serial_rx_has_data(const serial_rx_ring_t *r)
{
    return r->tail != r->head || r->lost_lines != 0;
}
