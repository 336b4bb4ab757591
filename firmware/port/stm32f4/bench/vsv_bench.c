/**
 * @file vsv_bench.c
 * @brief Bench entry points (vsv_bench.h). Built for host and MCU from this one source.
 *
 * Law path: the real controller (firmware/law, vsv_controller_*).
 * Node path: through vsv_app.h (real node, or the port's stand-in while vsv_node is missing).
 */
#include "vsv_bench.h"

#include <stddef.h>
#include <string.h>

#include "vsv_app.h"

/* ---------------------------------------------------------------- law path ------------ */
/* compile-time check (C99): vsv_bench_out_t.ctrl holds a vsv_controller_out_t */
typedef char vsv_bench_ctrl_fits[(sizeof(vsv_controller_out_t) <=
                                  sizeof(((vsv_bench_out_t *)0)->ctrl)) ? 1 : -1];

static vsv_controller_config_t g_cfg;
static vsv_controller_state_t g_st;
static float g_demand_m;
static uint32_t g_law_ok;

int32_t vsv_bench_law_init(uint32_t law, const vsv_bench_in_t *first) {
  g_law_ok = 0u;
  if (first == NULL) {
    return VSV_E_NULL;
  }
  int32_t rc = vsv_bench_config(law, &g_cfg);
  if (rc == VSV_OK) {
    rc = vsv_controller_init(&g_cfg, &g_st, first->y_m);
  }
  if (rc == VSV_OK) {
    rc = vsv_controller_set_demand(&g_cfg, &g_st, first->demand_m);
  }
  g_demand_m = first->demand_m;
  g_law_ok = rc == VSV_OK ? 1u : 0u;
  return rc;
}

int32_t vsv_bench_law_step(const vsv_bench_in_t *in, vsv_bench_out_t *out) {
  memset(out, 0, sizeof *out);
  if (!g_law_ok || in == NULL) {
    out->rc = VSV_E_STATE;
    return out->rc;
  }
  if (in->demand_m != g_demand_m) {
    /* an out-of-range demand is refused (VSV_E_RANGE) and the old one kept, as on the node */
    (void)vsv_controller_set_demand(&g_cfg, &g_st, in->demand_m);
    g_demand_m = in->demand_m;
  }
  const vsv_meas_t meas = {in->y_m, in->force_n, in->omega_rad_s};
  vsv_controller_out_t o;
  memset(&o, 0, sizeof o);
  out->rc = vsv_controller_step(&g_cfg, &g_st, &meas, &o);
  out->status = o.status;
  out->u_v = o.u_v;
  memcpy(out->ctrl, &o, sizeof o);
  return out->rc;
}

/* ---------------------------------------------------------------- node path ----------- */
static vsv_can_frame_t g_rx[4];
static uint32_t g_n_rx;

int32_t vsv_bench_node_init(uint32_t law) {
  g_n_rx = 0u;
  if (law >= VSV_BENCH_LAW_COUNT) {
    return -3;
  }
  return vsv_app_init();
}

int32_t vsv_bench_node_prepare(const vsv_bench_in_t *in) {
  /* stand-in layout (standin/vsv_app_standin.c): id 0x100, y in micrometres, int32 LE */
  const float y_um = in->y_m * 1.0e6f;
  const int32_t raw = (int32_t)y_um;
  const uint32_t u = (uint32_t)raw;
  memset(g_rx, 0, sizeof g_rx);
  g_rx[0].id = 0x100u;
  g_rx[0].dlc = 4u;
  g_rx[0].data[0] = (uint8_t)(u & 0xFFu);
  g_rx[0].data[1] = (uint8_t)((u >> 8) & 0xFFu);
  g_rx[0].data[2] = (uint8_t)((u >> 16) & 0xFFu);
  g_rx[0].data[3] = (uint8_t)((u >> 24) & 0xFFu);
  g_n_rx = 1u;
  return 0;
}

int32_t vsv_bench_node_run(vsv_bench_out_t *out) {
  memset(out, 0, sizeof *out);
  for (uint32_t i = 0u; i < g_n_rx && i < 4u; ++i) {
    vsv_app_on_frame(&g_rx[i]);
  }
  vsv_can_frame_t tx[VSV_APP_MAX_TX];
  const uint32_t n = vsv_app_tick(tx);
  out->n_tx = n;
  for (uint32_t i = 0u; i < n && i < VSV_BENCH_MAX_TX; ++i) {
    out->tx_id[i] = tx[i].id;
    out->tx_dlc[i] = tx[i].dlc;
    memcpy(out->tx_data[i], tx[i].data, 8u);
  }
  return 0;
}
