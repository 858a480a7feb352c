#pragma once
// `rheo help effects`: every effect with its options, defaults, units, fields and rules, printed
// from the declarations (physics/registry.hpp). The Markdown tables are those of configs/README.md
// (tests/code/effect_docs.py keeps the two equal).
#include <ostream>
#include <string>

namespace rheo {

// Every listed effect (or only `name`), then the passes the registry creates; false when `name`
// is not an effect.
bool print_effects(std::ostream& out, const std::string& name = "");
// table: "options" (the scene reference's effect table) or "rules" (its rules between effects).
void print_effect_table(std::ostream& out, const std::string& table);

}  // namespace rheo
