/* The body bus's master side (see body_bus.h). */
#include "body_bus.h"

#include <string.h>

#include "stm32f1.h"

static dxl_packet request, answer;
static uint8_t bytes[DXL_MAX_PACKET];

static void send(body_bus* b, size_t n) {
  if (b->send)
    b->send(b->port, bytes, n);
  else
    uart_write(b->port, bytes, n);
}

void body_bus_send(body_bus* b, const dxl_packet* p) {
  const size_t n = dxl_encode(p, bytes, sizeof bytes);
  if (n > 0) send(b, n);
}

/* Sends the request and waits for the status packet of its device. */
static int transact(body_bus* b) {
  const size_t n = dxl_encode(&request, bytes, sizeof bytes);
  const uint32_t start = b->now_ms();
  uint8_t byte;
  if (n == 0) return 0;
  while (uart_read(b->port, &byte, 1) == 1) { /* a late answer to an earlier request */
  }
  dxl_decoder_init(&b->decoder);
  send(b, n);
  while (b->now_ms() - start < b->timeout_ms) {
    if (uart_read(b->port, &byte, 1) != 1) {
      wait_for_interrupt(); /* the byte's or the clock's interrupt wakes it */
      continue;
    }
    if (dxl_decoder_push(&b->decoder, byte, &answer) && answer.id == request.id) {
      if (answer.code != 0) break;
      return 1;
    }
  }
  ++b->errors;
  return 0;
}

int body_bus_read(body_bus* b, uint8_t id, uint8_t address, uint8_t count, uint8_t* out) {
  request.id = id;
  request.code = DXL_READ;
  request.count = 2;
  request.params[0] = address;
  request.params[1] = count;
  if (!transact(b)) return 0;
  if (answer.count != count) {
    ++b->errors;
    return 0;
  }
  memcpy(out, answer.params, count);
  return 1;
}

int body_bus_write(body_bus* b, uint8_t id, uint8_t address, const uint8_t* data, uint8_t count) {
  if (count + 1u > DXL_MAX_PARAMS) return 0;
  request.id = id;
  request.code = DXL_WRITE;
  request.count = (uint8_t)(count + 1u);
  request.params[0] = address;
  memcpy(request.params + 1, data, count);
  return transact(b);
}
