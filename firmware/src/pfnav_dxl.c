/* Dynamixel Protocol 1.0 packets and the body device's sensor block (see pfnav_dxl.h). */
#include "pfnav_dxl.h"

#include <string.h>

static uint8_t checksum(const uint8_t* bytes, size_t size) {
  unsigned sum = 0;
  size_t i;
  for (i = 0; i < size; ++i) sum += bytes[i];
  return (uint8_t)(~sum & 0xFFu);
}

size_t dxl_encode(const dxl_packet* p, uint8_t* out, size_t capacity) {
  const size_t size = (size_t)p->count + 6u;
  if (p->count > DXL_MAX_PARAMS || capacity < size) return 0;
  out[0] = 0xFFu;
  out[1] = 0xFFu;
  out[2] = p->id;
  out[3] = (uint8_t)(p->count + 2u);
  out[4] = p->code;
  memcpy(out + 5, p->params, p->count);
  out[size - 1] = checksum(out + 2, size - 3);
  return size;
}

int dxl_sync_write16(dxl_packet* p, uint8_t address, const uint8_t* ids, const uint16_t* values,
                     unsigned count) {
  unsigned i;
  if (2u + 3u * count > DXL_MAX_PARAMS) return 0;
  p->id = DXL_BROADCAST;
  p->code = DXL_SYNC_WRITE;
  p->count = (uint8_t)(2u + 3u * count);
  p->params[0] = address;
  p->params[1] = 2u;
  for (i = 0; i < count; ++i) {
    p->params[2u + 3u * i] = ids[i];
    dxl_put16(p->params + 3u + 3u * i, values[i]);
  }
  return 1;
}

void dxl_decoder_init(dxl_decoder* d) {
  memset(d, 0, sizeof *d);
}

/* Drops the buffer's first byte and everything before the next possible FF FF. */
static void resync(dxl_decoder* d) {
  size_t start = 1;
  while (start < d->size && d->buffer[start] != 0xFFu) ++start;
  d->stats.dropped_bytes += (uint32_t)start;
  memmove(d->buffer, d->buffer + start, d->size - start);
  d->size -= start;
}

int dxl_decoder_push(dxl_decoder* d, uint8_t byte, dxl_packet* out) {
  if (d->size < sizeof d->buffer) d->buffer[d->size++] = byte;
  for (;;) {
    if (d->size == 0) return 0;
    if (d->buffer[0] != 0xFFu || (d->size >= 2 && d->buffer[1] != 0xFFu)) {
      resync(d);
      continue;
    }
    /* FF FF FF...: the id is never FF, so the first FF is noise. */
    if (d->size >= 3 && d->buffer[2] == 0xFFu) {
      resync(d);
      continue;
    }
    if (d->size < 4) return 0;
    {
      const uint8_t length = d->buffer[3];
      const size_t size = (size_t)length + 4u;
      if (length < 2u || length > DXL_MAX_PARAMS + 2u) {
        resync(d);
        continue;
      }
      if (d->size < size) return 0;
      if (checksum(d->buffer + 2, size - 3) != d->buffer[size - 1]) {
        ++d->stats.checksum_errors;
        resync(d);
        continue;
      }
      out->id = d->buffer[2];
      out->code = d->buffer[4];
      out->count = (uint8_t)(length - 2u);
      memcpy(out->params, d->buffer + 5, out->count);
      ++d->stats.packets;
      memmove(d->buffer, d->buffer + size, d->size - size);
      d->size -= size;
      return 1;
    }
  }
}

void dxl_put16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}

void dxl_put32(uint8_t* p, uint32_t v) {
  dxl_put16(p, (uint16_t)(v & 0xFFFFu));
  dxl_put16(p + 2, (uint16_t)(v >> 16));
}

uint16_t dxl_get16(const uint8_t* p) {
  return (uint16_t)(p[0] | (p[1] << 8));
}

uint32_t dxl_get32(const uint8_t* p) {
  return (uint32_t)dxl_get16(p) | ((uint32_t)dxl_get16(p + 2) << 16);
}

/* The block is a sensor frame's payload (pfnav_link.c has the layout), padded to full size. */
#define SENSOR_HEAD 14u
#define REGION_SIZE 11u

void body_pack_sensors(const pfl_sensor* m, uint8_t out[BODY_SENSORS_SIZE]) {
  pfl_frame f;
  pfl_pack_sensor(m, &f);
  memset(out, 0, BODY_SENSORS_SIZE);
  memcpy(out, f.payload, f.length);
}

int body_unpack_sensors(const uint8_t in[BODY_SENSORS_SIZE], pfl_sensor* m) {
  pfl_frame f;
  if (in[13] > PFL_MAX_REGIONS) return 0;
  memset(&f, 0, sizeof f);
  f.type = PFL_SENSOR;
  f.length = (uint8_t)(SENSOR_HEAD + REGION_SIZE * in[13]);
  memcpy(f.payload, in, f.length);
  memset(m, 0, sizeof *m);
  return pfl_unpack_sensor(&f, m);
}
