// What the PDDL reader (btforge/model/pddl_reader/reader.hpp) accepts beyond the s-expressions: the
// :requirements section, and the refusal by name, with its location, of a construct outside
// STRIPS and ADL (numbers, preferences, timed literals; in a plain STRIPS condition also
// disjunction, quantifiers and conditional effects, which formulas.cpp reads) wherever a
// condition or effect holds one.
#include "btforge/model/pddl_reader/features.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "btforge/model/names.hpp"
#include "btforge/model/pddl_lexer.hpp"
#include "btforge/model/pddl_reader/reader.hpp"

namespace btforge::model::pddl_reader {

// Requirements btforge reads, and the ones it refuses with the feature's name.
const std::set<std::string>& supported_requirements() {
  static const std::set<std::string> r = {":strips",
                                          ":typing",
                                          ":negative-preconditions",
                                          ":equality",
                                          ":action-costs",
                                          ":adl",
                                          ":conditional-effects",
                                          ":disjunctive-preconditions",
                                          ":existential-preconditions",
                                          ":universal-preconditions",
                                          ":quantified-preconditions",
                                          ":derived-predicates"};
  return r;
}
const std::map<std::string, std::string>& unsupported_requirements() {
  static const std::map<std::string, std::string> r = {
      {":numeric-fluents", "numeric fluents"},
      {":fluents", "numeric fluents"},
      {":object-fluents", "object fluents"},
      {":durative-actions", "durative actions"},
      {":duration-inequalities", "durative actions"},
      {":continuous-effects", "continuous effects"},
      {":timed-initial-literals", "timed initial literals"},
      {":preferences", "preferences"},
      {":constraints", "state trajectory constraints"},
  };
  return r;
}

const std::vector<std::string>& domain_sections() {
  static const std::vector<std::string> s = {":requirements", ":types",  ":constants", ":predicates",
                                             ":functions",    ":action", ":derived"};
  return s;
}

const std::vector<std::string>& problem_sections() {
  static const std::vector<std::string> s = {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"};
  return s;
}

std::string unknown_section(const char* kind, const std::string& head, const std::vector<std::string>& sections) {
  std::string list;
  for (const std::string& name : sections) list += (list.empty() ? "" : ", ") + name;
  return std::string("unknown ") + kind + " section " + pddl::shown(head, false) + " (expected " + list + ")" +
         suggestion(closest_name(head, sections));
}

// The features named must match supported_requirements(): a refusal that leaves one out sends
// the author away from something btforge reads.
const char* const kSupportedSummary =
    "(quantified and disjunctive conditions, conditional effects) with :typing, :negative-preconditions, "
    ":equality, :derived-predicates and :action-costs";

std::string unsupported(const std::string& feature, const std::string& requirement) {
  return feature + " (" + requirement + ") are not supported; btforge reads STRIPS and ADL " + kSupportedSummary;
}

std::string unsupported_singular(const std::string& feature, const std::string& requirement) {
  return feature + " (" + requirement + ") is not supported; btforge reads STRIPS and ADL " + kSupportedSummary;
}

void Reader::read_requirements(const SExpr& section) {
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const SExpr& r = section.items[i];
    if (r.is_list) {
      error(r.loc, "expected a requirement such as :strips, found a list");
      continue;
    }
    if (supported_requirements().count(r.atom)) continue;
    auto it = unsupported_requirements().find(r.atom);
    if (it != unsupported_requirements().end()) {
      error(r.loc, r.atom == ":adl" ? unsupported_singular(it->second, r.atom) : unsupported(it->second, r.atom));
      continue;
    }
    std::vector<std::string> known(supported_requirements().begin(), supported_requirements().end());
    for (const auto& u : unsupported_requirements()) known.push_back(u.first);
    error(r.loc, "unknown requirement " + shown_name(r.atom) + suggestion(closest_name(r.atom, known)));
  }
}

// Refuses a construct outside STRIPS by name; true when `e` was one.
bool Reader::refuse_construct(const SExpr& e, const std::string& head, bool effect, bool goal) {
  const SourceLoc& at = e.items[0].loc;
  if (effect && (head == "or" || head == "imply" || head == "exists")) {
    // Read as a condition these would name a supported feature; in an effect the mistake is the
    // place, and the conditional effect is the construct the author most likely meant.
    error(at, "'" + head + "' is a condition, not an effect; a conditional effect is written (when CONDITION EFFECT)");
  } else if (head == "or" || head == "imply") {
    error(at, goal ? unsupported("disjunctive goals", ":disjunctive-preconditions")
                   : unsupported("disjunctive preconditions", ":disjunctive-preconditions"));
  } else if (head == "exists") {
    error(at, unsupported("existential preconditions", ":existential-preconditions"));
  } else if (head == "forall") {
    error(at, effect ? unsupported("universally quantified effects", ":conditional-effects")
                     : unsupported("universal preconditions", ":universal-preconditions"));
  } else if (head == "when") {
    error(at, unsupported("conditional effects", ":conditional-effects"));
  } else if (head == "<" || head == ">" || head == "<=" || head == ">=") {
    error(at, unsupported("numeric fluents", ":numeric-fluents"));
  } else if (head == "increase" || head == "decrease" || head == "assign" || head == "scale-up" ||
             head == "scale-down") {
    const bool cost = e.items.size() >= 2 && e.items[1].has_head("total-cost");
    const std::string fn = e.items.size() >= 2 ? e.items[1].head() : std::string();
    if (cost) {
      error(at, "(total-cost) may only be increased, and only in an action's effect (:action-costs)");
    } else if (!fn.empty() && !function_ids_.count(fn)) {
      // A typo of total-cost would otherwise read as a request for numeric fluents.
      std::vector<std::string> known = {"total-cost"};
      for (const auto& f : function_ids_) known.push_back(f.first);
      std::sort(known.begin() + 1, known.end());  // ties resolve the same on every run
      error(e.items[1].loc, "unknown function " + shown_name(fn) + " (functions are declared in :functions)" +
                                suggestion(closest_name(fn, known)));
    } else {
      error(at, unsupported("numeric fluents", ":numeric-fluents"));
    }
  } else if (head == "preference") {
    error(at, unsupported("preferences", ":preferences"));
  } else if (head == "at" && e.items.size() == 3 && !e.items[1].is_list &&
             (std::isdigit(static_cast<unsigned char>(e.items[1].atom[0])) || e.items[1].atom[0] == '.')) {
    // No object name starts with a digit: (at 10 ...) is a timed literal even where the domain
    // has a predicate `at`.
    error(at, unsupported("timed initial literals", ":timed-initial-literals"));
  } else {
    return false;
  }
  return true;
}

}  // namespace btforge::model::pddl_reader
