#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace telos::scenarios {

/// The files a replay page is made of.
struct ReplayAssets {
  std::string page;      ///< the HTML template (tools/replay/replay.html)
  std::string script;    ///< the page's own script (tools/replay/replay.js)
  std::string three_js;  ///< three.js (Debian's libjs-three: three.min.js)
};

/// Reads the template and script from `folder` and three.js from `three_js`. Throws
/// `telos::InputError` naming the file that cannot be read (for three.js, with the Debian
/// package that provides it).
[[nodiscard]] ReplayAssets load_replay_assets(const std::filesystem::path& folder,
                                              const std::filesystem::path& three_js);

/// One self-contained HTML page: `assets.page` with three.js, the page's script and `data` (as
/// `replay_data` makes it) inlined where the template's markers `/*@THREE@*/`, `/*@SCRIPT@*/`
/// and `/*@DATA@*/` stand, and every `@TITLE@` replaced by `data["title"]`, HTML-escaped. Nothing
/// is fetched when the page opens. @pre the template holds every marker (`load_replay_assets`
/// checks).
[[nodiscard]] std::string replay_html(const ReplayAssets& assets, const nlohmann::json& data);

}  // namespace telos::scenarios
