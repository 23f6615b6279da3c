// `none` mapper: the same score everywhere (default -1, all free) — the "w/o TSM" ablation.
#include "saferpath/plugin.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath {
namespace {

class UniformMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("value", -1.0, "Score of every point (-1 = free everywhere)").range(-1.0, 1.0);
    return s;
  }
  UniformMapper(const Parameters& p, const PluginContext&)
      : field_(std::make_shared<const UniformScoreField>(p.get_double("value"))) {}

  std::shared_ptr<const ScoreField> map(const Observation&) override { return field_; }

 private:
  std::shared_ptr<const ScoreField> field_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::UniformMapper, "none", "No perception: one score everywhere (all free by default)")
