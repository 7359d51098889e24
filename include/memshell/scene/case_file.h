#pragma once
// The scene's names for reading a case (model/case_file.h, model/overrides.h).

#include "memshell/model/case_file.h"
#include "memshell/model/overrides.h"
#include "memshell/scene/case.h"

namespace memshell::scene {

using model::LoadedCase;
using model::Override;
using model::case_at_step;
using model::find_key_path;
using model::load_case;
using model::load_case_from_string;
using model::load_magnitude;
using model::parse_case;
using model::set_key_path;
using model::split_key_path;

}  // namespace memshell::scene
