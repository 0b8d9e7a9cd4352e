#include "platoon/core/names.hpp"

#include <sstream>

#include <algorithm>

namespace platoon::core {

std::string join_names(const std::vector<std::string_view>& names, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += sep;
    out += names[i];
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::string closest_name(std::string_view got, const std::vector<std::string_view>& known) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& k : known) {
    const std::size_t d = edit_distance(got, k);
    if (d < best_d) best_d = d, best = std::string(k);
  }
  return best_d <= std::max<std::size_t>(2, got.size() / 3) ? best : std::string();
}

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

std::string one_of_message(std::string_view got, const std::vector<std::string_view>& known) {
  const std::string hint = closest_name(got, known);
  return "must be one of " + join_names(known) + ", got '" + std::string(got) + "'" +
         (hint.empty() ? "" : " (did you mean '" + hint + "'?)");
}

}  // namespace platoon::core
