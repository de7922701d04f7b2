#include "csf/blackboard.hpp"

#include <fmt/format.h>

#include <utility>

namespace csf {

Blackboard::Blackboard(Blackboard&& other) noexcept
    : slots_(std::move(other.slots_)), cycle_(other.cycle_) {
  other.slots_.clear();
}

Blackboard& Blackboard::operator=(Blackboard&& other) noexcept {
  if (this != &other) {
    clear();
    slots_ = std::move(other.slots_);
    cycle_ = other.cycle_;
    other.slots_.clear();
  }
  return *this;
}

Blackboard::~Blackboard() {
  clear();
}

void Blackboard::clear() {
  for (auto& slot : slots_) {
    if (slot.value != nullptr) slot.ops->destroy(slot.value);
  }
  slots_.clear();
}

void Blackboard::ensure(const RepresentationRef& rep) {
  if (rep.id >= slots_.size()) slots_.resize(rep.id + 1);
  Slot& slot = slots_[rep.id];
  if (slot.value == nullptr) {
    slot.value = rep.ops->create();
    slot.ops = rep.ops;
  }
}

void* Blackboard::get(RepresentationId id) {
  if (!has(id)) {
    throw Error(ErrorCode::access_violation,
                fmt::format("the blackboard holds no '{}'", representation_name(id)));
  }
  return slots_[id].value;
}

const void* Blackboard::get(RepresentationId id) const {
  return const_cast<Blackboard*>(this)->get(id);
}

}  // namespace csf
