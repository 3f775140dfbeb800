#include "telos/scenarios/replay_page.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

std::string read_text(const std::filesystem::path& path, const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string()}, "cannot read the file" + hint);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Text placed inside a <script> element must not close it: "</" becomes "<\/", which means the
// same in JavaScript strings and JSON.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

}  // namespace

ReplayAssets load_replay_assets(const std::filesystem::path& folder,
                                const std::filesystem::path& three_js) {
  ReplayAssets a;
  a.page = read_text(folder / "replay.html", " (the replay page template)");
  a.script = read_text(folder / "replay.js", " (the replay page script)");
  a.three_js = read_text(three_js, " (three.js: install Debian's libjs-three, tools/setup.sh)");
  for (const char* marker : {"/*@THREE@*/", "/*@SCRIPT@*/", "/*@DATA@*/", "@TITLE@"}) {
    if (a.page.find(marker) == std::string::npos) {
      throw InputError({(folder / "replay.html").string()},
                       std::string("the template lacks its marker ") + marker);
    }
  }
  return a;
}

std::string replay_html(const ReplayAssets& assets, const nlohmann::json& data) {
  // Every marker is found in the template itself, then replaced from the last to the first, so
  // neither offsets nor marker-like text in the title, code or data can mislead a replacement.
  struct Part {
    std::size_t at;
    std::size_t size;
    const std::string* text;
  };
  const std::string title = html_escape(data.value("title", std::string("telos replay")));
  const std::string data_text = script_safe(data.dump());
  const std::string script = script_safe(assets.script);
  const std::string three = script_safe(assets.three_js);
  std::vector<Part> parts;
  const std::string& page = assets.page;
  for (const auto& [marker, text] : {std::pair<std::string, const std::string*>{"@TITLE@", &title},
                                     {"/*@DATA@*/", &data_text},
                                     {"/*@SCRIPT@*/", &script},
                                     {"/*@THREE@*/", &three}}) {
    const std::size_t before = parts.size();
    for (std::size_t at = page.find(marker); at != std::string::npos;
         at = page.find(marker, at + marker.size())) {
      parts.push_back({at, marker.size(), text});
    }
    TELOS_CHECK(parts.size() > before, "replay template marker missing");
  }
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.at > b.at; });
  std::string out = page;
  for (const auto& p : parts) out.replace(p.at, p.size, *p.text);
  return out;
}

}  // namespace telos::scenarios
