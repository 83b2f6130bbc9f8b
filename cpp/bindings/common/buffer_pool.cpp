#include "buffer_pool.hpp"

#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <map>
#include <mutex>
#include <new>

namespace rvc::bindings {
namespace {

class BufferPool {
 public:
  static constexpr std::size_t kMinBytes = std::size_t{1} << 20;    // smaller: numpy's allocator
  static constexpr std::size_t kCapBytes = std::size_t{256} << 20;  // most bytes kept cached
  static constexpr std::size_t kHeader = 64;                        // stores the size; keeps alignment

  static BufferPool& instance() {
    static BufferPool* pool = new BufferPool();  // never destroyed: arrays may outlive static objects
    return *pool;
  }

  void* take(std::size_t bytes) {
    if (bytes < kMinBytes) return nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = free_.lower_bound(bytes);
      if (it != free_.end() && it->first <= bytes + bytes / 4) {
        char* block = it->second.block;
        cached_ -= it->first;
        free_.erase(it);
        return block + kHeader;
      }
    }
    char* block = static_cast<char*>(std::aligned_alloc(kHeader, kHeader + ((bytes + 63) / 64) * 64));
    if (!block) throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(block) = bytes;
    return block + kHeader;
  }

  void give(void* data) {
    char* block = static_cast<char*>(data) - kHeader;
    const std::size_t bytes = *reinterpret_cast<std::size_t*>(block);
    if (bytes > kCapBytes) {  // never cached: keep the others
      std::free(block);
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // Evict the blocks given back longest ago: a loop that evaluates the same sizes again
    // finds its own blocks (evicting the largest first would drop exactly those of a large
    // call whenever smaller blocks are cached beside them).
    while (cached_ + bytes > kCapBytes && !free_.empty()) {
      auto oldest = free_.begin();
      for (auto it = free_.begin(); it != free_.end(); ++it)
        if (it->second.age < oldest->second.age) oldest = it;
      cached_ -= oldest->first;
      std::free(oldest->second.block);
      free_.erase(oldest);
    }
    if (cached_ + bytes > kCapBytes) {
      std::free(block);
      return;
    }
    free_.emplace(bytes, Cached{block, ++clock_});
    cached_ += bytes;
  }

 private:
  struct Cached {
    char* block;
    std::uint64_t age;  // when it was given back
  };
  std::mutex mutex_;
  std::multimap<std::size_t, Cached> free_;
  std::size_t cached_ = 0;
  std::uint64_t clock_ = 0;
};

}  // namespace

void* pool_take(std::size_t bytes) { return BufferPool::instance().take(bytes); }
void pool_give(void* data) { BufferPool::instance().give(data); }

}  // namespace rvc::bindings
