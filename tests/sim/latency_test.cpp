// Command latency: when queued commands take effect.
#include "saferpath/sim/latency.h"

#include <gtest/gtest.h>

#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"

namespace saferpath::sim {
namespace {

LatencyModel model(LatencyModel::Kind kind, double delay, double scale = 1.0) {
  LatencyModel m;
  m.kind = kind;
  m.delay = delay;
  m.compute_scale = scale;
  return m;
}

TEST(Latency, NoneActsImmediately) {
  CommandQueue q(model(LatencyModel::Kind::kNone, 0.5));
  EXPECT_DOUBLE_EQ(q.push({0.2, 0.1}, 1.0, 0.3), 1.0);
  EXPECT_EQ(q.active(1.0).v, 0.2);
}

TEST(Latency, FixedDelaysEveryCommandEqually) {
  CommandQueue q(model(LatencyModel::Kind::kFixed, 0.2), Command{0.05, 0.0});
  EXPECT_DOUBLE_EQ(q.push({0.2, 0.0}, 1.0, 5.0), 1.2);
  EXPECT_EQ(q.active(1.19).v, 0.05);  // the initial command until then
  EXPECT_EQ(q.active(1.2).v, 0.2);
  EXPECT_EQ(q.pending(), 0u);
}

TEST(Latency, MeasuredComputeTimeDelaysTheCommand) {
  CommandQueue q(model(LatencyModel::Kind::kMeasured, 0.05, 2.0));
  EXPECT_DOUBLE_EQ(q.push({0.3, 0.0}, 1.0, 0.3), 1.0 + 0.05 + 0.6);
  EXPECT_EQ(q.active(1.6).v, 0.0);
  EXPECT_EQ(q.active(1.65).v, 0.3);
  EXPECT_DOUBLE_EQ(model(LatencyModel::Kind::kMeasured, 0.0).delay_for(-1.0), 0.0);
}

TEST(Latency, ANewerDecisionIsNeverReplacedByAnOlderOne) {
  CommandQueue q(model(LatencyModel::Kind::kMeasured, 0.0));
  q.push({0.1, 0.0}, 0.0, 0.5);  // slow: effective at 0.5
  q.push({0.2, 0.0}, 0.1, 0.1);  // fast: effective at 0.2
  EXPECT_EQ(q.active(0.2).v, 0.2);
  EXPECT_EQ(q.active(0.6).v, 0.2);  // the slow, older command is stale
  EXPECT_EQ(q.pending(), 0u);
}

TEST(Latency, FromAValidatedSection) {
  const ConfigNode node =
      ConfigLoader().load_string("model: measured\ndelay: 0.02\ncompute_scale: 1.5\n", "latency.yaml");
  const LatencyModel m =
      LatencyModel::from_parameters(ParameterValidator(nullptr).validate_or_throw(node, latency_schema()));
  EXPECT_EQ(m.kind, LatencyModel::Kind::kMeasured);
  EXPECT_DOUBLE_EQ(m.delay_for(0.1), 0.02 + 0.15);
  EXPECT_THROW(ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string("model: slow\n", "l.yaml"),
                                                             latency_schema()),
               ConfigError);
}

}  // namespace
}  // namespace saferpath::sim
