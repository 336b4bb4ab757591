/**
 * @file vsv_bench_q.h
 * @brief Bench entry points of the FIXED-POINT controller (vsv_law_q): built for the M0+
 *        (vsv_bench_q_g0b1.elf, run on an emulated core by tools/mcu with --fixed) and for the
 *        host (tests/cross: vsv_bench_q_host), so "SIL = MCU bit for bit" and the instructions
 *        per tick of the fixed law are measured on the real code.
 *
 * Inputs are the float bench's rows (vsv_bench_in_t layout: tick + four binary32 values) taken
 * as bit patterns and converted to Q values in integer arithmetic (vsv_q_f32.h), so the image
 * contains no float code at all. The configuration: on the MCU the generated const tables
 * (g0b1/vsv_mcu_q_config.h); on the host (VSV_BENCH_Q_CONVERT) the host converter applied to
 * the same float config at run time -- so a replay also proves the checked-in tables equal the
 * converter's output for every field the ticks use.
 *
 * Outputs: the layout and size of vsv_bench_out_t, with the voltage as a Q14.17 raw value.
 * Not thread-safe, static state (one bench per process / emulated core).
 */
#ifndef VSV_BENCH_Q_H
#define VSV_BENCH_Q_H
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** One tick's inputs: tick counter, then demand [m], y [m], force [N], omega [rad/s] as IEEE-754
 *  binary32 bit patterns (the layout of vsv_bench_in_t). */
typedef struct {
  uint32_t tick;
  uint32_t demand_bits;
  uint32_t y_bits;
  uint32_t force_bits;
  uint32_t omega_bits;
} vsv_bench_q_in_t;

/** One tick's outputs (the layout of vsv_bench_out_t), compared bit for bit host vs MCU. */
typedef struct {
  int32_t rc;                 /**< return code of the step */
  uint32_t status;            /**< VSV_STATUS_* */
  int32_t u;                  /**< voltage, Q14.17 V */
  uint32_t ctrl[12];          /**< law path: vsv_controller_q_out_t, raw words (8 used) */
  uint32_t n_tx;              /**< node path: frames sent (0: no fixed-point node path yet) */
  uint32_t tx_id[2];
  uint32_t tx_dlc[2];
  uint8_t tx_data[2][8];
} vsv_bench_q_out_t;

/** Law path: the fixed controller for `law` (VSV_LAW_RC, VSV_LAW_SMC, VSV_LAW_HTI; RC-literal
 *  and anything else: a config error), at rest at first->y, demand first->demand.
 *  VSV_OK or < 0. */
int32_t vsv_bench_q_law_init(uint32_t law, const vsv_bench_q_in_t *first);
/** Law path: set demand (when its bits changed) + vsv_controller_q_step on *in; fills *out,
 *  returns out->rc. The tick counted as "the law" is the vsv_controller_q_step call. */
int32_t vsv_bench_q_law_step(const vsv_bench_q_in_t *in, vsv_bench_q_out_t *out);

#ifdef __cplusplus
}
#endif
#endif
