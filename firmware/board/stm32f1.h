/* The STM32F1 registers the boards use (RM0008), as plain addresses: no vendor headers. */
#ifndef PFNAV_STM32F1_H
#define PFNAV_STM32F1_H

#include <stdint.h>

#define REG32(address) (*(volatile uint32_t*)(address))

/* Reset and clock control. */
#define RCC_BASE 0x40021000u
#define RCC_CR REG32(RCC_BASE + 0x00u)
#define RCC_CFGR REG32(RCC_BASE + 0x04u)
#define RCC_APB2ENR REG32(RCC_BASE + 0x18u)
#define RCC_APB1ENR REG32(RCC_BASE + 0x1Cu)
#define RCC_APB2_AFIO (1u << 0)
#define RCC_APB2_GPIOA (1u << 2)
#define RCC_APB2_GPIOB (1u << 3)
#define RCC_APB2_GPIOC (1u << 4)
#define RCC_APB2_GPIOD (1u << 5)
#define RCC_APB2_ADC1 (1u << 9)
#define RCC_APB2_USART1 (1u << 14)
#define RCC_APB1_USART2 (1u << 17)
#define RCC_APB1_UART5 (1u << 20)

#define FLASH_ACR REG32(0x40022000u)

/* USART: status, data, baud rate, control. */
#define USART1_BASE 0x40013800u
#define USART2_BASE 0x40004400u
#define UART5_BASE 0x40005000u
#define USART_SR(base) REG32((base) + 0x00u)
#define USART_DR(base) REG32((base) + 0x04u)
#define USART_BRR(base) REG32((base) + 0x08u)
#define USART_CR1(base) REG32((base) + 0x0Cu)
#define USART_SR_ORE (1u << 3)
#define USART_SR_TC (1u << 6) /* the last byte has left the shift register */
#define USART_SR_RXNE (1u << 5)
#define USART_SR_TXE (1u << 7)
#define USART_CR1_RE (1u << 2)
#define USART_CR1_TE (1u << 3)
#define USART_CR1_RXNEIE (1u << 5)
#define USART_CR1_TXEIE (1u << 7)
#define USART_CR1_UE (1u << 13)

/* GPIO: configuration (4 bits a pin), output data, bit set/reset. */
#define GPIO_BASE(port) (0x40010800u + 0x400u * (port)) /* port 0 = A */
#define GPIO_CRL(port) REG32(GPIO_BASE(port) + 0x00u)
#define GPIO_CRH(port) REG32(GPIO_BASE(port) + 0x04u)
#define GPIO_BSRR(port) REG32(GPIO_BASE(port) + 0x10u)

/* A pin's 4 configuration bits (mode and CNF): 0x0 analog, 0x2 push-pull output, 0x4 floating
 * input, 0x8 pulled input, 0xB alternate-function push-pull. */
static inline void gpio_mode(unsigned port, unsigned pin, uint32_t mode) {
  volatile uint32_t* cr = pin < 8u ? &GPIO_CRL(port) : &GPIO_CRH(port);
  const unsigned shift = 4u * (pin % 8u);
  *cr = (*cr & ~(0xFu << shift)) | (mode << shift);
}

/* ADC1 (the CM-530's IR ports). */
#define ADC1_BASE 0x40012400u
#define ADC_SR REG32(ADC1_BASE + 0x00u)
#define ADC_CR2 REG32(ADC1_BASE + 0x08u)
#define ADC_SMPR1 REG32(ADC1_BASE + 0x0Cu) /* sample times of channels 10..17, 3 bits each */
#define ADC_SMPR2 REG32(ADC1_BASE + 0x10u) /* channels 0..9 */
#define ADC_SQR3 REG32(ADC1_BASE + 0x34u)
#define ADC_DR REG32(ADC1_BASE + 0x4Cu)
#define ADC_SR_EOC (1u << 1)
#define ADC_CR2_ADON (1u << 0)
#define ADC_CR2_CAL (1u << 2)
#define ADC_CR2_RSTCAL (1u << 3)
#define RCC_CFGR_ADCPRE_DIV6 (2u << 14) /* ADC clock: 72 MHz / 6 = 12 MHz (14 MHz at most) */

/* AFIO: the debug port's pins (PB3 and PB4 are JTAG's after reset). */
#define AFIO_MAPR REG32(0x40010004u)
#define AFIO_MAPR_SWJ_MASK (7u << 24)
#define AFIO_MAPR_SWJ_SWD_ONLY (2u << 24) /* JTAG off, SWD on: PB3, PB4, PA15 free */

/* Cortex-M3 core: SysTick and the NVIC. */
#define SYST_CSR REG32(0xE000E010u)
#define SYST_RVR REG32(0xE000E014u)
#define SYST_CVR REG32(0xE000E018u)
#define SYST_CSR_ENABLE (1u << 0)
#define SYST_CSR_TICKINT (1u << 1)
#define SYST_CSR_CLKSOURCE (1u << 2) /* the processor clock */
#define NVIC_ISER(n) REG32(0xE000E100u + 4u * (n))
#define NVIC_ICER(n) REG32(0xE000E180u + 4u * (n))
#define SCB_VTOR REG32(0xE000ED08u)

#define IRQ_USART1 37u
#define IRQ_USART2 38u
#define IRQ_UART5 53u

static inline void nvic_enable(unsigned irq) {
  NVIC_ISER(irq / 32u) = 1u << (irq % 32u);
}

static inline uint32_t irq_save(void) {
  uint32_t primask;
  __asm__ volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  return primask;
}

static inline void irq_restore(uint32_t primask) {
  __asm__ volatile("msr primask, %0" ::"r"(primask) : "memory");
}

static inline void wait_for_interrupt(void) {
  __asm__ volatile("wfi");
}

#endif
