/* The qemu board: STM32F100RB as QEMU's stm32vldiscovery has it. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 128K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 8K
}
INCLUDE stm32f1-sections.ld
