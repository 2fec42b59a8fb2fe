/* The cm530 board: the BIOLOID's CM-530 (STM32F103RE, 8 MHz crystal, 72 MHz), the PC's link
 * through the ZIG-110A on UART5 (TX PC12, RX PD2) at its fixed 57 600 baud
 * (../shared/notes/hardware.md); the motions played from the motion book built into the image
 * on the servos (servos.h), the IR sensors read on three OLLO ports (ir_ports.h). What it does
 * not read, and says so instead of pretending: a fall (no gyro is read), the camera's regions
 * (the HaViMo2's protocol on the Dynamixel bus is not implemented) — firmware/README.md. */
#include "board.h"
#include "clock.h"
#include "ir_ports.h"
#include "servos.h"
#include "stm32f1.h"
#include "uart.h"

#define CORE_HZ 72000000u
#define APB1_HZ 36000000u
#define APB2_HZ 72000000u
#define ZIGBEE_BAUD 57600u

static uart zigbee;

void uart5_handler(void) {
  uart_isr(&zigbee);
}

/* HSE 8 MHz x 9 = 72 MHz; APB1 at half (its limit is 36 MHz); two flash wait states. */
static void clocks_72mhz(void) {
  RCC_CR |= 1u << 16;              /* HSEON */
  while (!(RCC_CR & (1u << 17))) { /* HSERDY */
  }
  FLASH_ACR = 0x12u;                              /* prefetch on, latency 2 */
  RCC_CFGR = (7u << 18) | (1u << 16) | (4u << 8); /* PLLMUL x9, PLL from HSE, APB1 = HCLK / 2 */
  RCC_CR |= 1u << 24;                             /* PLLON */
  while (!(RCC_CR & (1u << 25))) {                /* PLLRDY */
  }
  RCC_CFGR |= 2u; /* SYSCLK from the PLL */
  while ((RCC_CFGR & (3u << 2)) != (2u << 2)) {
  }
}

void board_init(void) {
  clocks_72mhz();
  RCC_APB2ENR |= RCC_APB2_AFIO | RCC_APB2_GPIOC | RCC_APB2_GPIOD;
  RCC_APB1ENR |= RCC_APB1_UART5;
  gpio_mode(2, 12, 0xBu); /* PC12, ZIGBEE_TXD: alternate-function push-pull, 50 MHz */
  gpio_mode(3, 2, 0x4u);  /* PD2, ZIGBEE_RXD: floating input */
  clock_init(CORE_HZ);
  uart_init(&zigbee, UART5_BASE, APB1_HZ / ZIGBEE_BAUD, IRQ_UART5);
  ir_ports_init();
  servos_init(APB2_HZ);
}

uint32_t board_ms(void) {
  return clock_ms();
}

size_t board_link_read(uint8_t* out, size_t max) {
  return uart_read(&zigbee, out, max);
}

void board_link_write(const uint8_t* bytes, size_t size) {
  uart_write(&zigbee, bytes, size);
}

int board_start_motion(uint8_t motion, int16_t angle_cdeg) {
  return servos_start(motion, angle_cdeg, clock_ms());
}

int board_motion_ended(pfl_status* result) {
  return servos_ended(clock_ms(), result);
}

void board_stop(int new_session) {
  (void)new_session; /* the robot stays where it is in either case */
  servos_halt();
}

int board_read_sensors(pfl_sensor* m) {
  static const pfl_sensor none;
  *m = none;
  m->time_ms = clock_ms();
  ir_ports_read(m->ir_adc);
  m->pan_cdeg = servos_pan_cdeg();
  return 1;
}

uint32_t board_random(void) {
  return clock_random();
}

void board_report(const uint32_t counters[], unsigned count) {
  (void)counters; /* no body device to report to */
  (void)count;
}

void board_idle(void) {
  wait_for_interrupt();
}

void board_fault(void) {
  servos_halt();
}
