/* Internal to firmware/law (tests may include it): RC helpers shared by both variants. */
#ifndef VSV_RC_INTERNAL_H
#define VSV_RC_INTERNAL_H

#include "vsv/vsv_rc.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSV_RC_MAGIC 0x52434c31u /* "RCL1" */

/** Field-by-field validation shared by vsv_rc_init and vsv_rc_literal_init. */
int32_t vsv_rc_check_config(const vsv_rc_config_t *c);

#ifdef __cplusplus
}
#endif
#endif
