/**
 * @file vsv_g0b1_clock.c
 * @brief STM32G0B1 clock tree: SYSCLK = HCLK = PCLK = HSI16 (16 MHz, HSIDIV = 1), no PLL,
 *        0 flash wait states; FDCAN kernel clock = PCLK. Enough for the fixed-point law at
 *        1 kHz; a production build would run the PLL at 64 MHz from a crystal (HSE), as a CAN
 *        node needs (HSI16 is +-1 %).
 */
#include <stdint.h>

#include "vsv_g0b1.h"

uint32_t vsv_part_clock_init(void) {
  G0_RCC_CR &= ~G0_RCC_CR_HSIDIV_MASK;              /* HSISYS = HSI16 / 1 */
  G0_RCC_CFGR = 0u;                                 /* SW = HSISYS, AHB /1, APB /1 */
  G0_RCC_CCIPR2 &= ~G0_RCC_CCIPR2_FDCANSEL_MASK;    /* FDCAN kernel clock = PCLK */
  return 16000000u;
}
