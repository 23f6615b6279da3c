#include "saferpath/pipeline.h"

#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../plugins/analytic_fields.h"
#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/tube.h"
#include "saferpath/unicycle.h"

namespace saferpath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A guidance source whose behaviour a test switches by parameter.
class FaultyGuidance : public GuidanceSource {
 public:
  explicit FaultyGuidance(std::string mode) : mode_(std::move(mode)) {}
  Guidance propose(const Observation&) override {
    if (mode_ == "throw") throw std::runtime_error("model file vanished");
    Guidance g;
    g.trajectory = Trajectory::from_points({{0, 0}, {0.5, 0}, {1.0, 0}}, 0.5, Frame::kRobot);
    if (mode_ == "nan") g.trajectory.poses[1].y = kNaN;
    if (mode_ == "goal") g.goal_reached = true;
    if (mode_ == "none") g.status = Guidance::Status::kNoGuidance;
    return g;
  }
  std::string mode_;
};

class FaultyRefiner : public Refiner {
 public:
  explicit FaultyRefiner(std::string mode) : mode_(std::move(mode)) {}
  Refinement refine(const RefinementRequest& q) override {
    if (mode_ == "throw") throw std::runtime_error("solver exploded");
    Refinement r;
    r.trajectory = q.guidance;
    r.feasible = true;
    if (mode_ == "nan") r.trajectory.poses.back().x = kNaN;
    if (mode_ == "nan_cost") r.cost = kNaN;
    if (mode_ == "odom") r.trajectory.frame = Frame::kOdom;  // the wrong frame, once relabelled silently
    return r;
  }
  std::string mode_;
};

class FaultyTracker : public Tracker {
 public:
  explicit FaultyTracker(std::string mode) : mode_(std::move(mode)) {}
  TrackerOutput track(const Trajectory&, const RobotState&) override {
    if (mode_ == "throw") throw std::runtime_error("qp failed");
    if (mode_ == "nan") return {Command{kNaN, 0.1}, {}, true, "ok"};
    return {Command{5.0, -9.0}, {}, true, "ok"};  // beyond every limit: the pipeline clamps
  }
  std::string mode_;
};

// Three straight samples at y = 0, +0.5 and -0.8 (sample 0 first as `trajectory`); the
// `choice` parameter says whether the pipeline should pick the safest.
class SamplingGuidance : public GuidanceSource {
 public:
  explicit SamplingGuidance(Guidance::SampleChoice choice) : choice_(choice) {}
  Guidance propose(const Observation&) override {
    Guidance g;
    for (double y : {0.0, 0.5, -0.8})
      g.samples.push_back(
          Trajectory::from_points({{0, 0}, {0.5, y}, {1.0, y}, {1.5, y}, {2.0, y}}, 0.5, Frame::kRobot));
    g.trajectory = g.samples[0];
    g.chosen_sample = 0;
    g.sample_choice = choice_;
    return g;
  }
  Guidance::SampleChoice choice_;
};

// A refiner that finds a refinement feasible only when the guidance ends left of `min_end_y`
// (the guidance itself is the answer), recording the end y of every guidance it is given.
class SideRefiner : public Refiner {
 public:
  SideRefiner(double min_end_y, std::vector<double>* calls) : min_end_y_(min_end_y), calls_(calls) {}
  Refinement refine(const RefinementRequest& request) override {
    const double end_y = request.guidance.poses.back().y;
    calls_->push_back(end_y);
    Refinement out;
    out.trajectory = request.guidance;
    out.feasible = end_y > min_end_y_;
    out.status = out.feasible ? "feasible" : "infeasible";
    return out;
  }

 private:
  double min_end_y_;
  std::vector<double>* calls_;
};

// A disc obstacle of radius 0.3 m at (1.2, 0) in front of the robot: score falls off over 0.5 m.
class DiscMapper : public TraversabilityMapper {
 public:
  std::shared_ptr<const ScoreField> map(const Observation&) override {
    return std::make_shared<const test::DiscField>(Point2{1.2, 0.0}, 0.3, 0.5);
  }
};

// Which threads the guidance and the mapper ran on, and how often the mapper ran.
struct StageThreads {
  std::thread::id guidance, mapper;
  int mapper_calls = 0;
};

// The disc mapper that records its thread (or throws, with `fail`).
class RecordingMapper : public TraversabilityMapper {
 public:
  RecordingMapper(StageThreads* record, bool fail) : record_(record), fail_(fail) {}
  std::shared_ptr<const ScoreField> map(const Observation&) override {
    record_->mapper = std::this_thread::get_id();
    ++record_->mapper_calls;
    if (fail_) throw std::runtime_error("depth network failed");
    return std::make_shared<const test::DiscField>(Point2{1.2, 0.0}, 0.3, 0.5);
  }

 private:
  StageThreads* record_;
  bool fail_;
};

// The faulty guidance's straight line (or no guidance, with `none`), recording its thread.
class RecordingGuidance : public GuidanceSource {
 public:
  RecordingGuidance(StageThreads* record, bool none) : record_(record), none_(none) {}
  Guidance propose(const Observation&) override {
    record_->guidance = std::this_thread::get_id();
    Guidance g;
    g.trajectory = Trajectory::from_points({{0, 0}, {0.5, 0.1}, {1.0, 0.3}}, 0.5, Frame::kRobot);
    if (none_) g.status = Guidance::Status::kNoGuidance;
    return g;
  }

 private:
  StageThreads* record_;
  bool none_;
};

// Guidance that waits, in its second and later frames, until the test opens the gate: a slow
// network, to show that control ticks do not wait for it.
struct Gate {
  std::mutex mutex;
  std::condition_variable changed;
  bool open = false;
  bool waiting = false;
  int calls = 0;
};

class GatedGuidance : public GuidanceSource {
 public:
  explicit GatedGuidance(Gate* gate) : gate_(gate) {}
  Guidance propose(const Observation&) override {
    std::unique_lock<std::mutex> lock(gate_->mutex);
    const double lateral = gate_->calls == 0 ? 0.0 : 0.6;  // the second plan bends left
    if (gate_->calls++ > 0) {
      gate_->waiting = true;
      gate_->changed.notify_all();
      gate_->changed.wait(lock, [this] { return gate_->open; });
    }
    Guidance g;
    g.trajectory = Trajectory::from_points({{0, 0}, {0.5, lateral}, {1.0, 2 * lateral}}, 0.5, Frame::kRobot);
    return g;
  }

 private:
  Gate* gate_;
};

template <class Base, class T>
PluginInfo faulty(const std::string& name) {
  ParameterSchema s;
  s.add_enum("mode", "ok", {"ok", "throw", "nan", "nan_cost", "odom", "goal", "none"}, "Fault to inject");
  return PluginInfo{Base::kKind,
                    name,
                    "fault injection",
                    "",
                    s,
                    [](const Parameters& p, const PluginContext&) { return std::make_unique<T>(p.get_enum("mode")); }};
}

class PipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
    registry_.add(faulty<GuidanceSource, FaultyGuidance>("faulty"));
    registry_.add(faulty<Refiner, FaultyRefiner>("faulty"));
    registry_.add(faulty<Tracker, FaultyTracker>("faulty"));
    ParameterSchema sampling;
    sampling.add_enum("choice", "as_proposed", {"as_proposed", "safest", "safest_feasible"},
                      "Sample choice to ask for");
    registry_.add(PluginInfo{GuidanceSource::kKind, "sampling", "three samples", "", sampling,
                             [](const Parameters& p, const PluginContext&) {
                               const std::string choice = p.get_enum("choice");
                               return std::make_unique<SamplingGuidance>(
                                   choice == "safest"            ? Guidance::SampleChoice::kSafest
                                   : choice == "safest_feasible" ? Guidance::SampleChoice::kSafestFeasible
                                                                 : Guidance::SampleChoice::kAsProposed);
                             }});
    ParameterSchema side;
    side.add_double("min_end_y", 0.0, "Feasible only when the guidance ends left of this (m)");
    registry_.add(PluginInfo{Refiner::kKind, "side", "feasible only for guidance ending left of min_end_y", "",
                             side, [this](const Parameters& p, const PluginContext&) {
                               return std::make_unique<SideRefiner>(p.get_double("min_end_y"), &refined_ends_);
                             }});
    registry_.add(PluginInfo{TraversabilityMapper::kKind, "disc", "a disc obstacle ahead", "", ParameterSchema{},
                             [](const Parameters&, const PluginContext&) { return std::make_unique<DiscMapper>(); }});
    ParameterSchema flag;
    flag.add_bool("fault", false, "Throw (mapper) / give no guidance (guidance)");
    registry_.add(PluginInfo{TraversabilityMapper::kKind, "recording", "records its thread", "", flag,
                             [this](const Parameters& p, const PluginContext&) {
                               return std::make_unique<RecordingMapper>(&threads_, p.get_bool("fault"));
                             }});
    registry_.add(PluginInfo{GuidanceSource::kKind, "recording", "records its thread", "", flag,
                             [this](const Parameters& p, const PluginContext&) {
                               return std::make_unique<RecordingGuidance>(&threads_, p.get_bool("fault"));
                             }});
    registry_.add(PluginInfo{GuidanceSource::kKind, "gated", "waits for the test from its second frame on", "",
                             ParameterSchema{}, [this](const Parameters&, const PluginContext&) {
                               return std::make_unique<GatedGuidance>(&gate_);
                             }});
  }

  StageThreads threads_;
  Gate gate_;
  std::vector<double> refined_ends_;  // the side refiner's calls: each guidance's end y

  std::unique_ptr<Pipeline> make(const std::vector<std::string>& overrides) {
    const std::string file = std::string(SAFERPATH_SOURCE_DIR) + "/configs/pipelines/minimal.yaml";
    ConfigNode tree = ConfigLoader().load_file(file);
    ConfigLoader::apply_overrides(tree, overrides);
    const Parameters p = ParameterValidator(&registry_).validate_or_throw(tree, pipeline_document_schema());
    return std::make_unique<Pipeline>(p.get_section("pipeline"),
                                      RobotDescription::from_parameters(p.get_section("robot")), registry_,
                                      Logger(LogLevel::kOff), 1);
  }

  static Observation frame(double t, const RobotState& s) {
    Observation o;
    o.time = t;
    o.state = s;
    o.state.time = t;
    return o;
  }

  PluginRegistry registry_{Logger(LogLevel::kOff)};
};

TEST_F(PipelineTest, MinimalPipelineDrivesAlongTheRouteToTheGoal) {
  auto p = make({});
  RobotState s;
  int frames = 0;
  for (; frames < 80; ++frames) {
    const FrameReport& f = p->on_frame(frame(s.time, s));
    ASSERT_FALSE(f.stage_failed) << f.failure;
    if (f.decision.reason == "goal reached") break;
    ASSERT_EQ(f.decision.action, Decision::Action::kTrack);
    EXPECT_EQ(f.decision.trajectory.frame, Frame::kOdom);
    for (int t = 0; t < 5; ++t) {
      const ControlReport c = p->on_control(s);
      ASSERT_TRUE(c.command.is_finite());
      EXPECT_LE(c.command.v, 0.2 + 1e-12);
      s = step_unicycle(s, c.command, p->robot(), 0.1);
    }
  }
  ASSERT_LT(frames, 80) << "goal not reached";
  // The route ends at (2.0, 0.9) with goal_tolerance 0.2 m; it is 2.2 m long, so reaching
  // the tolerance circle takes at least (2.2 - 0.2) / 0.2 m/s = 10 s = 20 frames.
  EXPECT_LE(std::hypot(s.pose.x - 2.0, s.pose.y - 0.9), 0.2 + 1e-9);
  EXPECT_GE(frames, 20);
  EXPECT_EQ(p->on_control(s).command.v, 0.0);  // stopped at the goal
  EXPECT_EQ(p->timings().count(PipelineStage::kRefiner), static_cast<std::size_t>(frames));
  EXPECT_EQ(p->timings().count(PipelineStage::kTracker), static_cast<std::size_t>(5 * frames));
}

TEST_F(PipelineTest, DecisionIsKeptInOdomFrameAcrossControlTicks) {
  auto p = make({"pipeline.guidance={plugin: fixed, waypoints: [[1, 0]]}"});
  RobotState s;
  s.pose = {2.0, 3.0, M_PI / 2};
  const FrameReport& f = p->on_frame(frame(0.0, s));
  ASSERT_EQ(f.decision.action, Decision::Action::kTrack);
  // The robot-frame waypoint (1, 0) of a robot at (2, 3) facing +y is (2, 4) in odom.
  EXPECT_NEAR(f.decision.trajectory.poses.back().x, 2.0, 1e-12);
  EXPECT_NEAR(f.decision.trajectory.poses.back().y, 4.0, 1e-12);
  EXPECT_NEAR(p->decision().trajectory.poses.back().y, 4.0, 1e-12);
}

struct FaultCase {
  std::string override_text;
  std::string expected_failure;
};

class StageFaults : public PipelineTest, public ::testing::WithParamInterface<FaultCase> {};

TEST_P(StageFaults, ThrowingOrNonFiniteStageYieldsAStopWithAReason) {
  auto p = make({GetParam().override_text});
  RobotState s;
  s.v = 0.2;
  const FrameReport& f = p->on_frame(frame(0.0, s));
  EXPECT_TRUE(f.stage_failed);
  EXPECT_NE(f.failure.find(GetParam().expected_failure), std::string::npos) << f.failure;
  EXPECT_EQ(f.decision.action, Decision::Action::kStop);
  EXPECT_NE(f.decision.reason.find("failed"), std::string::npos);
  const ControlReport c = p->on_control(s);
  EXPECT_EQ(c.command.v, 0.0);
  EXPECT_EQ(c.command.omega, 0.0);
  EXPECT_EQ(c.action, Decision::Action::kStop);
}

INSTANTIATE_TEST_SUITE_P(
    Pipeline, StageFaults,
    ::testing::Values(FaultCase{"pipeline.guidance={plugin: faulty, mode: throw}",
                                "guidance: threw: model file vanished"},
                      FaultCase{"pipeline.guidance={plugin: faulty, mode: nan}", "guidance: non-finite trajectory"},
                      FaultCase{"pipeline.refiner={plugin: faulty, mode: throw}", "refiner: threw: solver exploded"},
                      FaultCase{"pipeline.refiner={plugin: faulty, mode: nan}", "refiner: non-finite"},
                      FaultCase{"pipeline.refiner={plugin: faulty, mode: nan_cost}", "refiner: non-finite"},
                      FaultCase{"pipeline.refiner={plugin: faulty, mode: odom}",
                                "refiner: returned a trajectory in the odom frame"}),
    [](const ::testing::TestParamInfo<FaultCase>& info) { return "case" + std::to_string(info.index); });

TEST_F(PipelineTest, TrackerFailuresStopAndCommandsAreClamped) {
  RobotState s;
  {
    auto p = make({"pipeline.tracker={plugin: faulty, mode: throw}"});
    p->on_frame(frame(0.0, s));
    const ControlReport c = p->on_control(s);
    EXPECT_EQ(c.command.v, 0.0);
    EXPECT_EQ(c.command.omega, 0.0);
    EXPECT_NE(c.reason.find("tracker failed: threw: qp failed"), std::string::npos) << c.reason;
  }
  {
    auto p = make({"pipeline.tracker={plugin: faulty, mode: nan}"});
    p->on_frame(frame(0.0, s));
    const ControlReport c = p->on_control(s);
    EXPECT_TRUE(c.command.is_finite());
    EXPECT_EQ(c.command.v, 0.0);
    EXPECT_NE(c.reason.find("non-finite command"), std::string::npos);
  }
  {
    auto p = make({"pipeline.tracker={plugin: faulty, mode: ok}"});
    p->on_frame(frame(0.0, s));
    const ControlReport c = p->on_control(s);
    EXPECT_DOUBLE_EQ(c.command.v, p->robot().max_linear_velocity);
    EXPECT_DOUBLE_EQ(c.command.omega, -p->robot().max_angular_velocity);
  }
}

TEST_F(PipelineTest, StaleDecisionsGoalAndMissingGuidanceStop) {
  RobotState s;
  auto p = make({});
  EXPECT_EQ(p->on_control(s).command.v, 0.0);  // nothing decided yet
  p->on_frame(frame(0.0, s));
  s.time = 0.5;
  EXPECT_GT(p->on_control(s).command.v, 0.0);
  s.time = 1.5;  // decision_timeout 1 s
  const ControlReport stale = p->on_control(s);
  EXPECT_EQ(stale.command.v, 0.0);
  EXPECT_NE(stale.reason.find("old"), std::string::npos);

  auto goal = make({"pipeline.guidance={plugin: faulty, mode: goal}"});
  EXPECT_EQ(goal->on_frame(frame(0.0, RobotState{})).decision.reason, "goal reached");
  auto none = make({"pipeline.guidance={plugin: faulty, mode: none}"});
  const FrameReport& f = none->on_frame(frame(0.0, RobotState{}));
  EXPECT_EQ(f.decision.action, Decision::Action::kStop);
  EXPECT_FALSE(f.stage_failed);

  RobotState broken;
  broken.pose.x = kNaN;
  EXPECT_TRUE(p->on_frame(frame(2.0, broken)).stage_failed);
  EXPECT_EQ(p->on_control(broken).command.v, 0.0);
}

TEST_F(PipelineTest, SafestSampleIsRefinedWhenTheGuidanceAsksForIt) {
  RobotState s;
  s.pose = {1.0, 2.0, 0.3};
  auto first = make({"pipeline.guidance={plugin: sampling}", "pipeline.mapper=disc"});
  const FrameReport& a = first->on_frame(frame(0.0, s));
  ASSERT_FALSE(a.stage_failed) << a.failure;
  EXPECT_EQ(a.guidance.chosen_sample, 0);
  EXPECT_DOUBLE_EQ(a.refinement.trajectory.poses.back().y, 0.0);  // through the disc: as proposed

  auto safest = make({"pipeline.guidance={plugin: sampling, choice: safest}", "pipeline.mapper=disc"});
  const FrameReport& b = safest->on_frame(frame(0.0, s));
  ASSERT_FALSE(b.stage_failed) << b.failure;
  // Tube maxima (width 0.3): y = 0 crosses the disc (+1), y = +0.5 comes within 0.35 m of its
  // centre (score (0.3 - 0.35) / 0.5 = -0.1), y = -0.8 within 0.65 m (-0.7): sample 2.
  EXPECT_EQ(b.guidance.chosen_sample, 2);
  EXPECT_EQ(safest_trajectory(b.guidance.samples, test::DiscField({1.2, 0.0}, 0.3, 0.5), 0.3), 2);
  EXPECT_DOUBLE_EQ(b.refinement.trajectory.poses.back().y, -0.8);
  EXPECT_DOUBLE_EQ(b.guidance.trajectory.capture_pose.x, 1.0);  // stamped like any guidance
  EXPECT_DOUBLE_EQ(b.guidance.samples[1].capture_pose.theta, 0.3);
  EXPECT_EQ(b.decision.action, Decision::Action::kTrack);
}

TEST_F(PipelineTest, SafestFeasibleRefinesTheNextSafestSamplesUntilOneIsFeasible) {
  RobotState s;
  // Safety order on the disc (see above): sample 2 (y = -0.8), 1 (+0.5), 0 (through the disc).
  // The side refiner accepts only guidance ending at y > 0: of the three, sample 1.
  auto safest = make({"pipeline.guidance={plugin: sampling, choice: safest}", "pipeline.mapper=disc",
                      "pipeline.refiner={plugin: side}"});
  const FrameReport& a = safest->on_frame(frame(0.0, s));
  ASSERT_FALSE(a.stage_failed) << a.failure;
  EXPECT_EQ(a.guidance.chosen_sample, 2);  // safest refines one sample only
  EXPECT_EQ(a.refined_samples, 1);
  EXPECT_FALSE(a.refinement.feasible);
  EXPECT_EQ(refined_ends_, (std::vector<double>{-0.8}));

  refined_ends_.clear();
  auto feasible = make({"pipeline.guidance={plugin: sampling, choice: safest_feasible}", "pipeline.mapper=disc",
                        "pipeline.refiner={plugin: side}"});
  const FrameReport& b = feasible->on_frame(frame(0.0, s));
  ASSERT_FALSE(b.stage_failed) << b.failure;
  EXPECT_EQ(refined_ends_, (std::vector<double>{-0.8, 0.5}));  // safest first; stops at the feasible one
  EXPECT_EQ(b.refined_samples, 2);
  EXPECT_EQ(b.guidance.chosen_sample, 1);
  EXPECT_TRUE(b.refinement.feasible);
  EXPECT_DOUBLE_EQ(b.refinement.trajectory.poses.back().y, 0.5);
  EXPECT_DOUBLE_EQ(b.guidance.trajectory.poses.back().y, 0.5);  // the guidance followed is the one refined
  EXPECT_EQ(b.decision.action, Decision::Action::kTrack);

  // No sample is feasible: every one is tried, and the safest sample's refinement is reported.
  refined_ends_.clear();
  auto none = make({"pipeline.guidance={plugin: sampling, choice: safest_feasible}", "pipeline.mapper=disc",
                    "pipeline.refiner={plugin: side, min_end_y: 1.0}"});
  const FrameReport& c = none->on_frame(frame(0.0, s));
  ASSERT_FALSE(c.stage_failed) << c.failure;
  EXPECT_EQ(refined_ends_, (std::vector<double>{-0.8, 0.5, 0.0}));
  EXPECT_EQ(c.refined_samples, 3);
  EXPECT_EQ(c.guidance.chosen_sample, 2);
  EXPECT_FALSE(c.refinement.feasible);
  EXPECT_DOUBLE_EQ(c.refinement.trajectory.poses.back().y, -0.8);
  EXPECT_EQ(c.decision.reason, "refinement infeasible, tracked anyway");  // the passthrough supervisor
}

TEST(SafestTrajectory, RankingIsTheSafestFirstOrderWithoutUnusableCandidates) {
  const test::HalfPlaneField field(0.0, 1.0);  // obstacle where y < 0, score -y
  const auto line = [](double y) { return Trajectory::from_points({{0, y}, {1, y}, {2, y}}, 0.5, Frame::kRobot); };
  Trajectory broken = line(5.0);
  broken.poses[1].x = kNaN;
  EXPECT_EQ(rank_by_safety({line(0.2), broken, line(0.6), line(0.4), line(0.6), Trajectory{}}, field, 0.2),
            (std::vector<int>{2, 4, 3, 0}));
  EXPECT_TRUE(rank_by_safety({broken}, field, 0.2).empty());
}

TEST(SafestTrajectory, LowestMaximumThenFewestViolationsThenLowestIndex) {
  const test::HalfPlaneField field(0.0, 1.0);  // obstacle where y < 0, score -y
  const auto line = [](double y) { return Trajectory::from_points({{0, y}, {1, y}, {2, y}}, 0.5, Frame::kRobot); };
  EXPECT_EQ(safest_trajectory({line(0.2), line(0.6), line(0.4)}, field, 0.2), 1);
  EXPECT_EQ(safest_trajectory({line(0.6), line(0.6)}, field, 0.2), 0);  // a tie: the lower index
  Trajectory broken = line(5.0);
  broken.poses[1].x = kNaN;
  EXPECT_EQ(safest_trajectory({broken, line(0.1)}, field, 0.2), 1);  // never a non-finite one
  EXPECT_EQ(safest_trajectory({}, field, 0.2), -1);
  // Equal maxima (every point of both is an obstacle, clipped to +1): fewer violations wins.
  const Trajectory longer = Trajectory::from_points({{0, -3}, {1, -3}, {2, -3}, {3, -3}}, 0.5, Frame::kRobot);
  const Trajectory shorter = Trajectory::from_points({{0, -3}, {1, -3}}, 0.5, Frame::kRobot);
  EXPECT_EQ(safest_trajectory({longer, shorter}, field, 0.2), 1);
}

TEST_F(PipelineTest, AConcurrentMapperRunsBesideTheGuidanceWithTheSameResults) {
  const std::vector<std::string> stages{"pipeline.guidance={plugin: recording}", "pipeline.mapper={plugin: recording}",
                                        "pipeline.refiner=mp_sves"};
  auto sequential = make(stages);
  std::vector<std::string> concurrent_stages = stages;
  concurrent_stages.push_back("pipeline.concurrent_mapper=true");
  auto concurrent = make(concurrent_stages);
  RobotState s;
  for (int k = 0; k < 3; ++k) {
    const FrameReport a = sequential->on_frame(frame(0.5 * k, s));
    EXPECT_EQ(threads_.guidance, threads_.mapper);
    const FrameReport& b = concurrent->on_frame(frame(0.5 * k, s));
    EXPECT_EQ(threads_.guidance, std::this_thread::get_id());
    EXPECT_NE(threads_.mapper, std::this_thread::get_id());  // the mapper had a thread of its own
    ASSERT_FALSE(b.stage_failed) << b.failure;
    EXPECT_EQ(a.decision.action, b.decision.action);
    EXPECT_EQ(a.refinement.parameters, b.refinement.parameters);  // the same seeded search on the same field
    ASSERT_EQ(a.decision.trajectory.size(), b.decision.trajectory.size());
    for (std::size_t i = 0; i < a.decision.trajectory.size(); ++i) {
      EXPECT_EQ(a.decision.trajectory.poses[i].x, b.decision.trajectory.poses[i].x);
      EXPECT_EQ(a.decision.trajectory.poses[i].y, b.decision.trajectory.poses[i].y);
    }
    EXPECT_GT(b.seconds[static_cast<std::size_t>(PipelineStage::kMapper)], 0.0);
  }
  // A mapper that throws on its thread: a stop naming it, as on the caller's.
  concurrent_stages[1] = "pipeline.mapper={plugin: recording, fault: true}";
  auto failing = make(concurrent_stages);
  const FrameReport& failed = failing->on_frame(frame(0.0, s));
  EXPECT_TRUE(failed.stage_failed);
  EXPECT_NE(failed.failure.find("mapper: threw: depth network failed"), std::string::npos) << failed.failure;
  EXPECT_EQ(failed.decision.action, Decision::Action::kStop);
  // Without guidance the frame stops; the concurrent mapper has run (and been joined) anyway.
  concurrent_stages[0] = "pipeline.guidance={plugin: recording, fault: true}";
  concurrent_stages[1] = "pipeline.mapper={plugin: recording}";
  threads_.mapper_calls = 0;
  auto idle = make(concurrent_stages);
  EXPECT_EQ(idle->on_frame(frame(0.0, s)).decision.action, Decision::Action::kStop);
  EXPECT_EQ(threads_.mapper_calls, 1);
  concurrent_stages.back() = "pipeline.concurrent_mapper=false";
  threads_.mapper_calls = 0;
  make(concurrent_stages)->on_frame(frame(0.0, s));
  EXPECT_EQ(threads_.mapper_calls, 0);
}

TEST_F(PipelineTest, ControlTicksRunWhileAFrameIsStillBeingPlanned) {
  // decision_timeout 10 s so that the first plan stays valid through the test.
  auto p = make({"pipeline.guidance=gated", "pipeline.decision_timeout=10"});
  RobotState s;
  ASSERT_EQ(p->on_frame(frame(0.0, s)).decision.action, Decision::Action::kTrack);
  const Command straight = p->on_control(s).command;
  EXPECT_GT(straight.v, 0.0);
  EXPECT_NEAR(straight.omega, 0.0, 1e-9);

  FrameReport second;
  Observation next = frame(0.5, s);
  next.sequence = 1;
  std::thread planning([&] { second = p->on_frame(next); });
  {
    std::unique_lock<std::mutex> lock(gate_.mutex);
    gate_.changed.wait(lock, [this] { return gate_.waiting; });
  }
  // The planning thread is inside the guidance stage: ticks answer from the first plan.
  for (int tick = 1; tick <= 20; ++tick) {
    RobotState now = s;
    now.time = 0.5 + 0.05 * tick;
    const ControlReport c = p->on_control(now);
    EXPECT_EQ(c.action, Decision::Action::kTrack) << c.reason;
    EXPECT_TRUE(c.from_frame);
    EXPECT_EQ(c.frame, 0u);  // the command follows frame 0's decision
    EXPECT_EQ(c.command.v, straight.v);
    EXPECT_EQ(c.command.omega, straight.omega);
  }
  EXPECT_EQ(p->decision().trajectory.poses.back().y, 0.0);
  {
    const std::lock_guard<std::mutex> lock(gate_.mutex);
    gate_.open = true;
  }
  gate_.changed.notify_all();
  planning.join();
  ASSERT_EQ(second.decision.action, Decision::Action::kTrack) << second.decision.reason;
  RobotState later = s;
  later.time = 1.6;
  const ControlReport bent = p->on_control(later);
  EXPECT_GT(bent.command.omega, 0.0);  // the new plan bends left
  EXPECT_EQ(bent.frame, 1u);
  EXPECT_NEAR(p->decision().trajectory.poses.back().y, 1.2, 1e-9);
  EXPECT_EQ(p->timings().count(PipelineStage::kTracker), 22u);
}

TEST_F(PipelineTest, ConstructionErrorsNameTheStage) {
  EXPECT_THROW(make({"pipeline.refiner=fixed"}), ConfigError);  // 'fixed' is a guidance plugin
}

}  // namespace
}  // namespace saferpath
