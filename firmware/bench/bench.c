/* Instructions per frame, measured under QEMU's -icount (scripts/firmware-bench): with
 * `-icount shift=0` every instruction advances the virtual clock by 1 ns, so SysTick (24 MHz on
 * the stm32vldiscovery) counts instructions. Measured, on the qemu board's startup and UART:
 *   receive: the bytes of one command frame through the decoder and the session, and its
 *            RUNNING status encoded (what a frame from the PC costs);
 *   sensors: a body device's sensor block unpacked, packed into a sensor frame and encoded (what
 *            each 38 ms sensor frame costs, without the bus transfer);
 *   cycle:   one 38 ms period of the robot: a sensor frame, a heartbeat received and the
 *            motion-status poll's Dynamixel packet encoded and its answer decoded;
 *   servos:  one 10 ms tick of the cm530 board's motion player on a walk (18 servos
 *            interpolated) and the SYNC WRITE of their goals encoded (what the cm530 board adds
 *            to every motion poll, without the bus transfer); the book is the test's
 *            (firmware/tests/motions/sample.mtn).
 * Prints "bench NAME RUNS INSTRUCTIONS_PER_RUN" lines on USART1, then "bench done". */
#include <string.h>

#include "clock.h"
#include "pfnav_dxl.h"
#include "pfnav_link.h"
#include "pfnav_motion.h"
#include "stm32f1.h"
#include "uart.h"

#define CORE_HZ 24000000u
#define RUNS 2000u

static uart out;
static pfl_decoder decoder;
static pfl_robot session;
static pfl_frame frame;
static uint8_t bytes[PFL_MAX_FRAME];
static uint8_t pc_command[PFL_MAX_FRAME], pc_heartbeat[PFL_MAX_FRAME];
static size_t command_size, heartbeat_size;
static uint8_t block[BODY_SENSORS_SIZE];
static volatile uint32_t sink;
extern const pfm_book pfm_stock_book;
static pfm_player player;
static uint8_t servo_ids[18];

void usart1_handler(void) {
  uart_isr(&out);
}
void board_fault(void) {}

/* The virtual time in SysTick counts (1/24 µs each): ms ticks and the counter's position. */
static uint64_t now_counts(void) {
  uint32_t ms, counter;
  do {
    ms = clock_ms();
    counter = SYST_CVR;
  } while (ms != clock_ms());
  return (uint64_t)ms * (CORE_HZ / 1000u) + (CORE_HZ / 1000u - 1u - counter);
}

static void print(const char* s) {
  uart_write(&out, (const uint8_t*)s, strlen(s));
}

static void print_number(uint32_t v) {
  char digits[12];
  int n = 0;
  do {
    digits[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0);
  while (n > 0) uart_write(&out, (const uint8_t*)&digits[--n], 1);
}

/* Instructions per run: 1 ns per instruction, 1/24 µs per count. */
static void report(const char* name, uint64_t counts) {
  const uint64_t ns = counts * 1000u / (CORE_HZ / 1000000u);
  print("bench ");
  print(name);
  print(" ");
  print_number(RUNS);
  print(" ");
  print_number((uint32_t)((ns + RUNS / 2u) / RUNS));
  print("\n");
}

static size_t pc_frame(uint8_t type, uint8_t seq, uint8_t* to) {
  pfl_frame f;
  memset(&f, 0, sizeof f);
  if (type == PFL_COMMAND) {
    pfl_command c = {0, 0};
    pfl_pack_command(&c, &f);
  } else {
    pfl_pack_heartbeat(1000u, &f);
  }
  f.session = session.session;
  f.seq = seq;
  return pfl_encode(&f, 0, to, PFL_MAX_FRAME);
}

static void feed(const uint8_t* b, size_t n, uint32_t now) {
  size_t i;
  pfl_command c;
  for (i = 0; i < n; ++i) {
    pfl_decoder_push(&decoder, b[i]);
    while (pfl_decoder_next(&decoder, &frame)) {
      if (pfl_robot_receive(&session, &frame, now, 7u, &c) == PFL_ROBOT_EXECUTE) {
        pfl_robot_status_frame(&session, &frame);
        sink += (uint32_t)pfl_encode(&frame, session.key, bytes, sizeof bytes);
      }
    }
  }
}

static void sensor_frame(void) {
  pfl_sensor m;
  (void)body_unpack_sensors(block, &m);
  pfl_robot_sensor_frame(&session, &m, &frame);
  sink += (uint32_t)pfl_encode(&frame, session.key, bytes, sizeof bytes);
}

static void status_poll(void) {
  static dxl_packet request, answer;
  static dxl_decoder d;
  uint8_t packet[DXL_MAX_PACKET];
  size_t n, i;
  request.id = BODY_ID;
  request.code = DXL_READ;
  request.count = 2;
  request.params[0] = BODY_STATE;
  request.params[1] = BODY_STATUS_SIZE;
  sink += (uint32_t)dxl_encode(&request, packet, sizeof packet);
  /* its answer: ten bytes of state */
  request.code = 0;
  request.count = BODY_STATUS_SIZE;
  memset(request.params, 0, BODY_STATUS_SIZE);
  n = dxl_encode(&request, packet, sizeof packet);
  for (i = 0; i < n; ++i) sink += (uint32_t)dxl_decoder_push(&d, packet[i], &answer);
}

static void servo_tick(void) {
  dxl_packet packet;
  uint16_t goals[18];
  unsigned i;
  if (!pfm_tick(&player, 10)) (void)pfm_start_motion(&player, 2, 0); /* walk on */
  for (i = 0; i < 18u; ++i) goals[i] = player.pose[servo_ids[i]];
  (void)dxl_sync_write16(&packet, 30, servo_ids, goals, 18);
  sink += (uint32_t)dxl_encode(&packet, bytes, sizeof bytes);
}

int main(void) {
  uint16_t centre[PFM_IDS];
  pfl_sensor m;
  pfl_frame hello;
  uint32_t k;
  uint64_t t0;
  clock_init(CORE_HZ);
  uart_init(&out, USART1_BASE, CORE_HZ / 115200u, IRQ_USART1);
  pfl_decoder_init(&decoder);
  pfl_robot_init(&session, 500, 0, 0);
  pfl_pack_hello(1234u, &hello); /* a session, as a PC opens one */
  feed(bytes, pfl_encode(&hello, 0, bytes, sizeof bytes), 0);
  memset(&m, 0, sizeof m);
  m.ir_adc[0] = 300;
  m.region_count = 1;
  m.regions[0].pixels = 400;
  body_pack_sensors(&m, block);
  heartbeat_size = pc_frame(PFL_HEARTBEAT, 0, pc_heartbeat);

  t0 = now_counts();
  for (k = 0; k < RUNS; ++k) {
    command_size = pc_frame(PFL_COMMAND, (uint8_t)(k + 1u), pc_command);
    feed(pc_command, command_size, k);
  }
  /* the command frames' own encoding is the PC's work: measured alone and taken off */
  {
    const uint64_t total = now_counts() - t0;
    uint64_t encoding;
    t0 = now_counts();
    for (k = 0; k < RUNS; ++k)
      sink += (uint32_t)pc_frame(PFL_COMMAND, (uint8_t)(k + 1u), pc_command);
    encoding = now_counts() - t0;
    report("receive", total - encoding);
  }
  t0 = now_counts();
  for (k = 0; k < RUNS; ++k) sensor_frame();
  report("sensors", now_counts() - t0);
  t0 = now_counts();
  for (k = 0; k < RUNS; ++k) {
    sensor_frame();
    feed(pc_heartbeat, heartbeat_size, RUNS + k);
    status_poll();
  }
  report("cycle", now_counts() - t0);
  for (k = 0; k < 18u; ++k) servo_ids[k] = (uint8_t)(k + 1u);
  for (k = 0; k < PFM_IDS; ++k) centre[k] = 512u;
  pfm_init(&player, &pfm_stock_book, centre);
  (void)pfm_start_motion(&player, 2, 0);
  t0 = now_counts();
  for (k = 0; k < RUNS; ++k) servo_tick();
  report("servos", now_counts() - t0);
  print("bench done\n");
  uart_flush(&out);
  for (;;) {
  }
}
