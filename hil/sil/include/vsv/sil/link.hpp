// The controller side of the lockstep loop, behind one interface, with two implementations:
//
//   DirectLink  (link_direct.cpp)  the plant's sensor values go straight into
//                                  vsv_controller_step(): no CAN, no quantisation.
//   FrameLink   (link_frames.cpp)  three nodes on an InProcessBus: the plant-side sensor
//                                  interface node encodes the sensor frames of tick k with the
//                                  codec, the controller node (firmware/node, unchanged) decodes
//                                  them, runs the law and sends the command frame, the sensor
//                                  interface node decodes it; a FADEC node sends demand + mode.
//                                  Every frame is logged in candump format.
//
// The runner (run.cpp) calls, for each tick k in order: fadec(k, ...) then exchange(k, ...).
// Both are deterministic functions of their inputs and the link's state.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "vsv/plant/simulator.hpp"

namespace vsv::sil {

/// What the controller answered for tick k.
struct TickAnswer {
  double u_v = 0.0;            ///< voltage to hold over [t_k, t_k+1)
  bool drive_enable = false;   ///< frames path: the command's DriveEnable bit
  double yd_m = 0.0;           ///< controller reference (read from the controller state)
  double demand_m = 0.0;       ///< the demand the controller holds
  std::uint32_t status = 0;    ///< controller + node status word
  double y_meas_m = 0.0;       ///< rod position as the controller received it
  bool ok = true;              ///< false: lockstep broken (missing / bad frame); see error
  std::string error;
  std::string fault;           ///< non-empty: the controller node failed safe (the cause)
  bool interrupted = false;    ///< bus path: SIGINT/SIGTERM ended the run (ok is false too)
};

class ControllerLink {
 public:
  virtual ~ControllerLink() = default;
  /// The FADEC's part of tick k: demand [m] and mode (true = ACTIVE).
  virtual void fadec(std::uint64_t k, double demand_m, bool active) = 0;
  /// Sensors of tick k in, command for tick k out.
  virtual TickAnswer exchange(std::uint64_t k, const plant::Sensors& sensors) = 0;
  /// Frames logged so far (0 for the direct path).
  virtual std::uint64_t frames_logged() const { return 0; }
  /// Flush and close logs; throws on an I/O error.
  virtual void finish() {}
  /// For metrics.json: bus statistics, E2E errors (empty object for the direct path).
  virtual nlohmann::ordered_json stats() const { return nlohmann::ordered_json::object(); }
};

}  // namespace vsv::sil
