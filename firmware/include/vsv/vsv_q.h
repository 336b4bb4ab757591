/**
 * @file vsv_q.h
 * @brief Fixed-point primitives of the fixed-point (Q-format) controller family.
 *
 * Every fixed-point value of the firmware is an `int32_t` word whose meaning is given by its
 * Q-format Qm.n: value = raw * 2^-n, m integer bits + n fraction bits + 1 sign bit = 32.
 * The Q-format of every signal is fixed, once, in vsv_q_scaling.h; the primitives below are
 * format-agnostic and take the re-scaling shift as an argument.
 *
 * Scaling and overflow behaviour (CMSIS-DSP style), common to all functions here:
 *  - SATURATING, never wrapping: a result outside [INT32_MIN, INT32_MAX] is clipped to the
 *    nearest end. No function here has undefined behaviour for any input (no signed overflow,
 *    no left shift of a negative value, no division by zero).
 *  - Rounding: "round half up" (add 2^(s-1), then arithmetic shift right by s), i.e.
 *    round-to-nearest with ties towards +inf. Error <= 0.5 LSB of the output per rounding.
 *  - Intermediates: products are formed exactly in 64 bits (31+31 = 62 magnitude bits; guard
 *    bits: 1 for the rounding constant). On a Cortex-M0+ (no 32x32->64 multiply instruction)
 *    each 64-bit product is a libgcc call (__aeabi_lmul, ~10-20 instructions) and each
 *    variable 64-bit shift another (__aeabi_lasr); vsv_q_mul16() is the cheap 16x16->32 path
 *    (one MULS) for signals that need only 15 bits. Division is a 64-bit division
 *    (__aeabi_ldivmod, ~100+ cycles on M0+): keep it out of the per-tick path.
 *  - Right shifts of negative values: GCC and Clang define `>>` on signed integers as an
 *    arithmetic shift (C99 6.5.7 leaves it implementation-defined); the code relies on that,
 *    and vsv_q.c checks it at compile time.
 *  - No floating point: these functions compile to integer instructions only (checked by the
 *    test fixed_no_float, see docs/fixed-point.md).
 *
 * Thread safety: all functions are pure (no state). Complexity: O(1), bounded.
 * Precision of every primitive against double over its whole input range is the table
 * tests/fixed/q_precision_expected.csv (produced by tools/q_precision.c).
 */
#ifndef VSV_Q_H
#define VSV_Q_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* forced inlining of the per-tick primitives (GCC/Clang; -Os would otherwise call them) */
#if defined(__GNUC__)
#define VSV_Q_ALWAYS_INLINE __attribute__((always_inline))
#else
#define VSV_Q_ALWAYS_INLINE
#endif

#define VSV_Q_MAX INT32_MAX
#define VSV_Q_MIN INT32_MIN

/**
 * Saturate a 64-bit value to 32 bits.
 * Format: unchanged (same Q-format in and out). Saturates: yes, to [INT32_MIN, INT32_MAX].
 */
static inline int32_t vsv_q_sat64(int64_t x) {
  if (x > (int64_t)INT32_MAX) return INT32_MAX;
  if (x < (int64_t)INT32_MIN) return INT32_MIN;
  return (int32_t)x;
}

/** Saturating addition a + b. Formats: a, b and the result share one Q-format.
 *  Exact when no saturation. Saturates: yes. 32-bit only (the wrapped sum is formed in
 *  unsigned arithmetic, where wrapping is defined, and overflow is detected from the signs:
 *  ~6 instructions on Cortex-M0+, no 64-bit arithmetic). Converting the unsigned sum back to
 *  int32_t relies on GCC/Clang's modulo conversion (implementation-defined in C99, 6.3.1.3).
 *  Faster paths, same results (the precision table, the bit-exact host = MCU replays and
 *  tools/mcu/prim_check.py on the emulated core check it): on Armv6-M (Cortex-M0/M0+) with GCC
 *  inline asm on the add's own V flag (adds + bvc, 2 instructions when no overflow; not with
 *  Clang, whose integrated assembler rejects the `.syntax divided` the block ends with); with
 *  other GCC/Clang (>= 5) targets __builtin_add_overflow. */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_add(int32_t a, int32_t b) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__thumb__) && !defined(__thumb2__)
  /* Armv6-M (Cortex-M0/M0+): GCC has no add-with-overflow pattern for Thumb-1 and tests the
   * signs (5 instructions); the add's own V flag is 2 (adds + bvc). On overflow the wrapped
   * sum has the opposite sign of a: saturate to 2^31 + (r >> 31) = INT32_MIN (a < 0) or
   * INT32_MAX (a > 0). Same results as the portable code (host = MCU replays check it). */
  int32_t r, t;
  __asm__(".syntax unified\n\t"
          "adds %0, %2, %3\n\t"
          "bvc 1f\n\t"
          "asrs %1, %0, #31\n\t"
          "movs %0, #1\n\t"
          "lsls %0, %0, #31\n\t"
          "adds %0, %0, %1\n"
          "1:\n\t"
          ".syntax divided" /* GCC wraps Thumb-1 inline asm in divided syntax */
          : "=&l"(r), "=&l"(t)
          : "l"(a), "l"(b)
          : "cc");
  return r;
#elif defined(__GNUC__) && (__GNUC__ >= 5)
  /* GCC/Clang: the overflow flag of the add itself (Cortex-M0+: adds + bvs, inlined) */
  int32_t r;
  if (__builtin_add_overflow(a, b, &r)) return (a < 0) ? INT32_MIN : INT32_MAX;
  return r;
#else
  int32_t r = (int32_t)((uint32_t)a + (uint32_t)b);
  if (((a ^ r) & (b ^ r)) < 0) return (a < 0) ? INT32_MIN : INT32_MAX;
  return r;
#endif
}

/** Saturating subtraction a - b. Formats: a, b and the result share one Q-format.
 *  Exact when no saturation. Saturates: yes. 32-bit only, as vsv_q_add. */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_sub(int32_t a, int32_t b) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__thumb__) && !defined(__thumb2__)
  /* Armv6-M: subs + bvc, as vsv_q_add (the wrapped difference has the opposite sign of a) */
  int32_t r, t;
  __asm__(".syntax unified\n\t"
          "subs %0, %2, %3\n\t"
          "bvc 1f\n\t"
          "asrs %1, %0, #31\n\t"
          "movs %0, #1\n\t"
          "lsls %0, %0, #31\n\t"
          "adds %0, %0, %1\n"
          "1:\n\t"
          ".syntax divided" /* GCC wraps Thumb-1 inline asm in divided syntax */
          : "=&l"(r), "=&l"(t)
          : "l"(a), "l"(b)
          : "cc");
  return r;
#elif defined(__GNUC__) && (__GNUC__ >= 5)
  int32_t r;
  if (__builtin_sub_overflow(a, b, &r)) return (a < 0) ? INT32_MIN : INT32_MAX;
  return r;
#else
  int32_t r = (int32_t)((uint32_t)a - (uint32_t)b);
  if (((a ^ b) & (a ^ r)) < 0) return (a < 0) ? INT32_MIN : INT32_MAX;
  return r;
#endif
}

/** Saturating negation: -INT32_MIN gives INT32_MAX. Format unchanged. */
static inline int32_t vsv_q_neg(int32_t a) {
  return (a == INT32_MIN) ? INT32_MAX : -a;
}

/** Saturating absolute value: |INT32_MIN| gives INT32_MAX. Format unchanged. */
static inline int32_t vsv_q_abs(int32_t a) {
  if (a == INT32_MIN) return INT32_MAX;
  return (a < 0) ? -a : a;
}

/** Clamp x to [lo, hi] (requires lo <= hi; if not, returns lo). Format unchanged. */
static inline int32_t vsv_q_clamp(int32_t x, int32_t lo, int32_t hi) {
  if (x > hi) x = hi;
  if (x < lo) x = lo;
  return x;
}

/** Sign: +1, 0 or -1 as a plain integer (not a Q value). */
static inline int32_t vsv_q_sign(int32_t x) {
  return (x > 0) - (x < 0);
}

/**
 * Saturating left shift x * 2^n (Q-format change Qm.f -> Qm.(f+n) without losing range
 * information: a result that does not fit is clipped). n in [0, 31]; n > 31 is treated as 31.
 * Exact when no saturation. Saturates: yes. (Implemented as a multiplication: a left shift
 * of a negative value is undefined in C99.)
 */
static inline int32_t vsv_q_shl(int32_t x, uint32_t n) {
  if (n > 31u) n = 31u;
  return vsv_q_sat64((int64_t)x * ((int64_t)1 << n));
}

/**
 * Rounding arithmetic right shift round(x / 2^n), ties towards +inf. n in [0, 32];
 * n > 32 is treated as 32 (the result is then 0 for every x, as round(x/2^32) is for
 * |x| < 2^31). Error <= 0.5 LSB of the output. Cannot overflow (the rounding constant is added
 * in 64 bits). Saturates: not needed (|result| <= |x|, result of INT32_MIN >> 0 is exact).
 */
static inline int32_t vsv_q_shr(int32_t x, uint32_t n) {
  if (n == 0u) return x;
  if (n > 32u) n = 32u;
  return (int32_t)(((int64_t)x + ((int64_t)1 << (n - 1u))) >> n);
}

/**
 * Rounding multiplication with re-scaling: round(a * b / 2^shift), saturated.
 * Formats: a in Qa, b in Qb, result in Q(a_frac + b_frac - shift): the caller chooses
 * `shift` from the scaling table. shift in [0, 62] (shift > 62 is treated as 62).
 * Intermediate: exact 64-bit product (|a*b| <= 2^62), 1 guard bit for the rounding constant.
 * Rounding: half up, error <= 0.5 LSB of the output. Saturates: yes (e.g. Q31 (-1)*(-1)).
 */
/* The implementation (vsv_q.c) forms the exact 64-bit product from four 16x16 MULS in 32-bit
 * words and shifts/saturates in 32-bit words: no __aeabi_lmul / __aeabi_lasr call on the
 * Cortex-M0+ (~45 instructions instead of ~110), bit-identical to the 64-bit formula (the
 * precision table and the host = MCU replays check it). Same code on every target. */
int32_t vsv_q_mul_w32(int32_t a, int32_t b, uint32_t shift);

static inline int32_t vsv_q_mul(int32_t a, int32_t b, uint32_t shift) {
  return vsv_q_mul_w32(a, b, shift);
}

/** Q31 x Q31 -> Q31 rounding, saturating multiplication (vsv_q_mul(a, b, 31)); the only
 *  saturating case is (-1) * (-1) -> INT32_MAX. Error <= 0.5 LSB (2^-32). */
static inline int32_t vsv_q31_mul(int32_t a, int32_t b) {
  return vsv_q_mul(a, b, 31u);
}

/**
 * 16 x 16 -> 32 rounding multiplication, the cheap path on Cortex-M0+ (one MULS, no libgcc
 * call): round(a * b / 2^shift). Formats: a in Qa (15 significant bits), b in Qb, result in
 * Q(a_frac + b_frac - shift). shift in [0, 31]. The product |a*b| <= 2^30 fits in 32 bits;
 * guard bits: 1. Saturates: cannot overflow (|result| <= 2^30).
 */
static inline int32_t vsv_q_mul16(int16_t a, int16_t b, uint32_t shift) {
  int32_t p = (int32_t)a * (int32_t)b;
  if (shift == 0u) return p;
  if (shift > 31u) shift = 31u;
  return (int32_t)(((int64_t)p + ((int64_t)1 << (shift - 1u))) >> shift);
}

/**
 * A gain (configuration constant) as mantissa and shift: value = k * 2^-shift in the units of
 * (output signal) / (input signal) when applied with vsv_q_gain_apply(). The shift folds the
 * input and output Q-formats in: applying it maps a signal in Q(f_in) to a signal in
 * Q(f_out) with raw_out = round(raw_in * k / 2^shift). The host converter
 * (vsv_q_gain_from_float, vsv_q_convert.h) chooses shift once per configuration so that
 * |k| uses 30..31 bits (maximum precision); on the target the shift is a constant of the
 * configuration, never adapted at run time.
 */
typedef struct {
  int32_t k;      /**< mantissa */
  uint8_t shift;  /**< 0..62 */
} vsv_q_gain_t;

/** y = round(x * g.k / 2^g.shift), saturated (vsv_q_mul). Error <= 0.5 LSB of the output plus
 *  the gain's own representation error (relative <= 2^-30 for a normalised mantissa). */
static inline int32_t vsv_q_gain_apply(vsv_q_gain_t g, int32_t x) {
  return vsv_q_mul(x, g.k, g.shift);
}

/**
 * FAST PATH for Cortex-M0+ (no 32x32->64 multiply): x * k / 2^s for a 16-bit gain mantissa.
 * Formats: x any Q-format (32 bits), k a gain mantissa with |k| <= 32767, s in [0, 46].
 * Two 32-bit MULS (x's halves times k), no 64-bit arithmetic, no libgcc call:
 *   p = x k = (x >> 16) k 2^16 + (x & 0xffff) k (exact, 47 bits);
 *   result = round(p / 2^s), round half up (error <= 0.5 LSB of the output).
 * Overflow: none for s >= 16 (|p / 2^16| <= 2^30 + 2^15); for s < 16 the result SATURATES.
 */
/** The s < 16 part of vsv_q_mul_fast (out of line: it saturates, and is the rarer case).
 *  hi = (x >> 16) k, lo = (x & 0xffff) k as formed by vsv_q_mul_fast. */
int32_t vsv_q_mul_fast_lo_shift(int32_t hi, int32_t lo, uint32_t s);


static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_mul_fast(int32_t x, int32_t k, uint32_t s) {
  int32_t hi = (x >> 16) * k;                             /* |.| <= 2^15 32767 < 2^30 */
  int32_t lo = (int32_t)((uint32_t)x & 0xFFFFu) * k;      /* |.| < 2^31 */
  if (s >= 16u) {
    /* floor(p / 2^15) = 2 hi + floor(lo / 2^15) exactly (|.| <= 2^31 - 2^16: no overflow for
     * |k| <= 32767); round(p / 2^s) = (floor(p / 2^(s-1)) + 1) >> 1 (nested floors): no
     * rounding constant, ~11 instructions on Cortex-M0+, inlined at every call */
    return (((2 * hi + (lo >> 15)) >> (s - 16u)) + 1) >> 1;
  }
  return vsv_q_mul_fast_lo_shift(hi, lo, s);
}

#if defined(__GNUC__)
#define VSV_Q_LIKELY(c) __builtin_expect(!!(c), 1)
#else
#define VSV_Q_LIKELY(c) (c)
#endif

/**
 * A 16-bit gain packed in ONE word (the RC law's per-tick gains): bits 0..15 hold the mantissa
 * k (two's complement, |k| <= 32767), bits 16..31 the signed exponent e = shift - 16
 * (shift 0..46 <-> e -16..30). Value and contract are those of vsv_q_mul_fast(x, k, shift);
 * the packing only saves loads on Cortex-M0+ (one LDR with an immediate offset, SXTH + ASRS to
 * unpack, and the sign of e selects the non-saturating path without a compare).
 * Unpacking relies on the modulo conversion to int16_t/int32_t and on arithmetic >>, as
 * everything here (checked in vsv_q.c).
 */
typedef int32_t vsv_q_g16_t;

/** Pack g (|g.k| <= 32767, g.shift <= 46: vsv_q_mul_fast's domain; the caller checks). */
static inline vsv_q_g16_t vsv_q_g16_pack(vsv_q_gain_t g) {
  return (vsv_q_g16_t)((((uint32_t)g.shift - 16u) << 16) | ((uint32_t)g.k & 0xFFFFu));
}
static inline int32_t vsv_q_g16_k(vsv_q_g16_t w) { return (int32_t)(int16_t)(uint16_t)((uint32_t)w & 0xFFFFu); }
static inline int32_t vsv_q_g16_e(vsv_q_g16_t w) { return w >> 16; }
/** The unpacked gain (k, shift); shift is e + 16 clipped to [0, 62] (a word that was not made
 *  by vsv_q_g16_pack can give any k, e: vsv_q_g16_ok tells). */
static inline vsv_q_gain_t vsv_q_g16_unpack(vsv_q_g16_t w) {
  vsv_q_gain_t g;
  const int32_t s = vsv_q_g16_e(w) + 16;
  g.k = vsv_q_g16_k(w);
  g.shift = (uint8_t)((s < 0) ? 0 : (s > 62) ? 62 : s);
  return g;
}
/** 1 if w is a valid packed gain: |k| <= 32767 and shift = e + 16 in [0, 46]. */
static inline int vsv_q_g16_ok(vsv_q_g16_t w) {
  const int32_t e = vsv_q_g16_e(w);
  return (vsv_q_g16_k(w) != -32768 && e >= -16 && e <= 30) ? 1 : 0;
}

/** round(x k / 2^shift) of a packed gain whose shift is >= 16 (e >= 0: |k / 2^shift| < 1/2,
 *  so the product CANNOT overflow, no saturation needed: the caller has checked e >= 0 once,
 *  at init). Exactly vsv_q_mul_fast(x, k, shift). ~12 instructions on Cortex-M0+. */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_g16_apply_hi(vsv_q_g16_t w, int32_t x) {
  const int32_t k = vsv_q_g16_k(w);
  const int32_t e = vsv_q_g16_e(w);
  const int32_t hi = (x >> 16) * k;
  const int32_t lo = (int32_t)((uint32_t)x & 0xFFFFu) * k;
  return (((2 * hi + (lo >> 15)) >> e) + 1) >> 1;
}

/** round(x k / 2^shift) of a packed gain, exactly vsv_q_mul_fast(x, k, shift) (w valid). */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_g16_apply(vsv_q_g16_t w, int32_t x) {
  const int32_t k = vsv_q_g16_k(w);
  const int32_t e = vsv_q_g16_e(w);
  const int32_t hi = (x >> 16) * k;
  const int32_t lo = (int32_t)((uint32_t)x & 0xFFFFu) * k;
  if (VSV_Q_LIKELY(e >= 0)) return (((2 * hi + (lo >> 15)) >> e) + 1) >> 1;
  return vsv_q_mul_fast_lo_shift(hi, lo, (uint32_t)(e + 16));
}

/**
 * x * w / 2^15 for a Q15 factor w (|w| <= 32767, e.g. a vsv_q_sin_hpi_q15 value), rounding
 * half up. Within the domain |x w / 2^15| <= 2^31 - 2^16, so the result always fits; the two
 * saturating tests are a guard only (conservative by up to 1 LSB, never reached: tools/mcu/
 * prim_check.py covers the domain on the M0+). Two MULS.
 */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_mul_q15(int32_t x, int32_t w) {
  int32_t hi = (x >> 16) * w;
  int32_t lo = (int32_t)((uint32_t)x & 0xFFFFu) * w;
  int32_t q = hi + (lo >> 16);                            /* floor(x w / 2^16) */
  int32_t r = (int32_t)((((uint32_t)lo & 0xFFFFu) + 0x4000u) >> 15); /* 0..2 */
  if (q > (INT32_MAX - 2) / 2) return INT32_MAX;
  if (q < INT32_MIN / 2) return INT32_MIN;
  return 2 * q + r;
}

/**
 * sin(pi/2 * x) for x in Q31 (only its top 16 bits are used), result in Q15, in
 * [-32767, 32767]. Odd minimax polynomial of degree 7 (approximation error 5.9e-7 = 0.02 LSB of
 * Q15), Horner with 16x16 -> 32 MULS only (5 multiplies, no 64-bit arithmetic): the fast
 * boundary-layer sine of the RC law on Cortex-M0+. Max error vs double: precision table
 * (~1-2 LSB of Q15, ~4e-5). Odd: f(-x) == -f(x) for x != INT32_MIN. Saturates: yes.
 */
int32_t vsv_q_sin_hpi_q15(int32_t x_q31);

/**
 * sin(pi/2 x) / x for x in Q31 (top 16 bits used), result in Q14, in [16384, 25736]
 * (= [1, pi/2]): the even factor P(x^2) of vsv_q_sin_hpi_q15. With it, r sin(pi/2 x) =
 * (r x) P(x^2) keeps the full 32-bit resolution of a small x (r x by vsv_q_gain_apply16), where
 * vsv_q_sin_hpi_q15(x) alone would quantise x to 16 bits. 16x16 MULS only.
 */
int32_t vsv_q_sinc_hpi_q14(int32_t x_q31);

/* The two 16-bit sines on a Q15 magnitude ax in [0, 32767] (= |x_q31| >> 16), inline for the
 * RC boundary layers: vsv_q_sinc_hpi_q14(x) == vsv_q_sinc_hpi_q14_x15(|x| >> 16) and
 * |vsv_q_sin_hpi_q15(x)| == vsv_q_sin_hpi_q15_x15(|x| >> 16) (the functions above are these).
 * Coefficients (Q14 C0, Q15 others): see vsv_q.c. 16x16 MULS only, no overflow
 * (|p x2| < 2^30 at every step). */
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_sinc_hpi_q14_x15(int32_t ax) {
  /* Horner, each step C + round(p x2 / 2^15) written as floor((p x2 + C 2^15 + 2^14) / 2^15)
   * (the same value: C 2^15 is a multiple of 2^15), one constant per step; every partial sum
   * stays in (-2^31, 2^31): |p x2| <= 21165 * 32768, |C 2^16| <= 25736 * 65536 */
  const int32_t x2 = (ax * ax + (1 << 14)) >> 15;
  int32_t p = (-142 * x2 + (2603 * 32768 + (1 << 14))) >> 15;      /* C3 -> C2, Q15 */
  p = (p * x2 + (-21165 * 32768 + (1 << 14))) >> 15;               /* C1 */
  return (p * x2 + (25736 * 65536 + (1 << 15))) >> 16; /* C0 (Q14); result Q14 in [1, pi/2] */
}
/**
 * cos(pi/2 x) for x in Q31 (top 16 bits used), result in Q15, in [0, 32767]: an even
 * polynomial of degree 8 in x (degree 4 in x^2; Lawson-weighted least squares on [0, 1],
 * approximation error 4.7e-8, coefficients rounded to Q15 and tuned on the integer grid),
 * Horner in 16x16 MULS on the same x2 = round(ax^2 / 2^15) as vsv_q_sinc_hpi_q14_x15 (so the
 * RC's loop 1 evaluates x^2 once for its sine and its cosine). Max error vs double: precision
 * table (3.1 LSB of Q15 incl. the 16-bit argument). Even: f(-x) == f(x) (x != INT32_MIN).
 */
int32_t vsv_q_cos_hpi_q15(int32_t x_q31);
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_cos_hpi_q15_x15(int32_t ax) {
  /* C0..C4 = 32768, -40426, 8313, -684, 29 (Q15); partial sums within (-2^31, 2^31):
   * |p x2| <= 40426 * 32768, C0 2^15 = 2^30 */
  const int32_t x2 = (ax * ax + (1 << 14)) >> 15;
  int32_t p = (29 * x2 + (-684 * 32768 + (1 << 14))) >> 15;
  p = (p * x2 + (8313 * 32768 + (1 << 14))) >> 15;
  p = (p * x2 + (-40426 * 32768 + (1 << 14))) >> 15;
  p = (p * x2 + (32768 * 32768 + (1 << 14))) >> 15;
  return (p > 32767) ? 32767 : (p < 0) ? 0 : p;
}
static inline VSV_Q_ALWAYS_INLINE int32_t vsv_q_sin_hpi_q15_x15(int32_t ax) {
  const int32_t r = (ax * vsv_q_sinc_hpi_q14_x15(ax) + (1 << 13)) >> 14; /* Q15 */
  return (r > 32767) ? 32767 : r;
}

/**
 * Gain application with the fast path: vsv_q_mul_fast when the mantissa has 16 bits
 * (|k| <= 32767) and shift <= 46 (the converter's gains, vsv_q_convert.h), else the exact
 * 64-bit vsv_q_mul. Result: round(x k / 2^shift), error <= 0.5 LSB, saturating.
 */
static inline int32_t vsv_q_gain_apply16(vsv_q_gain_t g, int32_t x) {
  if (g.k >= -32767 && g.k <= 32767 && g.shift <= 46u) {
    return vsv_q_mul_fast(x, g.k, g.shift);
  }
  return vsv_q_mul(x, g.k, g.shift);
}

/**
 * Physical gain arithmetic (run time, integer only): a gain in "physical" form has value
 * k * 2^-shift with |k| normalised to [2^30, 2^31) (or k == 0). These are used where a
 * constant depends on run-time data (the reference plan's T, T^2, 1/T^3 at a new demand):
 * "block floating point" computed once per plan, never per tick.
 *
 * vsv_q_gain_norm: renormalise a 64-bit mantissa m * 2^-shift to a 31-bit one (rounding, the
 *   relative error is <= 2^-31); shift may go negative internally and is clamped to [0, 62]
 *   (a value too large for that saturates k; one too small becomes 0).
 * vsv_q_gain_mul: g1 * g2 (relative error <= 2^-30).
 * vsv_q_gain_div_u32: g / d for an integer d >= 1 (d == 0 returns g unchanged); rel. error
 *   <= 2^-30; one 64-by-32 division.
 * vsv_q_gain_retarget: the same physical value, applied from a signal in Q(f_in) to a signal in
 *   Q(f_out): shift' = shift + f_in - f_out (a shift' < 0 returns k saturated, shift 0:
 *   the caller's output then saturates for any input >= 1 LSB, which is the exact behaviour of
 *   a gain that large; a shift' > 62 drops mantissa bits: the output is then < 1 LSB).
 */
vsv_q_gain_t vsv_q_gain_norm(int64_t m, int32_t shift);
vsv_q_gain_t vsv_q_gain_mul(vsv_q_gain_t g1, vsv_q_gain_t g2);
vsv_q_gain_t vsv_q_gain_div_u32(vsv_q_gain_t g, uint32_t d);
vsv_q_gain_t vsv_q_gain_retarget(vsv_q_gain_t g, int32_t f_in, int32_t f_out);

/**
 * floor(n / d) of a 64-bit unsigned n by a 32-bit d >= 1 (d == 0 returns 0), with the
 * remainder in *rem (if rem != NULL): exact, in 32-bit operations only, so no libgcc 64-bit
 * division (__aeabi_uldivmod / __aeabi_ldivmod) is needed on Cortex-M0+. d < 2^16: long
 * division in four 16-bit digits (four 32-by-32 divisions); larger d: restoring shift-subtract,
 * exactly 64 steps (bounded). Used once per reference plan, never per tick.
 */
uint64_t vsv_q_udiv64_u32(uint64_t n, uint32_t d, uint32_t *rem);

/** Number of significant bits of x: 0 for x == 0, else floor(log2(x)) + 1 (1..64). Exact,
 *  branchy binary search in 32-bit words (no loop, no libgcc call on Cortex-M0+). Used by the
 *  gain normalisation and the reference plan's block exponents (once per plan). */
uint32_t vsv_q_bitlen_u64(uint64_t x);

/** floor(sqrt(x)) of a 64-bit unsigned integer: bit-by-bit, at most 32 iterations (bounded;
 *  ceil(bitlen(x) / 2) of them: the leading ones, which change nothing, are skipped), exact.
 *  Used once per reference plan, never per tick. */
uint32_t vsv_q_isqrt64(uint64_t x);

/**
 * Rounding, saturating division round(num * 2^shift / den).
 * Formats: num in Qn, den in Qd, result in Q(n_frac - d_frac + shift). shift in [0, 31]
 * (larger is treated as 31). Intermediate: 64-bit dividend (|num * 2^shift| <= 2^62), unsigned
 * 64-bit division of the magnitudes, rounding half away from zero (error <= 0.5 LSB).
 * Saturates: yes. den == 0: returns INT32_MAX for num > 0, INT32_MIN for num < 0, 0 for 0
 * (the caller that can meet den == 0 must treat that case as a fault itself).
 * Cost: one 64-bit division (expensive on M0+, not used in the per-tick path).
 */
int32_t vsv_q_div(int32_t num, int32_t den, uint32_t shift);

/**
 * sin(pi/2 * x) for x in Q31 (x in [-1, 1)); result in Q31, clipped to [-INT32_MAX, INT32_MAX].
 * Odd minimax polynomial of degree 11 in x (x * P(x^2), 6 coefficients, approximation error
 * 0.03 LSB), Horner evaluation in Q31 with one final Q30 step: 7 rounding Q31 multiplies.
 * Max error against double over the whole input range: see the precision table (a few LSB,
 * ~1e-9). Monotone to within that error; odd symmetric: f(-x) == -f(x) exactly for
 * x != INT32_MIN (computed on |x|, sign restored). Saturates: yes (never exceeds +-INT32_MAX).
 * Used for the RC law's sine boundary layer sin(pi mu / (2 eps)), eq. (40).
 */
int32_t vsv_q_sin_hpi(int32_t x_q31);

#ifdef __cplusplus
}
#endif
#endif /* VSV_Q_H */
