/* The qemu board: QEMU's stm32vldiscovery (STM32F100RB, 24 MHz, 128 KiB flash, 8 KiB RAM). The
 * PC's link is USART1; the body is pfnav's simulator (`pfnav robot --body-bus`), a Dynamixel
 * device on USART2 (docs/body-bus.md). The robot's clock is SysTick's times the body's speed
 * register, so a simulator that runs 25 times faster than real time keeps the watchdog and the
 * sensor period in the robot's time. */
#include <string.h>

#include "board.h"
#include "body_bus.h"
#include "clock.h"
#include "pfnav_dxl.h"
#include "stm32f1.h"

#define CORE_HZ 24000000u
#define BAUD 115200u
#define BUS_TIMEOUT_MS 30u /* wall: a live body answers in under 1 ms, a busy host later */
/* QEMU's USART takes a byte only when the last one was read, so the host hands the guest one
 * byte per round of its main loop: an 86-byte sensor answer takes milliseconds, not the 0.9 ms
 * of the CM-530's 1 Mbps bus. At 25x the program would want one every 1.5 wall ms; reads closer
 * than these wall times give the last answer again (its body time says when it was sensed), and
 * a motion's end or start always reads afresh. */
#define SENSOR_REUSE_MS 4u
#define POLL_EVERY_MS 1u

static uart link_uart, bus_uart;
static body_bus bus;
static uint32_t speed = 1;
static uint8_t table[BODY_SENSORS_SIZE];
static pfl_sensor last_sensors;
static uint32_t last_sensors_ms, last_poll_ms;
static int sensors_fresh; /* last_sensors still describes the body */

void usart1_handler(void) {
  uart_isr(&link_uart);
}

void usart2_handler(void) {
  uart_isr(&bus_uart);
}

static uint32_t wall_ms(void) {
  return clock_ms();
}

void board_init(void) {
  RCC_APB2ENR |= RCC_APB2_GPIOA | RCC_APB2_AFIO | RCC_APB2_USART1;
  RCC_APB1ENR |= RCC_APB1_USART2;
  clock_init(CORE_HZ);
  uart_init(&link_uart, USART1_BASE, CORE_HZ / BAUD, IRQ_USART1);
  uart_init(&bus_uart, USART2_BASE, CORE_HZ / BAUD, IRQ_USART2);
  bus.port = &bus_uart;
  bus.timeout_ms = BUS_TIMEOUT_MS;
  bus.now_ms = wall_ms;
  dxl_decoder_init(&bus.decoder);
  /* The body first: its model and speed (it may start after the board). */
  for (;;) {
    if (body_bus_read(&bus, BODY_ID, BODY_MODEL_NUMBER, 6, table) &&
        dxl_get16(table) == BODY_MODEL) {
      speed = dxl_get16(table + BODY_SPEED);
      if (speed == 0) speed = 1;
      break;
    }
  }
  bus.errors = 0;
}

uint32_t board_ms(void) {
  return clock_ms() * speed;
}

size_t board_link_read(uint8_t* out, size_t max) {
  return uart_read(&link_uart, out, max);
}

void board_link_write(const uint8_t* bytes, size_t size) {
  uart_write(&link_uart, bytes, size);
}

int board_start_motion(uint8_t motion, int16_t angle_cdeg) {
  uint8_t w[4];
  sensors_fresh = 0;
  w[0] = motion;
  dxl_put16(w + 1, (uint16_t)angle_cdeg);
  w[3] = BODY_GO;
  return body_bus_write(&bus, BODY_ID, BODY_MOTION, w, sizeof w);
}

int board_motion_ended(pfl_status* result) {
  if (clock_ms() - last_poll_ms < POLL_EVERY_MS) return 0;
  last_poll_ms = clock_ms();
  if (!body_bus_read(&bus, BODY_ID, BODY_STATE, BODY_STATUS_SIZE, table)) return 0;
  if (table[0] != PFL_DONE) return 0;
  sensors_fresh = 0;
  memset(result, 0, sizeof *result);
  result->state = PFL_DONE;
  result->duration_ms = dxl_get32(table + (BODY_DURATION - BODY_STATE));
  result->moved_mm = dxl_get16(table + (BODY_MOVED - BODY_STATE));
  result->steps = table[BODY_STEPS - BODY_STATE];
  result->outcome = table[BODY_OUTCOME - BODY_STATE];
  return 1;
}

void board_stop(int new_session) {
  const uint8_t control = new_session ? BODY_STOP_SESSION : BODY_STOP_WATCHDOG;
  sensors_fresh = 0;
  /* Once more if the bus lost it: a robot that does not stop is the one thing not to risk. */
  if (!body_bus_write(&bus, BODY_ID, BODY_CONTROL, &control, 1))
    (void)body_bus_write(&bus, BODY_ID, BODY_CONTROL, &control, 1);
}

int board_read_sensors(pfl_sensor* m) {
  if (!sensors_fresh || clock_ms() - last_sensors_ms >= SENSOR_REUSE_MS) {
    if (!body_bus_read(&bus, BODY_ID, BODY_SENSORS, BODY_SENSORS_SIZE, table) ||
        !body_unpack_sensors(table, &last_sensors))
      return 0;
    last_sensors_ms = clock_ms();
    sensors_fresh = 1;
  }
  *m = last_sensors;
  return 1;
}

uint32_t board_random(void) {
  return clock_random();
}

void board_report(const uint32_t counters[], unsigned count) {
  uint8_t w[4 * BODY_FW_COUNT];
  unsigned i;
  if (count > BODY_FW_COUNT) count = BODY_FW_COUNT;
  for (i = 0; i < count; ++i) {
    uint32_t v = counters[i];
    if (i == BODY_FW_BUS_ERRORS) v += bus.errors;
    if (i == BODY_FW_RX_OVERRUNS) v += link_uart.rx_overruns;
    dxl_put32(w + 4 * i, v);
  }
  (void)body_bus_write(&bus, BODY_ID, BODY_FIRMWARE_STATS, w, (uint8_t)(4 * count));
}

void board_idle(void) {
  wait_for_interrupt();
}

void board_fault(void) {
  const uint8_t control = BODY_STOP_WATCHDOG;
  (void)body_bus_write(&bus, BODY_ID, BODY_CONTROL, &control, 1);
}
