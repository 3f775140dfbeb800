#pragma once

#include <string>

namespace telos {

/// Formats a double as the shortest text that reads back to the same bits ("0.1", "1e-06",
/// "nan", "inf", "-inf"); -0 is written "0". Locale-independent, so traces, databases and
/// messages compare byte for byte. The one number formatter of telos: every file and message
/// that prints a double exactly uses it.
[[nodiscard]] std::string format_double(double value);

/// Appends `format_double(value)` to `out` without a temporary string (no allocation once
/// `out` has room).
void append_double(std::string& out, double value);

}  // namespace telos
