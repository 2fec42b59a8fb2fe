/* pfnav link protocol: framing, CRC, messages, RC-100 packets (see pfnav_link.h). */
#include "pfnav_link.h"

#include <string.h>

uint16_t pfl_crc16(const uint8_t* data, size_t size, uint16_t crc) {
  size_t i;
  int bit;
  for (i = 0; i < size; ++i) {
    crc = (uint16_t)(crc ^ (uint16_t)(data[i] << 8));
    for (bit = 0; bit < 8; ++bit)
      crc = (uint16_t)((crc & 0x8000u) ? ((unsigned)crc << 1) ^ 0x1021u : (unsigned)crc << 1);
  }
  return crc;
}

#define SENSOR_HEAD 14u /* time 4, ir 6, pan 2, flags 1, region count 1 */
#define REGION_SIZE 11u /* color 1, pixels 2, cx16 2, cy16 2, min/max x/y 4 */

/* The payload size each type must have (sensor: it depends on the region count). */
static int payload_size_ok(uint8_t type, uint8_t length) {
  switch (type) {
    case PFL_SENSOR:
      return length >= SENSOR_HEAD && length <= SENSOR_HEAD + REGION_SIZE * PFL_MAX_REGIONS &&
             (length - SENSOR_HEAD) % REGION_SIZE == 0;
    case PFL_COMMAND:
      return length == 4u;
    case PFL_STATUS:
      return length == 10u;
    case PFL_HEARTBEAT:
    case PFL_HELLO:
    case PFL_WELCOME:
      return length == 4u;
    default:
      return 0;
  }
}

static uint64_t rotl(uint64_t x, int b) {
  return (x << b) | (x >> (64 - b));
}

static uint64_t get64(const uint8_t* p) {
  uint64_t v = 0;
  int i;
  for (i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

#define SIPROUND       \
  do {                 \
    v0 += v1;          \
    v1 = rotl(v1, 13); \
    v1 ^= v0;          \
    v0 = rotl(v0, 32); \
    v2 += v3;          \
    v3 = rotl(v3, 16); \
    v3 ^= v2;          \
    v0 += v3;          \
    v3 = rotl(v3, 21); \
    v3 ^= v0;          \
    v2 += v1;          \
    v1 = rotl(v1, 17); \
    v1 ^= v2;          \
    v2 = rotl(v2, 32); \
  } while (0)

uint64_t pfl_siphash24(const uint8_t key[PFL_KEY_SIZE], const uint8_t* data, size_t size) {
  const uint64_t k0 = get64(key), k1 = get64(key + 8);
  uint64_t v0 = k0 ^ 0x736f6d6570736575ull, v1 = k1 ^ 0x646f72616e646f6dull,
           v2 = k0 ^ 0x6c7967656e657261ull, v3 = k1 ^ 0x7465646279746573ull, m;
  size_t i, full = size - size % 8u;
  int round;
  for (i = 0; i < full; i += 8) {
    m = get64(data + i);
    v3 ^= m;
    SIPROUND;
    SIPROUND;
    v0 ^= m;
  }
  m = (uint64_t)(size & 0xFFu) << 56;
  for (i = full; i < size; ++i) m |= (uint64_t)data[i] << (8u * (i - full));
  v3 ^= m;
  SIPROUND;
  SIPROUND;
  v0 ^= m;
  v2 ^= 0xFFu;
  for (round = 0; round < 4; ++round) SIPROUND;
  return v0 ^ v1 ^ v2 ^ v3;
}

static void put32(uint8_t* p, uint32_t v);
static uint32_t get32(const uint8_t* p);

/* The header's bytes from the version on (what the tag and the CRC cover, with the payload). */
static void put_header(const pfl_frame* f, int tagged, uint8_t* out) {
  out[0] = PFL_VERSION;
  out[1] = (uint8_t)(f->type | (tagged ? PFL_AUTHENTICATED : 0u));
  put32(out + 2, f->session);
  out[6] = f->seq;
  out[7] = f->ack;
  out[8] = f->length;
}

static uint64_t frame_tag(const pfl_frame* f, const uint8_t key[PFL_KEY_SIZE]) {
  uint8_t bytes[PFL_HEADER_SIZE - 2u + PFL_MAX_PAYLOAD];
  put_header(f, 1, bytes);
  memcpy(bytes + PFL_HEADER_SIZE - 2u, f->payload, f->length);
  return pfl_siphash24(key, bytes, PFL_HEADER_SIZE - 2u + f->length);
}

size_t pfl_encode(const pfl_frame* f, const uint8_t* key, uint8_t* out, size_t capacity) {
  size_t size, at;
  uint16_t crc;
  if (!payload_size_ok(f->type, f->length)) return 0;
  size = PFL_OVERHEAD + f->length + (key ? PFL_TAG_SIZE : 0u);
  if (capacity < size) return 0;
  out[0] = PFL_SYNC0;
  out[1] = PFL_SYNC1;
  put_header(f, key != NULL, out + 2);
  memcpy(out + PFL_HEADER_SIZE, f->payload, f->length);
  at = PFL_HEADER_SIZE + f->length;
  if (key) {
    uint64_t tag = frame_tag(f, key);
    int i;
    for (i = 0; i < 8; ++i) out[at + (size_t)i] = (uint8_t)(tag >> (8 * i));
    at += PFL_TAG_SIZE;
  }
  crc = pfl_crc16(out + 2, at - 2u, PFL_CRC_INIT);
  out[at] = (uint8_t)(crc >> 8);
  out[at + 1] = (uint8_t)(crc & 0xFFu);
  return size;
}

int pfl_authentic(const pfl_frame* f, const uint8_t key[PFL_KEY_SIZE]) {
  uint64_t want;
  uint8_t diff = 0;
  int i;
  if (!f->authenticated || f->length > PFL_MAX_PAYLOAD) return 0;
  want = frame_tag(f, key);
  for (i = 0; i < 8; ++i) diff |= (uint8_t)(f->tag[i] ^ (uint8_t)(want >> (8 * i)));
  return diff == 0; /* every byte compared: the time does not tell how much was right */
}

void pfl_decoder_init(pfl_decoder* d) {
  memset(d, 0, sizeof *d);
}

int pfl_decoder_push(pfl_decoder* d, uint8_t byte) {
  if (d->size >= sizeof d->buffer) return 0;
  d->buffer[d->size++] = byte;
  return 1;
}

static void drop(pfl_decoder* d, size_t n) {
  memmove(d->buffer, d->buffer + n, d->size - n);
  d->size -= n;
}

int pfl_decoder_next(pfl_decoder* d, pfl_frame* out) {
  while (d->size > 0) {
    size_t length, size, tag;
    uint8_t type;
    uint16_t crc;
    if (d->buffer[0] != PFL_SYNC0 || (d->size > 1 && d->buffer[1] != PFL_SYNC1)) {
      ++d->stats.dropped_bytes;
      drop(d, 1);
      continue;
    }
    if (d->size < PFL_HEADER_SIZE) return 0;
    length = d->buffer[10];
    type = (uint8_t)(d->buffer[3] & (uint8_t)~PFL_AUTHENTICATED);
    tag = (d->buffer[3] & PFL_AUTHENTICATED) ? PFL_TAG_SIZE : 0u;
    if (d->buffer[2] != PFL_VERSION || !payload_size_ok(type, (uint8_t)length)) {
      ++d->stats.header_errors;
      ++d->stats.dropped_bytes;
      drop(d, 1); /* look for a sync inside what we took for a header */
      continue;
    }
    size = PFL_OVERHEAD + length + tag;
    if (d->size < size) return 0;
    crc = pfl_crc16(d->buffer + 2, size - 4u, PFL_CRC_INIT);
    if ((uint16_t)((d->buffer[size - 2] << 8) | d->buffer[size - 1]) != crc) {
      ++d->stats.crc_errors;
      ++d->stats.dropped_bytes;
      drop(d, 1);
      continue;
    }
    out->type = type;
    out->session = get32(d->buffer + 4);
    out->seq = d->buffer[8];
    out->ack = d->buffer[9];
    out->length = (uint8_t)length;
    memcpy(out->payload, d->buffer + PFL_HEADER_SIZE, length);
    out->authenticated = tag ? 1u : 0u;
    memset(out->tag, 0, sizeof out->tag);
    if (tag) memcpy(out->tag, d->buffer + PFL_HEADER_SIZE + length, PFL_TAG_SIZE);
    drop(d, size);
    ++d->stats.frames;
    return 1;
  }
  return 0;
}

/* Little-endian field access. */
static void put16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}
static void put32(uint8_t* p, uint32_t v) {
  put16(p, (uint16_t)(v & 0xFFFFu));
  put16(p + 2, (uint16_t)(v >> 16));
}
static uint16_t get16(const uint8_t* p) {
  return (uint16_t)(p[0] | (p[1] << 8));
}
static uint32_t get32(const uint8_t* p) {
  return (uint32_t)get16(p) | ((uint32_t)get16(p + 2) << 16);
}

#define MAX_CDEG 18000 /* a turn of at most 180° */

void pfl_pack_sensor(const pfl_sensor* m, pfl_frame* f) {
  uint8_t* p = f->payload;
  size_t i, count = m->region_count > PFL_MAX_REGIONS ? PFL_MAX_REGIONS : m->region_count;
  f->type = PFL_SENSOR;
  f->length = (uint8_t)(SENSOR_HEAD + REGION_SIZE * count);
  put32(p, m->time_ms);
  for (i = 0; i < 3; ++i) put16(p + 4 + 2 * i, m->ir_adc[i]);
  put16(p + 10, (uint16_t)m->pan_cdeg);
  p[12] = m->flags;
  p[13] = (uint8_t)count;
  for (i = 0; i < count; ++i) {
    const pfl_region* r = &m->regions[i];
    uint8_t* q = p + SENSOR_HEAD + REGION_SIZE * i;
    q[0] = r->color;
    put16(q + 1, r->pixels);
    put16(q + 3, r->cx16);
    put16(q + 5, r->cy16);
    q[7] = r->min_x;
    q[8] = r->max_x;
    q[9] = r->min_y;
    q[10] = r->max_y;
  }
}

int pfl_unpack_sensor(const pfl_frame* f, pfl_sensor* m) {
  const uint8_t* p = f->payload;
  size_t i;
  if (f->type != PFL_SENSOR || !payload_size_ok(f->type, f->length)) return 0;
  if (p[13] != (f->length - SENSOR_HEAD) / REGION_SIZE) return 0;
  if ((p[12] & ~(PFL_FLAG_FALLEN | PFL_FLAG_BATTERY_LOW | PFL_FLAG_STOPPED)) != 0) return 0;
  m->time_ms = get32(p);
  for (i = 0; i < 3; ++i) {
    m->ir_adc[i] = get16(p + 4 + 2 * i);
    if (m->ir_adc[i] > 1023u) return 0; /* a 10-bit ADC */
  }
  m->pan_cdeg = (int16_t)get16(p + 10);
  if (m->pan_cdeg > 9000 || m->pan_cdeg < -9000) return 0;
  m->flags = p[12];
  m->region_count = p[13];
  for (i = 0; i < m->region_count; ++i) {
    pfl_region* r = &m->regions[i];
    const uint8_t* q = p + SENSOR_HEAD + REGION_SIZE * i;
    r->color = q[0];
    r->pixels = get16(q + 1);
    r->cx16 = get16(q + 3);
    r->cy16 = get16(q + 5);
    r->min_x = q[7];
    r->max_x = q[8];
    r->min_y = q[9];
    r->max_y = q[10];
    if (r->min_x > r->max_x || r->min_y > r->max_y) return 0;
  }
  return 1;
}

void pfl_pack_command(const pfl_command* m, pfl_frame* f) {
  f->type = PFL_COMMAND;
  f->length = 4;
  f->payload[0] = m->motion;
  put16(f->payload + 1, (uint16_t)m->angle_cdeg);
  f->payload[3] = 0; /* reserved: must be 0 */
}

int pfl_unpack_command(const pfl_frame* f, pfl_command* m) {
  if (f->type != PFL_COMMAND || f->length != 4u) return 0;
  m->motion = f->payload[0];
  m->angle_cdeg = (int16_t)get16(f->payload + 1);
  return m->motion < PFL_MOTION_COUNT && m->angle_cdeg <= MAX_CDEG && m->angle_cdeg >= -MAX_CDEG &&
         f->payload[3] == 0;
}

void pfl_pack_status(const pfl_status* m, pfl_frame* f) {
  f->type = PFL_STATUS;
  f->length = 10;
  f->payload[0] = m->command_seq;
  f->payload[1] = m->state;
  put32(f->payload + 2, m->duration_ms);
  put16(f->payload + 6, m->moved_mm);
  f->payload[8] = m->steps;
  f->payload[9] = m->outcome;
}

int pfl_unpack_status(const pfl_frame* f, pfl_status* m) {
  if (f->type != PFL_STATUS || f->length != 10u) return 0;
  m->command_seq = f->payload[0];
  m->state = f->payload[1];
  m->duration_ms = get32(f->payload + 2);
  m->moved_mm = get16(f->payload + 6);
  m->steps = f->payload[8];
  m->outcome = f->payload[9];
  return (m->state == PFL_RUNNING || m->state == PFL_DONE) && (m->outcome & 0xC0u) == 0;
}

void pfl_pack_heartbeat(uint32_t time_ms, pfl_frame* f) {
  f->type = PFL_HEARTBEAT;
  f->length = 4;
  put32(f->payload, time_ms);
}

int pfl_unpack_heartbeat(const pfl_frame* f, uint32_t* time_ms) {
  if (f->type != PFL_HEARTBEAT || f->length != 4u) return 0;
  *time_ms = get32(f->payload);
  return 1;
}

void pfl_pack_hello(uint32_t nonce, pfl_frame* f) {
  f->type = PFL_HELLO;
  f->length = 4;
  f->session = 0;
  put32(f->payload, nonce);
}

int pfl_unpack_hello(const pfl_frame* f, uint32_t* nonce) {
  if (f->type != PFL_HELLO || f->length != 4u || f->session != 0) return 0;
  *nonce = get32(f->payload);
  return 1;
}

void pfl_pack_welcome(uint32_t nonce, pfl_frame* f) {
  f->type = PFL_WELCOME;
  f->length = 4;
  put32(f->payload, nonce);
}

int pfl_unpack_welcome(const pfl_frame* f, uint32_t* nonce) {
  if (f->type != PFL_WELCOME || f->length != 4u || f->session == 0) return 0;
  *nonce = get32(f->payload);
  return 1;
}

void pfl_robot_init(pfl_robot* r, uint32_t watchdog_ms, uint32_t now_ms, const uint8_t* key) {
  memset(r, 0, sizeof *r);
  r->watchdog_ms = watchdog_ms;
  r->last_heard_ms = now_ms;
  r->key = key;
}

/* A HELLO: a new session when the robot is free, the same WELCOME again for its own PC. */
static pfl_robot_action hello(pfl_robot* r, uint32_t nonce, uint32_t now_ms, uint32_t random) {
  uint32_t id;
  if (r->session != 0 && nonce == r->pc_nonce) return PFL_ROBOT_WELCOME; /* its WELCOME lost */
  if (r->session != 0 && !r->stopped) {
    ++r->refused_hellos; /* a live PC holds the robot */
    return PFL_ROBOT_NONE;
  }
  id = random ^ (nonce * 0x9E3779B1u);
  if (id == 0 || id == r->session) id = ~id ^ 0x5A5A5A5Au; /* never 0, never the last one */
  r->session = id;
  r->pc_nonce = nonce;
  r->has_command = 0;
  r->last_command = 0;
  r->stopped = 0;
  r->last_heard_ms = now_ms;
  memset(&r->status, 0, sizeof r->status);
  ++r->sessions;
  return PFL_ROBOT_SESSION;
}

pfl_robot_action pfl_robot_receive(pfl_robot* r, const pfl_frame* f, uint32_t now_ms,
                                   uint32_t random, pfl_command* command) {
  uint32_t value;
  uint8_t ahead;
  if (r->key && !pfl_authentic(f, r->key)) {
    ++r->unauthenticated;
    return PFL_ROBOT_NONE;
  }
  if (f->type == PFL_HELLO) {
    if (!pfl_unpack_hello(f, &value)) {
      ++r->rejected;
      return PFL_ROBOT_NONE;
    }
    return hello(r, value, now_ms, random);
  }
  if (r->session == 0 || f->session != r->session) {
    ++r->foreign; /* an earlier session's frame (a replay, a PC that lost its session) */
    return PFL_ROBOT_NONE;
  }
  if (f->type == PFL_HEARTBEAT && pfl_unpack_heartbeat(f, &value)) {
    r->last_heard_ms = now_ms;
    r->stopped = 0;
    return PFL_ROBOT_NONE;
  }
  if (f->type != PFL_COMMAND || !pfl_unpack_command(f, command)) {
    ++r->rejected;
    return PFL_ROBOT_NONE;
  }
  r->last_heard_ms = now_ms;
  r->stopped = 0;
  /* Serial-number arithmetic: the PC numbers commands one by one from 1 in a session. */
  ahead = (uint8_t)(f->seq - r->last_command);
  if (r->has_command && ahead == 0) {
    ++r->duplicates;
    return PFL_ROBOT_REPLY;
  }
  if (ahead == 0 || ahead > PFL_WINDOW) {
    ++r->stale; /* a late copy, or a number no PC of this session has reached */
    return PFL_ROBOT_NONE;
  }
  r->has_command = 1;
  r->last_command = f->seq;
  ++r->commands;
  memset(&r->status, 0, sizeof r->status);
  r->status.command_seq = f->seq;
  r->status.state = PFL_RUNNING;
  return PFL_ROBOT_EXECUTE;
}

int pfl_robot_watchdog(pfl_robot* r, uint32_t now_ms) {
  if (r->stopped || (uint32_t)(now_ms - r->last_heard_ms) < r->watchdog_ms) return 0;
  r->stopped = 1;
  ++r->watchdog_stops;
  return 1;
}

void pfl_robot_finish(pfl_robot* r, uint32_t duration_ms, uint16_t moved_mm, uint8_t steps,
                      uint8_t outcome) {
  r->status.state = PFL_DONE;
  r->status.duration_ms = duration_ms;
  r->status.moved_mm = moved_mm;
  r->status.steps = steps;
  r->status.outcome = outcome;
}

static void address(pfl_robot* r, pfl_frame* f) {
  f->session = r->session;
  f->seq = r->tx_seq++;
  f->ack = r->last_command;
}

void pfl_robot_status_frame(pfl_robot* r, pfl_frame* f) {
  pfl_pack_status(&r->status, f);
  address(r, f);
}

void pfl_robot_welcome_frame(pfl_robot* r, pfl_frame* f) {
  pfl_pack_welcome(r->pc_nonce, f);
  address(r, f);
}

void pfl_robot_sensor_frame(pfl_robot* r, const pfl_sensor* m, pfl_frame* f) {
  pfl_pack_sensor(m, f);
  address(r, f);
}

void pfl_rc100_encode(uint16_t value, uint8_t out[PFL_RC100_SIZE]) {
  out[0] = 0xFF;
  out[1] = 0x55;
  out[2] = (uint8_t)(value & 0xFFu);
  out[3] = (uint8_t)~out[2];
  out[4] = (uint8_t)(value >> 8);
  out[5] = (uint8_t)~out[4];
}

void pfl_rc100_init(pfl_rc100_decoder* d) {
  memset(d, 0, sizeof *d);
}

int pfl_rc100_push(pfl_rc100_decoder* d, uint8_t byte, uint16_t* value) {
  d->buffer[d->size++] = byte;
  /* Keep the buffer starting at a possible FF 55 header (as Robotis' parser does). */
  while (d->size > 0 && (d->buffer[0] != 0xFF || (d->size > 1 && d->buffer[1] != 0x55))) {
    memmove(d->buffer, d->buffer + 1, --d->size);
    ++d->dropped_bytes;
  }
  if (d->size < PFL_RC100_SIZE) return 0;
  if ((d->buffer[2] ^ d->buffer[3]) == 0xFF && (d->buffer[4] ^ d->buffer[5]) == 0xFF) {
    *value = (uint16_t)(d->buffer[2] | (d->buffer[4] << 8));
    d->size = 0;
    ++d->packets;
    return 1;
  }
  ++d->rejected;
  memmove(d->buffer, d->buffer + 1, --d->size); /* resynchronise after the bad header */
  while (d->size > 0 && (d->buffer[0] != 0xFF || (d->size > 1 && d->buffer[1] != 0x55))) {
    memmove(d->buffer, d->buffer + 1, --d->size);
    ++d->dropped_bytes;
  }
  return 0;
}

uint16_t pfl_rc100_word(uint8_t channel, uint16_t value) {
  return (uint16_t)(((unsigned)channel << 12) | (value & 0x0FFFu));
}

#define PAN_MOTION 6u

uint16_t pfl_rc100_command_word(const pfl_command* c) {
  int deg = (c->angle_cdeg >= 0 ? c->angle_cdeg + 50 : c->angle_cdeg - 50) / 100; /* rounded */
  if (c->motion == PAN_MOTION) deg += 90;
  if (deg < 0) deg = -deg;
  if (deg > 255) deg = 255;
  return pfl_rc100_word(PFL_RC100_COMMAND, (uint16_t)(((unsigned)c->motion << 8) | (unsigned)deg));
}

int pfl_rc100_parse_command(uint16_t word, pfl_command* c) {
  const unsigned value = word & 0x0FFFu, motion = value >> 8, deg = value & 0xFFu;
  if ((word >> 12) != PFL_RC100_COMMAND || motion >= PFL_MOTION_COUNT || deg > 180u) return 0;
  c->motion = (uint8_t)motion;
  c->angle_cdeg = (int16_t)(motion == PAN_MOTION ? ((int)deg - 90) * 100 : (int)deg * 100);
  return 1;
}
