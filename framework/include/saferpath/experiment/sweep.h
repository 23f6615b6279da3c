#pragma once
// Parameter grids in an experiment file: the `sweep:` section expands into one method per
// combination of values (docs/experiments.md, "Parameter sweeps").
//
//   sweep:
//     methods: [saferpath]                          # the methods varied (default: all of them)
//     keep_base: false                              # also keep each method as written
//     parameters:                                   # keys under the method; the grid is their product
//       pipeline.refiner.threshold: [0.0, 0.05, 0.1]
//       pipeline.refiner.particles: {from: 16, to: 64, step: 16}   # or {from, to, count}
//
// Dotted keys and nested maps are the same key (`pipeline: {refiner: {threshold: [...]}}`), so
// `--set sweep.parameters.pipeline.refiner.threshold=[0, 0.1]` replaces a file's list.
// Each combination becomes a method named `<method>__<key>_<value>__...` (a key by the shortest
// dotted suffix that tells the swept keys apart, '.' written '_'; in a value, 'p') and labelled
// `<label> (key=value, ...)`, in the place of the method it came from, combinations in
// row-major order (the last key varies fastest).

#include <cstddef>

#include "saferpath/config_node.h"

namespace saferpath::experiment {

// The most combinations one sweep may expand a method into.
inline constexpr std::size_t kMaxSweepCombinations = 1000;

// Replaces the `sweep:` section of an experiment tree (after `extends:` and overrides, before
// validation) by the methods it expands to; a tree without one is left as it is. Throws
// ConfigError (file:line, key, value, rule) for an unknown key, a method that is not in
// `methods:`, an empty value list, a range without exactly one of step/count or with
// from > to, two values that give one method name, and more than kMaxSweepCombinations
// combinations. The values
// themselves are checked by the validation of the expanded methods.
void expand_sweep(ConfigNode& tree);

}  // namespace saferpath::experiment
