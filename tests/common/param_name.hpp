#pragma once
// Readable names for value-parameterised tests: without a name generator, ctest lists a case as
// `.../0` or `.../64-byte object <60-92 B4-...>`.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <string_view>
#include <type_traits>

namespace btforge::testing {

// `label` as a GoogleTest test name: letters, digits and '_' only, anything else becomes '_'.
// (GoogleTest itself refuses an empty name and two cases with the same name.)
inline std::string valid_test_name(std::string_view label) {
  std::string name(label);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// The name generator (4th argument of INSTANTIATE_TEST_SUITE_P) for parameters that are their own
// label (a string) or carry one in a `name` field.
struct ParamName {
  template <class T>
  std::string operator()(const ::testing::TestParamInfo<T>& info) const {
    if constexpr (std::is_convertible_v<const T&, std::string_view>)
      return valid_test_name(info.param);
    else
      return valid_test_name(info.param.name);
  }
};

}  // namespace btforge::testing
