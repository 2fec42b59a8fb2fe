/* SysTick at 1 kHz (see clock.h). */
#include "clock.h"

#include "stm32f1.h"

static volatile uint32_t ticks;
static uint32_t random_state = 0x9E3779B9u;

void systick_handler(void) {
  ++ticks;
}

void clock_init(uint32_t core_hz) {
  SYST_RVR = core_hz / 1000u - 1u;
  SYST_CVR = 0;
  SYST_CSR = SYST_CSR_ENABLE | SYST_CSR_TICKINT | SYST_CSR_CLKSOURCE;
}

uint32_t clock_ms(void) {
  return ticks;
}

uint32_t clock_random(void) {
  random_state ^= SYST_CVR + ticks;
  random_state ^= random_state << 13;
  random_state ^= random_state >> 17;
  random_state ^= random_state << 5;
  return random_state;
}
