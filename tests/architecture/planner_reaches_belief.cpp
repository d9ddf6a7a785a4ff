// Must compile: the control for planner_reaches_truth.cpp, same set-up, a
// belief-side header.
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/thermals/updraft.hpp"

int main() { return soarsim::thermals::paper_updraft(3.0, 80.0, 0.0) > 0.0 ? 0 : 1; }
