#pragma once
// A run's event history: serialized JSON messages in order, appended by the planner's
// observer and read by any number of stream clients, each at its own cursor. Appending never
// waits for a reader, and nothing is ever dropped, so a late client replays the whole run.
//
// This header is shared with the WebSocket server, which is compiled as C++17 (websocketpp
// 0.8 does not build as C++20); it uses nothing newer.
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace bowc::server {

// Where a run's recorder puts its messages: the run's EventLog, or in a test a sink that
// stalls, to show that a stalled reader never holds up the planner.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  virtual void append(std::string message) = 0;
  virtual std::size_t bytes() const = 0;  // appended so far
};

class EventLog final : public MessageSink {
 public:
  void append(std::string message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    bytes_ += message.size();
    events_.push_back(std::move(message));
  }
  // After close() nothing more is appended; readers learn that the history is complete.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  // Copies events [from, from + max) into out; returns whether the log is closed and `from`
  // plus what was copied reached its end.
  bool read(std::size_t from, std::size_t max_events, std::size_t max_bytes, std::vector<std::string>& out) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t bytes = 0;
    std::size_t i = from;
    for (; i < events_.size() && out.size() < max_events; ++i) {
      if (!out.empty() && bytes + events_[i].size() > max_bytes) break;
      bytes += events_[i].size();
      out.push_back(events_[i]);
    }
    return closed_ && i >= events_.size();
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_.size();
  }
  std::size_t bytes() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
  }
  bool closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> events_;
  std::size_t bytes_ = 0;
  bool closed_ = false;
};

}  // namespace bowc::server
