// Must not compile: physics is below assembly, so the assembly headers (here a header-only
// one) are not on physics's include path.
#include "memshell/assembly/state.h"

int include_flow_upward_probe() { return 0; }
