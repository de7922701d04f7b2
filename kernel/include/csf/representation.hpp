#pragma once
// Representations: plain structs exchanged through the blackboard, identified by a registered
// name so that identity survives dlopen (a plugin and the kernel may each have their own copy of
// a type's template instantiations, but they agree on the name).
//
//   struct BallPercept { ... };
//   CSF_REPRESENTATION(csf::model::BallPercept, "csf.model.BallPercept");
//
// representation_id<T>() maps the name to a small dense integer (the blackboard index); the
// kernel's registry checks that every DSO registering a name agrees on its size and alignment.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "csf/export.hpp"

namespace csf {

/// Dense index of a registered representation; valid for the life of the process.
using RepresentationId = std::uint32_t;

/// Specialised by CSF_REPRESENTATION; an unspecialised use fails to compile with a clear note.
template <class T>
struct RepresentationTraits;

/// How the blackboard creates, copies and destroys a value it knows only by id. The functions
/// live in the DSO that registered them; the player keeps that DSO loaded while it uses them.
struct RepresentationOps {
  void* (*create)();
  void (*destroy)(void*);
  void (*copy)(void* dst, const void* src);
  std::size_t size;
  std::size_t alignment;
};

template <class T>
const RepresentationOps* representation_ops() {
  static_assert(std::is_default_constructible_v<T> && std::is_copy_assignable_v<T>,
                "a representation must be default-constructible and copyable");
  static const RepresentationOps ops{
      []() -> void* { return new T(); }, [](void* p) { delete static_cast<T*>(p); },
      [](void* dst, const void* src) { *static_cast<T*>(dst) = *static_cast<const T*>(src); },
      sizeof(T), alignof(T)};
  return &ops;
}

/// Registers (or finds) a representation by name. Throws csf::Error(representation_mismatch)
/// if the name is already registered with another size or alignment.
CSF_API RepresentationId register_representation(std::string_view name, std::size_t size,
                                                 std::size_t alignment);
/// The registered name of an id ("?" for an unknown id).
CSF_API std::string representation_name(RepresentationId id);
/// The id of a registered name, or -1 cast to RepresentationId if none.
CSF_API RepresentationId find_representation(std::string_view name);
constexpr RepresentationId kNoRepresentation = static_cast<RepresentationId>(-1);

template <class T>
RepresentationId representation_id() {
  static const RepresentationId id =
      register_representation(RepresentationTraits<T>::name, sizeof(T), alignof(T));
  return id;
}

/// A representation as the scheduler and the blackboard see it: id plus how to make one.
struct RepresentationRef {
  RepresentationId id = kNoRepresentation;
  const RepresentationOps* ops = nullptr;

  template <class T>
  static RepresentationRef of() {
    return {representation_id<T>(), representation_ops<T>()};
  }
  friend bool operator==(const RepresentationRef& a, const RepresentationRef& b) {
    return a.id == b.id;
  }
};

}  // namespace csf

#define CSF_REPRESENTATION(Type, Name)             \
  template <>                                      \
  struct csf::RepresentationTraits<Type> {         \
    static constexpr std::string_view name = Name; \
  }
