#pragma once
// The readers of one YAML scalar that every section of a domain file uses (the domain reader in
// btforge/model/yaml_reader/, `ga:` in btforge/ga, `physics:` in btforge/sim), so that a value
// means the same in every section and as a flag (cli/flag_checks.cpp): `true`/`false` only, and
// numbers in decimal notation (io::decimal_whole, io::decimal_number), never yaml-cpp's own
// conversions, which read "010" as octal, "0x10" as hexadecimal, `yes`/`off` as booleans and
// "1e-400" as 0.
#include <yaml-cpp/yaml.h>

namespace btforge::model {

// `true` or `false` exactly; false (out untouched) for anything else.
bool parse_bool(const YAML::Node& v, bool& out);
// A whole number from lo to hi (0 <= hi), decimal digits only.
bool parse_whole(const YAML::Node& v, long long lo, long long hi, long long& out);
// A finite number in decimal notation, the whole scalar.
bool parse_number(const YAML::Node& v, double& out);

}  // namespace btforge::model
