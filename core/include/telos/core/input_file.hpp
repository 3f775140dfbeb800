#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace telos {

/// The largest scenario, study, goal or fit file telos reads: 16 MiB (the paper's scenarios are
/// a few kilobytes).
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{16} << 20;
/// The largest teleoperation log or trace telos reads as a log: 512 MiB (a trace of an hour at
/// 100 Hz is about 200 MiB).
inline constexpr std::size_t kMaxLogFileBytes = std::size_t{512} << 20;

/// Reads the whole input file at `path` with one pass over it, so a pipe or `/dev/stdin` works
/// like a file. A leading UTF-8 byte order mark (EF BB BF) is dropped: every input of telos
/// (scenario, goal, study and fit files, logs) accepts one and reads the same without it.
/// Throws `telos::InputError` naming `path` when it cannot be opened, is a directory, or holds
/// more than `max_bytes` (it stops reading there, so `/dev/zero` is refused at once).
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace telos
