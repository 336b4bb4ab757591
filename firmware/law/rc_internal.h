/* Internal to firmware/law (tests may include it): RC helpers shared by both variants. */
#ifndef VSV_RC_INTERNAL_H
#define VSV_RC_INTERNAL_H

#include "vsv/vsv_rc.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSV_RC_MAGIC 0x52434c31u /* "RCL1" */

/** Field-by-field validation shared by vsv_rc_init and vsv_rc_literal_init (literal = 1 skips
 *  the fields only the engineered law uses: load_est_w_rad_s, dist_bw_rad_s). */
int32_t vsv_rc_check_config(const vsv_rc_config_t *c, uint32_t literal);
/** d/dmu of vsv_rc_boundary (0 outside the layer). */
float vsv_rc_boundary_slope(float mu, float rho, float eps);
/** Rigid-fluid rod speed per motor speed G(y) = (L1 + L2) kq / (L1 S1 + L2 S2) [m/rad]. */
float vsv_rc_flow_gain(const vsv_rc_config_t *c, float y_m);
/** min(1, dist_bw / load_est_w): fraction of dFf + dF left after the disturbance estimate. */
float vsv_rc_dist_frac(const vsv_rc_config_t *c);
void vsv_rc_diag_clear(vsv_rc_diag_t *d);
/** Largest admissible loop-2 gain per tick (docs/control-law.md). */
#define VSV_RC_G2_MAX 0.5f

#ifdef __cplusplus
}
#endif
#endif
