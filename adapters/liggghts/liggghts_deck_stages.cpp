// The stage loop of a shear deck: the pre-shear, then the production, run in
// chunks when an intruder can end it (LIGGGHTS 3.8 has no fix halt).
#include <fmt/format.h>

#include <algorithm>

#include "liggghts_deck.hpp"

namespace dembench::liggghts::deck {
namespace {

// Runs `steps` in chunks of `chunk`, stopping after a chunk in which the
// lowest intruder centre fell below `y_stop`.
std::string chunked_runs(long long steps, long long chunk, double y_stop) {
  const long long nchunks = steps / chunk;
  const long long rest = steps - nchunks * chunk;
  const std::string check =
      fmt::format("if \"${{intruder_ymin}} < {}\" then \"jump SELF production_end\"\n", num(y_stop));
  std::string d = "variable intruder_ymin equal bound(intruders,ymin)\n";
  d += fmt::format("run {}\n", chunk);
  d += check;
  if (nchunks > 1) {
    d += fmt::format("variable chunk loop {}\nlabel production_loop\n", nchunks - 1);
    d += fmt::format("run {} pre no\n", chunk);
    d += check;
    d += "next chunk\njump SELF production_loop\n";
  }
  if (rest > 0) d += fmt::format("run {} pre no\n", rest);
  d += "label production_end\n";
  return d;
}

}  // namespace

std::string shear_stages(const RunPlan& plan, const Deck& deck, bool has_bed, bool has_intruders) {
  std::string d = "# pre-shear: no gravity\n";
  if (plan.preshear_steps > 0) d += fmt::format("run {}\n", plan.preshear_steps);
  const long long prod = plan.production_steps;
  if (prod <= 0) return d;
  // Output covers the production only, as reference_dem's does; steps
  // restart at 0 so frames fall at the same times in every engine.
  d += "# production\nreset_timestep 0\n";
  d += wall_output(deck);
  d += dumps(deck);
  d += production_fixes(plan, has_bed, has_intruders);
  if (!plan.write_output || !has_intruders || !plan.stop_height) return d + fmt::format("run {}\n", prod);
  // The stop is checked once per frame (reference_dem checks every 500
  // steps, YADE at each output).
  const long long every = deck.frame_every > 0 ? deck.frame_every : plan.progress_every;
  return d + chunked_runs(prod, std::clamp(every, 1LL, prod), *plan.stop_height);
}

}  // namespace dembench::liggghts::deck
