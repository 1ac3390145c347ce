#include "btforge/model/names.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace btforge::model {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t w = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * w);
  for (std::size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t v = std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) v = std::min(v, d[(i - 2) * w + j - 2] + 1);
      d[i * w + j] = v;
    }
  return d[a.size() * w + b.size()];
}

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  // One- and two-letter names are all within a typo of each other: a hint would be noise.
  if (word.size() < 3) return best;
  std::size_t best_d = std::max<std::size_t>(1, std::min<std::size_t>(3, word.size() / 3)) + 1;
  for (const auto& c : candidates) {
    const std::string& name = c;
    if (name == word) continue;
    // Edit distance is quadratic; skip names whose length alone rules them out.
    const std::size_t len_diff = name.size() > word.size() ? name.size() - word.size() : word.size() - name.size();
    if (len_diff >= best_d) continue;
    const std::size_t d = edit_distance(word, name);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

std::string suggestion(const std::string& best) {
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

std::string union_type_name(const std::vector<std::string>& members) {
  std::string name = "(either";
  for (const std::string& m : members) name += " " + m;
  return name + ")";
}

bool is_union_type_name(const std::string& name) { return name.rfind("(either ", 0) == 0; }

std::size_t declared_type_count(const Domain& d) {
  return static_cast<std::size_t>(
      std::count_if(d.types.begin(), d.types.end(), [](const Type& t) { return !is_union_type_name(t.name); }));
}

std::vector<Diagnostic> unused_predicate_warnings(const std::vector<Predicate>& predicates,
                                                  const std::vector<char>& used) {
  std::vector<Diagnostic> out;
  for (std::size_t i = 0; i < predicates.size(); ++i)
    if (i < used.size() && !used[i])
      out.push_back(Diagnostic{Severity::Warning, predicates[i].loc,
                               "predicate '" + predicates[i].name + "' is never used by any action, init or goal"});
  return out;
}

bool is_pddl_keyword(const std::string& s) {
  static const char* const kKeywords[] = {"and",      "or",     "not",      "imply",      "forall",
                                          "exists",   "when",   "define",   "either",     "increase",
                                          "decrease", "assign", "scale-up", "scale-down", "preference"};
  return std::any_of(std::begin(kKeywords), std::end(kKeywords), [&](const char* k) { return s == k; });
}

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!std::isalpha(first) && s[0] != '_') return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

std::string fresh_goal_name(const std::function<bool(const std::string&)>& taken) {
  std::string pred = "goal-reached";
  for (int k = 2; taken(pred); ++k) pred = "goal-reached-" + std::to_string(k);
  return pred;
}

}  // namespace btforge::model
