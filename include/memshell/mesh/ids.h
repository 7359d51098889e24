#pragma once
// Typed element handles: a face index
// passed where a vertex index is expected does not compile.

#include <cstdint>
#include <functional>
#include <ostream>

namespace memshell::mesh {

template <class Tag>
struct Id {
  std::int32_t value = -1;
  constexpr Id() = default;
  constexpr explicit Id(std::int32_t v) : value(v) {}
  constexpr bool valid() const { return value >= 0; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
  friend constexpr bool operator!=(Id a, Id b) { return a.value != b.value; }
  friend constexpr bool operator<(Id a, Id b) { return a.value < b.value; }
  friend std::ostream& operator<<(std::ostream& os, Id id) { return os << id.value; }
};

struct VertexTag {};
struct FaceTag {};
struct EdgeTag {};
struct HalfedgeTag {};
using VertexId = Id<VertexTag>;
using FaceId = Id<FaceTag>;
using EdgeId = Id<EdgeTag>;
using HalfedgeId = Id<HalfedgeTag>;

}  // namespace memshell::mesh

template <class Tag>
struct std::hash<memshell::mesh::Id<Tag>> {
  std::size_t operator()(memshell::mesh::Id<Tag> id) const noexcept {
    return std::hash<std::int32_t>{}(id.value);
  }
};
