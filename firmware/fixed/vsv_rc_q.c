/* PRELIMINARY stub until the float RC body lands. */
#include "vsv/vsv_rc_q.h"

#include <stddef.h>

int32_t vsv_rc_q_init(const vsv_rc_q_config_t *cfg, vsv_rc_q_state_t *st) {
  if (cfg == NULL || st == NULL) return VSV_E_NULL;
  st->mu[0] = st->mu[1] = st->mu[2] = 0;
  st->magic = 1u;
  return VSV_OK;
}

int32_t vsv_rc_q_step(const vsv_rc_q_config_t *cfg, vsv_rc_q_state_t *st,
                      const vsv_law_in_q_t *in, int32_t *u) {
  if (cfg == NULL || st == NULL || in == NULL || u == NULL) return VSV_E_NULL;
  *u = 0;
  return VSV_OK;
}

int vsv_rc_q_in_boundary_layer(const vsv_rc_q_config_t *cfg, const vsv_rc_q_state_t *st) {
  return (vsv_q_abs(st->mu[0]) <= cfg->eps[0] && vsv_q_abs(st->mu[1]) <= cfg->eps[1] &&
          vsv_q_abs(st->mu[2]) <= cfg->eps[2]) ? 1 : 0;
}
