#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim {

ScenarioError::ScenarioError(const std::string& file, SourceMark mark, const std::string& key,
                             const std::string& message)
    : std::runtime_error((mark.line > 0 ? file + ":" + std::to_string(mark.line) + ":" + std::to_string(mark.column)
                                        : file) +
                         ": " + key + ": " + message),
      file_(file),
      mark_(mark),
      key_(key),
      message_(message) {}

}  // namespace soarsim::sim
