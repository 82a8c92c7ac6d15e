#pragma once
// The paper's claims as a table (id, where in the paper, what it says) with one measuring
// function each: each claim is judged from the cases of a reproduction.

#include <vector>

#include "studies/Reproduction.hpp"

namespace slungsim {

/// Every claim, in report order, judged from `r`'s cases (not measured where a case is missing).
std::vector<ClaimOutcome> buildClaims(const ReproductionResult& r);

}  // namespace slungsim
