/**
 * @file vsv_bench.c
 * @brief Bench entry points (vsv_bench.h). Built for host and MCU from this one source.
 *
 * VSV_BENCH_HAVE_LAW=1: law path = the real controller (firmware/law).
 * VSV_BENCH_HAVE_LAW=0: law path = the stand-in PI of standin/ (says so in every report).
 * The node path always goes through vsv_app.h (real node or stand-in, whichever is linked).
 */
#include "vsv_bench.h"

#include <stddef.h>
#include <string.h>

#include "vsv_app.h"

#ifndef VSV_BENCH_HAVE_LAW
#define VSV_BENCH_HAVE_LAW 0
#endif

/* ---------------------------------------------------------------- law path (stand-in) -- */
#if !VSV_BENCH_HAVE_LAW
static float g_integ_v;
static uint32_t g_law_ok;

int32_t vsv_bench_law_init(uint32_t law) {
  g_integ_v = 0.0f;
  g_law_ok = law < VSV_BENCH_LAW_COUNT ? 1u : 0u;
  return g_law_ok ? 0 : -3;
}

int32_t vsv_bench_law_step(const vsv_bench_in_t *in, vsv_bench_out_t *out) {
  memset(out, 0, sizeof *out);
  if (!g_law_ok) {
    out->rc = -2;
    return out->rc;
  }
  const float e_m = in->demand_m - in->y_m;
  g_integ_v += 50.0f * e_m;
  float u_v = 2000.0f * e_m + g_integ_v - 1.0e-4f * in->force_n + 0.001f * in->omega_rad_s;
  out->status = 0u;
  if (u_v > 24.0f) {
    u_v = 24.0f;
    out->status = 1u;
  } else if (u_v < -24.0f) {
    u_v = -24.0f;
    out->status = 1u;
  }
  out->u_v = u_v;
  return 0;
}
#endif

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
