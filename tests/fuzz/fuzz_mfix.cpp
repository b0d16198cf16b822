// libFuzzer target: any bytes as an MFiX project file (studies/casemesh/mfix_keywords.hpp and
// mfix_case.hpp): the keywords, then the mesh and solids they describe. Bad input must end in
// core::InputError; any other exception, a crash, a hang or a sanitizer report is a bug (a count
// of 10^9 cells or a repeat of 10^9 values must be refused, not allocated).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/core/input_error.hpp"
#include "studies/casemesh/mfix_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto keywords = cfddem::casemesh::MfixKeywords::parse(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.mfx");
    (void)cfddem::casemesh::mfix_case(keywords);
  } catch (const cfddem::core::InputError&) {
  }
  return 0;
}
