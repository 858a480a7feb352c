#pragma once
// A checked reader over a YAML map: typed access with defaults, errors with file, line, column
// and key path, unknown and duplicate keys reported with a "did you mean". Every value read
// (defaults included) is copied into an output node, which becomes the resolved scene.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "solver/types.hpp"

namespace rheo {

class ErrorList {
 public:
  explicit ErrorList(std::string file) : file_(std::move(file)) {}
  void add(const YAML::Mark& mark, const std::string& path, const std::string& message);
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> messages_;
};

// Closest candidate by edit distance, or "" when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

class MapReader {
 public:
  // `node` must be a map (or null, treated as empty); `path` is its dotted key path.
  MapReader(ErrorList& errors, const YAML::Node& node, std::string path, YAML::Node out,
            int dim = 3);

  bool has(const std::string& key) const;
  YAML::Node raw(const std::string& key) const;
  YAML::Mark mark(const std::string& key) const;  // the value's position (the map's if absent)
  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const YAML::Node& node() const { return node_; }
  YAML::Node& out() { return out_; }
  ErrorList& errors() { return errors_; }
  int dim() const { return dim_; }

  double number(const std::string& key, double def);
  std::optional<double> number(const std::string& key);  // required: error when absent
  std::optional<double> maybe_number(const std::string& key);
  long long integer(const std::string& key, long long def);
  std::optional<long long> maybe_integer(const std::string& key);
  bool boolean(const std::string& key, bool def);
  std::string text(const std::string& key, const std::string& def);
  std::optional<std::string> text(const std::string& key);  // required
  // One of `choices`; def = "" makes it required.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& def);
  // A list of `dim` numbers.
  std::optional<Vec> vec(const std::string& key, bool required);
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& def);
  // A required list of finite numbers (empty, with an error, when absent or malformed).
  std::vector<double> numbers(const std::string& key);

  // Range checks on a value already read; report at the key.
  void require(bool ok, const std::string& key, const std::string& message);

  // Marks a key as known without reading it (read elsewhere).
  void touch(const std::string& key) { used_.insert(key); }
  // Reports every key not read, with a suggestion from the keys that were.
  void finish(const std::vector<std::string>& extra_known = {});

 private:
  void error(const std::string& key, const std::string& message);

  ErrorList& errors_;
  YAML::Node node_;
  std::string path_;
  YAML::Node out_;
  int dim_;
  std::set<std::string> used_;
  mutable std::vector<std::string> known_;  // every key asked about, for did-you-mean
};

std::string describe(const YAML::Node& n);  // "a list", "'abc'", ... for messages
// YAML text of a node with doubles to 17 digits (they read back as the same numbers): block
// style (resolved scenes, checkpoints), or flow style on one line.
std::string yaml_text(const YAML::Node& n, bool flow = false);
// The text itself when short, else its start and its length: messages stay one screen line.
std::string excerpt(const std::string& text);

}  // namespace rheo
