// Must not compile: the case model is read by the scene and never reads it.
#include "memshell/scene/case.h"

int include_flow_model_probe() { return 0; }
