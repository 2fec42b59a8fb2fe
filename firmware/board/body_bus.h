/* The Dynamixel master on the body bus (pfnav_dxl.h): one transaction at a time, an answer
 * awaited for at most a timeout. */
#ifndef PFNAV_BODY_BUS_H
#define PFNAV_BODY_BUS_H

#include <stddef.h>
#include <stdint.h>

#include "pfnav_dxl.h"
#include "uart.h"

typedef struct {
  uart* port;
  dxl_decoder decoder;
  uint32_t timeout_ms; /* of the board's clock */
  uint32_t (*now_ms)(void);
  /* Sends a packet; NULL: uart_write. A half-duplex bus turns its line around in it. */
  void (*send)(uart* port, const uint8_t* bytes, size_t size);
  uint32_t errors; /* unanswered transactions, error bits in an answer */
} body_bus;

/* Reads count bytes at address of the device id into out; 1 when answered without error. */
int body_bus_read(body_bus* b, uint8_t id, uint8_t address, uint8_t count, uint8_t* out);
/* Sends a packet that gets no answer (a broadcast, a SYNC WRITE). */
void body_bus_send(body_bus* b, const dxl_packet* p);
/* Writes count bytes at address; 1 when the device acknowledged it. */
int body_bus_write(body_bus* b, uint8_t id, uint8_t address, const uint8_t* data, uint8_t count);

#endif
