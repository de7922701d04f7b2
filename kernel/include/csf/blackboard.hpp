#pragma once
// The blackboard of one player: one instance of each representation the player's components
// require or provide, indexed by RepresentationId. It only stores; who may read and write what is
// enforced by csf::Context.
#include <cstdint>
#include <vector>

#include "csf/error.hpp"
#include "csf/export.hpp"
#include "csf/representation.hpp"

namespace csf {

class CSF_API Blackboard {
 public:
  Blackboard() = default;
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;
  Blackboard(Blackboard&&) noexcept;
  Blackboard& operator=(Blackboard&&) noexcept;
  ~Blackboard();

  /// Makes sure a slot exists (default-constructed value); idempotent.
  void ensure(const RepresentationRef& rep);
  bool has(RepresentationId id) const { return id < slots_.size() && slots_[id].value != nullptr; }

  /// Untyped access; throws csf::Error(access_violation) when the slot does not exist.
  void* get(RepresentationId id);
  const void* get(RepresentationId id) const;

  template <class T>
  T& get() {
    return *static_cast<T*>(get(representation_id<T>()));
  }
  template <class T>
  const T& get() const {
    return *static_cast<const T*>(get(representation_id<T>()));
  }
  /// Creates the slot if needed and assigns the value (for hosts and the test kit).
  template <class T>
  T& put(const T& value) {
    const auto ref = RepresentationRef::of<T>();
    ensure(ref);
    T& slot = *static_cast<T*>(get(ref.id));
    slot = value;
    mark_written(ref.id);
    return slot;
  }

  /// Write stamps: the cycle in which a representation was last written successfully.
  void mark_written(RepresentationId id) { slots_[id].written_cycle = cycle_; }
  /// Forgets that a representation was written this cycle (its writer failed).
  void clear_stamp(RepresentationId id) {
    if (id < slots_.size()) slots_[id].written_cycle = static_cast<std::uint64_t>(-1);
  }
  bool written_this_cycle(RepresentationId id) const {
    return has(id) && slots_[id].written_cycle == cycle_;
  }
  /// Starts a new cycle: stamps from earlier cycles no longer count as "written this cycle".
  void begin_cycle(std::uint64_t cycle) { cycle_ = cycle; }
  std::uint64_t cycle() const { return cycle_; }

 private:
  struct Slot {
    void* value = nullptr;
    const RepresentationOps* ops = nullptr;
    std::uint64_t written_cycle = static_cast<std::uint64_t>(-1);
  };
  void clear();
  std::vector<Slot> slots_;
  std::uint64_t cycle_ = 0;
};

}  // namespace csf
