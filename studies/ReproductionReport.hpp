#pragma once
// The reproduction's report (report.md): where the claims come from (the paper, cited in full),
// the model and laws they are judged against (quoted from docs/MODEL.md), the verdict rules,
// the claims table, every run and the figures.

#include <string>

#include "studies/Reproduction.hpp"

namespace slungsim {

/// The Markdown text of the report of `r`, run with `options`.
std::string reportMarkdown(const ReproductionResult& r, const ReproductionOptions& options);

}  // namespace slungsim
