/* Internals of the physical-units codec: raw limits and the float <-> raw conversion shared
 * by the controller-role and peer-role objects. For the codec's own sources and for tests
 * only (never installed, never included by another module). */
#ifndef VSV_CODEC_INTERNAL_H
#define VSV_CODEC_INTERNAL_H

#include <stdint.h>

#include "vsv/vsv_codec.h"
#include "vsv_e2e_internal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Raw limits and LSBs per unit of the node's signals: vsv/vsv_codec.h (public: the node
 * converts raw values itself). */
#define VSV_CODEC_PRESS_RAW_MAX 50000
#define VSV_CODEC_PRESS_PER_PA 1e-3f

/* Compile-time check (C99 has no _Static_assert). */
#define VSV_CODEC_STATIC_ASSERT(name, cond) typedef char vsv_codec_assert_##name[(cond) ? 1 : -1]

/** Rounds half away from zero, exact for |v| < 2^31 (v finite). */
static inline int32_t vsv_codec_round(float v) {
  int32_t i;
  float frac;
  if (v >= 0.0f) {
    i = (int32_t)v;
    frac = v - (float)i;
    return (frac >= 0.5f) ? (i + 1) : i;
  }
  i = (int32_t)(-v);
  frac = -v - (float)i;
  return (frac >= 0.5f) ? -(i + 1) : -i;
}

/** Physical -> raw with saturation: x outside [x_min, x_max] gives the raw limit and sets
 *  *sat = 1; x inside is rounded to the nearest LSB and clamped to [r_min, r_max] (only the
 *  rounding of a limit value can reach past it). x must not be NaN (callers check first);
 *  infinities saturate. */
static inline int32_t vsv_codec_to_raw(float x, float per_unit, float x_min, float x_max,
                                       int32_t r_min, int32_t r_max, uint8_t *sat) {
  int32_t r;
  if (x > x_max) {
    *sat = 1u;
    return r_max;
  }
  if (x < x_min) {
    *sat = 1u;
    return r_min;
  }
  r = vsv_codec_round(x * per_unit);
  if (r > r_max) {
    r = r_max;
  }
  if (r < r_min) {
    r = r_min;
  }
  return r;
}

/** Raw -> physical: raw / per_unit (correctly rounded when per_unit is exact). The same
 *  expression as VSV_CODEC_POS_M & co. (vsv_codec.h). */
static inline float vsv_codec_from_raw(int32_t raw, float per_unit) {
  return (float)raw / per_unit;
}

#define VSV_CODEC_IS_NAN(x) ((x) != (x))

/* CRC-8 J1850 state after the data ID's two bytes (low, high) from the start value 0xFF: the
 * fast path (vsv_codec_fast.c) starts each frame's CRC there. Checked against the table by
 * tests/codec (CodecFastPath.CrcSeedsAreTheDataIdPrefix). */
#define VSV_CODEC_CRC_SEED_CMD 0x4Fu
#define VSV_CODEC_CRC_SEED_POS 0x03u
#define VSV_CODEC_CRC_SEED_FORCE 0xD7u
#define VSV_CODEC_CRC_SEED_SPEED 0x9Bu

/* Frame CRC (dlc 8): CRC-8 J1850 over the data ID (low, high byte) and data[1..7], unrolled,
 * from the state after the data ID (seed, a per-frame constant). */
static inline uint8_t vsv_codec_crc8_frame8(uint8_t seed, const uint8_t *d) {
  const uint8_t *t = vsv_e2e_crc8_table;
  uint8_t c = seed;
  c = t[(uint8_t)(c ^ d[1])];
  c = t[(uint8_t)(c ^ d[2])];
  c = t[(uint8_t)(c ^ d[3])];
  c = t[(uint8_t)(c ^ d[4])];
  c = t[(uint8_t)(c ^ d[5])];
  c = t[(uint8_t)(c ^ d[6])];
  c = t[(uint8_t)(c ^ d[7])];
  return (uint8_t)(c ^ VSV_E2E_CRC8_XOR);
}

/* VSV_CMD from its raw voltage: Counter 8|4, DriveEnable 12|1, Tick 16|16, Voltage 32|24
 * (two's complement), byte 7 0; then the CRC; the counter steps. */
static inline void vsv_codec_put_cmd(uint16_t tick, uint8_t drive_enable, uint32_t v, vsv_e2e_tx_t *tx,
                    vsv_can_frame_t *out) {
  uint8_t *d = out->data;
  out->id = (uint16_t)VSV_CODEC_ID_CMD;
  out->dlc = (uint8_t)VSV_CODEC_DLC;
  d[1] = (uint8_t)(tx->counter | ((drive_enable != 0u) ? 0x10u : 0u));
  d[2] = (uint8_t)(tick & 0xFFu);
  d[3] = (uint8_t)(tick >> 8);
  d[4] = (uint8_t)(v & 0xFFu);
  d[5] = (uint8_t)((v >> 8) & 0xFFu);
  d[6] = (uint8_t)((v >> 16) & 0xFFu);
  d[7] = 0u;
  d[VSV_E2E_CRC_BYTE] = vsv_codec_crc8_frame8((uint8_t)VSV_CODEC_CRC_SEED_CMD, d);
  tx->counter = (uint8_t)((tx->counter + 1u) & VSV_E2E_COUNTER_MASK);
}

/* Frame header check shared by the decoders. */
static inline int32_t vsv_codec_check_frame(const vsv_can_frame_t *frame, uint16_t id) {
  if (frame->id != id) {
    return VSV_CODEC_E_ID;
  }
  if (frame->dlc != VSV_CODEC_DLC) {
    return VSV_CODEC_E_LENGTH;
  }
  return VSV_OK;
}

#ifdef __cplusplus
}
#endif
#endif /* VSV_CODEC_INTERNAL_H */
