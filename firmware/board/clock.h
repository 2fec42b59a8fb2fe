/* The time base: SysTick at 1 kHz. */
#ifndef PFNAV_CLOCK_H
#define PFNAV_CLOCK_H

#include <stdint.h>

/* core_hz: the processor clock SysTick counts. */
void clock_init(uint32_t core_hz);
uint32_t clock_ms(void); /* milliseconds since clock_init (wraps at 2^32) */
/* xorshift32 stirred by SysTick's counter: when a PC's HELLO comes depends on the outside world,
 * so session ids differ from boot to boot. */
uint32_t clock_random(void);

#endif
