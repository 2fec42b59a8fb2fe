/* Reset and the vector table for the STM32F1 boards: copy .data from flash, zero .bss, run
 * main. Handlers a board does not define go to fault_handler, which stops the motors' board
 * (board_fault) and waits for the watchdog-less reset of a debugger. */
#include <stdint.h>

#include "stm32f1.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void _estack(void); /* the stack's top: a linker symbol, declared so it fits the table */
int main(void);
void board_fault(void);

void reset_handler(void);
void fault_handler(void);
void systick_handler(void) __attribute__((weak, alias("fault_handler")));
void usart1_handler(void) __attribute__((weak, alias("fault_handler")));
void usart2_handler(void) __attribute__((weak, alias("fault_handler")));
void uart5_handler(void) __attribute__((weak, alias("fault_handler")));

#define VECTORS (16 + 60) /* the core's 16 and the STM32F103's 60 interrupts */

__attribute__((section(".isr_vector"), used)) void (*const vector_table[VECTORS])(void) = {
    [0] = _estack,
    [1] = reset_handler,
    [2] = fault_handler,  /* NMI */
    [3] = fault_handler,  /* hard fault */
    [4] = fault_handler,  /* memory management */
    [5] = fault_handler,  /* bus fault */
    [6] = fault_handler,  /* usage fault */
    [11] = fault_handler, /* SVCall */
    [14] = fault_handler, /* PendSV */
    [15] = systick_handler,
    [16 + 37] = usart1_handler,
    [16 + 38] = usart2_handler,
    [16 + 53] = uart5_handler,
};

void reset_handler(void) {
  uint32_t* src = &_sidata;
  /* The table where this image put it (the CM-530's bootloader starts the application at
   * 0x08003000 with the vector table register still at its own). */
  SCB_VTOR = (uint32_t)(uintptr_t)vector_table;
  uint32_t* dst = &_sdata;
  while (dst < &_edata) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  (void)main();
  for (;;) {
  }
}

void fault_handler(void) {
  board_fault();
  for (;;) {
  }
}
