/**
 * @file vsv_bench_config.c
 * @brief The controller configuration of the bench (host and MCU compile this same source, so
 *        both sides run the identical config by construction; no struct bytes cross ABIs).
 *
 * Plant part: params/plant/identified.yaml (S1, S2, m, beta_e, V0, kq, km, Ja, Bm, Bp, l,
 * u_max, omega_max). Gains and bounds: plausible values chosen for the benchmark, NOT the
 * tuned params/controller files (which did not exist when this was written). When
 * tools/gen_fw_config.py produces the MCU's const table, the bench should take it instead.
 * Instruction counts depend on the config only through branches (saturation, boundary
 * layer, faults), so the figures are representative; the bit-exact replay holds for any
 * config.
 */
#include <string.h>

#include "vsv_bench.h"

#define BENCH_TICK_S 0.001f

static void plant_part(vsv_rc_config_t *rc) {
  rc->tick_s = BENCH_TICK_S;
  rc->S1_m2 = 0.00589f;
  rc->S2_m2 = 0.00589f;
  rc->mass_kg = 2.0f;
  rc->beta_e_pa = 1.65e9f;
  rc->V0_m3 = 5.0e-5f;
  rc->kq_m3_rad = 3.069e-5f;
  rc->km_nm_v = 1.9f;
  rc->Ja_kgm2 = 1.0f;
  rc->Bm_nms_rad = 11.596433f;
  rc->Bp_ns_m = 2000.0f;
  rc->stroke_m = 0.3f;
  rc->load_f0_n = 0.0f;
  rc->load_k_n_m = 2733.16f;
  rc->load_y0_m = 0.15f;
  rc->load_c_ns_m = 0.0f;
}

int32_t vsv_bench_config(uint32_t law, vsv_controller_config_t *cfg) {
  if (cfg == NULL) {
    return VSV_E_NULL;
  }
  memset(cfg, 0, sizeof *cfg);
  switch (law) {
    case VSV_LAW_RC: cfg->law = VSV_LAW_RC; break;
    case VSV_LAW_RC_LITERAL: cfg->law = VSV_LAW_RC_LITERAL; break;
    case VSV_LAW_SMC: cfg->law = VSV_LAW_SMC; break;
    case VSV_LAW_HTI: cfg->law = VSV_LAW_HTI; break;
    default: return VSV_E_RANGE;
  }
  cfg->tick_s = BENCH_TICK_S;
  cfg->u_max_v = 270.0f;
  cfg->y_min_m = -0.01f;
  cfg->y_max_m = 0.31f;
  cfg->force_max_n = 3.0e5f;
  cfg->omega_max_rad_s = 2000.0f;

  cfg->ref.tick_s = BENCH_TICK_S;
  cfg->ref.rise_time_s = 0.2f;
  cfg->ref.v_max_m_s = 0.5f;
  cfg->ref.a_max_m_s2 = 10.0f;
  cfg->ref.y_min_m = 0.0f;
  cfg->ref.y_max_m = 0.3f;

  cfg->est.tick_s = BENCH_TICK_S;
  cfg->est.mode = VSV_VEL_EST_FLOW;
  cfg->est.S1_m2 = 0.00589f;
  cfg->est.S2_m2 = 0.00589f;
  cfg->est.V0_m3 = 5.0e-5f;
  cfg->est.beta_e_pa = 1.65e9f;
  cfg->est.kq_m3_rad = 3.069e-5f;
  cfg->est.stroke_m = 0.3f;
  cfg->est.w0_rad_s = 100.0f;
  cfg->est.zeta = 0.9f;

  vsv_rc_config_t *rcs[2] = {&cfg->rc, &cfg->rc_literal};
  for (uint32_t i = 0u; i < 2u; ++i) {
    vsv_rc_config_t *rc = rcs[i];
    plant_part(rc);
    rc->k11 = 400.0f;
    rc->k12 = 40.0f;
    rc->k2 = 200.0f;
    rc->k3 = 400.0f;
    rc->beta1 = 1000.0f;
    rc->beta2 = 300.0f;
    rc->eps1 = 0.01f;
    rc->eps2 = 0.01f;
    rc->eps3 = 0.01f;
    rc->q11 = 1.0f;
    rc->q12 = 1.0f;
    rc->q2 = 1.0f;
    rc->q3 = 1.0f;
    rc->dFf_max_n = 200.0f;
    rc->dF_max_n = 100.0f;
    rc->dQc1_max_m3_s = 1.0e-7f;
    rc->dQc2_max_m3_s = 1.0e-7f;
    rc->ddq_max_m3_s = 1.0e-7f;
    rc->dQ_max_m3_s = 1.0e-7f;
    rc->dTb_max_nm = 0.1f;
    rc->dkm_max_nm_v = 0.1f;
    rc->vel_err_max_m_s = 0.01f;
  }

  cfg->smc.ks1_v = 50.0f;
  cfg->smc.ks2 = 30.0f;
  cfg->smc.ks3_s = 1.0f;
  cfg->smc.eps_kgm = 0.01f;
  cfg->smc.mass_kg = 2.0f;

  cfg->hti.kh1_v_kgm = 2000.0f;
  cfg->hti.kh2_v_s_kgm = 100.0f;
  cfg->hti.mass_kg = 2.0f;
  return VSV_OK;
}
