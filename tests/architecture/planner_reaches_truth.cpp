// Must NOT compile: planner/ sees belief, never the true field. CTest builds this
// with planner/'s include path and expects the truth header to be missing.
#include "soarsim/thermals/truth/field.hpp"

int main() { return 0; }
