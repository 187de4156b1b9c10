#include "asu_fusion/block_key_set.h"

namespace asu::fusion {
namespace {
constexpr int kInitialBits = 12;
}  // namespace

BlockKeySet::BlockKeySet()
    : slots_(std::size_t{1} << kInitialBits, kEmpty), shift_(64 - kInitialBits) {}

bool BlockKeySet::contains(std::uint64_t key) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = slotOf(key);; i = (i + 1) & mask) {
    if (slots_[i] == key) return true;
    if (slots_[i] == kEmpty) return false;
  }
}

void BlockKeySet::clear() {
  const std::size_t mask = slots_.size() - 1;
  // Erase only what was inserted: a probe run never crosses an empty slot, so clearing every
  // inserted key's run start and the slots it moved into empties the table.
  for (std::uint64_t key : keys_) {
    for (std::size_t i = slotOf(key);; i = (i + 1) & mask) {
      if (slots_[i] == kEmpty) break;
      slots_[i] = kEmpty;
    }
  }
  keys_.clear();
}

void BlockKeySet::grow() {
  std::vector<std::uint64_t> keys;
  keys.swap(keys_);
  slots_.assign(slots_.size() * 2, kEmpty);
  --shift_;
  for (std::uint64_t key : keys) insert(key);
}

}  // namespace asu::fusion
