#include "redis_client.hpp"

#include <sys/time.h>

#include <cerrno>
#include <cmath>

#include <hiredis/hiredis.h>

namespace bowc::server {

RedisAddress parse_redis_address(const std::string& text) {
  RedisAddress a;
  const auto colon = text.rfind(':');
  a.host = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string p = text.substr(colon + 1);
    std::size_t used = 0;
    long n = -1;
    try {
      n = std::stol(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (p.empty() || used != p.size() || n < 1 || n > 65535)
      throw std::invalid_argument("--redis must be HOST:PORT with a port from 1 to 65535 (got '" + text + "')");
    a.port = static_cast<int>(n);
  }
  if (a.host.empty()) throw std::invalid_argument("--redis must name a host, as HOST:PORT (got '" + text + "')");
  return a;
}

namespace {

timeval as_timeval(double s) {
  timeval tv{};
  tv.tv_sec = static_cast<long>(s);
  tv.tv_usec = static_cast<long>(std::lround((s - std::floor(s)) * 1e6));
  return tv;
}

RedisReply convert(const redisReply* r) {
  RedisReply out;
  switch (r->type) {
    case REDIS_REPLY_INTEGER:
      out.type = RedisReply::Type::Integer;
      out.integer = r->integer;
      break;
    case REDIS_REPLY_STRING:
    case REDIS_REPLY_STATUS:
    case REDIS_REPLY_ERROR:
      out.type = r->type == REDIS_REPLY_STRING   ? RedisReply::Type::String
                 : r->type == REDIS_REPLY_STATUS ? RedisReply::Type::Status
                                                 : RedisReply::Type::Error;
      out.str.assign(r->str, r->len);
      break;
    case REDIS_REPLY_ARRAY:
      out.type = RedisReply::Type::Array;
      out.elements.reserve(r->elements);
      for (std::size_t i = 0; i < r->elements; ++i) out.elements.push_back(convert(r->element[i]));
      break;
    default:
      break;  // nil
  }
  return out;
}

void append_command(redisContext* c, const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  std::vector<std::size_t> lens;
  argv.reserve(args.size());
  lens.reserve(args.size());
  for (const auto& a : args) {
    argv.push_back(a.data());
    lens.push_back(a.size());
  }
  redisAppendCommandArgv(c, static_cast<int>(args.size()), argv.data(), lens.data());
}

}  // namespace

RedisConnection::RedisConnection(RedisAddress address, double timeout_s) : address_(std::move(address)), timeout_s_(timeout_s) {}

RedisConnection::~RedisConnection() { drop(); }

void RedisConnection::drop() {
  if (context_) redisFree(context_);
  context_ = nullptr;
}

void RedisConnection::connect() {
  if (context_) return;
  context_ = redisConnectWithTimeout(address_.host.c_str(), address_.port, as_timeval(timeout_s_));
  if (!context_ || context_->err) {
    const std::string why = context_ ? context_->errstr : "out of memory";
    drop();
    throw RedisUnavailable("cannot reach Redis at " + address_.text() + ": " + why);
  }
  redisSetTimeout(context_, as_timeval(timeout_s_));
}

RedisReply RedisConnection::read_one() {
  void* raw = nullptr;
  if (redisGetReply(context_, &raw) != REDIS_OK || !raw) {
    const int e = errno;
    const bool closed = context_->err == REDIS_ERR_EOF || (context_->err == REDIS_ERR_IO && (e == ECONNRESET || e == EPIPE));
    const std::string why = context_->errstr;
    drop();
    throw RedisUnavailable("Redis at " + address_.text() + " did not answer: " + why, closed);
  }
  auto* r = static_cast<redisReply*>(raw);
  RedisReply out = convert(r);
  freeReplyObject(r);
  return out;
}

RedisReply RedisConnection::command(const std::vector<std::string>& args) { return pipeline({args}).front(); }

std::vector<RedisReply> RedisConnection::pipeline(const std::vector<std::vector<std::string>>& commands) {
  connect();
  for (const auto& c : commands) append_command(context_, c);
  std::vector<RedisReply> replies;
  replies.reserve(commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) replies.push_back(read_one());
  return replies;
}

RedisPool::RedisPool(RedisAddress address, double timeout_s, std::size_t keep)
    : address_(std::move(address)), timeout_s_(timeout_s), keep_(keep) {}

RedisPool::~RedisPool() = default;

std::unique_ptr<RedisConnection> RedisPool::lend(bool& reused) {
  {
    std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      auto c = std::move(idle_.back());
      idle_.pop_back();
      reused = true;
      return c;
    }
  }
  reused = false;
  return std::make_unique<RedisConnection>(address_, timeout_s_);
}

void RedisPool::give_back(std::unique_ptr<RedisConnection> c) {
  std::lock_guard lock(mutex_);
  if (idle_.size() < keep_) idle_.push_back(std::move(c));
}

RedisReply RedisPool::command(const std::vector<std::string>& args) { return pipeline({args}).front(); }

std::vector<RedisReply> RedisPool::pipeline(const std::vector<std::vector<std::string>>& commands) {
  bool reused = false;
  auto c = lend(reused);
  std::vector<RedisReply> replies;
  try {
    replies = c->pipeline(commands);
  } catch (const RedisUnavailable& e) {
    // An idle connection may have been closed by a Redis that restarted since; then nothing
    // was executed, and the commands go once more on a new connection (never after a timeout).
    if (!reused || !e.closed) throw;
    c = std::make_unique<RedisConnection>(address_, timeout_s_);
    replies = c->pipeline(commands);
  }
  give_back(std::move(c));  // a connection that failed is not given back
  return replies;
}

}  // namespace bowc::server
