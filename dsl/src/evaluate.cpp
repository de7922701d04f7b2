// Derived propositions: a tiny stack machine over features and earlier propositions. Runs once
// per decision for every derived proposition, so it uses a fixed stack and never allocates.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "csf/dsl/engine.hpp"

namespace csf::dsl {

namespace {

double ramp_up(double x, double lo, double hi) {
  if (hi == lo) return x >= hi ? 1.0 : 0.0;  // a degenerate ramp is a step
  return std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
}

double triangle(double x, double a, double b, double c) {
  if (x == b) return 1.0;  // first, so a == b or b == c still peaks at b
  if (x <= a || x >= c) return 0.0;
  return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

double trapezoid(double x, double a, double b, double c, double d) {
  if (b <= x && x <= c) return 1.0;
  if (x <= a || x >= d) return 0.0;
  return x < b ? (x - a) / (b - a) : (d - x) / (d - c);
}

// Programs come from the compiler, but a bad one must fail loudly rather than read garbage.
[[noreturn]] void bad_program(const Proposition& p, const char* why) {
  throw std::invalid_argument("derived proposition '" + p.name + "': " + why);
}

// How many operands each opcode pops (it then pushes one result).
int arity(OpCode op) {
  switch (op) {
    case OpCode::constant:
    case OpCode::feature:
    case OpCode::proposition:
      return 0;
    case OpCode::negate:
    case OpCode::absolute:
      return 1;
    case OpCode::ramp_up:
    case OpCode::ramp_down:
    case OpCode::clamp:
      return 3;
    case OpCode::triangle:
      return 4;
    case OpCode::trapezoid:
      return 5;
    default:
      return 2;
  }
}

double run(const Proposition& p, std::span<const double> truth, std::span<const double> features) {
  constexpr std::size_t kStackSize = 32;
  std::array<double, kStackSize> stack{};
  std::size_t top = 0;  // number of values on the stack
  for (const Instruction& in : p.program) {
    const auto n = static_cast<std::size_t>(arity(in.op));
    if (top < n) bad_program(p, "stack underflow");
    if (n == 0 && top == kStackSize) bad_program(p, "stack overflow");
    top -= n;
    const double* x = stack.data() + top;  // the operands, in push order
    double result = 0.0;
    switch (in.op) {
      case OpCode::constant:
        result = in.value;
        break;
      case OpCode::feature:
        if (in.operand >= features.size()) bad_program(p, "feature index out of range");
        result = features[in.operand];
        break;
      case OpCode::proposition:
        if (in.operand >= truth.size()) bad_program(p, "proposition index out of range");
        result = truth[in.operand];
        break;
      case OpCode::negate:
        result = 1.0 - x[0];
        break;
      case OpCode::product:
        result = x[0] * x[1];
        break;
      case OpCode::sum:
        result = x[0] + x[1] - x[0] * x[1];
        break;
      case OpCode::less:
        result = x[0] < x[1] ? 1.0 : 0.0;
        break;
      case OpCode::less_equal:
        result = x[0] <= x[1] ? 1.0 : 0.0;
        break;
      case OpCode::greater:
        result = x[0] > x[1] ? 1.0 : 0.0;
        break;
      case OpCode::greater_equal:
        result = x[0] >= x[1] ? 1.0 : 0.0;
        break;
      case OpCode::ramp_up:
        result = ramp_up(x[0], x[1], x[2]);
        break;
      case OpCode::ramp_down:
        result = 1.0 - ramp_up(x[0], x[1], x[2]);
        break;
      case OpCode::triangle:
        result = triangle(x[0], x[1], x[2], x[3]);
        break;
      case OpCode::trapezoid:
        result = trapezoid(x[0], x[1], x[2], x[3], x[4]);
        break;
      case OpCode::minimum:
        result = std::min(x[0], x[1]);
        break;
      case OpCode::maximum:
        result = std::max(x[0], x[1]);
        break;
      case OpCode::absolute:
        result = std::abs(x[0]);
        break;
      // Not std::clamp: lo > hi must not be undefined behavior.
      case OpCode::clamp:
        result = std::min(std::max(x[0], x[1]), x[2]);
        break;
    }
    stack[top++] = result;
  }
  if (top != 1) bad_program(p, "program does not leave exactly one value");
  return stack[0];
}

}  // namespace

void evaluate_propositions(const Network& network, std::span<double> truth,
                           std::span<const double> features) {
  for (Index i : network.evaluation_order) {
    if (i >= truth.size() || i >= network.propositions.size()) {
      throw std::invalid_argument("evaluate_propositions: proposition index out of range");
    }
    const double v = run(network.propositions[i], truth, features);
    // NaN (e.g. a feature the world model does not know) reads as false, not as poison for the
    // whole network.
    truth[i] = std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0);
  }
}

}  // namespace csf::dsl
