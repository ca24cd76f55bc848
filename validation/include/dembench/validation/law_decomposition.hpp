#pragma once
// The law / implementation decomposition of a difference between engines
// (docs/contact_laws.md). For engine A, whose own contact law reference_dem
// also runs, each observable of each condition splits into
//   total          = A - reference (its own law)
//   law            = reference under A's law - reference (its own law)
//   implementation = A - reference under A's law
// so total = law + implementation. Runs are paired by
// RunInfo::conditions_sha256; unhealthy runs enter nothing.
#include <map>
#include <string>
#include <vector>

#include "dembench/validation/observables.hpp"

namespace dembench::validation {

struct Effect {
  double value = kNaN;
  double uncertainty = kNaN;  // one standard error, the two runs' combined
  // |value| beyond the 95 % interval of the combined error (1.96 sigma).
  [[nodiscard]] bool significant() const;
};

struct LawDecompositionRow {
  std::string engine;      // A
  std::string law;         // A's own law
  std::string case_name;   // A's run of the condition
  std::string observable;
  Measurement engine_value, reference_value, emulated_value;  // A, reference, reference under A's law
  Effect total, law_effect, implementation;
};

struct LawDecompositionInput {
  std::string reference;                           // the reference engine's name
  std::map<std::string, std::string> own_law;      // engine -> its own law (its first declared)
  std::vector<std::string> observables;            // which to split
};

// Empty when no campaign run has reference_dem under another engine's law.
std::vector<LawDecompositionRow> decompose_laws(const std::vector<Observables>& runs,
                                                const LawDecompositionInput& input);

// A Markdown table, an HTML table and an inline SVG figure of the rows
// (each effect relative to the reference's value, with its 95 % interval).
std::string law_decomposition_markdown(const std::vector<LawDecompositionRow>& rows);
std::string law_decomposition_html(const std::vector<LawDecompositionRow>& rows);
std::string law_decomposition_svg(const std::vector<LawDecompositionRow>& rows);

// The report's section (heading, explanation, figure, table) and its
// Markdown; both empty when there is nothing to split.
struct LawDecompositionSection {
  std::string html, markdown;
  std::size_t rows = 0;
};
LawDecompositionSection law_decomposition_section(const std::vector<Observables>& runs,
                                                  const LawDecompositionInput& input);

}  // namespace dembench::validation
