#include "csf/component.hpp"

#include <fmt/format.h>

namespace csf {

const char* to_string(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::sensor:
      return "sensor";
    case ComponentKind::filter:
      return "filter";
    case ComponentKind::strategy:
      return "strategy";
    case ComponentKind::other:
      return "other";
    case ComponentKind::skill:
      return "skill";
  }
  return "?";
}

const ParameterSpec* ComponentSpec::find_parameter(std::string_view name) const {
  for (const auto& p : parameters_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

namespace {
constexpr std::uint8_t kRead = 1;
constexpr std::uint8_t kWrite = 2;
}  // namespace

Context::Context(Blackboard& blackboard, const ComponentSpec& spec, TimePoint now, Duration period,
                 std::uint64_t cycle)
    : blackboard_(&blackboard), spec_(&spec), now_(now), period_(period), cycle_(cycle) {
  auto grant = [this](RepresentationId id, std::uint8_t bits) {
    if (id >= access_.size()) access_.resize(id + 1, 0);
    access_[id] |= bits;
  };
  for (const auto& r : spec.required()) grant(r.id, kRead);
  // A provider may read back what it provides (last cycle's value, or what it just wrote).
  for (const auto& r : spec.provided()) grant(r.id, kRead | kWrite);
}

void Context::check_read(RepresentationId id) const {
  if (id >= access_.size() || (access_[id] & kRead) == 0) deny(id, "reads");
}

void Context::check_write(RepresentationId id) const {
  if (id >= access_.size() || (access_[id] & kWrite) == 0) deny(id, "writes");
}

void Context::deny(RepresentationId id, const char* what) const {
  const char* declaration = std::string_view(what) == "reads" ? "requires or provides" : "provides";
  throw Error(ErrorCode::access_violation,
              fmt::format("component '{}' {} '{}', which it does not declare in {}", spec_->name(),
                          what, representation_name(id), declaration));
}

Component::~Component() = default;
void Component::configure(const Parameters&) {}

Skill::~Skill() = default;
void Skill::start(Context&) {}
void Skill::stop(Context&) {}

}  // namespace csf
