// Library pieces: scale, colours, and the swap of a generator piece (see house_library.h).
#include "house_library.h"

#include <algorithm>
#include <memory>

namespace asu::sim::house {

namespace {

constexpr char kLibraryKindPrefix[] = "lib:";
constexpr double kAxisJitter = 0.04;
constexpr double kPrimaryShare = 0.6;  // of the parts after the first, which is always primary

const std::vector<Rgb>& GlassPalette() {
  static const std::vector<Rgb> p = {{{15, 15, 20}}, {{30, 30, 35}}};
  return p;
}

// The palettes a class's main and secondary colours come from.
void ClassPalettes(ClassId class_id, Rng* rng, const std::vector<Rgb>** primary,
                   const std::vector<Rgb>** secondary) {
  const bool coin = Chance(rng, 0.5);
  switch (static_cast<SemanticClass>(class_id)) {
    case SemanticClass::kChair:
      *primary = coin ? &WoodPalette() : &FabricPalette();
      *secondary = coin ? &FabricPalette() : &MetalPalette();
      break;
    case SemanticClass::kSofa:
    case SemanticClass::kBed:
      *primary = &FabricPalette();
      *secondary = coin ? &FabricPalette() : &WoodPalette();
      break;
    case SemanticClass::kTelevision:
      *primary = &MetalPalette();
      *secondary = &GlassPalette();
      break;
    case SemanticClass::kLamp:
      *primary = coin ? &MetalPalette() : &PaintPalette();
      *secondary = &PaintPalette();
      break;
    case SemanticClass::kPlant:
      *primary = &FabricPalette();
      *secondary = &WoodPalette();
      break;
    default:  // tables, desks, cabinets, shelves, night stands, other furniture
      *primary = coin ? &WoodPalette() : &PaintPalette();
      *secondary = coin ? &MetalPalette() : &WoodPalette();
      break;
  }
}

// Tables and seating stand in groups whose use depends on their height (a coffee table before
// a sofa, chairs at a dining table).
bool HeightMatters(ClassId class_id) {
  const SemanticClass c = static_cast<SemanticClass>(class_id);
  return c == SemanticClass::kTable || c == SemanticClass::kChair || c == SemanticClass::kSofa ||
         c == SemanticClass::kDesk;
}

}  // namespace

FurnitureModel MakeLibraryFurniture(const LibraryModel& model, Rng* rng) {
  const double lo = model.min_scale, hi = std::max(model.min_scale, model.max_scale);
  const double s = lo < hi ? Uniform(rng, lo, hi) : lo;
  Eigen::Vector3d scale;
  for (int a = 0; a < 2; ++a) {
    scale[a] = std::clamp(s * Uniform(rng, 1.0 - kAxisJitter, 1.0 + kAxisJitter), lo, hi);
  }
  scale.z() = s;
  const std::vector<Rgb>* primary = nullptr;
  const std::vector<Rgb>* secondary = nullptr;
  ClassPalettes(model.class_id, rng, &primary, &secondary);
  const Rgb main_rgb = PickColour(rng, *primary), other_rgb = PickColour(rng, *secondary);

  FurnitureModel m;
  m.semantic_class = static_cast<SemanticClass>(model.class_id);
  m.kind = kLibraryKindPrefix + model.name;
  const Eigen::Vector3f scale_f = scale.cast<float>();
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    const Part& source = model.parts[i];
    if (!source.mesh) continue;
    auto mesh = std::make_shared<TriangleMesh>(*source.mesh);
    for (Eigen::Vector3f& v : mesh->vertices) {
      v = v.cwiseProduct(scale_f);
      box.extend(v.cast<double>());
    }
    Part part;
    part.shape = ShapeType::kMesh;
    part.mesh = std::move(mesh);
    part.rgb = (i == 0 || Chance(rng, kPrimaryShare)) ? main_rgb : other_rgb;
    m.parts.push_back(std::move(part));
  }
  // The model is centred on its footprint; the footprint bounds every vertex.
  m.half_m = box.isEmpty() ? Eigen::Vector2d::Zero()
                           : Eigen::Vector2d(box.min().head<2>().cwiseAbs().cwiseMax(
                                 box.max().head<2>().cwiseAbs()));
  return m;
}

FurnitureModel LibrarySwapper::operator()(FurnitureModel piece) {
  if (library_ == nullptr || !(fraction_ > 0.0)) return piece;  // draws nothing
  const ClassId class_id = ToId(piece.semantic_class);
  const std::vector<const LibraryModel*> of_class = LibraryModelsOfClass(*library_, class_id);
  if (of_class.empty() || !Chance(rng_, fraction_)) return piece;
  double piece_height_m = 0.0;
  for (const Part& p : piece.parts) {
    piece_height_m = std::max(piece_height_m, PartBounds(p).max().z());
  }
  const bool height_matters = HeightMatters(class_id);
  std::vector<const LibraryModel*> fitting;
  for (const LibraryModel* m : of_class) {
    const bool small_enough =
        m->size_m.x() * m->min_scale <= 2.0 * piece.half_m.x() + kLibrarySizeSlackM &&
        m->size_m.y() * m->min_scale <= 2.0 * piece.half_m.y() + kLibrarySizeSlackM;
    const bool height_fits =
        !height_matters ||
        (m->size_m.z() * m->min_scale <= piece_height_m + kLibraryHeightSlackM &&
         m->size_m.z() * m->max_scale >= piece_height_m - kLibraryHeightSlackM);
    if (small_enough && height_fits && triangles_ + m->triangles <= kLibraryTriangleBudget) {
      fitting.push_back(m);
    }
  }
  if (fitting.empty()) return piece;
  const LibraryModel& chosen = *fitting[UniformInt(rng_, 0, static_cast<int>(fitting.size()) - 1)];
  triangles_ += chosen.triangles;
  ++swapped_;
  return MakeLibraryFurniture(chosen, rng_);
}

std::string LibraryModelName(const FurnitureModel& piece) {
  const std::string prefix = kLibraryKindPrefix;
  return piece.kind.rfind(prefix, 0) == 0 ? piece.kind.substr(prefix.size()) : std::string();
}

}  // namespace asu::sim::house
