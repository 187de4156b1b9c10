// Internal to the house generator: puts library models (HouseConfig::model_library) in place of
// the generator's own pieces. Without a library (or with a fraction of 0) nothing is swapped and
// no random number is drawn, so the houses stay what they were.
#pragma once

#include <cstddef>
#include <string>

#include "asu_sim/model_library.h"
#include "furniture.h"

namespace asu::sim::house {

// Library pieces in one house together stay within this many triangles (counted when swapped
// in, whether or not the piece then finds a place), on top of the generator's own budget.
constexpr std::size_t kLibraryTriangleBudget = 5000;
// A library model replaces a piece only when, at its smallest scale, it is no wider and no
// deeper than the piece by more than this: the room programs size pieces to their rooms.
constexpr double kLibrarySizeSlackM = 0.4;
// Tables, desks and seating also match the piece's height within this, at some scale of their
// range (a bar table does not stand in for a coffee table); other classes match by footprint.
constexpr double kLibraryHeightSlackM = 0.25;

// A library model as a generator piece: scaled by a factor from [min_scale, max_scale] with a
// small per-axis variation (+-4 %, kept within the range), every part given a random colour from
// the class's palettes. kind is "lib:<model name>"; the footprint is the scaled xy bounds.
FurnitureModel MakeLibraryFurniture(const LibraryModel& model, Rng* rng);

class LibrarySwapper {
 public:
  // library may be null (never swaps); fraction in [0, 1].
  LibrarySwapper(const ModelLibrary* library, double fraction, Rng* rng)
      : library_(library), fraction_(fraction), rng_(rng) {}

  // piece, or with probability fraction (when the library has its class, a model of that class
  // fits its size and the budget allows) a random library model of its class in its place.
  FurnitureModel operator()(FurnitureModel piece);
  std::size_t swapped() const { return swapped_; }
  std::size_t triangles() const { return triangles_; }

 private:
  const ModelLibrary* library_;
  double fraction_;
  Rng* rng_;
  std::size_t swapped_ = 0, triangles_ = 0;
};

// The library name a piece made by MakeLibraryFurniture carries ("" for the generator's own).
std::string LibraryModelName(const FurnitureModel& piece);

}  // namespace asu::sim::house
