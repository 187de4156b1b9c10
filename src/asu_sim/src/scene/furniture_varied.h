// Internal to the house generator: the varied style's furniture models. Each keeps its class's
// role and rough size but draws proportions and part structure from ranges (legs or pedestals,
// arms or none, solid or slatted backs, drawer and door fronts, shelf counts, headboards) and
// takes its colours from the one wide distribution. Clutter on tops is added later, within the
// house's part budget (house_varied.cpp); only bookshelves hold ornaments between their boards.
// The model frame is that of furniture.h; every part stays inside the footprint, above the floor.
#pragma once

#include <vector>

#include "furniture.h"

namespace asu::sim::house {

// Shared part builders.
Part RotatedBoxPart(const Vector3d& centre_m, const Vector3d& size_m, double yaw_rad,
                    const Rgb& rgb);
// Four legs (square or round) under a w x d top, inset from its edges, from the floor to top_z.
void AddFourLegs(double w, double d, double top_z, double leg_m, double inset_m, bool round,
                 const Rgb& rgb, std::vector<Part>* parts);
// Up to max_items small objects (books lying or standing, boxes, vases, bowls, potted plants)
// side by side on a w x d surface centred at (x, y) at height z; none reaches above z + max_h_m.
void AddClutter(double x, double y, double z, double w, double d, double max_h_m, int max_items,
                Rng* rng, std::vector<Part>* parts);
// cols x rows door or drawer fronts on the front face at y = front_y (parts lie in
// [front_y - 0.04, front_y]) over x in [-w/2, w/2] and z in [z0, z1], each with a handle
// unless handle is null (push-to-open fronts).
void AddFronts(int cols, int rows, double w, double front_y, double z0, double z1,
               const Rgb& front, const Rgb* handle, bool vertical_handles,
               std::vector<Part>* parts);

FurnitureModel VariedDiningChair(Rng* rng);
FurnitureModel VariedOfficeChair(Rng* rng);
FurnitureModel VariedArmchair(Rng* rng);
FurnitureModel VariedDiningTable(Rng* rng, double max_length_m);
FurnitureModel VariedCoffeeTable(Rng* rng);
FurnitureModel VariedDesk(Rng* rng);  // parts[0] is the top
FurnitureModel VariedBed(Rng* rng, double max_width_m);
FurnitureModel VariedSofa(Rng* rng, double max_width_m);
FurnitureModel VariedKitchenCounter(Rng* rng, double max_width_m);
FurnitureModel VariedSideboard(Rng* rng);
FurnitureModel VariedFilingCabinet(Rng* rng);
FurnitureModel VariedBookshelf(Rng* rng);
FurnitureModel VariedTelevision(Rng* rng);
FurnitureModel VariedFloorLamp(Rng* rng);
FurnitureModel VariedPlant(Rng* rng);
FurnitureModel VariedNightStand(Rng* rng);
FurnitureModel VariedWardrobe(Rng* rng);
FurnitureModel VariedDresser(Rng* rng);

}  // namespace asu::sim::house
