#include "telos/core/check.hpp"

#include <cstdio>
#include <cstdlib>

namespace telos::detail {

void check_failed(const char* condition, const char* message, std::source_location where) {
  std::fprintf(stderr, "telos: internal invariant failed at %s:%u: %s (%s)\n", where.file_name(),
               static_cast<unsigned>(where.line()), message, condition);
  std::abort();
}

}  // namespace telos::detail
