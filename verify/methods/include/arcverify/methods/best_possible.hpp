#pragma once
// What each best-possible method (role bound, docs/design.md §2.9, §2.10) answers, for the checks,
// the reports and the solve table: they ask this, never a method's name.
#include <optional>
#include <string_view>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

enum class BoundKind {
  limit,          // the physical limit of any trajectory, exact (closed form)
  polynomial,     // the best polynomial of a degree: a bracket [lower, upper]
  transcription,  // a direct transcription of the limit problem: a certified lower bound
};

// nullopt for a method that is not a bound (or that the catalogue does not hold).
std::optional<BoundKind> bound_kind_of(std::string_view method);

// The degree a polynomial bound solved for: its option `degree`, 0 meaning the case's n.
long long polynomial_degree(const MethodResult& r, const Problem& p);

}  // namespace arcverify
