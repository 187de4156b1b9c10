#include "asu_occupancy/log_odds_mirror.h"

namespace asu::occupancy {

octomap::OcTreeKey LogOddsMirror::KeyOf(std::uint64_t block_key, int i) {
  constexpr std::uint64_t kMask = (1ULL << kBlockKeyBits) - 1;
  constexpr int m = kBlockSide - 1;
  const auto axis = [&](int a) {
    const std::uint64_t block = (block_key >> (a * kBlockKeyBits)) & kMask;
    const int local = (i >> (a * kBlockBits)) & m;
    return static_cast<octomap::key_type>((block << kBlockBits) | local);
  };
  return octomap::OcTreeKey(axis(0), axis(1), axis(2));
}

LogOddsMirror::Block* LogOddsMirror::find(const octomap::OcTreeKey& k) const {
  const std::uint64_t bk = BlockKeyOf(k);
  if (bk == cached_key_) return cached_block_;
  if (slots_.empty()) return nullptr;
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = slotOf(bk);; i = (i + 1) & mask) {
    const Slot& slot = slots_[i];
    if (slot.key == bk) {
      cached_key_ = bk;
      cached_block_ = slot.block;
      return slot.block;
    }
    if (slot.key == kEmpty) return nullptr;  // absent blocks are not cached: they may appear
  }
}

LogOddsMirror::Block* LogOddsMirror::findOrCreate(const octomap::OcTreeKey& k) {
  if (Block* b = find(k)) return b;
  if (2 * (entries_.size() + 1) > slots_.size()) grow();
  const std::uint64_t bk = BlockKeyOf(k);
  entries_.push_back({bk, std::make_unique<Block>()});
  Block* block = entries_.back().block.get();
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = slotOf(bk);
  while (slots_[i].key != kEmpty) i = (i + 1) & mask;
  slots_[i] = {bk, block};
  cached_key_ = bk;
  cached_block_ = block;
  return block;
}

void LogOddsMirror::grow() {
  const std::size_t size = slots_.empty() ? 1024 : 2 * slots_.size();
  slots_.assign(size, Slot{kEmpty, nullptr});
  shift_ = 64 - __builtin_ctzll(size);
  const std::size_t mask = size - 1;
  for (const Entry& e : entries_) {
    std::size_t i = slotOf(e.key);
    while (slots_[i].key != kEmpty) i = (i + 1) & mask;
    slots_[i] = {e.key, e.block.get()};
  }
}

}  // namespace asu::occupancy
