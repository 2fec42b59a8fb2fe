/* The cm530 board: the BIOLOID's CM-530 (STM32F103RE, 8 MHz crystal, 72 MHz), the PC's link
 * through the ZIG-110A on UART5 (TX PC12, RX PD2) at its fixed 57 600 baud
 * (../shared/notes/hardware.md). What this board does not have yet, and says so to the PC
 * instead of pretending: the motion-page player that would drive the 18 AX-12A servos over the
 * Dynamixel bus (USART1 on PB6/PB7 with the direction pins PB4/PB5) through the stock walking
 * pages, and the IR ports' ADC channels (to measure on the board). Every motion is answered
 * refused and the sensor frames carry no readings (firmware/README.md). */
#include "board.h"
#include "clock.h"
#include "stm32f1.h"
#include "uart.h"

#define CORE_HZ 72000000u
#define APB1_HZ 36000000u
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
  /* PC12: alternate-function push-pull, 50 MHz (0xB); PD2: floating input (0x4). */
  GPIO_CRH(2) = (GPIO_CRH(2) & ~(0xFu << 16)) | (0xBu << 16);
  GPIO_CRL(3) = (GPIO_CRL(3) & ~(0xFu << 8)) | (0x4u << 8);
  clock_init(CORE_HZ);
  uart_init(&zigbee, UART5_BASE, APB1_HZ / ZIGBEE_BAUD, IRQ_UART5);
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
  (void)motion;
  (void)angle_cdeg;
  return 0; /* no motion-page player yet: the PC is told the motion was refused */
}

int board_motion_ended(pfl_status* result) {
  (void)result;
  return 0;
}

void board_stop(int new_session) {
  (void)new_session; /* nothing moves */
}

int board_read_sensors(pfl_sensor* m) {
  static const pfl_sensor none;
  *m = none;
  m->time_ms = clock_ms();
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

void board_fault(void) {}
