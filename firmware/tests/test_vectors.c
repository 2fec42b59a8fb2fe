/* The firmware library against firmware/test-vectors.txt (written from the spec, not from this
 * code): every line is packed and encoded to the expected bytes, and the expected bytes are
 * decoded back to the fields. Exit status 0 when all pass. Host only (uses stdio). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pfnav_link.h"

static int failures = 0;

static void fail(int line, const char* what) {
  fprintf(stderr, "test-vectors.txt:%d: %s\n", line, what);
  ++failures;
}

/* The value of "key=" in a line, as a long; 0 when absent. */
static long field(const char* line, const char* key) {
  char pattern[32];
  const char* at;
  snprintf(pattern, sizeof pattern, " %s=", key);
  at = strstr(line, pattern);
  return at ? strtol(at + strlen(pattern), NULL, 10) : 0;
}

static size_t expected_bytes(const char* line, uint8_t* out, size_t cap) {
  const char* hex = strstr(line, " = ");
  size_t n = 0;
  if (!hex) return 0;
  for (hex += 3; hex[0] && hex[1] && n < cap; hex += 2) {
    unsigned v;
    if (sscanf(hex, "%2x", &v) != 1) break;
    out[n++] = (uint8_t)v;
  }
  return n;
}

static const uint8_t vector_key[PFL_KEY_SIZE] = {0, 1, 2,  3,  4,  5,  6,  7,
                                                 8, 9, 10, 11, 12, 13, 14, 15};

/* Encodes f (with the vectors' key when the line says key=1) to the expected bytes, and decodes
 * those bytes back into *decoded: one frame, with the same session, authentic under the key. */
static void check_frame(int ln, const pfl_frame* f, const uint8_t* key, const uint8_t* want,
                        size_t want_size, pfl_frame* decoded) {
  uint8_t got[PFL_MAX_FRAME];
  pfl_decoder d;
  size_t i, size = pfl_encode(f, key, got, sizeof got);
  int frames = 0;
  if (size != want_size || memcmp(got, want, size) != 0) fail(ln, "encoding differs");
  pfl_decoder_init(&d);
  for (i = 0; i < want_size; ++i) {
    pfl_decoder_push(&d, want[i]);
    while (pfl_decoder_next(&d, decoded)) ++frames;
  }
  if (frames != 1) fail(ln, "the expected bytes do not decode to one frame");
  if (decoded->session != f->session || decoded->seq != f->seq || decoded->ack != f->ack)
    fail(ln, "header fields");
  if (key && !pfl_authentic(decoded, key)) fail(ln, "the tag does not verify");
  if (!key && decoded->authenticated) fail(ln, "an untagged frame decoded as tagged");
}

/* The bytes of "data=HEX" in a line. */
static size_t data_bytes(const char* line, uint8_t* out, size_t cap) {
  size_t n = 0;
  const char* hex = strstr(line, "data=") + 5;
  unsigned v;
  while (n < cap && hex[0] != ' ' && sscanf(hex, "%2x", &v) == 1) {
    out[n++] = (uint8_t)v;
    hex += 2;
  }
  return n;
}

static void parse_regions(const char* line, pfl_sensor* m) {
  const char* at = strstr(line, " regions=");
  m->region_count = 0;
  if (!at || at[9] == '-') return;
  at += 9;
  while (m->region_count < PFL_MAX_REGIONS) {
    unsigned v[8];
    pfl_region* r = &m->regions[m->region_count];
    if (sscanf(at, "%u:%u:%u:%u:%u:%u:%u:%u", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
               &v[7]) != 8)
      break;
    r->color = (uint8_t)v[0];
    r->pixels = (uint16_t)v[1];
    r->cx16 = (uint16_t)v[2];
    r->cy16 = (uint16_t)v[3];
    r->min_x = (uint8_t)v[4];
    r->max_x = (uint8_t)v[5];
    r->min_y = (uint8_t)v[6];
    r->max_y = (uint8_t)v[7];
    ++m->region_count;
    at = strchr(at, ';');
    if (!at || at > strstr(line, " = ")) break;
    ++at;
  }
}

int main(int argc, char** argv) {
  char line[1024];
  int ln = 0, checked = 0;
  FILE* in = fopen(argc > 1 ? argv[1] : "test-vectors.txt", "r");
  if (!in) {
    fprintf(stderr, "cannot open the test vectors\n");
    return 2;
  }
  while (fgets(line, sizeof line, in)) {
    uint8_t want[PFL_MAX_FRAME];
    size_t want_size = expected_bytes(line, want, sizeof want);
    pfl_frame f, back;
    const uint8_t* key;
    ++ln;
    if (line[0] == '#' || line[0] == '\n') continue;
    memset(&f, 0, sizeof f);
    memset(&back, 0, sizeof back);
    f.seq = (uint8_t)field(line, "seq");
    f.ack = (uint8_t)field(line, "ack");
    f.session = (uint32_t)field(line, "session");
    key = field(line, "key") ? vector_key : NULL;
    ++checked;
    if (strncmp(line, "crc16 ", 6) == 0) {
      uint8_t data[64];
      const size_t n = data_bytes(line, data, sizeof data);
      if (pfl_crc16(data, n, PFL_CRC_INIT) != (uint16_t)((want[0] << 8) | want[1]))
        fail(ln, "CRC differs");
    } else if (strncmp(line, "siphash ", 8) == 0) {
      uint8_t data[64];
      const size_t n = data_bytes(line, data, sizeof data);
      const uint64_t tag = pfl_siphash24(vector_key, data, n);
      int i;
      for (i = 0; i < 8; ++i)
        if (want_size != 8 || want[i] != (uint8_t)(tag >> (8 * i))) fail(ln, "SipHash differs");
    } else if (strncmp(line, "hello ", 6) == 0 || strncmp(line, "welcome ", 8) == 0) {
      const int is_hello = line[0] == 'h';
      uint32_t nonce = 0;
      const uint32_t want_nonce = (uint32_t)field(line, "nonce");
      if (is_hello)
        pfl_pack_hello(want_nonce, &f);
      else
        pfl_pack_welcome(want_nonce, &f);
      check_frame(ln, &f, key, want, want_size, &back);
      if (!(is_hello ? pfl_unpack_hello(&back, &nonce) : pfl_unpack_welcome(&back, &nonce)) ||
          nonce != want_nonce)
        fail(ln, "hello/welcome fields");
    } else if (strncmp(line, "rc100 ", 6) == 0) {
      uint8_t got[PFL_RC100_SIZE];
      pfl_rc100_decoder d;
      uint16_t value = 0;
      int i, packets = 0;
      pfl_rc100_encode((uint16_t)field(line, "value"), got);
      if (want_size != PFL_RC100_SIZE || memcmp(got, want, PFL_RC100_SIZE) != 0)
        fail(ln, "RC-100 packet differs");
      pfl_rc100_init(&d);
      for (i = 0; i < (int)PFL_RC100_SIZE; ++i) packets += pfl_rc100_push(&d, want[i], &value);
      if (packets != 1 || value != (uint16_t)field(line, "value")) fail(ln, "RC-100 decode");
    } else if (strncmp(line, "command ", 8) == 0) {
      pfl_command m = {0, 0}, out;
      m.motion = (uint8_t)field(line, "motion");
      m.angle_cdeg = (int16_t)field(line, "angle_cdeg");
      pfl_pack_command(&m, &f);
      check_frame(ln, &f, key, want, want_size, &back);
      if (!pfl_unpack_command(&back, &out) || out.motion != m.motion ||
          out.angle_cdeg != m.angle_cdeg || back.seq != f.seq || back.ack != f.ack)
        fail(ln, "command fields");
    } else if (strncmp(line, "status ", 7) == 0) {
      pfl_status m, out;
      memset(&m, 0, sizeof m); /* padding too: the structs are compared whole */
      memset(&out, 0, sizeof out);
      m.command_seq = (uint8_t)field(line, "command_seq");
      m.state = (uint8_t)field(line, "state");
      m.duration_ms = (uint32_t)field(line, "duration_ms");
      m.moved_mm = (uint16_t)field(line, "moved_mm");
      m.steps = (uint8_t)field(line, "steps");
      m.outcome = (uint8_t)field(line, "outcome");
      pfl_pack_status(&m, &f);
      check_frame(ln, &f, key, want, want_size, &back);
      if (!pfl_unpack_status(&back, &out) || memcmp(&out, &m, sizeof m) != 0)
        fail(ln, "status fields");
    } else if (strncmp(line, "heartbeat ", 10) == 0) {
      uint32_t t = 0;
      pfl_pack_heartbeat((uint32_t)field(line, "time_ms"), &f);
      check_frame(ln, &f, key, want, want_size, &back);
      if (!pfl_unpack_heartbeat(&back, &t) || t != (uint32_t)field(line, "time_ms"))
        fail(ln, "heartbeat fields");
    } else if (strncmp(line, "sensor ", 7) == 0) {
      pfl_sensor m, out;
      unsigned ir[3] = {0, 0, 0};
      memset(&m, 0, sizeof m);
      memset(&out, 0, sizeof out);
      m.time_ms = (uint32_t)field(line, "time_ms");
      sscanf(strstr(line, " ir=") + 4, "%u,%u,%u", &ir[0], &ir[1], &ir[2]);
      m.ir_adc[0] = (uint16_t)ir[0];
      m.ir_adc[1] = (uint16_t)ir[1];
      m.ir_adc[2] = (uint16_t)ir[2];
      m.pan_cdeg = (int16_t)field(line, "pan_cdeg");
      m.flags = (uint8_t)field(line, "flags");
      parse_regions(line, &m);
      pfl_pack_sensor(&m, &f);
      check_frame(ln, &f, key, want, want_size, &back);
      if (!pfl_unpack_sensor(&back, &out) || memcmp(&out, &m, sizeof m) != 0)
        fail(ln, "sensor fields");
    } else {
      fail(ln, "unknown kind");
    }
  }
  fclose(in);
  if (checked == 0) fail(0, "no vectors");
  printf("%d test vectors, %d failures\n", checked, failures);
  return failures == 0 ? 0 : 1;
}
