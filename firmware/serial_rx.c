/* serial_rx.c - see serial_rx.h. */
#include "serial_rx.h"

#include "protocol.h"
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
