/* SPDX-License-Identifier: GPL-3.0-or-later */
/* serial.c - see serial.h. The transmit ring is single-producer single-consumer with 8-bit
 * indices, so neither side needs to disable interrupts. The receive ring (serial_rx.c) is read
 * with interrupts off for a few cycles: its count of lost LFs is written by both sides. */
#include "serial.h"

#include <avr/interrupt.h>
#include <avr/pgmspace.h>
#include <avr/wdt.h>
#include <util/delay.h>
#include <util/atomic.h>

#include "config.h"
#include "cpu_map.h"
#include "codes.h"
#include "serial_rx.h"

static serial_rx_ring_t rx;
static volatile uint8_t rt_requests;

static uint8_t tx_buffer[TX_BUFFER_BYTES];
static uint8_t tx_head;
static volatile uint8_t tx_tail;

void serial_init(void)
{
    UBRR0H = (uint8_t)(UART_UBRR_VALUE >> 8);
    UBRR0L = (uint8_t)UART_UBRR_VALUE;
    UCSR0A = UART_DOUBLE_SPEED ? (1 << U2X0) : 0;
    UCSR0C = (1 << UCSZ01) | (1 << UCSZ00); /* 8N1 */
    UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);
}

ISR(USART_RX_vect)
{
    uint8_t byte = UDR0;
    uint8_t rt = serial_rx_realtime(rt_requests, byte);
    if (rt) {
        rt_requests = rt;
        return;
    }
    serial_rx_put(&rx, byte);
}

ISR(USART_UDRE_vect)
{
    UDR0 = tx_buffer[tx_tail];
    tx_tail = (uint8_t)((tx_tail + 1) % TX_BUFFER_BYTES);
    if (tx_tail == tx_head) {
        UCSR0B &= ~(1 << UDRIE0);
    }
}

uint16_t serial_read(void)
{
    uint16_t value;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        value = serial_rx_get(&rx);
    }
    return value;
}

uint8_t serial_take_realtime(void)
{
    uint8_t requests;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        requests = rt_requests;
        rt_requests = 0;
    }
    return requests;
}

uint8_t serial_has_work(void)
{
    return serial_rx_has_data(&rx) || rt_requests != 0;
}

void serial_write(uint8_t byte)
{
    uint8_t next = (uint8_t)((tx_head + 1) % TX_BUFFER_BYTES);
    while (next == tx_tail) {
        wdt_reset(); /* a long listing drains at line speed; that is not a hang */
    }
    tx_buffer[tx_head] = byte;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        /* Atomic: the empty-ring interrupt clears UDRIE0 in the same register. */
        tx_head = next;
        UCSR0B |= (1 << UDRIE0);
    }
}

void serial_write_text_P(const char *text)
{
    char c;
    while ((c = (char)pgm_read_byte(text++)) != '\0') {
        serial_write((uint8_t)c);
    }
}

void serial_write_uint(uint16_t value)
{
    char digits[5];
    uint8_t n = 0;
    do {
        digits[n++] = (char)('0' + value % 10);
        value /= 10;
    } while (value != 0);
    while (n > 0) {
        serial_write((uint8_t)digits[--n]);
    }
}

void serial_flush(void)
{
    while (tx_tail != tx_head || !(UCSR0A & (1 << UDRE0))) {
        wdt_reset();
    }
    /* The last byte is still in the shift register: give it two byte times to leave. */
    _delay_us(2 * 10 * 1000000.0 / BAUD_RATE);
}
