#pragma once
/// \file
/// JSON as every part of the library and the tool writes it: `dump` with invalid UTF-8
/// replaced (a model's reply or a user's command is echoed, and a stray byte must never make
/// the answer unprintable), `num` with NaN and infinities as null (which JSON cannot hold).
/// Part of the `vernacopter::json` target (nlohmann/json).

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

namespace vernacopter::io {

/// JSON text, on one line unless `indent` >= 0; invalid UTF-8 replaced, never fatal.
inline std::string dump(const nlohmann::json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// A JSON number, or null for NaN and infinities.
inline nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace vernacopter::io
