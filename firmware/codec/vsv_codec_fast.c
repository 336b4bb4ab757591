/* Controller-role fast path (the node's tick): one fused E2E check + decode for the three
 * sensor frames, and a direct VSV_CMD encoder. Hand-written from the DBC (vsv_eha.dbc) and
 * bit-identical to the generic path (vsv_e2e_check + vsv_codec_decode_*, vsv_codec_encode_cmd
 * over the cantools code): tests/codec checks that over every signal at its limits. The
 * manual is vsv/vsv_codec.h. */
#include "gen/vsv_dbc_ctrl.h"
#include "vsv/vsv_codec.h"
#include "vsv_codec_internal.h"
#include "vsv_e2e_internal.h"

/* The layout the fast path assumes is the DBC's (the generated definitions): the three
 * sensor frames share it: Crc 0|8, Counter 8|4, SensorFault 12|1, Tick 16|16, value 32|24. */
VSV_CODEC_STATIC_ASSERT(fast_pos_len, VSV_DBC_CTRL_EHA_POS_LENGTH == VSV_CODEC_DLC);
VSV_CODEC_STATIC_ASSERT(fast_force_len, VSV_DBC_CTRL_EHA_FORCE_LENGTH == VSV_CODEC_DLC);
VSV_CODEC_STATIC_ASSERT(fast_speed_len, VSV_DBC_CTRL_EHA_SPEED_LENGTH == VSV_CODEC_DLC);
VSV_CODEC_STATIC_ASSERT(fast_cmd_len, VSV_DBC_CTRL_VSV_CMD_LENGTH == VSV_CODEC_DLC);
VSV_CODEC_STATIC_ASSERT(fast_sensor_count, VSV_CODEC_SENSOR_COUNT == 3);

typedef struct {
  uint8_t crc_seed;  /* CRC state after the data ID (VSV_CODEC_CRC_SEED_*) */
  uint8_t is_signed; /* value: 24-bit two's complement (1) or unsigned (0) */
  int32_t raw_min;
  int32_t raw_max;
  float per_unit;
} sensor_layout_t;

static const sensor_layout_t k_sensor[VSV_CODEC_SENSOR_COUNT] = {
    {VSV_CODEC_CRC_SEED_POS, 0u, 0, VSV_CODEC_POS_RAW_MAX, VSV_CODEC_POS_PER_M},
    {VSV_CODEC_CRC_SEED_FORCE, 1u, -VSV_CODEC_FORCE_RAW_MAX, VSV_CODEC_FORCE_RAW_MAX,
     VSV_CODEC_FORCE_PER_N},
    {VSV_CODEC_CRC_SEED_SPEED, 1u, -VSV_CODEC_SPEED_RAW_MAX, VSV_CODEC_SPEED_RAW_MAX,
     VSV_CODEC_SPEED_PER_RAD_S},
};

/* Frame CRC (dlc 8): CRC-8 J1850 over the data ID (low, high byte) and data[1..7], unrolled,
 * from the state after the data ID (seed, a per-frame constant). */
static uint8_t crc8_frame8(uint8_t seed, const uint8_t *d) {
  const uint8_t *t = vsv_e2e_crc8_table;
  uint8_t c = seed;
  c = t[(uint8_t)(c ^ d[1])];
  c = t[(uint8_t)(c ^ d[2])];
  c = t[(uint8_t)(c ^ d[3])];
  c = t[(uint8_t)(c ^ d[4])];
  c = t[(uint8_t)(c ^ d[5])];
  c = t[(uint8_t)(c ^ d[6])];
  c = t[(uint8_t)(c ^ d[7])];
  return (uint8_t)(c ^ VSV_E2E_CRC8_XOR);
}

int32_t vsv_codec_rx_sensor(uint32_t sensor, uint8_t max_delta_counter, vsv_e2e_rx_t *rx,
                            const vsv_can_frame_t *frame, int32_t *e2e_status,
                            vsv_codec_sensor_t *out) {
  const sensor_layout_t *l;
  const uint8_t *d;
  uint8_t counter;
  uint8_t delta;
  int32_t e2e;
  uint32_t raw;
  int32_t value;
  if (rx == NULL || frame == NULL || e2e_status == NULL || out == NULL) {
    return VSV_E_NULL;
  }
  if (sensor >= (uint32_t)VSV_CODEC_SENSOR_COUNT) {
    return VSV_E_RANGE;
  }
  l = &k_sensor[sensor];
  d = frame->data;
  /* ---- E2E: as vsv_e2e_check with {data_id, dlc 8, max_delta_counter} ---- */
  if (max_delta_counter < 1u || max_delta_counter > VSV_E2E_MAX_DELTA_LIMIT) {
    *e2e_status = VSV_E_CONFIG_BASE - VSV_E2E_FIELD_MAX_DELTA;
    return VSV_E_FRAME;
  }
  if (frame->dlc != VSV_CODEC_DLC) {
    *e2e_status = (int32_t)VSV_E2E_WRONG_LENGTH;
    return VSV_E_FRAME;
  }
  if (d[VSV_E2E_CRC_BYTE] != crc8_frame8(l->crc_seed, d)) {
    *e2e_status = (int32_t)VSV_E2E_WRONG_CRC;
    return VSV_E_FRAME;
  }
  counter = (uint8_t)(d[VSV_E2E_COUNTER_BYTE] & VSV_E2E_COUNTER_MASK);
  if (rx->has_last == 0u) {
    rx->last_counter = counter;
    rx->has_last = 1u;
    rx->lost = 0u;
    e2e = (int32_t)VSV_E2E_INITIAL;
  } else {
    delta = (uint8_t)((uint8_t)(counter - rx->last_counter) & VSV_E2E_COUNTER_MASK);
    if (delta == 0u) {
      *e2e_status = (int32_t)VSV_E2E_REPEATED;
      return VSV_E_FRAME;
    }
    rx->last_counter = counter;
    if (delta == 1u) {
      rx->lost = 0u;
      e2e = (int32_t)VSV_E2E_OK;
    } else if (delta <= max_delta_counter) {
      rx->lost = (uint8_t)(delta - 1u);
      e2e = (int32_t)VSV_E2E_OK_SOME_LOST;
    } else {
      rx->lost = 0u;
      *e2e_status = (int32_t)VSV_E2E_WRONG_SEQUENCE;
      return VSV_E_FRAME;
    }
  }
  *e2e_status = e2e;
  /* ---- decode: as vsv_codec_decode_pos/force/speed (the id matched, dlc is 8) ---- */
  raw = (uint32_t)d[4] | ((uint32_t)d[5] << 8) | ((uint32_t)d[6] << 16);
  if (l->is_signed != 0u && (raw & 0x800000u) != 0u) {
    raw |= 0xFF000000u;
  }
  value = (int32_t)raw;
  if (value < l->raw_min || value > l->raw_max) {
    return VSV_CODEC_E_RAW_RANGE;
  }
  out->tick = (uint16_t)((uint16_t)d[2] | (uint16_t)((uint16_t)d[3] << 8));
  out->sensor_fault = (uint8_t)((d[VSV_E2E_COUNTER_BYTE] & 0x10u) >> 4);
  out->value = vsv_codec_from_raw(value, l->per_unit);
  return VSV_OK;
}

int32_t vsv_codec_encode_cmd_fast(const vsv_codec_cmd_t *in, vsv_e2e_tx_t *tx,
                                  vsv_can_frame_t *out) {
  uint8_t sat = 0u;
  uint32_t v;
  uint8_t *d;
  if (in == NULL || tx == NULL || out == NULL) {
    return VSV_E_NULL;
  }
  if (VSV_CODEC_IS_NAN(in->u_v)) {
    return VSV_CODEC_E_NAN;
  }
  if (tx->counter > VSV_E2E_COUNTER_MASK) {
    return VSV_E_RANGE;
  }
  v = (uint32_t)vsv_codec_to_raw(in->u_v, VSV_CODEC_VOLT_PER_V, VSV_CODEC_VOLT_MIN_V,
                                 VSV_CODEC_VOLT_MAX_V, -VSV_CODEC_VOLT_RAW_MAX,
                                 VSV_CODEC_VOLT_RAW_MAX, &sat);
  out->id = (uint16_t)VSV_CODEC_ID_CMD;
  out->dlc = (uint8_t)VSV_CODEC_DLC;
  d = out->data;
  /* Counter 8|4, DriveEnable 12|1, Tick 16|16, Voltage 32|24 (two's complement), byte 7 0. */
  d[1] = (uint8_t)(tx->counter | ((in->drive_enable != 0u) ? 0x10u : 0u));
  d[2] = (uint8_t)(in->tick & 0xFFu);
  d[3] = (uint8_t)(in->tick >> 8);
  d[4] = (uint8_t)(v & 0xFFu);
  d[5] = (uint8_t)((v >> 8) & 0xFFu);
  d[6] = (uint8_t)((v >> 16) & 0xFFu);
  d[7] = 0u;
  d[VSV_E2E_CRC_BYTE] = crc8_frame8((uint8_t)VSV_CODEC_CRC_SEED_CMD, d);
  tx->counter = (uint8_t)((tx->counter + 1u) & VSV_E2E_COUNTER_MASK);
  return (sat != 0u) ? VSV_CODEC_E_SATURATED : VSV_OK;
}
