/**
 * @file vsv_app.h
 * @brief Glue between the port's main loop and the node logic (internal to the port).
 *
 * vsv_app_node.c implements it with the real node (firmware/node, vsv_node); while that
 * library does not exist, standin/vsv_app_standin.c implements it with a stand-in so that the
 * image, the size report and the emulator tools can be built and exercised.
 */
#ifndef VSV_APP_H
#define VSV_APP_H
#include <stdint.h>

#include "vsv/vsv_can_frame.h"

/** Most frames the node sends in one tick. */
#define VSV_APP_MAX_TX 4u

/** Configures controller and node from the image's const configuration. VSV_OK or < 0. */
int32_t vsv_app_init(void);
/** Hands one received frame to the node. */
void vsv_app_on_frame(const vsv_can_frame_t *frame);
/** Runs one control tick; fills tx[0..n-1] with the frames to send, returns n (0..VSV_APP_MAX_TX). */
uint32_t vsv_app_tick(vsv_can_frame_t tx[VSV_APP_MAX_TX]);
#endif
