// The trajectory reader (io/trajectory_json.hpp) for every model, and its writer on what it
// accepted: what it reads it must be able to write back.
#include "fuzz_support.hpp"
#include "io/json_text.hpp"
#include "io/trajectory_json.hpp"
#include "model/model_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto models = [] {
    std::vector<std::unique_ptr<bowc::MotionModel>> m;
    for (const auto& name : bowc::model_names()) m.push_back(bowc::make_model(name));
    return m;
  }();
  bowc::fuzz::refusing_is_fine([&] {
    const auto j = bowc::parse_json_text(bowc::fuzz::as_text(data, size), "trajectory.json");
    for (const auto& model : models) {
      bowc::fuzz::refusing_is_fine([&] {
        const bowc::Trajectory t = bowc::trajectory_from_json(j, *model);
        (void)bowc::dump_json(bowc::to_json(t));
      });
    }
  });
  return 0;
}
