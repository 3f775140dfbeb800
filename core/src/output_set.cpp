#include "telos/core/output_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "telos/core/input_error.hpp"

namespace telos {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& target, const std::string& what) {
  throw InputError(InputLocation(target.string()), what);
}

// The descriptor a path names when it is one of this process's own: /dev/stdout, /dev/stderr,
// /dev/fd/N, /proc/self/fd/N.
std::optional<int> own_descriptor(const fs::path& target) {
  const std::string s = target.lexically_normal().string();
  if (s == "/dev/stdout") return 1;
  if (s == "/dev/stderr") return 2;
  for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (!s.starts_with(prefix)) continue;
    int fd = -1;
    const char* first = s.data() + prefix.size();
    const char* last = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(first, last, fd);
    if (ec == std::errc() && ptr == last && first != last && fd >= 0) return fd;
  }
  return std::nullopt;
}

void write_all(int fd, std::string_view content, const fs::path& target) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(target, std::string("cannot write the output: ") + std::strerror(errno));
    content.remove_prefix(static_cast<std::size_t>(n));
  }
}

void write_path(const fs::path& path, std::string_view content, const fs::path& target) {
  // No O_CREAT and no O_TRUNC: the path is a temporary created by `stage` or a node that is
  // written through (a FIFO, a device).
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(target, std::string("cannot open for writing: ") + std::strerror(errno));
  try {
    write_all(fd, content, target);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail(target, std::string("writing failed: ") + std::strerror(errno));
}

}  // namespace

OutputSet::~OutputSet() {
  if (!committed_) discard();
}

void OutputSet::create_directories(const fs::path& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the output folder: " + ec.message());
  if (!fs::is_directory(dir, ec)) fail(dir, "expected an output folder, got a file");
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) created_dirs_.push_back(*it);
}

OutputSet::Entry& OutputSet::reserve(const fs::path& target) {
  if (target.empty()) fail(target, "expected an output path, got an empty one");
  for (const Entry& e : entries_) {
    if (e.target == target) fail(target, "given as two outputs of one command");
  }
  Entry e;
  e.target = target;
  if (const auto fd = own_descriptor(target)) {
    e.descriptor = fd;
    e.path = target;
    return entries_.emplace_back(std::move(e));
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(target, "is a directory; expected a file path");
    if (S_ISBLK(st.st_mode))
      fail(target, "is a block device; expected a file, FIFO or character device");
    if (!S_ISREG(st.st_mode)) {  // a character device, FIFO or socket: written through
      e.path = target;
      return entries_.emplace_back(std::move(e));
    }
  } else if (errno != ENOENT) {
    fail(target, std::string("cannot write here: ") + std::strerror(errno));
  }
  std::error_code ec;
  // A link to a regular file stays a link: the file it names is replaced.
  const fs::path resolved = fs::is_symlink(target, ec) ? fs::canonical(target, ec) : target;
  e.rename_to = ec ? target : resolved;
  e.path = e.rename_to->string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  const int fd = ::open(e.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(target, std::string("cannot create the output file: ") + std::strerror(errno));
  ::close(fd);
  return entries_.emplace_back(std::move(e));
}

fs::path OutputSet::stage(const fs::path& target) { return reserve(target).path; }

void OutputSet::write(const fs::path& target, std::string_view content) {
  reserve(target).content = std::string(content);
}

void OutputSet::commit() {
  try {
    for (const Entry& e : entries_) {
      if (!e.content) continue;
      if (e.descriptor) {
        std::fflush(nullptr);  // after what this process printed before
        write_all(*e.descriptor, *e.content, e.target);
      } else {
        write_path(e.path, *e.content, e.target);
      }
    }
    for (Entry& e : entries_) {
      if (!e.rename_to) continue;
      std::error_code ec;
      fs::rename(e.path, *e.rename_to, ec);
      if (ec) fail(e.target, "cannot rename into place: " + ec.message());
      e.rename_to.reset();  // renamed: no longer this set's to remove
    }
  } catch (...) {
    discard();
    throw;
  }
  committed_ = true;
}

void OutputSet::discard() noexcept {
  std::error_code ec;
  for (const Entry& e : entries_) {
    if (e.rename_to) fs::remove(e.path, ec);
  }
  entries_.clear();
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) {
    if (fs::is_empty(*it, ec) && !ec) fs::remove(*it, ec);
  }
  created_dirs_.clear();
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  OutputSet set;
  set.write(path, content);
  set.commit();
}

}  // namespace telos
