// A mutation campaign against a real server process (loopback only, request log on): valid
// problems of every model, inline and built-in maps, stream and pause options, each mutated
// at a random place (a value of another type or an edge value, a key dropped or added, the
// text cut short or a byte flipped) and sent to POST /api/plan or POST /api/runs. Every
// answer must be an HTTP reply below 500, the connection must not be dropped, no request may
// hang past the server's time limit plus the inline-map build cap, and the server must be
// healthy afterwards. The seed and the count are fixed, so a failure names its request.
//
// BOWC_MUTATIONS=N sets the count (CI runs 5000, about a minute; the campaign is 20000).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "support/server_process.hpp"

namespace bowc {
namespace {

using nlohmann::json;

std::vector<json> base_bodies() {
  const json bounds = {{"min", {0, 0}}, {"max", {10, 10}}};
  const json wall = {{"dimension", 2},
                     {"bounds", bounds},
                     {"obstacles", {{{"type", "rect"}, {"min", {4.5, 0}}, {"max", {5.5, 6}}},
                                    {{"type", "circle"}, {"center", {7, 8}}, {"radius", 0.5}},
                                    {{"type", "polygon"}, {"points", {{1, 7}, {2, 7}, {1.5, 8}}}}}}};
  const json occupancy = {{"dimension", 2},
                          {"bounds", bounds},
                          {"occupancy", {{"resolution", 0.5}, {"origin", {0, 0}}, {"width", 20}, {"height", 20}, {"runs", {150, 10, 240}}}}};
  return {
      {{"map", "bugtrap"}, {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {10.5, 10.0, 0.0}}, {"goal", {17.5, 10.0}},
       {"goal_radius", 0.3}, {"time_limit_s", 0.1}, {"seed", 3}},
      {{"map", wall}, {"model", "bicycle"}, {"planner", "bowconnect"}, {"robot_radius", 0.25}, {"start", {1, 1, 0}},
       {"goal", {9, 1}}, {"goal_radius", 0.5}, {"time_limit_s", 0.1}, {"params", {{"deterministic", true}, {"workers", 2}}}},
      {{"map", "quad-1"}, {"model", "quadrotor"}, {"planner", "bow"}, {"robot_radius", 0.2}, {"start", {1, 1, 1, 0}}, {"goal", {2, 2, 1}},
       {"goal_radius", 0.3}, {"time_limit_s", 0.1}, {"stream", {{"windows", true}, {"grid_size", 8}}}},
      {{"map", occupancy}, {"model", "unicycle"}, {"planner", "rrt"}, {"robot_radius", 0.2}, {"start", {1, 1, 0}}, {"goal", {9, 9}},
       {"goal_radius", 0.5}, {"time_limit_s", 0.1}, {"paused", false}},
  };
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  json value() {
    static const std::vector<json> edges = {nullptr, true, false, 0, -1, 1, 2147483648LL, -9223372036854775807LL - 1,
                                            18446744073709551615ULL, 1e308, -1e308, 1e-320, -0.0, 0.5, "", "x",
                                            "\xc3\xa9\xe2\x82\xac", "nan", "1e999", json::array(), json::object(),
                                            json::array({0, 0}), json::array({1, 2, 3, 4, 5, 6, 7, 8, 9}),
                                            json::array({json::array({1, 2}), json::array({3})}), json{{"type", "rect"}}};
    switch (below(4)) {
      case 0: return std::string(static_cast<std::size_t>(below(3000)), 'a' + static_cast<char>(below(26)));
      case 1: return std::uniform_real_distribution<double>(-1e4, 1e4)(rng_);
      case 2: {
        json deep = 1;
        for (int i = below(300); i > 0; --i) deep = json::array({deep});
        return deep;
      }
      default: return edges[static_cast<std::size_t>(below(static_cast<int>(edges.size())))];
    }
  }

  // One change at a random place of the document.
  void mutate(json& doc) {
    json* at = &doc;
    for (int depth = 0; depth < 6 && (at->is_object() || at->is_array()) && !at->empty() && below(3) != 0; ++depth) {
      auto it = at->begin();
      std::advance(it, below(static_cast<int>(at->size())));
      at = &*it;
    }
    if (at->is_object() && below(2) == 0) {
      if (!at->empty() && below(2) == 0) {
        auto it = at->begin();
        std::advance(it, below(static_cast<int>(at->size())));
        at->erase(it.key());
      } else {
        static const std::vector<std::string> keys = {"type", "note", "min", "max", "points", "center", "radius", "limits",
                                                      "occupancy", "params", "stream", "model", "\xff\xfe", ""};
        (*at)[keys[static_cast<std::size_t>(below(static_cast<int>(keys.size())))]] = value();
      }
    } else if (at->is_array() && below(2) == 0) {
      if (below(2) == 0 && !at->empty()) at->erase(at->begin() + below(static_cast<int>(at->size())));
      else at->push_back(value());
    } else if (at->is_number() && below(2) == 0) {
      *at = at->get<double>() * std::uniform_real_distribution<double>(-2.0, 3.0)(rng_);  // plausible, often still valid
    } else {
      *at = value();
    }
  }

  // The request's text: mostly the mutated JSON, sometimes cut short or with a byte changed.
  std::string text(const json& doc) {
    std::string s = doc.dump(-1, ' ', false, json::error_handler_t::replace);
    switch (below(12)) {
      case 0: s.resize(static_cast<std::size_t>(below(static_cast<int>(s.size()) + 1))); break;
      case 1:
        if (!s.empty()) s[static_cast<std::size_t>(below(static_cast<int>(s.size())))] = static_cast<char>(below(256));
        break;
      default: break;
    }
    return s;
  }

 private:
  std::mt19937_64 rng_;
};

TEST(MutationCampaign, NoMutatedRequestEarnsA5xxDropsItsConnectionOrHangs) {
  const char* env = std::getenv("BOWC_MUTATIONS");
  const int count = env ? std::max(1, std::atoi(env)) : 5000;
  // Short limits, so that the valid mutants plan quickly; inline maps capped as in production.
  test::ServerProcess server({"--quiet=0", "--max-time-limit", "0.3", "--max-runs", "64", "--run-ttl", "2"});
  const double hang_s = 0.3 + 10.0;  // the time limit, plus an inline map's build (--max-map-work, ~2 s) and a loaded CI machine
  const std::vector<json> bases = base_bodies();
  Mutator m(20261220);
  int by_class[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < count; ++i) {
    json doc = bases[static_cast<std::size_t>(m.below(static_cast<int>(bases.size())))];
    for (int k = m.below(2) == 0 ? 1 : 1 + m.below(3); k > 0; --k) m.mutate(doc);
    const std::string body = m.text(doc);
    const bool runs = m.below(3) == 0;
    const std::string path = runs ? "/api/runs" : "/api/plan";
    const std::string request = "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Type: application/json\r\n"
                                "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    const auto r = test::raw_http(server.http_port(), request, hang_s);
    ASSERT_NE(r.status, 0) << "request " << i << " got no reply within " << hang_s << " s: " << path << " " << body.substr(0, 400);
    ASSERT_LT(r.status, 500) << "request " << i << ": " << path << " " << body.substr(0, 400) << "\n-> " << r.body.substr(0, 400);
    if (r.status >= 400) {
      EXPECT_NO_THROW(r.json()["error"]["message"].get<std::string>()) << "request " << i << ": " << r.body.substr(0, 200);
    }
    ++by_class[r.status / 100];
    if (runs && r.status == 201) test::http(server.http_port(), "DELETE", "/api/runs/" + r.json()["id"].get<std::string>());
  }
  std::printf("[ mutation ] %d requests: %d answered 2xx, %d 4xx\n", count, by_class[2], by_class[4]);
  EXPECT_GT(by_class[2], count / 50) << "almost nothing was valid: the campaign tests only the parser";
  EXPECT_GT(by_class[4], count / 3);
  const auto health = test::http(server.http_port(), "GET", "/api/health");
  EXPECT_EQ(health.status, 200);
  EXPECT_EQ(test::http(server.http_port(), "POST", "/api/plan", bases[0].dump()).status, 200);
}

}  // namespace
}  // namespace bowc
