#pragma once
// PDDL in: a domain file and a problem file read into the same lifted Domain as a YAML file
// (btforge/model/domain.hpp). Covered: STRIPS with :typing (a type hierarchy, `either`), constants,
// :negative-preconditions and :equality. Everything else (conditional effects, numeric fluents,
// durative actions, derived predicates, disjunctive or quantified conditions, action costs...)
// is refused by name, with the file:line:col where it appears. PDDL semantics: parameters may
// bind the same object unless `(not (= ?x ?y))` says otherwise.
#include <cstddef>
#include <string>

#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/domain.hpp"

namespace btforge::model {

// The reader lists at most this many errors (and as many warnings), then one "... and K more"
// line, as the YAML reader does: a file of a million bad atoms gives a short report in bounded
// memory (the PDDL reader stops storing at the cap rather than cutting the list afterwards).
constexpr std::size_t kMaxPddlDiagnostics = kMaxDiagnostics;

LoadResult load_pddl_text(const std::string& domain_text, const std::string& domain_file,
                          const std::string& problem_text, const std::string& problem_file);
LoadResult load_pddl_files(const std::string& domain_path, const std::string& problem_path);

// Whether a file is PDDL rather than YAML: a ".pddl" name, or text whose first token is '('.
bool is_pddl_file(const std::string& path);
// The same judged on the text already read from `path`: a domain is read once, since a pipe
// (`<(cat d.yaml)`, /dev/stdin) or a FIFO cannot be read a second time.
bool is_pddl_text(const std::string& path, const std::string& text);

// The error for a PDDL file given without a problem file after it: a domain is told to add its
// problem, a problem (define (problem ...)) that its domain goes first.
std::string pddl_file_alone_message(const std::string& text);

}  // namespace btforge::model
