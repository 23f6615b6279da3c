// `saferpath run --methods`: which methods a selection keeps, and what it refuses.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "saferpath/experiment/method_selection.h"

namespace saferpath::experiment {
namespace {

const std::vector<std::string> kMethods{"gnm_baseline", "gnm_saferpath", "nomad_baseline", "nomad_saferpath",
                                        "nomad_saferpath_safest"};

TEST(MethodSelection, NullsEveryMethodNoPatternMatchesInTheExperimentsOrder) {
  EXPECT_EQ(method_selection_overrides(kMethods, "nomad_*"),
            (std::vector<std::string>{"methods.gnm_baseline=null", "methods.gnm_saferpath=null"}));
  EXPECT_EQ(method_selection_overrides(kMethods, "nomad_saferpath,gnm_baseline"),
            (std::vector<std::string>{"methods.gnm_saferpath=null", "methods.nomad_baseline=null",
                                      "methods.nomad_saferpath_safest=null"}));
  // A name is matched whole: nomad_saferpath does not keep nomad_saferpath_safest.
  EXPECT_EQ(method_selection_overrides(kMethods, "*_saferpath"),
            (std::vector<std::string>{"methods.gnm_baseline=null", "methods.nomad_baseline=null",
                                      "methods.nomad_saferpath_safest=null"}));
  EXPECT_TRUE(method_selection_overrides(kMethods, "*").empty());
  EXPECT_EQ(method_selection_overrides(kMethods, "?nm_*,nomad_saferpath_safest").size(), 2u);
}

std::string refusal(const std::string& selection) {
  try {
    method_selection_overrides(kMethods, selection);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MethodSelection, RefusesAPatternThatMatchesNothingAndEmptyEntries) {
  const std::string none = refusal("vint_*,gnm_baseline");
  EXPECT_NE(none.find("no method matches 'vint_*'"), std::string::npos) << none;
  EXPECT_NE(none.find("gnm_baseline, gnm_saferpath, nomad_baseline, nomad_saferpath, nomad_saferpath_safest"),
            std::string::npos)
      << none;
  EXPECT_NE(refusal("gnm_baseline,").find("an empty entry"), std::string::npos);
  EXPECT_NE(refusal(",gnm_baseline").find("an empty entry"), std::string::npos);
  EXPECT_NE(refusal("").find("empty"), std::string::npos);
}

}  // namespace
}  // namespace saferpath::experiment
