#include "io/help.hpp"

#include <fmt/format.h>

#include "physics/registry.hpp"

namespace rheo {

namespace {
std::string type_name(const OptionSpec& o) {
  switch (o.type) {
    case OptionType::number: return "number";
    case OptionType::integer: return "integer";
    case OptionType::boolean: return "boolean";
    case OptionType::choice: return "word";
    case OptionType::vector: return "vector";
    case OptionType::materials: return o.list_size ? fmt::format("list of {} words", o.list_size) : "list of words";
    case OptionType::auto_or_number: return "number or `auto`";
    case OptionType::table: return "list of maps";
  }
  return "";
}

std::string unit_text(const OptionSpec& o) {
  if (!o.unit.empty()) return o.unit;
  return o.type == OptionType::number ? "dimensionless" : "";
}

std::string default_text(const OptionSpec& o) {
  if (!o.default_doc.empty()) return o.default_doc;
  if (o.required) return "required";
  if (o.type == OptionType::boolean || o.type == OptionType::choice) return "`" + o.default_value + "`";
  return o.default_value;
}

std::string allowed_text(const OptionSpec& o) {
  if (!o.range_doc.empty()) return o.range_doc;
  if (o.type == OptionType::choice) {
    std::string s;
    for (const auto& c : o.choices) s += (s.empty() ? "`" : ", `") + c + "`";
    return s;
  }
  const std::string r = o.range_text();
  return r.empty() ? "" : "`" + r + "`";
}

std::string stage_names(unsigned stages) {
  std::string s;
  const std::pair<unsigned, const char*> names[] = {{kPreDrift, "pre-drift"},
                                                    {kPostDrift, "post-drift"},
                                                    {kPreForce, "pre-force"},
                                                    {kForce, "force"},
                                                    {kDensityRate, "density rate in the kicks"}};
  for (const auto& [bit, name] : names)
    if (stages & bit) s += (s.empty() ? "" : ", ") + std::string(name);
  return s.empty() ? "none of its own" : s;
}

std::string field_list(const std::vector<Field>& fields) {
  std::string s;
  for (Field f : fields) s += (s.empty() ? "" : ", ") + std::string(field_name(f));
  return s.empty() ? "-" : s;
}

template <class T, class F>
std::string joined(const std::vector<T>& items, F text) {
  std::string s;
  for (const T& x : items) s += (s.empty() ? "" : ", ") + text(x);
  return s.empty() ? "-" : s;
}

void print_option(std::ostream& out, const OptionSpec& o, const std::string& prefix) {
  std::string line = fmt::format("    {}{}: {}", prefix, o.key, type_name(o));
  if (!unit_text(o).empty()) line += " [" + unit_text(o) + "]";
  line += ", default " + default_text(o);
  if (!allowed_text(o).empty()) line += ", allowed " + allowed_text(o);
  out << line << "\n";
  if (!o.doc.empty()) out << "        " << o.doc << "\n";
  for (const OptionSpec& c : o.row) print_option(out, c, prefix + o.key + "[q].");
}

void print_spec(std::ostream& out, const EffectSpec& s) {
  out << s.name << ": " << s.summary << "\n";
  if (s.internal) out << "  created when " << s.created_when << "\n";
  if (!s.internal) {
    if (s.options.empty()) out << "  options: none\n";
    else out << "  options:\n";
    for (const OptionSpec& o : s.options) print_option(out, o, "");
  }
  out << "  stages: " << stage_names(s.stages) << "\n";
  out << "  allocates: " << field_list(s.allocates) << "\n";
  out << "  reads from neighbours: " << field_list(s.reads_from_neighbours) << "\n";
  out << "  time-step bounds: " << joined(s.dt_bounds, [](const std::string& b) { return b; }) << "\n";
  out << "  thermo columns: " << joined(s.columns, [](const Column& c) { return c.name; }) << "\n";
  for (const RuleDoc& r : s.rules) out << "  rule: " << r.condition << " -> " << r.at << ": " << r.message << "\n";
  out << "\n";
}

// A Markdown table row; an empty cell is written "| |".
std::string row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const std::string& c : cells) s += c.empty() ? " |" : " " + c + " |";
  return s + "\n";
}

void option_rows(std::ostream& out, const OptionSpec& o, const std::string& prefix) {
  out << row({"", "`" + prefix + o.key + "`", type_name(o), unit_text(o), default_text(o), allowed_text(o), o.doc});
  for (const OptionSpec& c : o.row) option_rows(out, c, prefix + o.key + "[q].");
}
}  // namespace

bool print_effects(std::ostream& out, const std::string& name) {
  bool found = false;
  for (const EffectSpec& s : effect_specs())
    if (name.empty() ? !s.internal : s.name == name) {
      print_spec(out, s);
      found = true;
    }
  if (!name.empty()) return found;
  out << "Passes the solver creates from the effects above (never listed in a scene):\n\n";
  for (const EffectSpec& s : effect_specs())
    if (s.internal) print_spec(out, s);
  out << "Core fields (x, v, a, m, id, material, phase, motion) always exist and are always in the halo.\n"
         "Effects run in the order above within each stage (MODEL.md section 10).\n";
  return true;
}

void print_effect_table(std::ostream& out, const std::string& table) {
  if (table == "options") {
    out << "| effect | key | type | dimension | default | allowed | meaning |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const EffectSpec& s : effect_specs()) {
      if (s.internal) continue;
      out << row({"`" + s.name + "`", "", "", "", "", "", s.summary});
      for (const OptionSpec& o : s.options) option_rows(out, o, "");
    }
    return;
  }
  out << "| condition | reported at | message |\n"
         "|---|---|---|\n";
  for (const EffectSpec& s : effect_specs())
    for (const RuleDoc& r : s.rules) out << row({r.condition, r.at, r.message});
}

}  // namespace rheo
