/**
 * @file vsv_app_standin.c
 * @brief STAND-IN for vsv_app.h, linked only while firmware/node (vsv_node) does not exist, so
 *        that the image, the size report and the emulator tools can be built and exercised.
 *        A proportional-integral position loop on a made-up frame layout (id 0x100: y in
 *        micrometres, int32 LE; id 0x200 out: voltage in millivolts, int16 LE). NOT the node
 *        logic and NOT the paper's law: every figure measured with it says "stand-in".
 */
#include <stdint.h>

#include "vsv/vsv_port.h"
#include "vsv_app.h"

typedef struct {
  float y_m;
  float demand_m;
  float integ_v;
  uint32_t have_meas;
} standin_state_t;

static standin_state_t g_st;

int32_t vsv_app_init(void) {
  g_st.y_m = 0.0f;
  g_st.demand_m = 0.02f;
  g_st.integ_v = 0.0f;
  g_st.have_meas = 0u;
  return 0;
}

void vsv_app_on_frame(const vsv_can_frame_t *frame) {
  if (frame->id == 0x100u && frame->dlc >= 4u) {
    const uint32_t raw = (uint32_t)frame->data[0] | ((uint32_t)frame->data[1] << 8) |
                         ((uint32_t)frame->data[2] << 16) | ((uint32_t)frame->data[3] << 24);
    g_st.y_m = (float)(int32_t)raw * 1.0e-6f;
    g_st.have_meas = 1u;
  }
}

uint32_t vsv_app_tick(void) {
  vsv_can_frame_t tx[1];
  const float e_m = g_st.demand_m - g_st.y_m;
  g_st.integ_v += 50.0f * e_m;
  float u_v = 2000.0f * e_m + g_st.integ_v;
  u_v = u_v > 24.0f ? 24.0f : (u_v < -24.0f ? -24.0f : u_v);
  /* u_v is clamped to +-24 V above, so +-24000 mV fits int16 (NaN: y was NaN -> 0) */
  const int16_t mv = (g_st.have_meas && u_v == u_v) ? (int16_t)(u_v * 1000.0f) : (int16_t)0;
  tx[0].id = 0x200u;
  tx[0].dlc = 2u;
  tx[0].data[0] = (uint8_t)((uint16_t)mv & 0xFFu);
  tx[0].data[1] = (uint8_t)((uint16_t)mv >> 8);
  (void)vsv_port_send(&tx[0]);
  return 1u;
}
