/**
 * @file vsv_vel_est_q.h
 * @brief Fixed-point rod-velocity estimator: the integer twin of vsv_vel_est.h (same
 *        position-corrected flow observer, same forward-Euler discretisation, same modes).
 *
 *     v_flow = G(y) omega,  G(y) = kq (a + b) / (S1 b + S2 a + (S2 - S1) y)
 *                                 = g0 / (1 + r y),
 *              a = V0/S1, b = V0/S2 + l     (= (L1+L2) kq / (L1 S1 + L2 S2), beta_e cancels;
 *                                            y clamped to [0, l]; G = kq/S for S1 = S2)
 *     vhat = v_flow + bhat;  yhat += tick (vhat + l1 e);  bhat += (tick l2) e;  e = y - yhat
 * Scaling: y, yhat Q0.31 m; omega Q12.19 rad/s; v_flow, bhat, vhat Q4.27 m/s; e Q0.31 m.
 * Gains (configuration time): g_flow = g0 (omega -> m/s), r_y (S1 != S2 only: one
 * division by 1 + r y in Q3.28 per tick); l1 (Q0.31 m -> Q4.27 m/s); tick (Q4.27 m/s -> Q0.31 m); tick l2 (Q0.31 -> Q4.27).
 * Overflow: every sum saturates; a saturated vhat/yhat/bhat (an estimate at the edge of its
 * format: |vhat| >= 16 m/s) returns VSV_E_RANGE with the state unchanged, the twin of the float
 * estimator's non-finite check. Cost: 4 multiplies (S1 == S2) + 1 division otherwise.
 */
#ifndef VSV_VEL_EST_Q_H
#define VSV_VEL_EST_Q_H

#include <stdint.h>
#include "vsv/vsv_common.h"
#include "vsv/vsv_q.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint32_t mode;          /**< VSV_VEL_EST_FLOW (0) or VSV_VEL_EST_DIFF (1) of vsv_vel_est.h */
  uint32_t equal_areas;   /**< 1: S1 == S2, G constant; 0: G(y) = g_flow / (1 + r y) */
  vsv_q_gain_t g_flow;    /**< G(0)-form numerator g0 = kq (a+b) / (S1 b + S2 a) [m/rad]:
                               Q12.19 rad/s -> Q4.27 m/s (= kq / S for equal areas) */
  vsv_q_gain_t r_y;       /**< r = (S2 - S1) / (S1 b + S2 a) [1/m]: Q0.31 m -> Q3.28 */
  int32_t stroke;         /**< l, Q0.31 m */
  vsv_q_gain_t l1;        /**< 2 zeta w0: Q0.31 m -> Q4.27 m/s */
  vsv_q_gain_t tick;      /**< tick_s: Q4.27 m/s -> Q0.31 m */
  vsv_q_gain_t tick_l2;   /**< tick_s w0^2: Q0.31 m -> Q4.27 m/s */
} vsv_vel_est_q_config_t;

typedef struct {
  int32_t yhat;  /**< Q0.31 m */
  int32_t bhat;  /**< Q4.27 m/s */
  int32_t vhat;  /**< Q4.27 m/s */
  uint32_t magic;
} vsv_vel_est_q_state_t;

/** Validates cfg (errors VSV_E_CONFIG_BASE - VSV_VEL_F_*) and starts at rest at y0. */
int32_t vsv_vel_est_q_init(const vsv_vel_est_q_config_t *cfg, vsv_vel_est_q_state_t *st,
                           int32_t y0);

/** One tick: the estimate for this tick's y, omega in *vhat (Q4.27), then the update. */
int32_t vsv_vel_est_q_step(const vsv_vel_est_q_config_t *cfg, vsv_vel_est_q_state_t *st,
                           int32_t y, int32_t omega, int32_t *vhat);

#ifdef __cplusplus
}
#endif
#endif /* VSV_VEL_EST_Q_H */
