/**
 * @file vsv_controller_on_q.c
 * @brief The float controller API (vsv_controller.h: init, set_demand, step,
 *        config_field_name) implemented on the FIXED-POINT controller (vsv_law_q), so the
 *        unchanged node logic (firmware/node) runs the fixed law in the STM32G0B1 (Cortex-M0+)
 *        image vsv_fw_q_g0b1.elf. Linked INSTEAD of firmware/law (the linker takes these
 *        definitions from the image's own objects and never pulls libvsv_law.a's members).
 *
 * - Configuration: the generated const Q table of the image's law VSV_MCU_LAW (vsv_mcu_q_config.h;
 *   one table in flash). init refuses (VSV_E_CONFIG_BASE - VSV_CTRL_F_LAW) another law, a law
 *   without a table (RC-literal, -DVSV_MCU_LAW=VSV_LAW_RC_LITERAL) and any float config
 *   whose CRC-32 differs from the one the table was converted from: the fixed law never runs a
 *   configuration other than the one the node was given.
 * - Inputs: float measurements / demand converted bit-exactly in integer arithmetic
 *   (vsv_q_f32.h); a NaN, an infinity or an unrepresentable value becomes INT32_MIN, i.e. a
 *   range fault (VSV_STATUS_FAULT_MEAS_RANGE; the float controller reports FAULT_MEAS_NAN for
 *   a NaN) or a rejected demand (VSV_E_RANGE).
 * - Outputs: Q values to float, (float)raw * 2^-frac (one IEEE rounding to 24 bits, the same on
 *   host and MCU). ydot_used_m_s = the estimate.
 * - State: the Q state is this file's static (one controller per image, as on the node); the
 *   caller's vsv_controller_state_t only carries the binding (its magic). A second state object
 *   is refused (VSV_E_STATE). Not reentrant, like the node.
 * Uses float for the output conversion only (soft float on the M0+: the node and codec use it
 * anyway); the law itself is vsv_law_q (no float).
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "vsv/vsv_controller.h"
#include "vsv/vsv_controller_q.h"
#include "vsv/vsv_q_f32.h"
#include "vsv/vsv_q_scaling.h"
#include "vsv_cfg_crc.h"
#include "vsv_mcu_config.h" /* VSV_MCU_LAW */
#include "vsv_mcu_q_config.h"

#define VSV_ON_Q_MAGIC 0x4F4E5151u /* "ONQQ" */
#define CFG_ERR(f) ((int32_t)VSV_E_CONFIG_BASE - (int32_t)(f))

static vsv_controller_q_state_t g_q;
static const vsv_controller_q_config_t *g_qcfg;
static const vsv_controller_config_t *g_bound_cfg;
static vsv_controller_state_t *g_bound_st;

static uint32_t bits_of(float x) {
  uint32_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

static int32_t q_of(float x, int32_t frac) { return vsv_q_from_f32_bits_or_min(bits_of(x), frac); }

static float f_of(int32_t raw, float lsb) { return (float)raw * lsb; }

#define LSB(frac) (1.0f / (float)(1ul << (frac)))

int32_t vsv_controller_init(const vsv_controller_config_t *cfg, vsv_controller_state_t *st,
                            float y0_m) {
  const vsv_controller_q_config_t *q;
  int32_t rc;
  if (cfg == NULL || st == NULL) return VSV_E_NULL;
  st->magic = 0u;
  g_bound_st = NULL;
  /* only the image's law (VSV_MCU_LAW, vsv_mcu_config.h): a constant selection, so the image
   * holds one table */
  q = vsv_mcu_q_config((uint32_t)VSV_MCU_LAW);
  if (q == NULL || (uint32_t)cfg->law != (uint32_t)VSV_MCU_LAW ||
      vsv_cfg_crc32(cfg, sizeof *cfg) != vsv_mcu_q_config_float_crc((uint32_t)VSV_MCU_LAW)) {
    return CFG_ERR(VSV_CTRL_F_LAW);
  }
  rc = vsv_controller_q_init(q, &g_q, q_of(y0_m, VSV_QF_Y_M));
  if (rc != VSV_OK) return rc;
  g_qcfg = q;
  g_bound_cfg = cfg;
  g_bound_st = st;
  st->ticks = 0u;
  st->u_prev_v = 0.0f;
  st->magic = VSV_ON_Q_MAGIC;
  return VSV_OK;
}

static int bound(const vsv_controller_config_t *cfg, const vsv_controller_state_t *st) {
  return (st->magic == VSV_ON_Q_MAGIC && st == g_bound_st && cfg == g_bound_cfg) ? 1 : 0;
}

int32_t vsv_controller_set_demand(const vsv_controller_config_t *cfg, vsv_controller_state_t *st,
                                  float demand_m) {
  if (cfg == NULL || st == NULL) return VSV_E_NULL;
  if (!bound(cfg, st)) return VSV_E_STATE;
  return vsv_controller_q_set_demand(g_qcfg, &g_q, q_of(demand_m, VSV_QF_Y_M));
}

int32_t vsv_controller_step(const vsv_controller_config_t *cfg, vsv_controller_state_t *st,
                            const vsv_meas_t *meas, vsv_controller_out_t *out) {
  vsv_meas_q_t m;
  vsv_controller_q_out_t o;
  int32_t rc;
  if (out != NULL) {
    memset(out, 0, sizeof *out);
    out->status = VSV_STATUS_FAULT_INTERNAL;
  }
  if (cfg == NULL || st == NULL || meas == NULL || out == NULL) return VSV_E_NULL;
  if (!bound(cfg, st)) return VSV_E_STATE;
  m.y = q_of(meas->y_m, VSV_QF_Y_M);
  m.force = q_of(meas->force_n, VSV_QF_FORCE_N);
  m.omega = q_of(meas->omega_rad_s, VSV_QF_OMEGA_RAD_S);
  rc = vsv_controller_q_step(g_qcfg, &g_q, &m, &o);
  if (rc != VSV_OK) return rc;
  out->u_v = f_of(o.u, LSB(VSV_QF_VOLT_V));
  out->status = o.status;
  out->yd_m = f_of(o.ref.yd, LSB(VSV_QF_Y_M));
  out->ydot_est_m_s = f_of(o.ydot_est, LSB(VSV_QF_V_M_S));
  out->yd_dot_m_s = f_of(o.ref.yd_dot, LSB(VSV_QF_V_M_S));
  out->yd_ddot_m_s2 = f_of(o.ref.yd_ddot, LSB(VSV_QF_A_M_S2));
  out->yd_dddot_m_s3 = f_of(o.ref.yd_dddot, LSB(VSV_QF_J_M_S3));
  out->u_unsat_v = f_of(o.u_unsat, LSB(VSV_QF_VOLT_V));
  out->ydot_used_m_s = out->ydot_est_m_s;
  if (st->ticks < 0xFFFFFFFFu) st->ticks += 1u;
  st->u_prev_v = out->u_v;
  return VSV_OK;
}

const char *vsv_controller_config_field_name(int32_t code) {
  switch (code) {
    case CFG_ERR(VSV_CTRL_F_LAW):
      return "law (no fixed-point table for this float config: regenerate "
             "g0b1/vsv_mcu_q_config_gen.h)";
    case CFG_ERR(VSV_CTRL_F_UMAX): return "u_max_v";
    case CFG_ERR(VSV_CTRL_F_YMIN): return "y_min_m";
    case CFG_ERR(VSV_CTRL_F_YMAX): return "y_max_m";
    case CFG_ERR(VSV_CTRL_F_FMAX): return "force_max_n";
    case CFG_ERR(VSV_CTRL_F_WMAX): return "omega_max_rad_s";
    default: return (code <= VSV_E_CONFIG_BASE - 1 && code > VSV_E_CONFIG_BASE - 200)
                        ? "(fixed-point config field)" : "";
  }
}
