#pragma once
// The value rules of a trajectory (docs/trajectory_schema.md, "What the
// reader refuses") as predicates, so the reader, which checks files, and the
// extractor, which also takes trajectories built in memory, apply one rule
// each with their own message.
#include <cstddef>
#include <optional>
#include <vector>

namespace dembench {

// The first index whose value is not finite or not above 0; none when all are.
std::optional<std::size_t> first_not_positive(const std::vector<double>& v);

// The first index whose value is not finite, or (from the second on) not
// above its predecessor (`strictly`) or below it (not `strictly`).
std::optional<std::size_t> first_out_of_order(const std::vector<double>& t, bool strictly);

}  // namespace dembench
