#include <gtest/gtest.h>

#include <vector>

#include "saferpath/logger.h"

namespace saferpath {
namespace {

struct Captured {
  LogLevel level;
  std::string component, message;
};

TEST(Logger, FiltersByLevelAndNamesTheComponent) {
  std::vector<Captured> seen;
  Logger root([&](LogLevel l, const std::string& c, const std::string& m) { seen.push_back({l, c, m}); },
              LogLevel::kWarn);
  Logger child = root.child("refiner");
  child.info("ignored");
  child.warn("x = ", 3, " too big");
  root.error("bad");
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].component, "saferpath.refiner");
  EXPECT_EQ(seen[0].message, "x = 3 too big");
  EXPECT_EQ(seen[1].level, LogLevel::kError);
  child.set_level(LogLevel::kDebug);  // shared by every handle
  root.debug("now visible");
  EXPECT_EQ(seen.size(), 3u);
  root.set_level(LogLevel::kOff);
  root.error("silenced");
  EXPECT_EQ(seen.size(), 3u);
}

TEST(Logger, ParsesLevels) {
  EXPECT_EQ(parse_log_level("debug"), LogLevel::kDebug);
  EXPECT_EQ(parse_log_level("off"), LogLevel::kOff);
  EXPECT_THROW(parse_log_level("loud"), std::invalid_argument);
}

}  // namespace
}  // namespace saferpath
