// The law / implementation decomposition on runs built with a known answer:
// each effect is the difference it names, with the two runs' errors
// combined, and runs are paired by their conditions, not their names.
#include <gtest/gtest.h>

#include <cmath>

#include "dembench/validation/law_decomposition.hpp"

namespace dembench::validation {
namespace {

Observables run(const std::string& engine, const std::string& law, const std::string& conditions, double v_s,
                double u) {
  Observables o;
  o.run.engine = engine;
  o.run.contact_law = law;
  o.run.conditions_sha256 = conditions;
  o.run.case_name = engine + "-" + conditions;
  o.run.top_velocity = 0.5;
  o.health.judged = true;
  o.health.healthy = true;
  Measurement m;
  m.value = v_s;
  m.uncertainty = u;
  o.values["v_s"] = m;
  return o;
}

LawDecompositionInput input() {
  return {"reference", {{"reference", "liggghts"}, {"yade", "yade"}, {"liggghts", "liggghts"}}, {"v_s", "phi"}};
}

TEST(LawDecomposition, SplitsTheDifferenceIntoLawAndImplementation) {
  const std::vector<Observables> runs{run("reference", "", "c1", 1.0, 0.03), run("reference", "yade", "c1", 1.5, 0.04),
                                      run("yade", "", "c1", 1.6, 0.0), run("liggghts", "", "c1", 1.01, 0.01)};
  const auto rows = decompose_laws(runs, input());
  ASSERT_EQ(rows.size(), 1u);  // LIGGGHTS runs reference's own law: nothing to split
  const auto& r = rows[0];
  EXPECT_EQ(r.engine, "yade");
  EXPECT_EQ(r.observable, "v_s");
  EXPECT_NEAR(r.total.value, 0.6, 1e-12);
  EXPECT_NEAR(r.law_effect.value, 0.5, 1e-12);
  EXPECT_NEAR(r.implementation.value, 0.1, 1e-12);
  EXPECT_NEAR(r.total.value, r.law_effect.value + r.implementation.value, 1e-12);
  EXPECT_NEAR(r.law_effect.uncertainty, 0.05, 1e-12);
  EXPECT_NEAR(r.implementation.uncertainty, 0.04, 1e-12);
  EXPECT_TRUE(r.law_effect.significant());       // 0.5 against 1.96 x 0.05
  EXPECT_TRUE(r.implementation.significant());   // 0.1 against 1.96 x 0.04 = 0.078
  const Effect noise{0.07, 0.04};
  EXPECT_FALSE(noise.significant());
}

TEST(LawDecomposition, PairsByConditionsAndLeavesOutUnhealthyRuns) {
  std::vector<Observables> runs{run("reference", "", "c1", 1.0, 0.1), run("reference", "yade", "c2", 1.5, 0.1),
                                run("yade", "", "c1", 1.6, 0.1)};
  EXPECT_TRUE(decompose_laws(runs, input()).empty());  // no emulated run of condition c1
  runs.push_back(run("reference", "yade", "c1", 1.4, 0.1));
  EXPECT_EQ(decompose_laws(runs, input()).size(), 1u);
  runs.back().health.healthy = false;
  EXPECT_TRUE(decompose_laws(runs, input()).empty());
}

TEST(LawDecomposition, TablesAndFigureShowEveryRow) {
  const std::vector<Observables> runs{run("reference", "", "c1", 1.0, 0.03), run("reference", "yade", "c1", 1.5, 0.04),
                                      run("yade", "", "c1", 1.6, 0.0)};
  const auto rows = decompose_laws(runs, input());
  const std::string md = law_decomposition_markdown(rows);
  EXPECT_NE(md.find("| yade | yade-c1 (U = 0.5 m/s) | v_s | +0.6"), std::string::npos) << md;
  EXPECT_NE(law_decomposition_html(rows).find("<td>v_s</td>"), std::string::npos);
  const std::string svg = law_decomposition_svg(rows);
  EXPECT_NE(svg.find("<circle"), std::string::npos);
  EXPECT_NE(svg.find("<rect"), std::string::npos);
}

}  // namespace
}  // namespace dembench::validation
