// Internal to the house generator: seeded random helpers, 2-D footprints and the furniture
// models. A model is built in its own frame: origin at the centre of its footprint on the floor,
// z up, +y the front (what faces into the room), -y the back (what stands against a wall).
// Every part lies inside the footprint, so the footprint is a conservative bound of the object.
#pragma once

#include <Eigen/Core>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/transform.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/scene.h"

namespace asu::sim::house {

// The house's one random stream, which also tells every builder the style it draws for: a style
// is a choice of distributions, so it travels with the generator of the draws. Classic draws are
// exactly those of a plain std::mt19937.
class Rng : public std::mt19937 {
 public:
  explicit Rng(std::uint32_t seed, HouseStyle style = HouseStyle::kClassic)
      : std::mt19937(seed), style_(style) {}
  HouseStyle style() const { return style_; }
  bool varied() const { return style_ == HouseStyle::kVaried; }

 private:
  HouseStyle style_;
};

double Uniform(Rng* rng, double lo, double hi);
int UniformInt(Rng* rng, int lo, int hi);  // inclusive bounds
bool Chance(Rng* rng, double p);
// A colour from the palette, each channel moved by up to +-jitter. In the varied style a palette
// of several colours is ignored and the colour is drawn from WideColour() instead, so that no
// class is told by its colour; a one-colour palette (a shade of a colour already drawn) is kept.
Rgb PickColour(Rng* rng, const std::vector<Rgb>& palette, int jitter = 12);
// The one distribution of the varied style for every surface of every class: greys from black to
// white, wood browns, and any hue at any saturation and lightness.
Rgb WideColour(Rng* rng);
// rgb scaled by factor (< 1 darker, > 1 lighter), clamped.
Rgb Shade(const Rgb& rgb, double factor);

// An oriented rectangle on the floor (map frame).
struct Footprint {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  Eigen::Vector2d half_m = Eigen::Vector2d::Zero();  // half extents along its own x and y
};

std::array<Eigen::Vector2d, 4> FootprintCorners(const Footprint& f);
// True when the rectangles, each grown by gap_m / 2, intersect (separating axis test).
bool FootprintsOverlap(const Footprint& a, const Footprint& b, double gap_m);

struct FurnitureModel {
  SemanticClass semantic_class = SemanticClass::kOtherFurniture;
  std::string kind;                                  // e.g. "dining_chair", for logs and tests
  Eigen::Vector2d half_m = Eigen::Vector2d::Zero();  // footprint half extents (x width, y depth)
  std::vector<Part> parts;                           // T_map_part holds the pose in the model frame
};

// Part builders in the model frame (vertical cylinders).
Part BoxPart(const Vector3d& centre_m, const Vector3d& size_m, const Rgb& rgb);
Part CylinderPart(const Vector3d& centre_m, double radius_m, double length_m, const Rgb& rgb);
Part SpherePart(const Vector3d& centre_m, double radius_m, const Rgb& rgb);

// Colour families shared by the model builders.
const std::vector<Rgb>& WoodPalette();
const std::vector<Rgb>& FabricPalette();
const std::vector<Rgb>& PaintPalette();  // whites, greys, a few pastel lacquers
const std::vector<Rgb>& MetalPalette();

// The model placed at a floor pose: its parts in the map frame. The instance id is left 0.
SceneObject InstantiateModel(const FurnitureModel& model, const Pose2d& pose);
Footprint FootprintAt(const FurnitureModel& model, const Pose2d& pose);

FurnitureModel MakeDiningChair(Rng* rng);
FurnitureModel MakeOfficeChair(Rng* rng);
FurnitureModel MakeArmchair(Rng* rng);
FurnitureModel MakeDiningTable(Rng* rng, double max_length_m);
FurnitureModel MakeCoffeeTable(Rng* rng);
FurnitureModel MakeDesk(Rng* rng);
FurnitureModel MakeBed(Rng* rng, double max_width_m);
FurnitureModel MakeSofa(Rng* rng, double max_width_m);
FurnitureModel MakeKitchenCounter(Rng* rng, double max_width_m);
FurnitureModel MakeSideboard(Rng* rng);
FurnitureModel MakeFilingCabinet(Rng* rng);
FurnitureModel MakeBookshelf(Rng* rng);
FurnitureModel MakeTelevision(Rng* rng);
FurnitureModel MakeFloorLamp(Rng* rng);
FurnitureModel MakePlant(Rng* rng);
FurnitureModel MakeNightStand(Rng* rng);
FurnitureModel MakeWardrobe(Rng* rng);
FurnitureModel MakeDresser(Rng* rng);

}  // namespace asu::sim::house
