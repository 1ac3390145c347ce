#pragma once
// Private to the PDDL reader (btforge/model/pddl_reader/): only its .cpp files include this.
// What btforge reads of PDDL and how it refuses the rest: the supported requirements, the
// unsupported ones with the feature each names, and the one wording of every refusal, so a
// requirement, a section and a construct outside STRIPS are refused in the same words.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace btforge::model::pddl_reader {

// Requirements btforge reads, and the ones it refuses with the feature's name.
const std::set<std::string>& supported_requirements();
const std::map<std::string, std::string>& unsupported_requirements();

// The sections a domain or a problem file may hold, in the order messages list them: the one
// table the "unknown section" messages are made from (read_domain and read_problem read each).
const std::vector<std::string>& domain_sections();
const std::vector<std::string>& problem_sections();
// "unknown domain section :x (expected :requirements, ...)" with a "did you mean" when close.
std::string unknown_section(const char* kind, const std::string& head, const std::vector<std::string>& sections);

// "FEATURE (REQUIREMENT) are not supported; btforge reads STRIPS with ..."
std::string unsupported(const std::string& feature, const std::string& requirement);
// The same with "is", for a feature named in the singular (ADL).
std::string unsupported_singular(const std::string& feature, const std::string& requirement);

}  // namespace btforge::model::pddl_reader
