#pragma once
// Sky views (sky_view.hpp) kept per receiver surface and point, so that a change of sky or sun
// sums the new luminance over what each point saw instead of splitting the portals and casting
// their rays again. A view is geometry only: its rays are cast again when a surface between the
// point and the openings changes, and it is dropped when an opening does (change_ops.cpp).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "solver/kernels/sky_view.hpp"

namespace imrad {

class SkyViewCache {
 public:
  // A point with its normal (views depend on both), compared bit for bit: the mesh builder
  // evaluates the same points again wherever the new sky refines as the old one did.
  struct Key {
    Vec3 point, normal;
    bool operator==(const Key& other) const {
      return point == other.point && normal == other.normal;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const;
  };
  using Views = std::unordered_map<Key, std::vector<SkyViewPiece>, KeyHash>;

  // The views on one receiver surface. A shard is locked by whoever uses it (one builder at a
  // time in practice: meshes are built one receiver per task).
  struct Shard {
    std::mutex mutex;
    Views views;
  };

  // At most max_pieces pieces are kept (8 bytes each; the default, 64 M, is 512 MB: the three
  // data offices keep 3.3 M); past it new views are not kept and are computed as if none were.
  explicit SkyViewCache(std::size_t max_pieces = kDefaultMaxPieces) : max_pieces_(max_pieces) {}
  static constexpr std::size_t kDefaultMaxPieces = std::size_t{64} << 20U;

  // The shard of a surface, made on first use.
  Shard& shard(int surface);
  // Keeps a view in a shard (whose lock the caller holds) and returns it where it is kept, or
  // null when it would pass the budget (or the point has one already).
  const std::vector<SkyViewPiece>* record(Shard& shard, const Key& key,
                                          std::vector<SkyViewPiece> pieces);
  // Drops a surface's views.
  void erase(int surface);
  // Calls `edit` on each of a surface's views, under the shard's lock.
  void for_each(int surface,
                const std::function<void(const Key&, std::vector<SkyViewPiece>&)>& edit);
  void clear();

  // For saving and restoring a state (io/state), and statistics: these read the shards without
  // their locks, so no mesh may be building meanwhile (callers are serial).
  // Every surface with views:
  std::vector<int> surfaces() const;
  const Views* views(int surface) const;

  std::size_t view_count() const;
  std::size_t piece_count() const;
  std::size_t memory_bytes() const;

 private:
  std::size_t max_pieces_;
  std::atomic<std::size_t> pieces_{0};
  mutable std::mutex shards_mutex_;
  std::unordered_map<int, std::unique_ptr<Shard>> shards_;
};

}  // namespace imrad
