// InProcessMedium / InProcessBus — a deterministic CAN bus inside one process.
//
// A medium is the wire; each InProcessBus is one node's endpoint attached to it. A frame
// sent by one endpoint is delivered, in send order, to every OTHER endpoint whose filters
// accept it (and to the sender too when its recv_own_msgs option is set), exactly like
// CAN_RAW sockets on one interface. Every endpoint has a bounded receive queue.
//
// Overflow is never silent: a send is all-or-nothing. If any endpoint that would accept the
// frame has a full queue, the frame is delivered to nobody, send() returns
// Status::queue_full, the sender's stats().tx_dropped counts it and last_error() names the
// full endpoint. (A real bus would lose the frame at the slow receiver; in a lockstep SIL
// that is a harness bug, and it must stop the run rather than change the result.)
//
// Determinism: delivery order is the order in which send() calls take the medium's lock —
// in a single-threaded lockstep loop, the program order. No clock is read except by
// receive() with timeout_us > 0, which waits on a condition variable for another thread's
// send (use timeout 0 in a single-threaded loop).
//
// Lifetime: endpoints share ownership of the medium's state, so destroying the
// InProcessMedium handle before its endpoints is safe. close() on the medium makes every
// endpoint's send/receive return Status::closed (and wakes waiting receivers).
//
// Taps: set_tap() installs a callback that sees every frame the medium carries, in order,
// under the medium's lock (like candump on the interface); CandumpLogger::tap() plugs in
// here. The tap must not call back into the medium.
#pragma once

#include "vsv/transport/bus.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vsv::transport {

struct InProcessEndpointOptions {
  std::size_t queue_depth = 1024;              ///< frames; must be >= 1
  std::optional<std::vector<can_filter>> filters;  ///< nullopt = accept all
  bool recv_own_msgs = false;                  ///< also receive this endpoint's own frames
  std::string label;                           ///< for error messages ("plant", "ctrl")
};

class InProcessBus;

class InProcessMedium {
 public:
  /// name: the interface name used in logs (default "vcan0", like the SocketCAN runs).
  explicit InProcessMedium(std::string name = "vcan0");
  ~InProcessMedium();
  InProcessMedium(const InProcessMedium&) = delete;
  InProcessMedium& operator=(const InProcessMedium&) = delete;

  /// A new endpoint. Throws TransportError on bad options (queue_depth 0, > kMaxFilters filters).
  std::unique_ptr<InProcessBus> attach(InProcessEndpointOptions options = {});

  /// Callback for every frame carried, in order (nullptr removes it).
  using Tap = std::function<void(const can_frame&)>;
  void set_tap(Tap tap);

  void close();
  const std::string& name() const noexcept;
  std::uint64_t frames_carried() const;

  struct State;  // implementation detail (in_process_bus.cpp)

 private:
  std::shared_ptr<State> state_;
};

class InProcessBus final : public Bus {
 public:
  ~InProcessBus() override;  // detaches from the medium; queued frames are discarded

  Status send(const can_frame& frame) override;
  Status receive(can_frame& frame, std::int64_t timeout_us) override;
  Status set_filters(const std::vector<can_filter>& filters) override;
  BusStats stats() const override;
  const std::string& interface_name() const override;
  const std::string& last_error() const override;

  /// Frames waiting in this endpoint's queue.
  std::size_t queued() const;

  struct Endpoint;  // implementation detail

 private:
  friend class InProcessMedium;
  InProcessBus(std::shared_ptr<InProcessMedium::State> medium, std::shared_ptr<Endpoint> ep);
  std::shared_ptr<InProcessMedium::State> medium_;
  std::shared_ptr<Endpoint> ep_;
  std::string last_error_;
};

}  // namespace vsv::transport
