/**
 * @file vsv_q_f32.h
 * @brief IEEE-754 binary32 bit patterns <-> Q values in integer arithmetic only, so an image
 *        without an FPU (and without soft-float helpers) can take float-coded inputs (e.g. the
 *        bench's recorded measurements, a float-valued frame field) into the fixed-point law.
 *        Part of vsv_law_q: no floating point in the object file (test fixed_no_float).
 *
 * vsv_q_from_f32_bits(bits, frac, &raw): raw = floor(x 2^frac + 1/2) computed EXACTLY (round
 * half up, the convention of every vsv_q primitive), saturating to [INT32_MIN, INT32_MAX].
 *   - returns VSV_OK, or VSV_E_RANGE when x is NaN/inf (raw = 0) or saturated (raw = the limit);
 *   - subnormals and +-0 give 0; frac 0..62 (other values: VSV_E_RANGE, raw = 0).
 *   Difference from the host converter vsv_q_from_float (float arithmetic): that one forms
 *   floorf(ldexpf(x, frac) + 0.5f) in float, whose "+ 0.5f" rounds for |x 2^frac| >= 2^23 (and
 *   at 0.5 - 2^-25), so it can be 1 LSB above the exact value there; this function is exact
 *   (tests/fixed/test_q_f32.cpp: against double, 2^20 bit patterns per format + every edge).
 * vsv_meas_q_from_f32_bits: the three measurements; any error -> INT32_MIN, which every valid
 *   controller config rejects as a range fault (the rule of vsv_meas_q_from_float).
 * Cost on Cortex-M0+: ~25 instructions per value (shifts, no multiply, no division).
 */
#ifndef VSV_Q_F32_H
#define VSV_Q_F32_H

#include <stdint.h>
#include "vsv/vsv_common.h"

#ifdef __cplusplus
extern "C" {
#endif

int32_t vsv_q_from_f32_bits(uint32_t bits, int32_t frac, int32_t *raw);

/** Measurements as binary32 bit patterns (y [m], force [N], omega [rad/s]) -> Q0.31, Q19.12,
 *  Q12.19 raw values (vsv_meas_q_t order); an invalid value becomes INT32_MIN. */
void vsv_meas_q_from_f32_bits(uint32_t y_bits, uint32_t force_bits, uint32_t omega_bits,
                              int32_t *y, int32_t *force, int32_t *omega);

/** One value with the measurement rule: INT32_MIN on any error. */
int32_t vsv_q_from_f32_bits_or_min(uint32_t bits, int32_t frac);

#ifdef __cplusplus
}
#endif
#endif /* VSV_Q_F32_H */
