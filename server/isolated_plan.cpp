#include "isolated_plan.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <system_error>

#include "api_error.hpp"
#include "io/json_text.hpp"
#include "io/plan_json.hpp"
#include "planner_process.hpp"
#include "planners/planner_catalog.hpp"

namespace bowc::server {

namespace {

// In the planner process: the answer, or the error the request earned (as_api_error's, as on
// the server's thread).
void plan_in_child(const PlanJob& job, ChildChannel& channel) {
  std::atomic<bool> cancel{false};
  CommandThread commands(channel, [&](Command c) {
    if (c == Command::Cancel) cancel = true;
  });
  try {
    PlanRequest pr = job.setup.request(*job.problem);
    pr.cancel = &cancel;
    const PlanResult r = plan(*job.setup.info, *job.setup.planner, pr);
    channel.send(Frame::Result, dump_json(plan_answer_json(r, job)));
  } catch (...) {
    const ApiError e = as_api_error(std::current_exception());
    channel.send(Frame::Error, dump_json({{"status", e.status}, {"code", e.code}, {"message", e.what()}, {"field", e.field},
                                          {"retry_after_s", e.retry_after_s}}));
  }
}

}  // namespace

std::string plan_isolated(const PlanJob& job, const std::atomic<bool>& stop) {
  std::unique_ptr<PlannerProcess> process;
  try {
    process = std::make_unique<PlannerProcess>();
    process->start([&job](ChildChannel& channel) { plan_in_child(job, channel); });
  } catch (const std::system_error& e) {  // out of processes or memory: capacity, not the request
    throw ApiError(503, "no_planner_process", std::string("the server could not start a planner process (") + e.what() + "); retry shortly", "", 2);
  }
  Watchdog watchdog(job.setup.time_limit_s);
  bool cancelled = false;
  std::string answer, hung;
  std::optional<ApiError> refused;
  Frame kind{};
  std::string payload;
  for (;;) {
    const PlannerProcess::Read r = process->read(kind, payload, 250);
    if (r == PlannerProcess::Read::End) break;
    if (r == PlannerProcess::Read::Timeout) {
      if (stop && !cancelled) cancelled = process->command(Command::Cancel);
      if (!(hung = watchdog.overdue(stop, 0.0)).empty()) break;
      continue;
    }
    if (kind == Frame::Result) {
      answer = std::move(payload);
      break;
    }
    if (kind == Frame::Error) {
      const nlohmann::json e = nlohmann::json::parse(payload, nullptr, false);
      if (e.is_object())
        refused.emplace(e.value("status", 422), e.value("code", "unprocessable"), e.value("message", ""), e.value("field", ""),
                        e.value("retry_after_s", 0));
      break;
    }
  }
  if (!answer.empty() || refused) {
    // The answer need not wait for the child's exit (3-6 ms of unmapping here).
    reap_in_background(std::move(process));
    if (refused) throw *refused;
    return answer;
  }
  const std::string ended = process->wait(!hung.empty());
  const std::string what = describe_failure(hung, ended, "ended without an answer");
  std::cerr << dump_json({{"event", "planner_process_failed"}, {"what", what}}) << std::endl;
  throw ApiError(500, "planner_failed", what + " while planning this request; the server is unaffected. This is a bug in the planner: please report it with the request");
}

}  // namespace bowc::server
