// btforge check DOMAIN: validate a domain; warnings for unused or unreachable parts.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"

namespace btforge::cli {

CommandRun add_check_command(CLI::App& app) {
  struct Options {
    std::string domain, problem;
    bool json = false;
    std::size_t max_ground = 10'000'000;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("check", "Validate a domain file");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_flag("--json", opt->json, "Print a machine-readable summary on stdout");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [opt]() {
    auto loaded = load_domain(opt->domain, opt->max_ground, opt->problem);
    if (!loaded) return kExitInvalid;
    const model::Domain& d = loaded->domain;
    const model::Grounded& g = loaded->grounded;
    if (opt->json) {
      nlohmann::json out = {
          {"domain", d.name},        {"file", opt->domain},
          {"types", d.types.size()}, {"objects", d.objects.size()},
          {"predicates", d.predicates.size()}, {"actions", d.actions.size()},
          {"ground_literals", g.literal_count()}, {"ground_actions", g.action_count()},
          {"warnings", nlohmann::json::array()}, {"valid", true},
      };
      for (const auto& w : loaded->warnings) out["warnings"].push_back(w.str());
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout << opt->domain << ": domain '" << d.name << "' is valid: " << d.types.size() << " types, "
                << d.objects.size() << " objects, " << d.predicates.size() << " predicates, " << d.actions.size()
                << " action templates; " << g.literal_count() << " ground literals, " << g.action_count()
                << " ground actions; " << loaded->warnings.size() << " warning(s)\n";
    }
    return kExitOk;
  };
}

}  // namespace btforge::cli
