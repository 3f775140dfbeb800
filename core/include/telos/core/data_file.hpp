#pragma once

#include <filesystem>
#include <string_view>

namespace telos {

/// Where a file that telos ships beside its executables lives: the installed copy when this
/// program runs from an installation, else the copy in the source tree it was built from.
///
/// An installed program is `<prefix>/bin/<name>` with its data under `<prefix>/share/telos/`;
/// when `<directory of this executable>/../share/telos/<installed>` exists, that path is
/// returned, otherwise `source` (the path the build recorded). Nothing is read from the
/// environment and nothing is created.
/// @param installed the file's path below `share/telos/`, e.g. "tools/study_report.py".
/// @param source the file's path in the source tree (a compile-time constant).
[[nodiscard]] std::filesystem::path data_file(std::string_view installed, std::string_view source);

}  // namespace telos
