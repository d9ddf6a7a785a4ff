// TEMPORARY: a placeholder until the planner branch lands with the real
// implementation of paper_rrtstar.hpp; it solves nothing, so the benchmark links
// and reports the faithful baseline as unsolved meanwhile.

#include "soarsim/planner/paper_rrtstar.hpp"

namespace soarsim::planner {

PaperRrtStarResult paper_rrtstar(const DeconflictionProblem& /*problem*/,
                                 const PaperRrtStarParams& /*params*/) {
  return PaperRrtStarResult{};
}

}  // namespace soarsim::planner
