#include "io/expression.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rheo {

struct Expression::Node {
  enum Kind { number, var, neg, add, sub, mul, div, pow, func } kind = number;
  double value = 0.0;
  int var_index = 0;
  double (*fn)(double) = nullptr;
  std::shared_ptr<const Node> a, b;

  double eval(const double* vars) const {
    switch (kind) {
      case number: return value;
      case var: return vars[var_index];
      case neg: return -a->eval(vars);
      case add: return a->eval(vars) + b->eval(vars);
      case sub: return a->eval(vars) - b->eval(vars);
      case mul: return a->eval(vars) * b->eval(vars);
      case div: return a->eval(vars) / b->eval(vars);
      case pow: return std::pow(a->eval(vars), b->eval(vars));
      case func: return fn(a->eval(vars));
    }
    return 0.0;
  }
};

namespace {

using NodePtr = std::shared_ptr<const Expression::Node>;

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  NodePtr parse() {
    NodePtr n = sum();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(what + " at character " + std::to_string(pos_ + 1));
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) { ++pos_; return true; }
    return false;
  }
  static NodePtr make(Expression::Node::Kind k, NodePtr a = nullptr, NodePtr b = nullptr) {
    auto n = std::make_shared<Expression::Node>();
    n->kind = k; n->a = std::move(a); n->b = std::move(b);
    return n;
  }
  NodePtr sum() {
    NodePtr n = product();
    for (;;) {
      if (eat('+')) n = make(Expression::Node::add, n, product());
      else if (eat('-')) n = make(Expression::Node::sub, n, product());
      else return n;
    }
  }
  NodePtr product() {
    NodePtr n = unary();
    for (;;) {
      if (eat('*')) n = make(Expression::Node::mul, n, unary());
      else if (eat('/')) n = make(Expression::Node::div, n, unary());
      else return n;
    }
  }
  NodePtr unary() {
    if (eat('-')) return make(Expression::Node::neg, unary());
    if (eat('+')) return unary();
    return power();
  }
  NodePtr power() {
    NodePtr base = atom();
    if (eat('^')) return make(Expression::Node::pow, base, unary());  // right-associative
    return base;
  }
  NodePtr atom() {
    skip();
    if (pos_ >= s_.size()) fail("unexpected end of expression");
    if (eat('(')) {
      NodePtr n = sum();
      if (!eat(')')) fail("missing ')'");
      return n;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s_.c_str() + pos_, &end);
      const std::size_t used = static_cast<std::size_t>(end - (s_.c_str() + pos_));
      if (used == 0) fail("expected a number");
      if (errno == ERANGE && std::abs(v) > 1.0) fail("number out of range");
      pos_ += used;
      auto n = std::make_shared<Expression::Node>();
      n->value = v;
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      static const std::vector<std::pair<std::string, double (*)(double)>> funcs = {
          {"sin", [](double v) { return std::sin(v); }},   {"cos", [](double v) { return std::cos(v); }},
          {"tan", [](double v) { return std::tan(v); }},   {"exp", [](double v) { return std::exp(v); }},
          {"log", [](double v) { return std::log(v); }},   {"sqrt", [](double v) { return std::sqrt(v); }},
          {"abs", [](double v) { return std::abs(v); }},   {"tanh", [](double v) { return std::tanh(v); }}};
      for (const auto& [fname, fn] : funcs) {
        if (name == fname) {
          if (!eat('(')) fail("expected '(' after " + name);
          NodePtr arg = sum();
          if (!eat(')')) fail("missing ')'");
          auto n = std::make_shared<Expression::Node>();
          n->kind = Expression::Node::func; n->fn = fn; n->a = arg;
          return n;
        }
      }
      auto n = std::make_shared<Expression::Node>();
      if (name == "pi") { n->value = M_PI; return n; }
      n->kind = Expression::Node::var;
      if (name == "x") n->var_index = 0;
      else if (name == "y") n->var_index = 1;
      else if (name == "z") n->var_index = 2;
      else if (name == "t") n->var_index = 3;
      else fail("unknown name '" + name + "' (variables are x, y, z, t)");
      return n;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

Expression Expression::parse(const std::string& text) {
  // The parser, the evaluation and the tree's destruction recurse once per nesting level or
  // operator; a bounded length bounds that depth far below the stack's limit.
  if (text.size() > kMaxLength)
    throw std::invalid_argument("longer than " + std::to_string(kMaxLength) + " characters");
  Expression e;
  Parser p(text);
  e.root_ = p.parse();
  return e;
}

double Expression::operator()(double x, double y, double z, double t) const {
  const double vars[4] = {x, y, z, t};
  return root_->eval(vars);
}

}  // namespace rheo
