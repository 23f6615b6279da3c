#pragma once
// The tsm mapper's parameters, declared once and bound to the settings of its stages
// (saferpath/parameter_binding.h): the free-space classifier, the refinement (the
// `refinement:` section) and the signed score. The schema holds the only defaults; the stage
// structs have none.

#include "free_space_classifier.h"
#include "free_space_refinement.h"
#include "saferpath/parameter_binding.h"
#include "signed_score.h"

namespace saferpath::tsm {

// The three stages' settings.
struct TsmSettings {
  ClassifierSettings classifier;
  RefinementSettings refinement;
  ScoreSettings score;
};

const BoundParameters<ClassifierSettings>& classifier_parameters();
const BoundParameters<RefinementSettings>& refinement_parameters();
const BoundParameters<ScoreSettings>& score_parameters();

// The whole tsm block: depth, map_width, map_height, the classifier's keys, `refinement:`, the
// score's keys and the view policy's keys (those read by the mapper itself), with the checks.
const BoundParameters<TsmSettings>& tsm_parameters();

// Every default of each stage (for tests and tools that build a stage alone).
ClassifierSettings classifier_defaults();
RefinementSettings refinement_defaults();
ScoreSettings score_defaults();

}  // namespace saferpath::tsm
