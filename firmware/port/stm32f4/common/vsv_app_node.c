/**
 * @file vsv_app_node.c
 * @brief vsv_app.h on the real node logic (firmware/node): the image's node config is const
 *        (flash), the node state static (RAM).
 */
#include <stddef.h>
#include <string.h>

#include "vsv/vsv_node.h"
#include "vsv/vsv_port.h"
#include "vsv_app.h"
#include "vsv_mcu_config.h"

static const vsv_node_config_t g_node_cfg = {
    .ctrl = VSV_MCU_CTRL_CONFIG_INIT(VSV_MCU_LAW),
    .sensor_timeout_ticks = VSV_NODE_DEFAULT_SENSOR_TIMEOUT_TICKS,
    .fadec_timeout_ticks = VSV_NODE_DEFAULT_FADEC_TIMEOUT_TICKS,
    .status_period_ticks = VSV_NODE_DEFAULT_STATUS_PERIOD_TICKS,
    .max_delta_counter = VSV_NODE_DEFAULT_MAX_DELTA_COUNTER,
};

static const vsv_node_config_t *g_cfg = &g_node_cfg;
static vsv_node_state_t g_st;

int32_t vsv_app_init_node(const vsv_node_config_t *cfg) {
  g_cfg = cfg != NULL ? cfg : &g_node_cfg;
  return vsv_node_init(g_cfg, &g_st);
}

int32_t vsv_app_init(void) { return vsv_app_init_node(&g_node_cfg); }

void vsv_app_on_frame(const vsv_can_frame_t *frame) {
  (void)vsv_node_on_frame(g_cfg, &g_st, frame); /* rejections are counted by the node */
}

uint32_t vsv_app_tick(void) {
  vsv_node_output_t out;
  if (vsv_node_tick(g_cfg, &g_st, &out) != VSV_OK) {
    return 0u;
  }
  const uint32_t n = out.count <= VSV_NODE_TX_MAX ? out.count : VSV_NODE_TX_MAX;
  for (uint32_t i = 0u; i < n; ++i) {
    (void)vsv_port_send(&out.frames[i]);
  }
  return n;
}
