#pragma once
// Which build made a benchmark record: the commit (with "-dirty" when the work tree had
// uncommitted changes), the build type, the host and the date, so that a table made of
// records from several runs says which row came from where.
#include <nlohmann/json.hpp>

namespace bowc {

// {"commit", "build_type", "host", "date"} (date: UTC, ISO 8601).
nlohmann::json build_record();

}  // namespace bowc
