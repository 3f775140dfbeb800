#include "telos/core/data_file.hpp"

#include <system_error>

namespace telos {

std::filesystem::path data_file(std::string_view installed, std::string_view source) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path candidate =
        exe.parent_path() / ".." / "share" / "telos" / std::filesystem::path(installed);
    if (std::filesystem::exists(candidate, ec) && !ec) return candidate.lexically_normal();
  }
  return std::filesystem::path(source);
}

}  // namespace telos
