/* Internals of the physical-units codec: raw limits and the float <-> raw conversion shared
 * by the controller-role and peer-role objects. For the codec's own sources and for tests
 * only (never installed, never included by another module). */
#ifndef VSV_CODEC_INTERNAL_H
#define VSV_CODEC_INTERNAL_H

#include <stdint.h>

#include "vsv/vsv_codec.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Raw limits (= DBC [min|max] / scale) and LSBs per unit (= 1 / scale). */
#define VSV_CODEC_POS_RAW_MAX 15000000
#define VSV_CODEC_POS_PER_M 5e7f /* exact in float */
#define VSV_CODEC_FORCE_RAW_MAX 8000000
#define VSV_CODEC_FORCE_PER_N 100.0f
#define VSV_CODEC_SPEED_RAW_MAX 8000000
#define VSV_CODEC_SPEED_PER_RAD_S 1e4f
#define VSV_CODEC_VOLT_RAW_MAX 3000000
#define VSV_CODEC_VOLT_PER_V 1e4f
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

/** Raw -> physical: raw / per_unit (correctly rounded when per_unit is exact). */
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
