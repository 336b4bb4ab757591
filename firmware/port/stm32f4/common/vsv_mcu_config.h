/**
 * @file vsv_mcu_config.h
 * @brief The image's controller configuration as a C99 designated initializer, so the node
 *        image keeps it `const` in flash (no RAM) and the bench (host and MCU) builds the
 *        identical values from the same text. Internal to firmware/port/stm32f4.
 *
 * HAND-COPIED VALUES until tools/gen_fw_config.py generates this table from params/ (the
 * architecture's plan): plant part from params/plant/identified.yaml (the vane centring
 * stiffness as load_k about mid-stroke), gains and design bounds from
 * params/controller/default.yaml as of this commit; RC-literal uses the same design bounds
 * (hil/config may derive the paper's printed ones instead). A change in those files is NOT
 * picked up here automatically. Instruction counts depend on the values only through branches
 * (saturation, boundary layer, faults); the bit-exact replay holds for any config.
 */
#ifndef VSV_MCU_CONFIG_H
#define VSV_MCU_CONFIG_H

#include "vsv/vsv_controller.h"

#ifndef VSV_MCU_LAW
#define VSV_MCU_LAW VSV_LAW_RC /**< law of the node image (-DVSV_MCU_LAW=VSV_LAW_SMC ...) */
#endif

#define VSV_MCU_TICK_S 0.001f

/* Plant part shared by RC and RC-literal (params/plant/identified.yaml). */
#define VSV_MCU_RC_PLANT                                                                     \
  .tick_s = VSV_MCU_TICK_S, .S1_m2 = 0.00589f, .S2_m2 = 0.00589f, .mass_kg = 2.0f,           \
  .beta_e_pa = 1.65e9f, .V0_m3 = 5.0e-5f, .kq_m3_rad = 3.069e-5f, .km_nm_v = 1.9f,            \
  .Ja_kgm2 = 1.0f, .Bm_nms_rad = 11.596433f, .Bp_ns_m = 2000.0f, .stroke_m = 0.3f,            \
  .load_f0_n = 0.0f, .load_k_n_m = 2733.16f, .load_y0_m = 0.15f, .load_c_ns_m = 0.0f          \
  VSV_MCU_RC_APPENDED_PLANT

/* Fields the RC implementation appends to vsv_rc_config_t; VSV_MCU_RC_APPENDED is defined by
 * CMake (firmware/port/stm32f4/CMakeLists.txt) when vsv_rc.h has them, so this file builds
 * against the header before and after that change. */
#if defined(VSV_MCU_RC_APPENDED) && VSV_MCU_RC_APPENDED
#define VSV_MCU_RC_APPENDED_PLANT , .pump_torque_coupling = 1.0f, .u_max_v = 270.0f
#define VSV_MCU_RC_APPENDED_GAINS , .load_est_w_rad_s = 188.0f, .dist_bw_rad_s = 31.4f
#else
#define VSV_MCU_RC_APPENDED_PLANT
#define VSV_MCU_RC_APPENDED_GAINS
#endif

/* Design uncertainty bounds (params/controller/default.yaml design_*). */
#define VSV_MCU_RC_BOUNDS                                                                    \
  .dFf_max_n = 300.0f, .dF_max_n = 120.0f, .dQc1_max_m3_s = 1.2e-6f,                          \
  .dQc2_max_m3_s = 1.2e-6f, .ddq_max_m3_s = 1.2e-5f, .dQ_max_m3_s = 6.0e-6f,                  \
  .dTb_max_nm = 6.0f, .dkm_max_nm_v = 0.25f

/* Gains: params/controller/default.yaml rc_* and lit_*. */
#define VSV_MCU_RC_CONFIG_INIT                                                               \
  {                                                                                          \
    VSV_MCU_RC_PLANT, VSV_MCU_RC_BOUNDS, .k11 = 3600.0f, .k12 = 120.0f, .k2 = 100.0f,         \
    .k3 = 150.0f, .beta1 = 3.9e6f, .beta2 = 10.0f, .eps1 = 1.2e-3f, .eps2 = 1000.0f,          \
    .eps3 = 0.163f, .q11 = 1.0f, .q12 = 8.3e-4f, .q2 = 2.0e-2f, .q3 = 1.0f,                   \
    .vel_err_max_m_s = 2.0e-4f VSV_MCU_RC_APPENDED_GAINS                                     \
  }
#define VSV_MCU_RC_LITERAL_CONFIG_INIT                                                       \
  {                                                                                          \
    VSV_MCU_RC_PLANT, VSV_MCU_RC_BOUNDS, .k11 = 140000.0f, .k12 = 100.0f, .k2 = 10.0f,        \
    .k3 = 0.005f, .beta1 = 1000.0f, .beta2 = 300.0f, .eps1 = 0.35f, .eps2 = 0.01f,            \
    .eps3 = 5.0f, .q11 = 1.0f, .q12 = 1.0f, .q2 = 1.0f, .q3 = 1.0f,                           \
    .vel_err_max_m_s = 2.0e-4f VSV_MCU_RC_APPENDED_GAINS                                     \
  }

#define VSV_MCU_CTRL_CONFIG_INIT(LAW)                                                        \
  {                                                                                          \
    .tick_s = VSV_MCU_TICK_S, .law = (LAW), .u_max_v = 270.0f, .y_min_m = -0.005f,            \
    .y_max_m = 0.305f, .force_max_n = 3.0e5f, .omega_max_rad_s = 2000.0f,                     \
    .ref = {.tick_s = VSV_MCU_TICK_S, .rise_time_s = 0.2f, .v_max_m_s = 0.2f,                 \
            .a_max_m_s2 = 10.0f, .y_min_m = 0.0f, .y_max_m = 0.3f},                            \
    .est = {.tick_s = VSV_MCU_TICK_S, .mode = VSV_VEL_EST_FLOW, .S1_m2 = 0.00589f,            \
            .S2_m2 = 0.00589f, .V0_m3 = 5.0e-5f, .beta_e_pa = 1.65e9f,                        \
            .kq_m3_rad = 3.069e-5f, .stroke_m = 0.3f, .w0_rad_s = 31.4f, .zeta = 1.0f},        \
    .rc = VSV_MCU_RC_CONFIG_INIT, .rc_literal = VSV_MCU_RC_LITERAL_CONFIG_INIT,               \
    .smc = {.ks1_v = 8000.0f, .ks2 = 1.0f, .ks3_s = 0.1f, .eps_kgm = 0.1f, .mass_kg = 2.0f},  \
    .hti = {.kh1_v_kgm = 35440.0f, .kh2_v_s_kgm = 851.0f, .mass_kg = 2.0f},                   \
  }

#endif /* VSV_MCU_CONFIG_H */
