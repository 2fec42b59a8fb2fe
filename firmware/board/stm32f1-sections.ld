/* The sections of every STM32F1 board (its MEMORY comes first): the vector table at the start
 * of FLASH, code and constants, .data copied from FLASH at reset, .bss zeroed, the stack at the
 * top of RAM. */
ENTRY(reset_handler)
_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack = 1024;

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : { *(.text*) *(.rodata*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  _sidata = LOADADDR(.data);
  .data : { _sdata = .; *(.data*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { _sbss = .; *(.bss*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
  ASSERT(_ebss + _min_stack <= _estack, "RAM: no room left for a 1 KiB stack")
}
