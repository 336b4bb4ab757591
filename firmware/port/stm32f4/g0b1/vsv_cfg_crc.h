/**
 * @file vsv_cfg_crc.h
 * @brief CRC-32 (IEEE 802.3, reflected 0xEDB88320, init/xorout 0xFFFFFFFF) of a float
 *        controller configuration's bytes: ties the generated fixed-point tables
 *        (vsv_mcu_q_config_gen.h) to the float configuration they were converted from, so the
 *        fixed-point node adapter (vsv_controller_on_q.c) refuses any other float config.
 *        vsv_controller_config_t has only 4-byte members (no padding), identical on the host
 *        and on Arm EABI. Bitwise (no table): ~10 instructions per bit, run at init only.
 */
#ifndef VSV_CFG_CRC_H
#define VSV_CFG_CRC_H

#include <stddef.h>
#include <stdint.h>

static inline uint32_t vsv_cfg_crc32(const void *data, size_t n) {
  const uint8_t *p = (const uint8_t *)data;
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0u; i < n; ++i) {
    c ^= p[i];
    for (uint32_t b = 0u; b < 8u; ++b) {
      c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
  }
  return c ^ 0xFFFFFFFFu;
}

#endif /* VSV_CFG_CRC_H */
