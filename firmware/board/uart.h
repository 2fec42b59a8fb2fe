/* An interrupt-driven UART: the receive interrupt fills a ring, the transmit-empty interrupt
 * drains one. A full receive ring drops the newest byte and counts it (the link's framing and
 * retransmission recover); a full transmit ring makes the writer wait. */
#ifndef PFNAV_UART_H
#define PFNAV_UART_H

#include <stddef.h>
#include <stdint.h>

#define UART_RX_SIZE 1024u /* powers of two: 90 ms of the PC at 115200 baud */
#define UART_TX_SIZE 256u

typedef struct {
  uint32_t base;
  volatile uint8_t rx[UART_RX_SIZE];
  volatile uint32_t rx_head, rx_tail; /* head: written by the interrupt */
  volatile uint8_t tx[UART_TX_SIZE];
  volatile uint32_t tx_head, tx_tail; /* tail: advanced by the interrupt */
  volatile uint32_t rx_overruns;      /* bytes lost: the ring full, or the hardware's overrun */
} uart;

/* brr: the baud-rate register's value for the bus clock and baud (clock / baud). */
void uart_init(uart* u, uint32_t base, uint32_t brr, unsigned irq);
size_t uart_read(uart* u, uint8_t* out, size_t max);
void uart_write(uart* u, const uint8_t* bytes, size_t size);
/* Waits until every byte written has gone to the hardware. */
void uart_flush(uart* u);
/* The interrupt handler's body for this UART. */
void uart_isr(uart* u);

#endif
