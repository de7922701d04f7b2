#include "csf/representation.hpp"

#include <fmt/format.h>

#include <mutex>
#include <unordered_map>
#include <vector>

#include "csf/error.hpp"

namespace csf {
namespace {

struct Entry {
  std::string name;
  std::size_t size;
  std::size_t alignment;
};

// One registry per process: it lives in the kernel library, which every plugin links.
struct Registry {
  std::mutex mutex;
  std::vector<Entry> entries;
  std::unordered_map<std::string, RepresentationId> by_name;
};

Registry& registry() {
  static Registry instance;
  return instance;
}

}  // namespace

RepresentationId register_representation(std::string_view name, std::size_t size,
                                         std::size_t alignment) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const std::string key(name);
  if (auto it = r.by_name.find(key); it != r.by_name.end()) {
    const Entry& e = r.entries[it->second];
    if (e.size != size || e.alignment != alignment) {
      throw Error(ErrorCode::representation_mismatch,
                  fmt::format("representation '{}' registered twice with different layouts "
                              "(size {} align {} vs size {} align {}); a plugin was built "
                              "against other headers",
                              key, e.size, e.alignment, size, alignment));
    }
    return it->second;
  }
  const auto id = static_cast<RepresentationId>(r.entries.size());
  r.entries.push_back({key, size, alignment});
  r.by_name.emplace(key, id);
  return id;
}

std::string representation_name(RepresentationId id) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  return id < r.entries.size() ? r.entries[id].name : std::string("?");
}

RepresentationId find_representation(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.by_name.find(std::string(name));
  return it == r.by_name.end() ? kNoRepresentation : it->second;
}

}  // namespace csf
