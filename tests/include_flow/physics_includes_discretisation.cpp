// Compiles: physics may include the stages below it (here discretisation, header only).
#include "memshell/discretisation/surface_point.h"

int include_flow_downward_probe() { return 0; }
