/* Paper-literal RC: see vsv_rc.h and docs/control-law.md ("RC-literal"). */
#include "vsv/vsv_rc.h"

#include "law_util.h"
#include "rc_internal.h"

int32_t vsv_rc_literal_init(const vsv_rc_config_t *cfg, vsv_rc_state_t *st) {
  int32_t rc;
  if (cfg == NULL || st == NULL) {
    return VSV_E_NULL;
  }
  st->magic = 0u;
  rc = vsv_rc_check_config(cfg);
  if (rc != VSV_OK) {
    return rc;
  }
  /* Q = I (the literal reading): q11, q12, q2, q3 of the config are not used. */
  vsv_rc_lyap2(cfg->k11, cfg->k12, 1.0f, 1.0f, &st->p11, &st->p12, &st->p22);
  st->p2 = 1.0f / (2.0f * cfg->k2);
  st->p3 = 1.0f / (2.0f * cfg->k3);
  st->rhoE3 = cfg->dkm_max_nm_v / cfg->km_nm_v;
  st->literal = 1u;
  st->diag.mu[0] = st->diag.mu[1] = st->diag.mu[2] = 0.0f;
  st->magic = VSV_RC_MAGIC;
  return VSV_OK;
}

int32_t vsv_rc_literal_step(const vsv_rc_config_t *cfg, vsv_rc_state_t *st,
                            const vsv_law_in_t *in, float *u_v) {
  if (cfg == NULL || st == NULL || in == NULL || u_v == NULL) {
    return VSV_E_NULL;
  }
  if (st->magic != VSV_RC_MAGIC || st->literal != 1u) {
    return VSV_E_STATE;
  }
  *u_v = 0.0f; /* work in progress */
  return VSV_OK;
}
