#include "vsv/transport/in_process_bus.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>

namespace vsv::transport {

struct InProcessBus::Endpoint {
  std::uint64_t id = 0;
  std::string label;
  std::size_t depth = 0;
  std::optional<std::vector<can_filter>> filters;
  bool recv_own_msgs = false;
  std::deque<can_frame> queue;
  BusStats stats;

  bool accepts(const can_frame& f) const {
    return !filters.has_value() || filters_accept(*filters, f);
  }
};

struct InProcessMedium::State {
  explicit State(std::string n) : name(std::move(n)) {}
  const std::string name;
  mutable std::mutex mutex;
  std::condition_variable cv;
  std::vector<std::shared_ptr<InProcessBus::Endpoint>> endpoints;  // attach order
  Tap tap;
  bool closed = false;
  std::uint64_t carried = 0;
  std::uint64_t next_id = 0;
};

namespace {
std::string describe(const InProcessBus::Endpoint& ep) {
  return ep.label.empty() ? "endpoint #" + std::to_string(ep.id)
                          : "endpoint '" + ep.label + "' (#" + std::to_string(ep.id) + ")";
}

void check_filters(const std::vector<can_filter>& filters) {
  if (filters.size() > kMaxFilters) {
    throw TransportError("in-process bus: " + std::to_string(filters.size()) +
                         " receive filters given, at most " + std::to_string(kMaxFilters));
  }
}
}  // namespace

InProcessMedium::InProcessMedium(std::string name) : state_(std::make_shared<State>(std::move(name))) {}

InProcessMedium::~InProcessMedium() = default;

std::unique_ptr<InProcessBus> InProcessMedium::attach(InProcessEndpointOptions options) {
  if (options.queue_depth == 0) {
    throw TransportError("in-process bus '" + state_->name + "': queue_depth must be >= 1");
  }
  if (options.filters) check_filters(*options.filters);
  auto ep = std::make_shared<InProcessBus::Endpoint>();
  ep->label = std::move(options.label);
  ep->depth = options.queue_depth;
  ep->filters = std::move(options.filters);
  ep->recv_own_msgs = options.recv_own_msgs;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    if (state_->closed) throw TransportError("in-process bus '" + state_->name + "' is closed");
    ep->id = state_->next_id++;
    state_->endpoints.push_back(ep);
  }
  return std::unique_ptr<InProcessBus>(new InProcessBus(state_, std::move(ep)));
}

void InProcessMedium::set_tap(Tap tap) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->tap = std::move(tap);
}

void InProcessMedium::close() {
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->closed = true;
  }
  state_->cv.notify_all();
}

const std::string& InProcessMedium::name() const noexcept { return state_->name; }

std::uint64_t InProcessMedium::frames_carried() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->carried;
}

InProcessBus::InProcessBus(std::shared_ptr<InProcessMedium::State> medium, std::shared_ptr<Endpoint> ep)
    : medium_(std::move(medium)), ep_(std::move(ep)) {}

InProcessBus::~InProcessBus() {
  std::lock_guard<std::mutex> lock(medium_->mutex);
  auto& eps = medium_->endpoints;
  eps.erase(std::remove(eps.begin(), eps.end(), ep_), eps.end());
}

Status InProcessBus::send(const can_frame& frame) {
  std::string why;
  std::unique_lock<std::mutex> lock(medium_->mutex);
  if (medium_->closed) {
    last_error_ = "in-process bus '" + medium_->name + "' is closed";
    ep_->stats.tx_dropped++;
    ep_->stats.frames_dropped++;
    return Status::closed;
  }
  if (validate_frame(frame, &why) != Status::ok) {
    last_error_ = "send on '" + medium_->name + "' refused: " + why;
    ep_->stats.invalid_frames++;
    return Status::invalid_frame;
  }
  // All-or-nothing: check every receiver first.
  for (const auto& rx : medium_->endpoints) {
    if (rx == ep_ && !rx->recv_own_msgs) continue;
    if (!rx->accepts(frame)) continue;
    if (rx->queue.size() >= rx->depth) {
      char id[16];
      std::snprintf(id, sizeof id, "0x%X", frame.can_id);
      last_error_ = "send of frame " + std::string(id) + " on '" + medium_->name + "' refused: receive queue of " +
                    describe(*rx) + " is full (" + std::to_string(rx->depth) + " frames); frame not sent";
      ep_->stats.tx_dropped++;
      ep_->stats.frames_dropped++;
      return Status::queue_full;
    }
  }
  for (const auto& rx : medium_->endpoints) {
    if (rx == ep_ && !rx->recv_own_msgs) continue;
    if (!rx->accepts(frame)) continue;
    rx->queue.push_back(frame);
  }
  ep_->stats.frames_sent++;
  medium_->carried++;
  if (medium_->tap) medium_->tap(frame);
  lock.unlock();
  medium_->cv.notify_all();
  return Status::ok;
}

Status InProcessBus::receive(can_frame& frame, std::int64_t timeout_us) {
  std::unique_lock<std::mutex> lock(medium_->mutex);
  auto ready = [&] { return !ep_->queue.empty() || medium_->closed; };
  if (!ready() && timeout_us > 0) {
    medium_->cv.wait_for(lock, std::chrono::microseconds(timeout_us), ready);
  }
  if (!ep_->queue.empty()) {
    frame = ep_->queue.front();
    ep_->queue.pop_front();
    ep_->stats.frames_received++;
    return Status::ok;
  }
  if (medium_->closed) {
    last_error_ = "in-process bus '" + medium_->name + "' is closed";
    return Status::closed;
  }
  ep_->stats.receive_timeouts++;
  last_error_ = "no frame within " + std::to_string(std::max<std::int64_t>(timeout_us, 0)) + " us";
  return Status::timeout;
}

Status InProcessBus::set_filters(const std::vector<can_filter>& filters) {
  if (filters.size() > kMaxFilters) {
    last_error_ = std::to_string(filters.size()) + " receive filters given, at most " + std::to_string(kMaxFilters);
    return Status::invalid_argument;
  }
  std::lock_guard<std::mutex> lock(medium_->mutex);
  ep_->filters = filters;
  return Status::ok;
}

BusStats InProcessBus::stats() const {
  std::lock_guard<std::mutex> lock(medium_->mutex);
  return ep_->stats;
}

const std::string& InProcessBus::interface_name() const { return medium_->name; }

const std::string& InProcessBus::last_error() const { return last_error_; }

std::size_t InProcessBus::queued() const {
  std::lock_guard<std::mutex> lock(medium_->mutex);
  return ep_->queue.size();
}

}  // namespace vsv::transport
