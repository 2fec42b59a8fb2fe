/* The UART driver (see uart.h). */
#include "uart.h"

#include "stm32f1.h"

void uart_init(uart* u, uint32_t base, uint32_t brr, unsigned irq) {
  u->base = base;
  u->rx_head = u->rx_tail = u->tx_head = u->tx_tail = 0;
  u->rx_overruns = 0;
  USART_BRR(base) = brr;
  USART_CR1(base) = USART_CR1_UE | USART_CR1_TE | USART_CR1_RE | USART_CR1_RXNEIE;
  nvic_enable(irq);
}

size_t uart_read(uart* u, uint8_t* out, size_t max) {
  size_t n = 0;
  while (n < max && u->rx_tail != u->rx_head) {
    out[n++] = u->rx[u->rx_tail % UART_RX_SIZE];
    ++u->rx_tail;
  }
  return n;
}

/* Moves bytes from the ring to the data register while it is empty; the transmit interrupt
 * stays enabled only while bytes are left. Called with interrupts off or from the handler. */
static void pump(uart* u) {
  while (u->tx_tail != u->tx_head && (USART_SR(u->base) & USART_SR_TXE)) {
    USART_DR(u->base) = u->tx[u->tx_tail % UART_TX_SIZE];
    ++u->tx_tail;
  }
  if (u->tx_tail != u->tx_head)
    USART_CR1(u->base) |= USART_CR1_TXEIE;
  else
    USART_CR1(u->base) &= ~USART_CR1_TXEIE;
}

void uart_write(uart* u, const uint8_t* bytes, size_t size) {
  size_t i;
  for (i = 0; i < size; ++i) {
    while (u->tx_head - u->tx_tail >= UART_TX_SIZE) wait_for_interrupt();
    u->tx[u->tx_head % UART_TX_SIZE] = bytes[i];
    ++u->tx_head;
    if (u->tx_head - u->tx_tail == 1u || i + 1 == size) {
      const uint32_t saved = irq_save();
      pump(u);
      irq_restore(saved);
    }
  }
}

void uart_flush(uart* u) {
  while (u->tx_tail != u->tx_head) {
    const uint32_t saved = irq_save();
    pump(u);
    irq_restore(saved);
  }
}

void uart_isr(uart* u) {
  const uint32_t status = USART_SR(u->base);
  if (status & (USART_SR_RXNE | USART_SR_ORE)) {
    const uint8_t byte = (uint8_t)USART_DR(u->base); /* reading DR clears RXNE and ORE */
    if (status & USART_SR_ORE) ++u->rx_overruns;
    if (u->rx_head - u->rx_tail < UART_RX_SIZE) {
      u->rx[u->rx_head % UART_RX_SIZE] = byte;
      ++u->rx_head;
    } else {
      ++u->rx_overruns;
    }
  }
  pump(u);
}
