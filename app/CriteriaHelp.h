#pragma once
// `coalesce help criteria`: every criterion's parameters and those every run, the observables
// and the flow-group filter take, printed from their declarations (ARCHITECTURE.md §2).

#include <string>

namespace coalesce::app {

std::string criteriaHelpText();

} // namespace coalesce::app
