/* SysTick at 1 kHz (see clock.h). */
#include "clock.h"

#include "stm32f1.h"

static volatile uint32_t ticks;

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
