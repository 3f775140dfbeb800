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

void replace_all(std::string* page, const std::string& marker, const std::string& with) {
  for (std::size_t at = page->find(marker); at != std::string::npos;
       at = page->find(marker, at + with.size())) {
    page->replace(at, marker.size(), with);
  }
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
  std::string page = assets.page;
  // The title first: the inlined code and data may contain the other markers' text.
  replace_all(&page, "@TITLE@", html_escape(data.value("title", std::string("telos replay"))));
  const std::size_t data_at = page.find("/*@DATA@*/");
  const std::size_t script_at = page.find("/*@SCRIPT@*/");
  const std::size_t three_at = page.find("/*@THREE@*/");
  TELOS_CHECK(data_at != std::string::npos && script_at != std::string::npos &&
                  three_at != std::string::npos,
              "replay template marker missing");
  // Replace from the last marker to the first so earlier offsets stay valid.
  struct Part {
    std::size_t at;
    std::size_t size;
    std::string text;
  };
  std::vector<Part> parts = {{data_at, 10, script_safe(data.dump())},
                             {script_at, 12, script_safe(assets.script)},
                             {three_at, 11, script_safe(assets.three_js)}};
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.at > b.at; });
  for (const auto& p : parts) page.replace(p.at, p.size, p.text);
  return page;
}

}  // namespace telos::scenarios
