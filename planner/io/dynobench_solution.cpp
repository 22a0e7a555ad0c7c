#include "io/dynobench_solution.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "model/model_base.hpp"
#include "util/input_error.hpp"

namespace bowc {

namespace {

template <class V>
std::vector<V> rows(const YAML::Node& root, const char* key, int width) {
  const YAML::Node n = root[key];
  if (!n || !n.IsSequence()) throw InputError(key, std::string(key) + " is missing or not a list");
  std::vector<V> out;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string f = std::string(key) + "[" + std::to_string(k) + "]";
    if (!n[k].IsSequence() || static_cast<int>(n[k].size()) != width)
      throw InputError(f, f + " must be a list of " + std::to_string(width) + " numbers");
    V v(width);
    for (int i = 0; i < width; ++i) {
      try {
        v[i] = n[k][static_cast<std::size_t>(i)].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(f, f + "[" + std::to_string(i) + "] must be a number");
      }
      if (!std::isfinite(v[i])) throw InputError(f, f + "[" + std::to_string(i) + "] must be finite");
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace

DynobenchSolution read_dynobench_solution(const std::filesystem::path& file, const MotionModel& model) {
  std::ifstream in(file);
  if (!in) throw InputError("solution", "cannot read '" + file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError("solution", "'" + file.string() + "' is not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError("solution", "'" + file.string() + "' must be a mapping with states and actions");
  return {rows<State>(root, "states", model.state_dim()), rows<Control>(root, "actions", model.control_dim())};
}

std::string dynobench_solution_yaml(const Trajectory& t, const MotionModel& model) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "cost: " << t.dt * static_cast<double>(t.controls.size()) << "\n";
  out << "num_states: " << t.states.size() << "\nstates:\n";
  for (const State& s : t.states) {
    out << "  - [";
    for (int i = 0; i < s.size(); ++i) out << (i ? ", " : "") << (model.is_angle(i) ? wrap_angle(s[i]) : s[i]);
    out << "]\n";
  }
  out << "num_actions: " << t.controls.size() << "\nactions:\n";
  for (const Control& u : t.controls) {
    out << "  - [";
    for (int i = 0; i < u.size(); ++i) out << (i ? ", " : "") << u[i];
    out << "]\n";
  }
  return out.str();
}

}  // namespace bowc
