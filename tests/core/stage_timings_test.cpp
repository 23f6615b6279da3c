#include <gtest/gtest.h>

#include "saferpath/stage_timings.h"

namespace saferpath {
namespace {

TEST(StageTimings, QuantilesAndRingBuffer) {
  StageTimings t(4);
  for (double v : {1.0, 2.0, 3.0, 4.0}) t.record(PipelineStage::kRefiner, v);
  EXPECT_DOUBLE_EQ(t.quantile(PipelineStage::kRefiner, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(t.quantile(PipelineStage::kRefiner, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(t.quantile(PipelineStage::kRefiner, 1.0), 4.0);
  t.record(PipelineStage::kRefiner, 10.0);  // replaces the oldest (1.0)
  EXPECT_EQ(t.count(PipelineStage::kRefiner), 4u);
  EXPECT_DOUBLE_EQ(t.mean(PipelineStage::kRefiner), (2.0 + 3.0 + 4.0 + 10.0) / 4);
  EXPECT_DOUBLE_EQ(t.last(PipelineStage::kRefiner), 10.0);
  EXPECT_EQ(t.count(PipelineStage::kMapper), 0u);
  EXPECT_DOUBLE_EQ(t.quantile(PipelineStage::kMapper, 0.5), 0.0);
}

}  // namespace
}  // namespace saferpath
