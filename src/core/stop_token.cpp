#include "memshell/core/stop_token.h"

#include <string>

namespace memshell {

Interrupted::Interrupted(int reason)
    : Error("interrupted (stop requested, code " + std::to_string(reason) + ")"), reason_(reason) {}

}  // namespace memshell
