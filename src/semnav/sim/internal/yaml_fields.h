#pragma once

// Strict reading of a YAML mapping (Cartographer's "every key used exactly once" habit): each getter
// marks its key as used, Finish() reports the first key nobody asked for. Every error names the file,
// the 1-based line (yaml-cpp node marks) and the field path ("objects[3].size").

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>

#include "semnav/core/error.h"

namespace semnav::sim::internal {

class YamlFields {
 public:
  // Throws SemnavError when `node` is not a mapping.
  YamlFields(const YAML::Node& node, std::string path, std::string file);

  bool Has(const std::string& key) const;
  // The child node; throws when missing.
  YAML::Node Required(const std::string& key);
  // The child node or an undefined node when missing.
  YAML::Node Optional(const std::string& key);

  double Double(const std::string& key, std::optional<double> fallback = std::nullopt);
  int Int(const std::string& key, std::optional<int> fallback = std::nullopt);
  bool Bool(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string String(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // A fixed-length list of numbers ([x, y] or [x, y, z]).
  Eigen::VectorXd Vector(const std::string& key, int length, std::optional<Eigen::VectorXd> fallback = std::nullopt);

  // Throws for the first key that no getter consumed.
  void Finish() const;

  std::string FieldPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key, const std::string& message) const;

 private:
  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::set<std::string> used_;
};

// Free helpers for nodes that are not map fields (list elements).
[[noreturn]] void FailAt(const YAML::Node& at, const std::string& file, const std::string& field,
                         const std::string& message);
double NodeDouble(const YAML::Node& node, const std::string& file, const std::string& field);
Eigen::VectorXd NodeVector(const YAML::Node& node, int length, const std::string& file, const std::string& field);
// A list of [x, y] points with at least `min_points` entries.
std::vector<Eigen::Vector2d> NodePoints(const YAML::Node& node, std::size_t min_points, const std::string& file,
                                        const std::string& field);

}  // namespace semnav::sim::internal
