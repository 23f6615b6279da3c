#include "schema_tables.h"

#include "saferpath/experiment/dataset_generation.h"
#include "saferpath/experiment/experiment_spec.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "saferpath/config_schemas.h"

namespace saferpath::cli {
namespace {

struct Row {
  std::string name, type, default_value, unit, allowed, description;
};

void collect(const ParameterSchema& schema, const std::string& prefix, std::vector<Row>& rows) {
  for (const ParameterSpec& s : schema.specs()) {
    const std::string name = prefix + s.name();
    std::string type = to_string(s.type());
    if (s.type() == ParamType::kPlugin) type = std::string("plugin (") + to_string(s.plugin_interface()) + ")";
    std::string def = s.is_required() ? "required" : s.default_text();
    if (s.type() == ParamType::kSection) def = s.is_required() ? "required" : "";
    if (s.type() == ParamType::kSectionList) def = "[]";
    if (s.type() == ParamType::kSectionMap) def = "{}";
    if (!s.is_required() && !s.has_default()) def = "(optional)";
    rows.push_back({name, type, def, s.unit_text(), s.type() == ParamType::kPlugin ? "" : s.constraint_text(),
                    s.description()});
    if (s.type() == ParamType::kSection) collect(*s.section(), name + ".", rows);
    if (s.type() == ParamType::kSectionList) collect(*s.section(), name + "[].", rows);
    if (s.type() == ParamType::kSectionMap) collect(*s.section(), name + ".NAME.", rows);
  }
}

std::string escape_markdown(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

}  // namespace

std::string schema_text_table(const ParameterSchema& schema) {
  std::vector<Row> rows;
  collect(schema, "", rows);
  if (rows.empty()) return "  (no parameters)\n";
  const std::vector<std::string> headers{"parameter", "type", "default", "unit", "allowed"};
  std::vector<std::size_t> width(headers.size());
  for (std::size_t i = 0; i < headers.size(); ++i) width[i] = headers[i].size();
  for (const Row& r : rows) {
    const std::string cells[] = {r.name, r.type, r.default_value, r.unit, r.allowed};
    for (std::size_t i = 0; i < headers.size(); ++i) width[i] = std::max(width[i], cells[i].size());
  }
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells, const std::string& last) {
    out << "  ";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      out << cells[i] << std::string(width[i] - cells[i].size() + 2, ' ');
    }
    out << last << "\n";
  };
  line(headers, "description");
  for (const Row& r : rows) line({r.name, r.type, r.default_value, r.unit, r.allowed}, r.description);
  return out.str();
}

std::string schema_markdown_table(const ParameterSchema& schema) {
  std::vector<Row> rows;
  collect(schema, "", rows);
  if (rows.empty()) return "No parameters.\n";
  std::ostringstream out;
  out << "| parameter | type | default | unit | allowed | description |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    out << "| `" << r.name << "` | " << escape_markdown(r.type) << " | "
        << (r.default_value.empty() ? "" : "`" + escape_markdown(r.default_value) + "`") << " | "
        << escape_markdown(r.unit) << " | " << escape_markdown(r.allowed) << " | " << escape_markdown(r.description)
        << " |\n";
  }
  return out.str();
}

namespace {

// The thresholds that decide "safe", each with what it means (one place for all of them).
std::string safety_thresholds_section() {
  return R"(## Safety thresholds

Every score field is signed: below 0 free floor (more negative = farther from obstacles), above 0
obstacle, 0 the boundary (`saferpath::kObstacleBoundary`). What decides "safe", and where:

| threshold | key | default | meaning |
|---|---|---|---|
| refinement threshold δ | `threshold` of `mp_sves`, `nlopt`, `ipopt`, `scaling_nlp` | `-0.08` | A refinement is feasible when every point of its dense tube scores <= δ: stations every 2 cm from `tube_first_pose`, 5 points across the tube width (`saferpath::verify_feasibility`). A negative δ keeps a margin inside free floor. |
| search margin | `search_margin` of the same refiners | `0.02` | The search itself demands <= δ - margin, on its sparser tube (`tube_lateral_points`, `tube_interpolation`), so that its answers survive the dense check against δ. 0 = the official code's search. |
| passthrough threshold | `threshold` of `passthrough` | `0.0` | The unchanged guidance is feasible when every waypoint (not a tube) scores <= it: the "w/o MP-SVES" control. |
| tube width d | `tube_width` / `tube_margin` of the refiners, else `robot.width` | `robot.width` | The width of every tube a refiner searches and verifies, and of the emergency indicator's check of claims no refiner verified (`mp_sves` with `verify: false`). |
| safest sample | none (the obstacle boundary) | `0` | A guidance with `sample_choice: safest` follows the sample whose tube (robot width, 2 cm stations) has the lowest largest score; ties go to the fewest points above 0. `safest_feasible` refines the samples in this order until a refinement is feasible. |
| free space for the rotation | `free_below` of `emergency_indicator` | `0` | A near-field point counts as free when it scores below this; the indicator turns toward the side with more free points. |
| robot body | `robot.footprint` | circle, r 0.15 m | The body the simulator checks collisions and clearance with; planning never uses it (it uses `robot.width`). |

)";
}

}  // namespace

std::string configuration_reference(const PluginRegistry& registry) {
  std::ostringstream out;
  out << "# Configuration reference\n\n"
      << "<!-- Generated by `saferpath config reference` from the parameter schemas; do not edit.\n"
      << "     Regenerate with scripts/update-docs. A test fails when this file is stale. -->\n\n"
      << "Every key below is checked before anything runs: unknown keys, wrong types, out-of-range\n"
      << "values and missing required keys are errors that name the file, line, column, key and rule.\n"
      << "Any mapping may `extends:` other files (see docs/config-files.md). Plugin blocks are\n"
      << "`{plugin: NAME, ...parameters}` or just `NAME` when every parameter keeps its default.\n\n"
      << safety_thresholds_section()
      << "## Pipeline file\n\n"
      << "The top level of a pipeline file (`saferpath validate`, `saferpath dry-run`).\n\n"
      << schema_markdown_table(pipeline_document_schema()) << "\n"
      << "## Experiment file\n\n"
      << "The top level of an experiment file (`saferpath run`; docs/experiments.md): the scene (its world: "
         "obstacles, floor, sky, randomisers), the mission, the methods (each a pipeline with a latency model), "
         "the topomap recorder and the outputs.\n\n"
      << schema_markdown_table(experiment::experiment_schema()) << "\n"
      << "## Dataset file\n\n"
      << "The top level of a training-dataset file (`saferpath dataset generate`; docs/models.md, \"Training "
         "data\").\n\n"
      << schema_markdown_table(experiment::dataset_schema()) << "\n"
      << "## Plugins\n\n"
      << "The plugins shipped with SaferPath, by interface.\n";
  for (InterfaceKind kind : kAllInterfaceKinds) {
    const std::vector<const PluginInfo*> plugins = registry.list(kind);
    if (plugins.empty()) continue;
    out << "\n### " << to_string(kind) << "\n";
    for (const PluginInfo* p : plugins) {
      out << "\n#### `" << p->name << "`\n\n" << p->description << "\n\n" << schema_markdown_table(p->schema);
    }
  }
  return out.str();
}

}  // namespace saferpath::cli
