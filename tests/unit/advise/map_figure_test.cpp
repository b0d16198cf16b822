// The gnuplot scripts of the reference map print no number beyond the precision it carries: every
// quoted string (tick labels, labels, legends, titles) is read and no number in it may have more
// than six significant digits. Runs without gnuplot: it reads the script text.
#include <catch2/catch.hpp>

#include <regex>
#include <string>

#include "studies/advise/map_figure.hpp"

using namespace cfddem;
using Catch::Matchers::Contains;

namespace {

// Significant digits of a decimal number as written ("0.00123" -> 3, "3.968631077963083" -> 16).
int significant_digits(std::string number) {
  if (const auto e = number.find_first_of("eE"); e != std::string::npos) number.erase(e);
  std::string digits;
  for (const char c : number)
    if (c >= '0' && c <= '9') digits += c;
  const auto first = digits.find_first_not_of('0');
  return first == std::string::npos ? 1 : static_cast<int>(digits.size() - first);
}

// The numbers in the script's quoted strings that carry more than six significant digits.
std::vector<std::string> overlong_numbers(const std::string& script) {
  std::vector<std::string> found;
  const std::regex quoted(R"re('([^']*)'|"([^"]*)")re"), number(R"re([0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)re");
  for (auto q = std::sregex_iterator(script.begin(), script.end(), quoted); q != std::sregex_iterator(); ++q) {
    const std::string text = (*q)[1].matched ? (*q)[1].str() : (*q)[2].str();
    for (auto n = std::sregex_iterator(text.begin(), text.end(), number); n != std::sregex_iterator(); ++n)
      if (significant_digits(n->str()) > 6) found.push_back(n->str());
  }
  return found;
}

advise::MapFigure figure(const refmap::Thresholds& t) {
  advise::MapFigure f;
  f.title = "Reference bed";
  f.thresholds = t;
  advise::DomainCurve d{46.0355987055016, "campaign's domain", {}, "campaign grids"};
  d.grids.push_back({{2.375719833602692, 19.381042166866997}, "26x2x140"});
  d.grids.push_back({{3.968631077963083, 11.6}, "16x1x84"});
  f.domains.push_back(d);
  f.mesh = advise::LabelledPoint{{2.375719833602692, 19.381042166866997}, "your mesh"};
  return f;
}

}  // namespace

TEST_CASE("the test's own reader finds a long number in a label", "[advise][figures]") {
  CHECK(overlong_numbers("set xtics ('3.968631077963083' 3.968631077963083)") ==
        std::vector<std::string>{"3.968631077963083"});
  CHECK(overlong_numbers("set label 1 'alpha = 46.04' at 3.968631077963083, 1").empty());
  CHECK(significant_digits("0.00123") == 3);
}

TEST_CASE("map scripts print criteria, ratios and alphas to their precision", "[advise][figures]") {
  refmap::Thresholds measured = refmap::kSeedThresholds;
  measured.pcm = {3.968631077963083, 0.70};  // a wide measured band
  refmap::Thresholds narrow = refmap::kSeedThresholds;
  narrow.pcm = {3.8212345678, 0.0123456};
  narrow.lower = {1.6312345678, 0.0712345};
  for (const auto& t : {refmap::kSeedThresholds, measured, narrow}) {
    const std::string script = advise::map_script(figure(t));
    INFO(script);
    CHECK(overlong_numbers(script).empty());
  }
  const std::string wide = advise::map_script(figure(measured));
  CHECK_THAT(wide, Contains("'3.97' 3.968631077963083"));
  CHECK_THAT(wide, Contains("t 'campaign grids'"));
  CHECK_THAT(advise::map_script(figure(narrow)), Contains("'3.82' 3.82"));
}
