/**
 * @file vsv_rx_ring.h
 * @brief Single-producer (CAN RX interrupt) / single-consumer (main loop) frame ring.
 *        Lock-free on a single core: the producer writes only head, the consumer only tail.
 *        Internal to firmware/port/stm32f4.
 */
#ifndef VSV_RX_RING_H
#define VSV_RX_RING_H
#include <stdint.h>

#include "vsv/vsv_can_frame.h"

/** Capacity (power of two). 4 frames = one tick's sensor set (3) + the FADEC demand. Every
 *  RX interrupt wakes the main loop (WFI), which drains the ring; a frame takes >= 100 us on
 *  a 1 Mbit/s bus, a node tick ~20 us at 168 MHz, so the ring holds 1..2 frames in practice.
 *  A full ring drops the frame and counts it (vsv_port_stats_t.rx_overruns). */
#define VSV_RX_RING_SIZE 4u

typedef struct {
  vsv_can_frame_t slot[VSV_RX_RING_SIZE];
  volatile uint32_t head; /**< written by the producer */
  volatile uint32_t tail; /**< written by the consumer */
  volatile uint32_t overruns;
} vsv_rx_ring_t;

/** Producer: returns 1 when stored, 0 when full (frame dropped, overruns counted). */
static inline uint32_t vsv_rx_ring_push(vsv_rx_ring_t *r, const vsv_can_frame_t *f) {
  const uint32_t head = r->head;
  if (head - r->tail >= VSV_RX_RING_SIZE) {
    r->overruns = r->overruns + 1u;
    return 0u;
  }
  r->slot[head & (VSV_RX_RING_SIZE - 1u)] = *f;
  __asm__ volatile("" ::: "memory");
  r->head = head + 1u;
  return 1u;
}

/** Consumer: returns 1 with *f filled, 0 when empty. */
static inline uint32_t vsv_rx_ring_pop(vsv_rx_ring_t *r, vsv_can_frame_t *f) {
  const uint32_t tail = r->tail;
  if (r->head == tail) {
    return 0u;
  }
  *f = r->slot[tail & (VSV_RX_RING_SIZE - 1u)];
  __asm__ volatile("" ::: "memory");
  r->tail = tail + 1u;
  return 1u;
}
#endif
