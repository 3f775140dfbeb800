#include "telos/scenarios/subject_population.hpp"

#include <charconv>
#include <cstdio>

#include "telos/core/check.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::scenarios {

std::vector<Override> Subject::overrides(const StudySpec& spec) const {
  std::vector<Override> out;
  out.push_back({"operator.profile", spec.groups[group].profile});
  if (!spec.groups[group].model.empty())
    out.push_back({"operator.model", spec.groups[group].model});
  for (const auto& [key, value] : params) {
    out.push_back({"operator.params." + key, format_double(value)});
  }
  return out;
}

Subject draw_subject(const StudySpec& spec, std::size_t group, std::size_t interface,
                     std::size_t number) {
  TELOS_CHECK(group < spec.groups.size() && interface < spec.interfaces.size() && number >= 1,
              "subject out of range");
  Subject s;
  s.group = group;
  s.interface = interface;
  s.number = number;
  char num[32];
  std::snprintf(num, sizeof num, "%02zu", number);
  s.id = spec.groups[group].name + "-" + spec.interfaces[interface] + "-" + num;
  const RandomStream root = RandomStream::derive(spec.seed, "study-subject:" + s.id, 0);
  for (const auto& p : spec.groups[group].params) {
    RandomStream rng = root.split(p.key);
    s.params.emplace_back(p.key, p.distribution.draw(rng));
  }
  return s;
}

std::vector<Subject> draw_population(const StudySpec& spec) {
  std::vector<Subject> out;
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    for (std::size_t i = 0; i < spec.interfaces.size(); ++i) {
      for (std::size_t n = 1; n <= spec.groups[g].counts[i]; ++n) {
        out.push_back(draw_subject(spec, g, i, n));
      }
    }
  }
  return out;
}

}  // namespace telos::scenarios
