/**
 * @file vsv_smc.h
 * @brief SMC baseline (paper Section 6): linear sliding surface with a linear boundary layer.
 *
 *     z11 = m (y - yd),  z12 = m (y' - yd')                           (eq. 6)
 *     s   = ks2 z11 + ks3 z12                         [kg m]
 *     u   = -ks1 sgn(s)       if |s| >  eps                           (Section 6)
 *     u   = -ks1 s / eps      if |s| <= eps
 * Table 2: ks1 = 8000 V, ks2 = 1, ks3 = 0.1 s, eps = 0.1 kg m. Inside the layer u =
 * -80000 z11 - 8000 z12, on the printed model poles -9.89 and -160.2 (tests pin them).
 * The output is not saturated here; vsv_controller clips it at +-u_max_v.
 * Stateless; O(1); re-entrant.
 */
#ifndef VSV_SMC_H
#define VSV_SMC_H

#include <stdint.h>
#include "vsv/vsv_common.h"
#include "vsv/vsv_ref.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { VSV_SMC_F_KS1 = 50, VSV_SMC_F_KS2 = 51, VSV_SMC_F_KS3 = 52, VSV_SMC_F_EPS = 53,
       VSV_SMC_F_MASS = 54 };

typedef struct {
  float ks1_v;        /**< switching amplitude [V] > 0 */
  float ks2;          /**< surface weight on z11 [-] > 0 */
  float ks3_s;        /**< surface weight on z12 [s] > 0 */
  float eps_kgm;      /**< boundary-layer half width on s [kg m] > 0 */
  float mass_kg;      /**< m of z11 [kg] > 0 (design model) */
} vsv_smc_config_t;

int32_t vsv_smc_check(const vsv_smc_config_t *cfg);

/** Sliding variable s [kg m] (for diagnostics and tests). */
float vsv_smc_surface(const vsv_smc_config_t *cfg, const vsv_law_in_t *in);

/** u per Section 6 (unsaturated) [V]. */
int32_t vsv_smc_step(const vsv_smc_config_t *cfg, const vsv_law_in_t *in, float *u_v);

#ifdef __cplusplus
}
#endif
#endif /* VSV_SMC_H */
