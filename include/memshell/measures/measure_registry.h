#pragma once
// The measure types a case file may name (`[[measure]] type = ...`), one MeasureKind each
// (measure_kind.h). The list is built in one function, in the order of the case reference;
// a new measure is its file src/measures/<type>_measure.cpp and its line there.

#include <string>
#include <vector>

#include "memshell/measures/measure_kind.h"

namespace memshell::measures {

/// Every measure type, in documentation order; types are unique.
std::vector<MeasureKind> measure_kinds();

/// The kind of `type` in kinds, or nullptr.
const MeasureKind* find_measure_kind(const std::vector<MeasureKind>& kinds, const std::string& type);

}  // namespace memshell::measures
