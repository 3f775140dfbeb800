#include "telos/command_registry.hpp"

#include <algorithm>

namespace telos::cli {

namespace {
std::vector<CommandEntry>& registry() {
  static std::vector<CommandEntry> entries;
  return entries;
}
std::vector<std::string>& recorded_command_line() {
  static std::vector<std::string> args;
  return args;
}
}  // namespace

void set_command_line(int argc, const char* const* argv) {
  // The program's own path says where it was built, not what it did.
  auto& args = recorded_command_line();
  args.assign({"telos"});
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
}

const std::vector<std::string>& command_line() { return recorded_command_line(); }

bool register_command(CommandEntry entry) {
  registry().push_back(std::move(entry));
  return true;
}

std::vector<CommandEntry> registered_commands() {
  auto entries = registry();
  std::sort(entries.begin(), entries.end(), [](const CommandEntry& a, const CommandEntry& b) {
    return a.rank != b.rank ? a.rank < b.rank : a.name < b.name;
  });
  return entries;
}

std::vector<CommandEntry> commands_for(std::string_view first) {
  auto entries = registered_commands();
  for (auto& entry : entries) {
    if (entry.name == first) return {std::move(entry)};
  }
  return entries;
}

}  // namespace telos::cli
