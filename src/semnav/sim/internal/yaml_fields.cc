#include "semnav/sim/internal/yaml_fields.h"

#include <cmath>

namespace semnav::sim::internal {

void FailAt(const YAML::Node& at, const std::string& file, const std::string& field, const std::string& message) {
  Error error = MakeError(ErrorCode::kParseError, message).WithFile(file).WithField(field);
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (mark.line >= 0) error.line = mark.line + 1;
  throw SemnavError(std::move(error));
}

double NodeDouble(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node.IsScalar()) FailAt(node, file, field, "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    FailAt(node, file, field, "expected a finite number, got '" + node.Scalar() + "'");
  }
  return value;
}

Eigen::VectorXd NodeVector(const YAML::Node& node, int length, const std::string& file, const std::string& field) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != length) {
    FailAt(node, file, field, "expected a list of " + std::to_string(length) + " numbers");
  }
  Eigen::VectorXd v(length);
  for (int i = 0; i < length; ++i) v[i] = NodeDouble(node[i], file, field + "[" + std::to_string(i) + "]");
  return v;
}

std::vector<Eigen::Vector2d> NodePoints(const YAML::Node& node, std::size_t min_points, const std::string& file,
                                        const std::string& field) {
  if (!node.IsSequence() || node.size() < min_points) {
    FailAt(node, file, field, "expected a list of at least " + std::to_string(min_points) + " [x, y] points");
  }
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < node.size(); ++i) {
    points.push_back(NodeVector(node[i], 2, file, field + "[" + std::to_string(i) + "]"));
  }
  return points;
}

YamlFields::YamlFields(const YAML::Node& node, std::string path, std::string file)
    : node_(node), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) FailAt(node_, file_, path_.empty() ? "(top level)" : path_, "expected a mapping of key: value");
}

bool YamlFields::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

void YamlFields::Fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  FailAt(at.IsDefined() ? at : node_, file_, FieldPath(key), message);
}

YAML::Node YamlFields::Required(const std::string& key) {
  used_.insert(key);
  YAML::Node child = node_[key];
  if (!child) Fail(node_, key, "missing required field");
  return child;
}

YAML::Node YamlFields::Optional(const std::string& key) {
  used_.insert(key);
  return node_[key];
}

double YamlFields::Double(const std::string& key, std::optional<double> fallback) {
  YAML::Node child = Optional(key);
  if (!child) {
    if (!fallback) Fail(node_, key, "missing required field");
    return *fallback;
  }
  return NodeDouble(child, file_, FieldPath(key));
}

int YamlFields::Int(const std::string& key, std::optional<int> fallback) {
  YAML::Node child = Optional(key);
  if (!child) {
    if (!fallback) Fail(node_, key, "missing required field");
    return *fallback;
  }
  int value = 0;
  if (!child.IsScalar() || !YAML::convert<int>::decode(child, value)) Fail(child, key, "expected an integer");
  return value;
}

bool YamlFields::Bool(const std::string& key, std::optional<bool> fallback) {
  YAML::Node child = Optional(key);
  if (!child) {
    if (!fallback) Fail(node_, key, "missing required field");
    return *fallback;
  }
  bool value = false;
  if (!child.IsScalar() || !YAML::convert<bool>::decode(child, value)) Fail(child, key, "expected true or false");
  return value;
}

std::string YamlFields::String(const std::string& key, std::optional<std::string> fallback) {
  YAML::Node child = Optional(key);
  if (!child) {
    if (!fallback) Fail(node_, key, "missing required field");
    return *fallback;
  }
  if (!child.IsScalar()) Fail(child, key, "expected a string");
  return child.Scalar();
}

Eigen::VectorXd YamlFields::Vector(const std::string& key, int length, std::optional<Eigen::VectorXd> fallback) {
  YAML::Node child = Optional(key);
  if (!child) {
    if (!fallback) Fail(node_, key, "missing required field");
    return *fallback;
  }
  return NodeVector(child, length, file_, FieldPath(key));
}

void YamlFields::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!used_.count(key)) FailAt(entry.first, file_, FieldPath(key), "unknown key");
  }
}

}  // namespace semnav::sim::internal
