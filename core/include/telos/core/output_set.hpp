#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace telos {

/// The output files of one command, made to appear together or not at all.
///
/// The rules for a target path:
/// * a regular file or a new path: written to a temporary beside it (`<name>.tmp-<pid>`) that
///   `commit` renames onto it, so a reader never sees half a file and a failed command leaves
///   none. A symbolic link to a regular file stays a link; the file it names is replaced.
/// * a character device, a FIFO or a socket (`/dev/null`, a named pipe): written straight
///   through; the node is never replaced.
/// * an open descriptor of this process (`/dev/stdout`, `/dev/stderr`, `/dev/fd/N`,
///   `/proc/self/fd/N`): written straight to that descriptor, after whatever this process
///   printed before.
/// * a directory or a block device: refused with `telos::InputError` naming the path.
///
/// Until `commit`, contents given to `write` are held back; destroying a set that was not
/// committed removes every temporary and every folder it created (when empty), so a failed
/// command leaves nothing it started behind.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Creates the folder `dir` and its missing parents; those created here are removed again by
  /// `discard` when they are empty. Throws `telos::InputError` naming `dir` when it cannot.
  void create_directories(const std::filesystem::path& dir);

  /// Reserves `target` for a writer that streams (a trace) and returns the path to open: the
  /// temporary for a regular file or a new path, else `target` itself (written through). Throws
  /// `telos::InputError` naming `target` for a directory, a block device, a target staged twice
  /// or a temporary that cannot be created.
  [[nodiscard]] std::filesystem::path stage(const std::filesystem::path& target);

  /// Reserves `target` (as `stage`) and writes `content` to it at `commit`.
  void write(const std::filesystem::path& target, std::string_view content);

  /// Writes the held contents, then renames every temporary onto its target in the order they
  /// were staged. Throws `telos::InputError` naming the target that failed (every temporary not
  /// yet renamed is removed).
  void commit();

  /// Removes every temporary and every empty folder this set created. Never throws.
  void discard() noexcept;

 private:
  struct Entry {
    std::filesystem::path target;                    ///< as given, for messages
    std::filesystem::path path;                      ///< where the bytes go (temporary or target)
    std::optional<std::filesystem::path> rename_to;  ///< set for a temporary
    std::optional<int> descriptor;                   ///< an open descriptor written straight to
    std::optional<std::string> content;              ///< held by `write` until `commit`
  };
  Entry& reserve(const std::filesystem::path& target);

  std::vector<Entry> entries_;
  std::vector<std::filesystem::path> created_dirs_;  // deepest last
  bool committed_ = false;
};

/// Writes `content` to `path` as a one-file `OutputSet` (the rules above). Throws
/// `telos::InputError` naming `path` when it cannot.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace telos
