// Large numpy output arrays from a small cache of freed blocks, shared by every binding.
#pragma once

#include <pybind11/numpy.h>

#include <cstddef>
#include <vector>

namespace rvc::bindings {

// A fresh block costs the kernel's page zeroing on first touch (about 4 ms for 24 MB), often
// more than the work that fills it; blocks returned by arrays that died are reused instead.
// Blocks below 1 MiB come from numpy's allocator.
void* pool_take(std::size_t bytes);  // nullptr below the pooling size
void pool_give(void* data);

// A C-contiguous numpy array of `shape` whose data lives in a pooled block (uninitialised).
template <typename T>
pybind11::array_t<T> pooled_array(const std::vector<pybind11::ssize_t>& shape) {
  std::size_t count = 1;
  for (pybind11::ssize_t d : shape) count *= static_cast<std::size_t>(d);
  T* data = static_cast<T*>(pool_take(count * sizeof(T)));
  if (!data) return pybind11::array_t<T>(shape);
  pybind11::capsule owner(data, [](void* p) { pool_give(p); });
  return pybind11::array_t<T>(shape, data, owner);
}

}  // namespace rvc::bindings
