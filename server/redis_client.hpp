#pragma once
// A thin C++ face on hiredis (Debian's libhiredis 0.14, the synchronous API): one connection
// per RedisConnection, which reconnects on its next command after any failure, and a pool of
// them for the HTTP threads. Redis is reached only when the server runs with --redis
// (run_cluster.hpp); nothing else in the server includes this.
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

struct redisContext;

namespace bowc::server {

// Redis could not be reached, or did not answer in time: the caller's request is refused
// with 503 and Retry-After, never a 500, and the next command tries again.
struct RedisUnavailable : std::runtime_error {
  explicit RedisUnavailable(const std::string& what, bool closed = false) : std::runtime_error(what), closed(closed) {}
  bool closed;  // Redis had closed the connection: what was sent on it was not executed
};

struct RedisAddress {
  std::string host = "127.0.0.1";
  int port = 6379;
  std::string text() const { return host + ":" + std::to_string(port); }
};
// "HOST:PORT" or "HOST" (port 6379); throws std::invalid_argument naming --redis.
RedisAddress parse_redis_address(const std::string& text);

struct RedisReply {
  enum class Type { Nil, Integer, String, Array, Status, Error };
  Type type = Type::Nil;
  long long integer = 0;
  std::string str;  // String, Status and Error
  std::vector<RedisReply> elements;

  bool nil() const { return type == Type::Nil; }
  bool error() const { return type == Type::Error; }
};

class RedisConnection {
 public:
  // timeout_s bounds connecting and each reply; a blocking command needs a longer one than
  // its own block time.
  RedisConnection(RedisAddress address, double timeout_s);
  ~RedisConnection();
  RedisConnection(const RedisConnection&) = delete;
  RedisConnection& operator=(const RedisConnection&) = delete;

  // Throws RedisUnavailable when Redis cannot be reached or answered late (the connection is
  // dropped and remade next time); an error reply is returned, not thrown.
  RedisReply command(const std::vector<std::string>& args);
  // Every command sent at once, the replies read in order.
  std::vector<RedisReply> pipeline(const std::vector<std::vector<std::string>>& commands);

 private:
  void connect();
  void drop();
  RedisReply read_one();

  RedisAddress address_;
  double timeout_s_;
  redisContext* context_ = nullptr;
};

// Connections for threads that each need one for a command or two (the HTTP threads): a
// free one is lent, or a new one made; at most `keep` idle ones are kept.
class RedisPool {
 public:
  RedisPool(RedisAddress address, double timeout_s, std::size_t keep = 8);
  ~RedisPool();
  const RedisAddress& address() const { return address_; }

  RedisReply command(const std::vector<std::string>& args);
  std::vector<RedisReply> pipeline(const std::vector<std::vector<std::string>>& commands);

 private:
  std::unique_ptr<RedisConnection> lend(bool& reused);
  void give_back(std::unique_ptr<RedisConnection> c);

  RedisAddress address_;
  double timeout_s_;
  std::size_t keep_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<RedisConnection>> idle_;
};

}  // namespace bowc::server
