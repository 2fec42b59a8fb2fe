/* The IR ports' ADC (see ir_ports.h). */
#include "ir_ports.h"

#include "stm32f1.h"

#ifndef CM530_IR_FRONT
#define CM530_IR_FRONT 1
#endif
#ifndef CM530_IR_LEFT
#define CM530_IR_LEFT 2
#endif
#ifndef CM530_IR_RIGHT
#define CM530_IR_RIGHT 5
#endif

#if CM530_IR_FRONT < 1 || CM530_IR_FRONT > 6 || CM530_IR_LEFT < 1 || CM530_IR_LEFT > 6 || \
    CM530_IR_RIGHT < 1 || CM530_IR_RIGHT > 6
#error "the IR ports are the CM-530's ports 1..6"
#endif

#define PORT_A 0u
#define PORT_B 1u
#define PORT_C 2u
#define SETTLE_SPINS 600u /* about 30 us at 72 MHz: the multiplexer's output settles */

typedef struct {
  uint8_t gpio, plus, minus; /* SIG_MOT+ and SIG_MOT- */
} ollo_port;

/* Ports 1..6: SIG_MOT1+ PA0, 1- PA1, 2+ PA2, 2- PA3, 3+ PC6, 3- PC7, 4+ PC8, 4- PC9, 5+ PA8,
 * 5- PA11, 6+ PB8, 6- PB9. */
static const ollo_port ports[6] = {{PORT_A, 0, 1}, {PORT_A, 2, 3},  {PORT_C, 6, 7},
                                   {PORT_C, 8, 9}, {PORT_A, 8, 11}, {PORT_B, 8, 9}};
static const uint8_t sensors[3] = {CM530_IR_FRONT, CM530_IR_LEFT, CM530_IR_RIGHT};

static void spin(unsigned n) {
  volatile unsigned i;
  for (i = 0; i < n; ++i) {
  }
}

void ir_ports_init(void) {
  unsigned i;
  RCC_APB2ENR |= RCC_APB2_GPIOA | RCC_APB2_GPIOB | RCC_APB2_GPIOC | RCC_APB2_ADC1;
  RCC_CFGR = (RCC_CFGR & ~(3u << 14)) | RCC_CFGR_ADCPRE_DIV6;
  gpio_mode(PORT_C, 0, 0x0u); /* SIG_ADC0: analog */
  gpio_mode(PORT_A, 5, 0x0u); /* SIG_ADC1: analog */
  gpio_mode(PORT_C, 1, 0x2u); /* ADC_SELECT0, ADC_SELECT1: outputs */
  gpio_mode(PORT_C, 2, 0x2u);
  for (i = 0; i < 3; ++i) { /* each sensor's port powered: + high, - low */
    const ollo_port* p = &ports[sensors[i] - 1];
    gpio_mode(p->gpio, p->plus, 0x2u);
    gpio_mode(p->gpio, p->minus, 0x2u);
    GPIO_BSRR(p->gpio) = (1u << p->plus) | (1u << (p->minus + 16u));
  }
  ADC_SMPR1 |= 7u << 0;  /* channel 10: 239.5 cycles (the multiplexer's output is not stiff) */
  ADC_SMPR2 |= 7u << 15; /* channel 5 */
  ADC_CR2 |= ADC_CR2_ADON;
  spin(SETTLE_SPINS); /* t_STAB, 1 us */
  ADC_CR2 |= ADC_CR2_RSTCAL;
  while (ADC_CR2 & ADC_CR2_RSTCAL) {
  }
  ADC_CR2 |= ADC_CR2_CAL;
  while (ADC_CR2 & ADC_CR2_CAL) {
  }
}

static uint16_t read_port(unsigned port) {
  const unsigned select = (port - 1u) % 3u; /* ports 1/4: 00, 2/5: 01, 3/6: 10 (SELECT1 SELECT0) */
  GPIO_BSRR(PORT_C) =
      ((select & 1u) ? (1u << 1) : (1u << 17)) | ((select & 2u) ? (1u << 2) : (1u << 18));
  spin(SETTLE_SPINS);
  ADC_SQR3 = port <= 3u ? 10u : 5u;
  ADC_CR2 |= ADC_CR2_ADON; /* ADON again starts a conversion */
  while (!(ADC_SR & ADC_SR_EOC)) {
  }
  return (uint16_t)((ADC_DR & 0xFFFu) >> 2); /* 12 bits to the link's 10 */
}

void ir_ports_read(uint16_t out[3]) {
  unsigned i;
  for (i = 0; i < 3; ++i) out[i] = read_port(sensors[i]);
}
