// Incremental against full inference in the paper's setting: "a new local input overlapping the
// stored record by 50% / 75%".
//
// A window is a box of blocks, length_blocks long in x, width_blocks wide in y and spanning the
// volume's whole z extent (a storey: floor to ceiling). Old input A = the volume's blocks inside a
// window; new input B = the blocks inside the same window shifted along +x by
// round((1 - overlap) * length_blocks) blocks. The stored record is a SemanticMap fully computed
// on volume A. When B arrives the volume is A u B:
//   incremental = markChanged(B \ A) + update on A u B (the blocks whose cube touches new data),
//   full        = a fresh map, markAll + update on volume B alone (the local input that a
//                 non-incremental network processes).
// The incremental map is then compared, block by block, with a fresh full recompute of A u B: by
// the exactness of per-block inference (semantic_map.h) the two must agree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/semantic_map.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

struct WindowConfig {
  int length_blocks = 16;    // along x: 6.4 m with 5 cm voxels in 8^3 blocks
  int width_blocks = 16;     // along y; z spans the whole volume
  int min_blocks = 300;      // both A and B must hold at least this many TSDF blocks
  int pairs_per_volume = 4;  // window pairs wanted per volume and overlap
  int max_attempts = 400;    // random positions tried per volume and overlap
  Status validate() const;   // names the field
};

struct WindowPair {
  double overlap = 0.0;       // nominal, e.g. 0.5
  int shift_blocks = 0;       // B = A shifted by this along +x
  BlockIndex a_min, a_max;    // A's box, inclusive corners (z: the volume's extent)
  std::vector<BlockIndex> a;  // the volume's blocks in A, sorted (BlockIndexLess)
  std::vector<BlockIndex> b;  // and in B
};

// round((1 - overlap) * length_blocks), at least 1. overlap must be in [0, 1).
int ShiftForOverlap(int length_blocks, double overlap);

// Up to config.pairs_per_volume pairs at random positions (deterministic from seed; the corner
// of A uniform over the positions where A and B lie inside the volume's block bounds) with
// |A| and |B| >= config.min_blocks. Positions are drawn config.max_attempts times at most; an
// empty result means no position qualified (too small a volume). The config must be valid.
std::vector<WindowPair> ChooseWindowPairs(const fusion::TsdfVolume& volume, double overlap,
                                          const WindowConfig& config, std::uint32_t seed);

// The sorted union of two sorted block lists, and the blocks of `b` not in `a`.
std::vector<BlockIndex> UnionOfBlocks(const std::vector<BlockIndex>& a,
                                      const std::vector<BlockIndex>& b);
std::vector<BlockIndex> BlocksNotIn(const std::vector<BlockIndex>& b,
                                    const std::vector<BlockIndex>& a);

// Copies the listed blocks of src (those present) into dst (same geometry), replacing any there.
void CopyBlocks(const fusion::TsdfVolume& src, const std::vector<BlockIndex>& blocks,
                fusion::TsdfVolume* dst);

// Largest absolute difference between the current distributions of two maps, over the blocks
// and voxels both have; *same_layout tells whether they have the same blocks with the same voxels
// (when not, the difference is infinite). *compared (optional) gets the values compared.
double MaxProbDiff(const SemanticMap& a, const SemanticMap& b, bool* same_layout,
                   std::size_t* compared = nullptr);

struct WindowComparison {
  std::size_t blocks_a = 0, blocks_b = 0, blocks_union = 0;
  std::size_t blocks_new = 0;                  // |B \ A|
  std::size_t recomputed_incremental = 0;      // network runs of the incremental update
  std::size_t recomputed_full = 0;             // network runs of the full run on B
  double record_ms = 0.0;                      // the stored record on A (not part of the ratio)
  double incremental_ms = 0.0, full_ms = 0.0;  // SemanticMap::update total_ms
  double max_abs_diff = 0.0;                   // incremental vs full recompute of A u B
  bool same_layout = false;
  std::size_t compared_values = 0;
};

// Runs one pair on the blocks of `volume` (the model's thread setting applies).
Status CompareIncrementalToFull(const std::shared_ptr<SemanticModel>& model,
                                const fusion::TsdfVolume& volume, const WindowPair& pair,
                                WindowComparison* out);

}  // namespace asu::semantic
