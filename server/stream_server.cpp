// Compiled as C++17 (see stream_server.hpp). websocketpp is the WebSocket implementation the
// project uses: cpp-httplib 0.11 has none. Standalone Asio (ASIO_STANDALONE, set by CMake),
// no Boost.
#include "stream_server.hpp"

#include <atomic>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "thread_priority.hpp"

namespace bowc::server {

namespace {
using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
constexpr std::size_t kMaxFrameBytes = 1 << 20;
constexpr std::size_t kMaxBacklogBytes = 4 << 20;  // a client further behind is skipped this tick
}  // namespace

struct StreamServer::Impl {
  std::string host;
  int port;
  Lookup lookup;
  Limits limits;
  int period_ms;
  WsServer ws;
  std::thread io;
  std::atomic<int> bound_port{0};
  std::atomic<bool> stopping{false};

  struct Client {
    std::shared_ptr<EventLog> log;
    std::size_t cursor = 0;
    bool closing = false;
  };
  // Touched only on the io thread, except clients_count.
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  std::atomic<std::size_t> clients_count{0};

  void on_open(Hdl h) {
    auto con = ws.get_con_from_hdl(h);
    std::string res = con->get_resource();
    if (auto q = res.find('?'); q != std::string::npos) res.resize(q);
    const std::string prefix = "/runs/";
    std::shared_ptr<EventLog> log;
    if (res.compare(0, prefix.size(), prefix) == 0) log = lookup(res.substr(prefix.size()));
    if (!log) {
      websocketpp::lib::error_code ec;
      ws.send(h, R"js({"type":"batch","first":0,"messages":[{"type":"error","message":"no such run (streams are ws://HOST:PORT/runs/{id})"}]})js",
              websocketpp::frame::opcode::text, ec);
      ws.close(h, websocketpp::close::status::policy_violation, "no such run", ec);
      return;
    }
    std::size_t on_this_run = 0;
    for (const auto& [other, c] : clients) on_this_run += c.log == log ? 1 : 0;
    if (clients.size() >= limits.max_clients || on_this_run >= limits.max_clients_per_run) {
      const bool all = clients.size() >= limits.max_clients;
      const std::string why = all ? "the server is streaming to " + std::to_string(clients.size()) + " clients, its maximum"
                                  : "this run is streamed to " + std::to_string(on_this_run) + " clients, its maximum";
      websocketpp::lib::error_code ec;
      ws.send(h, R"({"type":"batch","first":0,"messages":[{"type":"error","code":"too_many_clients","message":")" + why +
                     R"(; try again shortly"}]})",
              websocketpp::frame::opcode::text, ec);
      ws.close(h, websocketpp::close::status::try_again_later, "too many clients", ec);
      return;
    }
    clients[h] = Client{log, 0, false};
    clients_count = clients.size();
    pump(h, clients[h]);  // the history so far goes out at once
  }

  void on_close(Hdl h) {
    clients.erase(h);
    clients_count = clients.size();
  }

  void pump(Hdl h, Client& c) {
    if (c.closing) return;
    websocketpp::lib::error_code ec;
    auto con = ws.get_con_from_hdl(h, ec);
    if (ec || con->get_buffered_amount() > kMaxBacklogBytes) return;
    std::vector<std::string> events;
    const bool complete = c.log->read(c.cursor, 100000, kMaxFrameBytes, events);
    if (!events.empty()) {
      std::string frame = "{\"type\":\"batch\",\"first\":" + std::to_string(c.cursor) + ",\"messages\":[";
      for (std::size_t i = 0; i < events.size(); ++i) {
        if (i) frame += ',';
        frame += events[i];
      }
      frame += "]}";
      ws.send(h, frame, websocketpp::frame::opcode::text, ec);
      if (ec) return;
      c.cursor += events.size();
    }
    // Close only once everything queued has gone out: websocketpp's close handshake timer
    // would otherwise drop what a slow reader has not taken yet.
    if (complete && con->get_buffered_amount() == 0) {
      c.closing = true;
      ws.close(h, websocketpp::close::status::normal, "run finished", ec);
    }
  }

  void tick() {
    if (stopping) return;
    for (auto& [h, c] : clients) pump(h, c);
    ws.set_timer(period_ms, [this](const websocketpp::lib::error_code& ec) {
      if (!ec) tick();
    });
  }
};

StreamServer::StreamServer(std::string host, int port, Lookup lookup, Limits limits, int frames_per_second)
    : impl_(new Impl) {
  impl_->host = std::move(host);
  impl_->port = port;
  impl_->lookup = std::move(lookup);
  impl_->limits = limits;
  impl_->period_ms = std::max(1, 1000 / std::max(1, frames_per_second));
}

StreamServer::~StreamServer() { stop(); }

void StreamServer::start() {
  Impl& s = *impl_;
  s.ws.clear_access_channels(websocketpp::log::alevel::all);
  s.ws.clear_error_channels(websocketpp::log::elevel::all);
  s.ws.init_asio();
  s.ws.set_reuse_addr(true);
  s.ws.set_open_handler([&s](Hdl h) { s.on_open(h); });
  s.ws.set_close_handler([&s](Hdl h) { s.on_close(h); });
  s.ws.set_fail_handler([&s](Hdl h) { s.on_close(h); });
  websocketpp::lib::error_code ec;
  s.ws.listen(s.host, std::to_string(s.port), ec);
  if (ec) throw std::runtime_error("cannot listen for WebSockets on " + s.host + ":" + std::to_string(s.port) + ": " + ec.message() +
                                   " (choose another port with --ws-port or BOWC_WS_PORT)");
  s.ws.start_accept(ec);
  if (ec) throw std::runtime_error("cannot accept WebSockets: " + ec.message());
  auto ep = s.ws.get_local_endpoint(ec);
  s.bound_port = ec ? s.port : ep.port();
  s.ws.set_timer(s.period_ms, [&s](const websocketpp::lib::error_code& e) {
    if (!e) s.tick();
  });
  s.io = std::thread([&s] {
    lower_this_thread();  // below the planner's workers: viewers wait, planning does not
    s.ws.run();
  });
}

void StreamServer::stop() {
  Impl& s = *impl_;
  if (!s.io.joinable() || s.stopping.exchange(true)) return;
  asio::post(s.ws.get_io_service(), [&s] {
    websocketpp::lib::error_code ec;
    s.ws.stop_listening(ec);
    for (auto& [h, c] : s.clients) s.ws.close(h, websocketpp::close::status::going_away, "server shutting down", ec);
  });
  // Give the close handshakes a moment, then stop the loop whatever the clients do.
  for (int i = 0; i < 50 && s.clients_count > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  s.ws.stop();
  s.io.join();
}

int StreamServer::port() const { return impl_->bound_port; }
std::size_t StreamServer::clients() const { return impl_->clients_count; }

}  // namespace bowc::server
