#include "solver/kernels/sky_view_cache.hpp"

#include <algorithm>
#include <bit>

namespace imrad {

std::size_t SkyViewCache::KeyHash::operator()(const Key& key) const {
  // FNV-1a over the coordinates' bits (+0 and −0 never both occur: points come from one mesh
  // builder's arithmetic).
  std::uint64_t h = 1469598103934665603ULL;
  const double values[6] = {key.point.x(),  key.point.y(),  key.point.z(),
                            key.normal.x(), key.normal.y(), key.normal.z()};
  for (double v : values) {
    h ^= std::bit_cast<std::uint64_t>(v);
    h *= 1099511628211ULL;
    h ^= h >> 29U;
  }
  return static_cast<std::size_t>(h);
}

SkyViewCache::Shard& SkyViewCache::shard(int surface) {
  const std::lock_guard lock(shards_mutex_);
  std::unique_ptr<Shard>& s = shards_[surface];
  if (!s) s = std::make_unique<Shard>();
  return *s;
}

void SkyViewCache::erase(int surface) {
  const std::lock_guard lock(shards_mutex_);
  shards_.erase(surface);
}

void SkyViewCache::erase_if(int surface, const std::function<bool(const Key&)>& drop) {
  const std::lock_guard lock(shards_mutex_);
  const auto it = shards_.find(surface);
  if (it == shards_.end()) return;
  const std::lock_guard shard_lock(it->second->mutex);
  std::erase_if(it->second->views, [&](const auto& entry) { return drop(entry.first); });
}

void SkyViewCache::clear() {
  const std::lock_guard lock(shards_mutex_);
  shards_.clear();
}

std::vector<int> SkyViewCache::surfaces() const {
  const std::lock_guard lock(shards_mutex_);
  std::vector<int> out;
  for (const auto& [surface, shard] : shards_)
    if (!shard->views.empty()) out.push_back(surface);
  std::sort(out.begin(), out.end());
  return out;
}

const SkyViewCache::Views* SkyViewCache::views(int surface) const {
  const std::lock_guard lock(shards_mutex_);
  const auto it = shards_.find(surface);
  return it == shards_.end() ? nullptr : &it->second->views;
}

std::size_t SkyViewCache::view_count() const {
  const std::lock_guard lock(shards_mutex_);
  std::size_t n = 0;
  for (const auto& [surface, shard] : shards_) n += shard->views.size();
  return n;
}

std::size_t SkyViewCache::piece_count() const {
  const std::lock_guard lock(shards_mutex_);
  std::size_t n = 0;
  for (const auto& [surface, shard] : shards_)
    for (const auto& [key, pieces] : shard->views) n += pieces.size();
  return n;
}

std::size_t SkyViewCache::memory_bytes() const {
  const std::lock_guard lock(shards_mutex_);
  std::size_t bytes = 0;
  for (const auto& [surface, shard] : shards_)
    for (const auto& [key, pieces] : shard->views)
      bytes += sizeof(Key) + sizeof(pieces) + 2 * sizeof(void*) +
               pieces.capacity() * sizeof(SkyViewPiece);
  return bytes;
}

}  // namespace imrad
