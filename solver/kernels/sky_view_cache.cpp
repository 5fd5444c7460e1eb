#include "solver/kernels/sky_view_cache.hpp"

#include <algorithm>
#include <bit>

namespace imrad {

std::size_t SkyViewCache::KeyHash::operator()(const Key& key) const {
  // FNV-1a over the coordinates' bits.
  std::uint64_t h = 1469598103934665603ULL;
  const double values[6] = {key.point.x(),  key.point.y(),  key.point.z(),
                            key.normal.x(), key.normal.y(), key.normal.z()};
  for (double v : values) {
    h ^= std::bit_cast<std::uint64_t>(v + 0.0);  // −0 hashes as +0, as == has them equal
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

const std::vector<SkyViewPiece>* SkyViewCache::record(Shard& shard, const Key& key,
                                                      std::vector<SkyViewPiece> pieces) {
  const std::size_t n = pieces.size();
  std::size_t held = pieces_.load();
  do {
    if (held + n > max_pieces_) return nullptr;
  } while (!pieces_.compare_exchange_weak(held, held + n));
  const auto [it, inserted] = shard.views.emplace(key, std::move(pieces));
  if (!inserted) {
    pieces_ -= n;
    return nullptr;
  }
  return &it->second;
}

namespace {
std::size_t pieces_in(const SkyViewCache::Views& views) {
  std::size_t n = 0;
  for (const auto& [key, pieces] : views) n += pieces.size();
  return n;
}
}  // namespace

void SkyViewCache::erase(int surface) {
  const std::lock_guard lock(shards_mutex_);
  const auto it = shards_.find(surface);
  if (it == shards_.end()) return;
  pieces_ -= pieces_in(it->second->views);
  shards_.erase(it);
}

void SkyViewCache::for_each(
    int surface, const std::function<void(const Key&, std::vector<SkyViewPiece>&)>& edit) {
  Shard* shard = nullptr;
  {
    const std::lock_guard lock(shards_mutex_);
    const auto it = shards_.find(surface);
    if (it == shards_.end()) return;
    shard = it->second.get();
  }
  const std::lock_guard shard_lock(shard->mutex);
  for (auto& [key, pieces] : shard->views) edit(key, pieces);
}

void SkyViewCache::clear() {
  const std::lock_guard lock(shards_mutex_);
  shards_.clear();
  pieces_ = 0;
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
  return pieces_.load();
}

std::size_t SkyViewCache::memory_bytes() const {
  // The pieces, and per view its key, its vector and the hash node's links (estimated, from the
  // counts: stats ask every iteration, and walking every view would cost more than the rest).
  constexpr std::size_t per_view =
      sizeof(Key) + sizeof(std::vector<SkyViewPiece>) + 2 * sizeof(void*);
  return piece_count() * sizeof(SkyViewPiece) + view_count() * per_view;
}

}  // namespace imrad
