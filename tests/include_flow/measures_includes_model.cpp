// Must not compile: the case model reads the measures' declarations, which never read it.
#include "memshell/model/measure_section.h"

int include_flow_measures_probe() { return 0; }
