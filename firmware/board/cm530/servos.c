/* The servos on the CM-530's Dynamixel bus (see servos.h). */
#include "servos.h"

#include "body_bus.h"
#include "clock.h"
#include "pfnav_dxl.h"
#include "stm32f1.h"
#include "uart.h"

#define DXL_BAUD 1000000u
#define GOAL_POSITION 30u /* AX-12A control table: u16 */
#define PRESENT_POSITION 36u
#define ANSWER_MS 3u /* a servo answers within its return delay (0.5 ms by default) */
#define PORT_B 1u
#define PIN_TX_ENABLE 4u
#define PIN_RX_ENABLE 5u

extern const pfm_book pfm_stock_book; /* generated from a .mtn (scripts/firmware-image) */

static uart dxl_uart;
static body_bus bus;
static pfm_player player;
static dxl_packet packet;
static uint8_t ids[PFM_IDS];
static uint16_t goals[PFM_IDS];
static unsigned driven;
static uint32_t last_tick_ms;

void usart1_handler(void) {
  uart_isr(&dxl_uart);
}

/* The bus's line belongs to the sender until its last bit is out, then to the servos. */
static void half_duplex_send(uart* port, const uint8_t* bytes, size_t size) {
  GPIO_BSRR(PORT_B) = (1u << PIN_TX_ENABLE) | (1u << (PIN_RX_ENABLE + 16u));
  uart_write(port, bytes, size);
  uart_flush(port);
  while (!(USART_SR(port->base) & USART_SR_TC)) {
  }
  GPIO_BSRR(PORT_B) = (1u << (PIN_TX_ENABLE + 16u)) | (1u << PIN_RX_ENABLE);
}

static void send_pose(void) {
  unsigned i;
  for (i = 0; i < driven; ++i) goals[i] = player.pose[ids[i]];
  if (dxl_sync_write16(&packet, GOAL_POSITION, ids, goals, driven)) body_bus_send(&bus, &packet);
}

static void read_pose(uint16_t pose[PFM_IDS]) {
  const pfm_book* book = &pfm_stock_book;
  const int has_first = book->page_count > 1 && book->step_count > 0;
  unsigned i;
  for (i = 0; i < PFM_IDS; ++i) pose[i] = has_first ? book->steps[0].goal[i] : 512u;
  for (i = 0; i < driven; ++i) {
    uint8_t bytes[2];
    if (body_bus_read(&bus, ids[i], PRESENT_POSITION, 2, bytes)) pose[ids[i]] = dxl_get16(bytes);
  }
}

void servos_init(uint32_t apb2_hz) {
  uint16_t pose[PFM_IDS];
  unsigned i;
  RCC_APB2ENR |= RCC_APB2_GPIOB | RCC_APB2_AFIO | RCC_APB2_USART1;
  AFIO_MAPR = (AFIO_MAPR & ~AFIO_MAPR_SWJ_MASK) | AFIO_MAPR_SWJ_SWD_ONLY; /* PB4 from JTAG */
  gpio_mode(PORT_B, PIN_TX_ENABLE, 0x2u);
  gpio_mode(PORT_B, PIN_RX_ENABLE, 0x2u);
  gpio_mode(PORT_B, 6, 0xBu); /* DXL_TXD */
  gpio_mode(PORT_B, 7, 0x8u); /* DXL_RXD, pulled up by its output bit below */
  GPIO_BSRR(PORT_B) = (1u << 7) | (1u << (PIN_TX_ENABLE + 16u)) | (1u << PIN_RX_ENABLE);
  uart_init(&dxl_uart, USART1_BASE, apb2_hz / DXL_BAUD, IRQ_USART1);
  bus.port = &dxl_uart;
  bus.timeout_ms = ANSWER_MS;
  bus.now_ms = clock_ms;
  bus.send = half_duplex_send;
  dxl_decoder_init(&bus.decoder);
  for (i = 0; i < PFM_IDS; ++i)
    if (((pfm_stock_book.enabled >> i) & 1u) || i == pfm_stock_book.pan_servo)
      ids[driven++] = (uint8_t)i;
  read_pose(pose);
  pfm_init(&player, &pfm_stock_book, pose);
  send_pose();
}

int servos_start(uint8_t motion, int16_t angle_cdeg, uint32_t now_ms) {
  if (!pfm_start_motion(&player, motion, angle_cdeg)) return 0;
  last_tick_ms = now_ms;
  send_pose();
  return 1;
}

int servos_ended(uint32_t now_ms, pfl_status* result) {
  const int playing = pfm_tick(&player, now_ms - last_tick_ms);
  last_tick_ms = now_ms;
  send_pose();
  if (playing) return 0;
  result->state = PFL_DONE;
  result->duration_ms = player.elapsed_ms;
  result->moved_mm = pfm_nominal_mm(&player);
  result->steps = (uint8_t)(player.pages_begun > 255u ? 255u : player.pages_begun);
  result->outcome = player.broken ? PFL_OUT_ABORTED : 0u;
  return 1;
}

void servos_halt(void) {
  pfm_halt(&player);
  send_pose();
}

int16_t servos_pan_cdeg(void) {
  const uint8_t id = pfm_stock_book.pan_servo;
  if (id >= PFM_IDS) return 0;
  return (int16_t)(((int32_t)player.pose[id] - 512) * (int32_t)PFM_PAN_UNIT_CDEG);
}

uint32_t servos_errors(void) {
  return bus.errors;
}
