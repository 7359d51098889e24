#pragma once
// Per-element containers indexed by typed ids (after geometry-central's
// VertexData/FaceData). Sized once from the element count; indexing with the wrong kind
// of id does not compile.

#include <vector>

#include "memshell/core/error.h"
#include "memshell/mesh/ids.h"

namespace memshell::mesh {

template <class IdT, class T>
class ElementData {
 public:
  ElementData() = default;
  explicit ElementData(std::size_t count, const T& init = T()) : data_(count, init) {}
  T& operator[](IdT id) {
    MEMSHELL_ASSERT(id.valid() && id.index() < data_.size(), "id " << id.value << " out of range");
    return data_[id.index()];
  }
  const T& operator[](IdT id) const {
    MEMSHELL_ASSERT(id.valid() && id.index() < data_.size(), "id " << id.value << " out of range");
    return data_[id.index()];
  }
  std::size_t size() const { return data_.size(); }
  auto begin() { return data_.begin(); }
  auto end() { return data_.end(); }
  auto begin() const { return data_.begin(); }
  auto end() const { return data_.end(); }
  const std::vector<T>& raw() const { return data_; }
  std::vector<T>& raw() { return data_; }

 private:
  std::vector<T> data_;
};

template <class T>
using VertexData = ElementData<VertexId, T>;
template <class T>
using FaceData = ElementData<FaceId, T>;
template <class T>
using EdgeData = ElementData<EdgeId, T>;

}  // namespace memshell::mesh
