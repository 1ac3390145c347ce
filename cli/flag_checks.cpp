#include "cli/flag_checks.hpp"

#include <charconv>
#include <cctype>
#include <cmath>
#include <string>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"
#include "btforge/model/names.hpp"

namespace btforge::cli {
namespace {

// The value as the user typed it, cut and with control bytes escaped, for the message.
std::string shown(const std::string& text) { return bt::shown_token(text, false); }

// A leading '+' is allowed on a flag (a shell script's "+$n"); the digits are decimal.
bool whole_number(const std::string& text, std::uint64_t& value) {
  return io::decimal_whole(!text.empty() && text[0] == '+' ? std::string_view(text).substr(1) : std::string_view(text),
                           value);
}

// Decimal notation only, as docs/commands.md "Files and safety" promises (io::decimal_number); a
// leading '+' as for whole numbers.
bool finite_number(const std::string& text, double& value) {
  return io::decimal_number(!text.empty() && text[0] == '+' ? std::string_view(text).substr(1) : std::string_view(text),
                            value);
}

std::string joined(const std::vector<std::string>& values, const char* separator) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : separator) + v;
  return out;
}

std::string lower_case(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Every long and short name of the options of `app` and of the subcommands it parsed.
void option_names(const CLI::App& app, std::vector<std::string>& names) {
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  for (const CLI::App* sub : app.get_subcommands()) option_names(*sub, names);
}

// The arguments nobody took, of `app` and of the subcommands it parsed.
void unknown_options(const CLI::App& app, std::vector<std::string>& out) {
  for (const std::string& a : app.remaining(false))
    if (a.size() > 1 && a[0] == '-') out.push_back(a.substr(0, a.find('=')));
  for (const CLI::App* sub : app.get_subcommands()) unknown_options(*sub, out);
}

// The known name closest to the unknown flag `u`: within a typo (model::closest_name), or else
// the longest known flag that `u` extends by more words ("--action-failure-probability" for
// --action-failure, as the YAML key action_failure_probability reads), which no edit distance
// reaches.
std::string closest_flag(const std::string& u, const std::vector<std::string>& names) {
  std::string best = model::closest_name(u, names);
  if (!best.empty()) return best;
  for (const std::string& n : names)
    if (n.size() > 3 && n.size() > best.size() && u.size() > n.size() && u.compare(0, n.size(), n) == 0 &&
        (u[n.size()] == '-' || u[n.size()] == '_'))
      best = n;
  return best;
}

}  // namespace

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& text) {
        return text.empty() ? std::string("must not be empty (an unset variable?)") : std::string();
      },
      "", "non-empty");
}

CLI::Validator spelled_as(std::vector<std::string> values) {
  return CLI::Validator(
      [values](std::string& text) -> std::string {
        const std::string lower = lower_case(text);
        for (const auto& v : values)
          if (lower_case(v) == lower) text = v;
        return {};
      },
      "");
}

CLI::Validator one_of(std::vector<std::string> values) {
  const std::string description = "{" + joined(values, ",") + "}";
  return CLI::Validator(
      [values](std::string& text) -> std::string {
        const std::string lower = lower_case(text);
        for (const auto& v : values)
          if (lower_case(v) == lower) {
            text = v;
            return {};
          }
        return "must be one of " + joined(values, ", ") + ", not '" + shown(text) + "'" +
               model::suggestion(model::closest_name(lower, values));
      },
      description);
}

std::string unknown_command_message(const CLI::App& app, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == word) return {};
    names.push_back(sub->get_name());
  }
  return "btforge: error: unknown command '" + shown(word) + "'" + model::suggestion(model::closest_name(word, names)) +
         " (commands: " + joined(names, ", ") + "; btforge --help lists them)\n";
}

CLI::Validator count_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (!whole_number(text, v)) {
          const bool digits = !text.empty() && text.find_first_not_of("+0123456789") == std::string::npos;
          if (digits) return "must be at most " + std::to_string(hi);  // too large for 64 bits
          return "must be a whole number, not '" + shown(text) + "'";
        }
        if (v < lo) return "must be at least " + std::to_string(lo);
        if (v > hi) return "must be at most " + std::to_string(hi);
        // CLI11 converts the text again, reading "010" as octal eight and refusing "08" in its
        // own words: hand it the number in the notation this check read.
        text = std::to_string(v);
        return {};
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator probability() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!finite_number(text, v) || v < 0.0 || v > 1.0)
          return "must be a probability from 0 to 1, not '" + shown(text) + "'";
        return {};
      },
      "PROBABILITY in [0 - 1]");
}

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!finite_number(text, v) || v <= 0.0)
          return "must be a positive number of seconds, not '" + shown(text) + "'";
        return {};
      },
      "SECONDS > 0");
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (!whole_number(text, v))
          return "must be a whole number from 0 to 18446744073709551615, not '" + shown(text) + "'";
        text = std::to_string(v);  // as count_in: CLI11 would read "010" as octal
        return {};
      },
      "UINT64");
}

std::string flag_failure_message(const CLI::App* app, const CLI::Error& e) {
  std::string what = e.what();
  if (app && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    std::vector<std::string> unknown, names;
    unknown_options(*app, unknown);
    option_names(*app, names);
    for (const auto& u : unknown)
      if (std::string best = closest_flag(u, names); !best.empty()) {
        what = "unknown option " + shown(u) + model::suggestion(best);
        break;
      }
  }
  if (const auto at = what.find(": must "); at != std::string::npos) what.erase(at, 1);
  std::string out = "btforge: error: " + what + "\n";
  if (app && app->get_help_ptr() != nullptr)
    out += "Run with " + app->get_help_ptr()->get_name() + " for more information.\n";
  return out;
}

}  // namespace btforge::cli
