#include "io/reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace rheo {

void ErrorList::add(const YAML::Mark& mark, const std::string& path, const std::string& message) {
  std::ostringstream os;
  os << file_;
  // Nodes made by --set overrides or defaults have no position in the file.
  if (!mark.is_null()) os << ":" << mark.line + 1 << ":" << mark.column + 1;
  os << ": error: ";
  if (!path.empty()) os << path << ": ";
  os << message;
  messages_.push_back(os.str());
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      prev.swap(cur);
    }
    return prev[b.size()];
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) { best_d = d; best = c; }
  }
  // Else a candidate that the word begins (wendland for wendland_c4), when only one does.
  if (best.empty() && word.size() >= 3) {
    std::set<std::string> begun;
    for (const auto& c : candidates)
      if (c.size() > word.size() && c.compare(0, word.size(), word) == 0) begun.insert(c);
    if (begun.size() == 1) best = *begun.begin();
  }
  return best;
}

std::string excerpt(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "'" + excerpt(n.Scalar()) + "'";
}

MapReader::MapReader(ErrorList& errors, const YAML::Node& node, std::string path, YAML::Node out,
                     int dim)
    : errors_(errors), node_(node), path_(std::move(path)), out_(out), dim_(dim) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    errors_.add(node_.Mark(), path_, "expected a map of keys, got " + describe(node_));
    node_ = YAML::Node(YAML::NodeType::Map);
    return;
  }
  if (!node_.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    auto it = first_line.find(key);
    if (it != first_line.end())
      errors_.add(kv.first.Mark(), this->path(key),
                  "duplicate key (first given on line " + std::to_string(it->second) + ")");
    else
      first_line[key] = kv.first.Mark().line + 1;
  }
}

bool MapReader::has(const std::string& key) const {
  known_.push_back(key);
  if (!node_.IsMap()) return false;
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return true;
  return false;
}

YAML::Node MapReader::raw(const std::string& key) const {
  if (!node_.IsMap()) return YAML::Node();
  for (const auto& kv : node_)
    if (kv.first.Scalar() == key) return kv.second;
  return YAML::Node();
}

YAML::Mark MapReader::mark(const std::string& key) const {
  const YAML::Node v = raw(key);
  if (v.IsDefined()) {
    const YAML::Mark m = v.Mark();
    if (m.line >= 0) return m;
    for (const auto& kv : node_)
      if (kv.first.Scalar() == key) return kv.first.Mark();
  }
  return node_.Mark();
}

void MapReader::error(const std::string& key, const std::string& message) {
  errors_.add(mark(key), path(key), message);
}

void MapReader::require(bool ok, const std::string& key, const std::string& message) {
  if (!ok) error(key, message);
}

std::optional<double> MapReader::maybe_number(const std::string& key) {
  known_.push_back(key);
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  const YAML::Node v = raw(key);
  double x = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, x)) {
    error(key, "expected a number, got " + describe(v));
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    error(key, "expected a finite number, got " + describe(v));
    return std::nullopt;
  }
  out_[key] = x;
  return x;
}

double MapReader::number(const std::string& key, double def) {
  auto v = maybe_number(key);
  if (!v) {
    if (!has(key)) out_[key] = def;
    return def;
  }
  return *v;
}

std::optional<double> MapReader::number(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    error(key, "missing required key (a number)");
    return std::nullopt;
  }
  return maybe_number(key);
}

std::optional<long long> MapReader::maybe_integer(const std::string& key) {
  known_.push_back(key);
  if (!has(key)) return std::nullopt;
  used_.insert(key);
  const YAML::Node v = raw(key);
  long long x = 0;
  if (!v.IsScalar() || !YAML::convert<long long>::decode(v, x)) {
    error(key, "expected an integer, got " + describe(v));
    return std::nullopt;
  }
  out_[key] = x;
  return x;
}

long long MapReader::integer(const std::string& key, long long def) {
  auto v = maybe_integer(key);
  if (!v) {
    if (!has(key)) out_[key] = def;
    return def;
  }
  return *v;
}

bool MapReader::boolean(const std::string& key, bool def) {
  known_.push_back(key);
  if (!has(key)) {
    out_[key] = def;
    return def;
  }
  used_.insert(key);
  const YAML::Node v = raw(key);
  bool x = def;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, x)) {
    error(key, "expected true or false, got " + describe(v));
    return def;
  }
  out_[key] = x;
  return x;
}

std::string MapReader::text(const std::string& key, const std::string& def) {
  known_.push_back(key);
  if (!has(key)) {
    out_[key] = def;
    return def;
  }
  used_.insert(key);
  const YAML::Node v = raw(key);
  if (!v.IsScalar()) {
    error(key, "expected a word, got " + describe(v));
    return def;
  }
  out_[key] = v.Scalar();
  return v.Scalar();
}

std::optional<std::string> MapReader::text(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    error(key, "missing required key");
    return std::nullopt;
  }
  return text(key, std::string());
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices,
                              const std::string& def) {
  if (def.empty() && !has(key)) {
    known_.push_back(key);
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    error(key, "missing required key (one of " + list + ")");
    return "";
  }
  const std::string v = text(key, def);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    std::string msg = "expected one of " + list + ", got '" + excerpt(v) + "'";
    const std::string near = did_you_mean(v, choices);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    error(key, msg);
    return "";
  }
  return v;
}

std::optional<Vec> MapReader::vec(const std::string& key, bool required) {
  known_.push_back(key);
  if (!has(key)) {
    if (required)
      error(key, "missing required key (a list of " + std::to_string(dim_) + " numbers)");
    return std::nullopt;
  }
  used_.insert(key);
  const YAML::Node v = raw(key);
  const std::string expect = "expected a list of " + std::to_string(dim_) + " numbers";
  if (!v.IsSequence() || static_cast<int>(v.size()) != dim_) {
    error(key, expect + ", got " + describe(v) +
                   (v.IsSequence() ? " of " + std::to_string(v.size()) : std::string()));
    return std::nullopt;
  }
  Vec out = Vec::Zero();
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int a = 0; a < dim_; ++a) {
    double x = 0.0;
    if (!v[a].IsScalar() || !YAML::convert<double>::decode(v[a], x) || !std::isfinite(x)) {
      errors_.add(v[a].Mark(), path(key) + "[" + std::to_string(a) + "]",
                  std::string(std::isfinite(x) ? "expected a number" : "expected a finite number") +
                      ", got " + describe(v[a]));
      return std::nullopt;
    }
    out[a] = x;
    seq.push_back(x);
  }
  seq.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = seq;
  return out;
}

std::vector<double> MapReader::numbers(const std::string& key) {
  known_.push_back(key);
  std::vector<double> result;
  if (!has(key)) {
    error(key, "required: a list of numbers");
    return result;
  }
  used_.insert(key);
  const YAML::Node v = raw(key);
  if (!v.IsSequence()) {
    error(key, "expected a list of numbers, got " + describe(v));
    return result;
  }
  bool ok = true;
  for (const auto& item : v) {
    double x = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, x) || !std::isfinite(x)) {
      errors_.add(item.Mark(), path(key), "expected a finite number, got " + describe(item));
      ok = false;
      continue;
    }
    result.push_back(x);
  }
  if (!ok) result.clear();
  YAML::Node seq(YAML::NodeType::Sequence);
  for (double x : result) seq.push_back(x);
  seq.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = seq;
  return result;
}

std::vector<std::string> MapReader::strings(const std::string& key,
                                            const std::vector<std::string>& def) {
  known_.push_back(key);
  std::vector<std::string> result = def;
  if (has(key)) {
    used_.insert(key);
    const YAML::Node v = raw(key);
    if (!v.IsSequence()) {
      error(key, "expected a list of words, got " + describe(v));
    } else {
      result.clear();
      for (const auto& item : v) {
        if (!item.IsScalar()) {
          errors_.add(item.Mark(), path(key), "expected a word, got " + describe(item));
          continue;
        }
        result.push_back(item.Scalar());
      }
    }
  }
  YAML::Node seq(YAML::NodeType::Sequence);
  for (const auto& s : result) seq.push_back(s);
  seq.SetStyle(YAML::EmitterStyle::Flow);
  out_[key] = seq;
  return result;
}

void MapReader::finish(const std::vector<std::string>& extra_known) {
  if (!node_.IsMap()) return;
  std::vector<std::string> known = known_;
  known.insert(known.end(), extra_known.begin(), extra_known.end());
  for (const auto& k : used_) known.push_back(k);
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (used_.count(key)) continue;
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string msg = "unknown key";
    const std::string near = did_you_mean(key, known);
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    errors_.add(kv.first.Mark(), path(key), msg);
  }
}

std::string yaml_text(const YAML::Node& n, bool flow) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  if (flow) e << YAML::Flow;
  e << n;
  return e.c_str();
}

}  // namespace rheo
