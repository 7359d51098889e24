// Must not compile: the run driver composes the scene, which never reads it.
#include "memshell/driver/run_case.h"

int include_flow_scene_probe() { return 0; }
