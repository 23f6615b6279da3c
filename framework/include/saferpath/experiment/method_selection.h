#pragma once
// `saferpath run --methods`: running some of an experiment's methods without editing its file.

#include <string>
#include <vector>

namespace saferpath::experiment {

// The overrides that keep only the methods `selection` names: one `methods.<name>=null` for
// every name in `methods` (the experiment's methods, in its order) that no pattern of
// `selection` matches. `selection` is a comma-separated list of names or shell-style patterns
// (`*`, `?`, `[...]`, as fnmatch), e.g. "nomad_*,gnm_saferpath".
// Throws std::invalid_argument, naming the experiment's methods, when `selection` holds an
// empty entry or a pattern that matches none of them.
std::vector<std::string> method_selection_overrides(const std::vector<std::string>& methods,
                                                    const std::string& selection);

}  // namespace saferpath::experiment
