#pragma once
// A small arithmetic expression in x, y, z (and t), for initial velocity fields:
// numbers, pi, + - * / ^, parentheses, and sin cos tan exp log sqrt abs tanh.
#include <memory>
#include <string>

namespace rheo {

class Expression {
 public:
  struct Node;
  static constexpr std::size_t kMaxLength = 1000;  // characters
  static Expression parse(const std::string& text);  // throws std::invalid_argument
  double operator()(double x, double y, double z, double t = 0.0) const;

 private:
  std::shared_ptr<const Node> root_;
};

}  // namespace rheo
