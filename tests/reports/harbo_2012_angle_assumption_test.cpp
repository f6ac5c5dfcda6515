// The run's assumptions list (reports/study_provenance.hpp) says that a harbo_2012_angle strength has a
// single-subject shape, and says nothing of it for a study without one.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "reports/study_provenance.hpp"
#include "studies/input/study_parser.hpp"

namespace ergopop::reports {
namespace {

bool mentions_shape(const std::vector<std::string>& assumptions) {
  for (const std::string& a : assumptions)
    if (a.find("single-subject shape (Jackson 2010 / Kentel 2011)") != std::string::npos) return true;
  return false;
}

TEST(Harbo2012AngleAssumption, ListedOnlyForTheComposite) {
  std::ifstream in(std::string(ERGOPOP_SOURCE_DIR) + "/tests/app/data/elbow_45_study.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(mentions_shape(run_assumptions(studies::parse_study(text.str(), "elbow_45_study.yaml"))));
  EXPECT_FALSE(mentions_shape(run_assumptions(studies::resolve_study("drilling_published"))));
}

}  // namespace
}  // namespace ergopop::reports
