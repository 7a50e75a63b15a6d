// A run record as one JSON object and back, exactly: what a sweep writes to
// DIR/runs/ as each run ends and what `binpick report` reads. Every field
// round-trips bit for bit (doubles in their shortest exact form, NaN and
// infinities as the strings "nan", "inf", "-inf"), so tables made from the
// files equal tables made from the records in memory.
#pragma once

#include <nlohmann/json.hpp>

#include "binpick/trial/record.hpp"

namespace binpick::trial {

nlohmann::json run_record_json(const RunRecord& run);
/// Throws std::invalid_argument naming the field that is missing or of the
/// wrong type.
RunRecord run_record_from_json(const nlohmann::json& j);

}  // namespace binpick::trial
