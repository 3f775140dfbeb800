#pragma once
// The one rule for the names of scenarios, goals, objects, study groups, tasks and studies: they
// become folder names, CSV fields and subject ids, so they are plain words. A name has 1 to
// `kMaxNameLength` characters from A-Z a-z 0-9 '_' '.' '-' and does not start with '.' (so it is
// never "." or "..", a hidden file, or a path). Commas, quotes, spaces, slashes and control
// characters (NUL included) never need quoting or escaping anywhere names are written.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// The longest name allowed (characters).
inline constexpr std::size_t kMaxNameLength = 64;

/// What is wrong with `name` under the name rule ("expected a name of ..., got '...'", with
/// unprintable characters shown as \xNN), or nothing when it follows the rule.
[[nodiscard]] std::optional<std::string> name_problem(std::string_view name);

/// The string at `node`, checked against the name rule. Throws `telos::InputError` at `node`.
[[nodiscard]] std::string read_name(const YamlNode& node);

}  // namespace telos::scenarios
