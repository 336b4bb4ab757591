/**
 * @file vsv_rc_q.h
 * @brief Fixed-point RC law (twin of vsv_rc.h). PRELIMINARY: the float RC body is not yet
 *        committed; this header fixes only the interface shape.
 */
#ifndef VSV_RC_Q_H
#define VSV_RC_Q_H

#include <stdint.h>
#include "vsv/vsv_common.h"
#include "vsv/vsv_q.h"
#include "vsv/vsv_ref_q.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int32_t eps[3];
} vsv_rc_q_config_t;

typedef struct {
  int32_t mu[3];
  uint32_t magic;
} vsv_rc_q_state_t;

int32_t vsv_rc_q_init(const vsv_rc_q_config_t *cfg, vsv_rc_q_state_t *st);
int32_t vsv_rc_q_step(const vsv_rc_q_config_t *cfg, vsv_rc_q_state_t *st,
                      const vsv_law_in_q_t *in, int32_t *u);
int vsv_rc_q_in_boundary_layer(const vsv_rc_q_config_t *cfg, const vsv_rc_q_state_t *st);

#ifdef __cplusplus
}
#endif
#endif /* VSV_RC_Q_H */
