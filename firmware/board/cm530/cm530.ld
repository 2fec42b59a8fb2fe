/* The cm530 board: STM32F103RE, the application above the Robotis bootloader at 0x08003000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08003000, LENGTH = 512K - 12K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 64K
}
INCLUDE stm32f1-sections.ld
