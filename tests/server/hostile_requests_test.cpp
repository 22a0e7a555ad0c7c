// Requests a careless or hostile client sends, against a real server process with its request
// log on (the log itself once crashed on a path of invalid UTF-8): each gets a 4xx with a JSON
// error that parses, nothing takes the server down, and a normal request still plans after.
#include <zlib.h>

#include <chrono>

#include <gtest/gtest.h>

#include "support/server_process.hpp"

namespace bowc {
namespace {

using test::http;
using test::raw_http;
using test::ServerProcess;

std::string bugtrap(const nlohmann::json& extra = nlohmann::json::object()) {
  nlohmann::json j = {{"map", "bugtrap"}, {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {10.5, 10.0, 0.0}},
                      {"goal", {17.5, 10.0}}, {"goal_radius", 0.3}, {"time_limit_s", 10.0}};
  j.update(extra);
  return j.dump();
}

std::string post(const std::string& path, const std::string& body, const std::string& extra_headers = "") {
  return "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Type: application/json\r\n" +
         extra_headers + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

// gzip of `n` spaces: a few KB that inflate to n bytes.
std::string gzip_of_spaces(std::size_t n) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 31, 9, Z_DEFAULT_STRATEGY), Z_OK);
  const std::string chunk(1 << 20, ' ');
  std::string out;
  char buf[1 << 16];
  for (std::size_t done = 0; done < n;) {
    const std::size_t k = std::min(chunk.size(), n - done);
    done += k;
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(chunk.data()));
    z.avail_in = static_cast<uInt>(k);
    const int flush = done == n ? Z_FINISH : Z_NO_FLUSH;
    do {
      z.next_out = reinterpret_cast<Bytef*>(buf);
      z.avail_out = sizeof buf;
      deflate(&z, flush);
      out.append(buf, sizeof buf - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  return out;
}

class Hostile : public ::testing::Test {
 protected:
  // --quiet=0: the request log on, as in production.
  static void SetUpTestSuite() { server_ = new ServerProcess({"--quiet=0", "--max-body-bytes", "1048576"}); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static int port() { return server_->http_port(); }
  static inline ServerProcess* server_ = nullptr;

  // A 4xx whose body is a JSON error; returns the error object.
  static nlohmann::json expect_client_error(const test::HttpReply& r, int status, const std::string& what) {
    EXPECT_EQ(r.status, status) << what << ": " << r.body.substr(0, 300);
    nlohmann::json j;
    try {
      j = r.json();
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": the error body is not JSON: " << r.body.substr(0, 300);
      return {};
    }
    EXPECT_TRUE(j.contains("error")) << what;
    EXPECT_FALSE(j["error"]["message"].get<std::string>().empty()) << what;
    return j["error"];
  }
  void TearDown() override { ASSERT_EQ(http(port(), "GET", "/api/health").status, 200) << "the server died"; }
};

TEST_F(Hostile, PathsOfInvalidUtf8) {
  expect_client_error(http(port(), "GET", "/%FF"), 404, "/%FF");
  expect_client_error(http(port(), "GET", "/api/maps/%ff"), 404, "/api/maps/%ff");
  expect_client_error(http(port(), "GET", "/api/maps/%ff/image.png"), 404, "/api/maps/%ff/image.png");
  expect_client_error(http(port(), "GET", "/api/runs/%C0%AF"), 404, "an overlong slash");
  // A request line of raw bytes: whatever httplib answers, the server lives (TearDown).
  const auto r = raw_http(port(), "\xff\xfe\xfd\r\n\r\n", 10.0);
  EXPECT_TRUE(r.status == 0 || (r.status >= 400 && r.status < 500)) << r.status;
  raw_http(port(), "GET /\xff\xfe HTTP/1.1\r\nHost: \xff\r\nX-\xfe: \xfd\r\nConnection: close\r\n\r\n", 10.0);
}

TEST_F(Hostile, DeepNestingIsRefusedNamingTheField) {
  // A million deep in a field nobody reads, 2 MB: under the body cap of 8 MiB by default.
  ServerProcess big({"--quiet=0"});
  const std::string arrays = std::string(1000000, '[') + std::string(1000000, ']');
  auto r = http(big.http_port(), "POST", "/api/plan", bugtrap().insert(1, "\"note\": " + arrays + ","));
  auto e = expect_client_error(r, 400, "10^6 nested arrays");
  EXPECT_EQ(e["field"], "note[0][0][0][0][0]");
  EXPECT_NE(e["message"].get<std::string>().find("nested deeper than 64"), std::string::npos);
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  objects += '1';
  objects.append(100000, '}');
  r = http(big.http_port(), "POST", "/api/runs", bugtrap().insert(1, "\"note\": " + objects + ","));
  e = expect_client_error(r, 400, "10^5 nested objects");
  EXPECT_EQ(e["field"], "note.a.a.a.a.a");
  EXPECT_EQ(http(big.http_port(), "GET", "/api/health").status, 200);
  // Depths a problem could have are fine.
  EXPECT_EQ(http(port(), "POST", "/api/plan", bugtrap({{"note", nlohmann::json::parse("[[[[{\"a\": [1]}]]]]")}})).status, 200);
}

// The mutated requests that earned 500s.
TEST_F(Hostile, MutationsThatOnceEarned500) {
  std::string accents = "a";
  for (int i = 0; i < 30; ++i) accents += "\xc3\xa9";  // é: a two-byte character across the 37-byte cut
  auto e = expect_client_error(http(port(), "POST", "/api/plan", bugtrap({{"robot_radius", accents}})), 400, "accented string");
  EXPECT_EQ(e["field"], "robot_radius");
  expect_client_error(http(port(), "POST", "/api/plan", "{\"map\": \"\xff\"}"), 400, "invalid UTF-8 in a string");
  expect_client_error(http(port(), "POST", "/api/plan", "{\"map\": \"bugtrap\", \"\xc0\": 1}"), 400, "invalid UTF-8 in a key");
  const nlohmann::json bounds = {{"min", {0, 0}}, {"max", {10, 10}}};
  for (const auto& map : {nlohmann::json{{"dimension", 2}, {"bounds", bounds}, {"obstacles", {{{"type", 5}}}}},
                          nlohmann::json{{"dimension", nullptr}, {"bounds", bounds}, {"obstacles", nlohmann::json::array()}},
                          nlohmann::json{{"dimension", "3"}, {"bounds", bounds}, {"sdf_resolution", "x"}},
                          nlohmann::json{{"dimension", 2}, {"bounds", bounds}, {"occupancy", {{"width", "w"}}}}}) {
    const auto r = http(port(), "POST", "/api/plan", bugtrap({{"map", map}, {"start", {1, 1, 0}}, {"goal", {9, 9}}}));
    EXPECT_GE(r.status, 400) << map.dump();
    EXPECT_LT(r.status, 500) << map.dump() << ": " << r.body;
  }
  e = expect_client_error(http(port(), "POST", "/api/runs", bugtrap({{"stream", {{"grid_size", 4294967301LL}}}})), 422, "grid_size 2^32 + 5");
  EXPECT_EQ(e["field"], "stream.grid_size");
}

// curl -X POST .../step sends no body and no Content-Length: that is an empty body, answered
// at once, not after httplib's 5 s read timeout.
TEST_F(Hostile, BodylessPostsAndDeletesAnswerAtOnce) {
  const auto t0 = std::chrono::steady_clock::now();
  auto bodyless = [&](const std::string& method, const std::string& path) {
    return raw_http(port(), method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n", 10.0);
  };
  EXPECT_EQ(expect_client_error(bodyless("POST", "/api/runs/0123456789abcdef/step"), 404, "step")["code"], "unknown_run");
  EXPECT_EQ(expect_client_error(bodyless("POST", "/api/runs/0123456789abcdef/pause"), 404, "pause")["code"], "unknown_run");
  EXPECT_EQ(expect_client_error(bodyless("DELETE", "/api/runs/0123456789abcdef"), 404, "cancel")["code"], "unknown_run");
  EXPECT_EQ(expect_client_error(bodyless("POST", "/api/plan"), 400, "plan")["code"], "malformed_json");
  expect_client_error(bodyless("POST", "/api/nowhere"), 404, "unknown endpoint");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
  // And with a run that exists: pause and step with no body work.
  const auto c = http(port(), "POST", "/api/runs", bugtrap({{"paused", true}, {"time_limit_s", 30.0}}));
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  EXPECT_EQ(bodyless("POST", "/api/runs/" + id + "/step").status, 200);
  EXPECT_EQ(bodyless("DELETE", "/api/runs/" + id).status, 200);
}

TEST_F(Hostile, BodyCapHoldsForChunkedAndCompressedBodies) {
  // 4 MiB in 64 KiB chunks against a 1 MiB cap.
  std::string chunked = "POST /api/plan HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nTransfer-Encoding: chunked\r\n\r\n";
  const std::string piece(65536, ' ');
  for (int i = 0; i < 64; ++i) chunked += "10000\r\n" + piece + "\r\n";
  chunked += "0\r\n\r\n";
  expect_client_error(raw_http(port(), chunked), 413, "chunked body past the cap");
  // A small chunked body is read normally.
  const std::string body = bugtrap();
  char size[16];
  std::snprintf(size, sizeof size, "%zx", body.size());
  const auto ok = raw_http(port(), "POST /api/plan HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nTransfer-Encoding: chunked\r\n\r\n" +
                                       std::string(size) + "\r\n" + body + "\r\n0\r\n\r\n");
  EXPECT_EQ(ok.status, 200) << ok.body.substr(0, 300);
  // 64 MiB of spaces gzipped into about 64 KB.
  const std::string bomb = gzip_of_spaces(64u << 20);
  ASSERT_LT(bomb.size(), 1u << 20);
  const auto t0 = std::chrono::steady_clock::now();
  expect_client_error(raw_http(port(), post("/api/plan", bomb, "Content-Encoding: gzip\r\n")), 413, "gzip bomb");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST_F(Hostile, AmbiguousFramingAndHugeHeaders) {
  const std::string body = bugtrap();
  auto r = raw_http(port(), "POST /api/plan HTTP/1.1\r\nHost: x\r\nConnection: close\r\nContent-Length: 2\r\nContent-Length: " +
                                std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(expect_client_error(r, 400, "two Content-Lengths")["code"], "bad_framing");
  r = raw_http(port(), "POST /api/plan HTTP/1.1\r\nHost: x\r\nConnection: close\r\nTransfer-Encoding: chunked\r\nContent-Length: " +
                           std::to_string(body.size()) + "\r\n\r\n" + body);
  EXPECT_EQ(expect_client_error(r, 400, "length beside chunking")["code"], "bad_framing");
  std::string headers;
  for (int i = 0; i < 40; ++i) headers += "X-Pad-" + std::to_string(i) + ": " + std::string(4000, 'p') + "\r\n";
  r = raw_http(port(), "GET /api/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n" + headers + "\r\n");
  EXPECT_EQ(expect_client_error(r, 431, "160 KB of headers")["code"], "headers_too_large");
}

TEST_F(Hostile, HostHeaderIsNotEchoedIntoTheStreamUrl) {
  auto r = raw_http(port(), "GET /api/config HTTP/1.1\r\nHost: evil\"><script>\r\nConnection: close\r\n\r\n");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.json()["ws_url"], "ws://127.0.0.1:" + std::to_string(server_->ws_port()));
  r = raw_http(port(), "GET /api/config HTTP/1.1\r\nHost: studio.example.org:8080\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(r.json()["ws_url"], "ws://studio.example.org:" + std::to_string(server_->ws_port()));
}

// An inline map that would cost minutes to build (400 large circles on a 50 x 50 m map, a
// 25 KB body) is refused before it is built, at once, naming its obstacles; the plan slot is
// taken before the map is built, so such requests also count against --max-plans.
TEST_F(Hostile, AnInlineMapTooCostlyToBuildIsRefusedAtOnce) {
  nlohmann::json circles = nlohmann::json::array();
  for (int i = 0; i < 400; ++i) circles.push_back({{"type", "circle"}, {"center", {5 + (i % 20) * 2.0, 5 + (i / 20) * 2.0}}, {"radius", 20.0}});
  circles.push_back({{"type", "rect"}, {"min", {0, 0}}, {"max", {1, 1}}});
  const nlohmann::json map = {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {50, 50}}}}, {"obstacles", circles}};
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = http(port(), "POST", "/api/plan", bugtrap({{"map", map}, {"start", {0.5, 49, 0}}, {"goal", {49, 0.5}}, {"time_limit_s", 0.1}}));
  const auto e = expect_client_error(r, 422, "400 large circles");
  EXPECT_EQ(e["field"], "map.obstacles");
  EXPECT_NE(e["message"].get<std::string>().find("distance evaluations"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

// A reader slower than the run (50 KB/s) still gets every event and the final "done", then
// a normal close: the close waits for what is queued (websocketpp's close timer of 5 s used
// to drop it).
TEST_F(Hostile, ASlowStreamReaderStillGetsTheWholeRun) {
  constexpr double kReadBytesPerS = 50e3;
  const nlohmann::json walled = {{"dimension", 2},
                                 {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}},
                                 {"obstacles", {{{"type", "rect"}, {"min", {6, 3}}, {"max", {10, 3.5}}},
                                                {{"type", "rect"}, {"min", {6, 6.5}}, {"max", {10, 7}}},
                                                {{"type", "rect"}, {"min", {6, 3}}, {"max", {6.5, 7}}}}}};
  const auto c = http(port(), "POST", "/api/runs",
                      bugtrap({{"map", walled}, {"start", {2, 5, 0}}, {"goal", {8, 5}}, {"time_limit_s", 0.3},
                                {"stream", {{"grid_size", 0}, {"windows_per_s", 1000}, {"max_tree_bytes_per_s", 1e9}}}}));
  ASSERT_EQ(c.status, 201) << c.body;
  const auto s = test::read_stream(server_->ws_port(), "/runs/" + c.json()["id"].get<std::string>(), 120.0, kReadBytesPerS);
  ASSERT_TRUE(s.upgraded);
  ASSERT_FALSE(s.messages.empty());
  EXPECT_EQ(s.messages.back()["type"], "done");
  EXPECT_EQ(s.close_code, 1000);
  std::size_t bytes = 0;
  for (const auto& m : s.messages) bytes += m.dump().size();
  // Reading it must outlast websocketpp's 5 s close timer by a margin, however busy the machine.
  EXPECT_GT(bytes, 8.0 * kReadBytesPerS) << "too little to outlast the close timer";
}

}  // namespace
}  // namespace bowc
