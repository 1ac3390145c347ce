// libFuzzer target: the YAML domain loader, then grounding under a small limit (so a fuzzed
// domain cannot make a run allocate for minutes). The loader never throws; a loaded domain either
// grounds or is refused with an error; a grounded domain's tables agree with each other.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/grounding_checks.hpp"
#include "fuzz/require.hpp"
#include "btforge/model/domain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const std::string text(reinterpret_cast<const char*>(data), size);
  model::LoadResult loaded = model::load_domain_text(text, "fuzz.yaml");
  bool has_error = false;
  for (const auto& d : loaded.diagnostics) {
    (void)d.str();
    has_error = has_error || d.severity == model::Severity::Error;
  }
  fuzz::require(loaded.domain.has_value() != has_error, "a domain is returned exactly when there is no error");
  if (!loaded.domain) return 0;

  (void)fuzz::ground_and_check(*loaded.domain, fuzz::small_ground_limits());
  return 0;
}
