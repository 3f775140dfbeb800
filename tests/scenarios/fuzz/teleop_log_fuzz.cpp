// libFuzzer entry point for the teleoperation-log reader (`telos infer`, `fit-beta`, `fit`),
// built by the `fuzz` preset and run over its corpus by `scenarios.fuzz_corpus` in every build.
// Any bytes are either a log (whose step features are then computed) or a `telos::InputError`;
// any other exception, a crash or a sanitizer report is a bug. The reader takes a path, so each
// input is written to one scratch file of this process. (Whether a log's huge positions give
// finite distances is the reader's position bound, tested with the reader.)
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/models/inference/teleop_log.hpp"

namespace {

const std::filesystem::path& scratch_file() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("telos-log-fuzz-" + std::to_string(static_cast<long long>(getpid())) + ".csv");
  return path;
}

std::vector<telos::models::Goal> goals() {
  std::vector<telos::models::Goal> out(3);
  const char* names[] = {"cup_left", "cup_middle", "cup_right"};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].name = names[i];
    out[i].pose.position = telos::Vec3(0.5, -0.2 + 0.2 * static_cast<double>(i), 0.1);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch_file(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  static const auto kGoals = goals();
  try {
    const auto log = telos::models::read_teleop_log(scratch_file(), kGoals);
    (void)telos::models::teleop_log_features(log, kGoals,
                                             telos::models::ActionSubspace::kActiveMode);
  } catch (const telos::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
