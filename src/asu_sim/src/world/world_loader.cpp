#include "asu_sim/world_loader.h"

#include <sdf/Console.hh>
#include <sdf/Element.hh>
#include <sdf/Error.hh>
#include <sdf/Link.hh>
#include <sdf/Model.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Root.hh>
#include <sdf/World.hh>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>

#include "geometry_import.h"
#include "mesh_import.h"
#include "model_import.h"
#include "resource_paths.h"
#include "world_layout.h"

namespace asu::sim {

namespace {

// sdformat reports some problems (XML syntax errors with their line) only on its console;
// this routes the console into a buffer for the duration of a load.
class SdfConsoleCapture {
 public:
  SdfConsoleCapture() : previous_(sdf::Console::Instance()->GetMsgStream().GetStream()) {
    sdf::Console::Instance()->GetMsgStream().SetStream(&buffer_);
  }
  ~SdfConsoleCapture() { sdf::Console::Instance()->GetMsgStream().SetStream(previous_); }
  SdfConsoleCapture(const SdfConsoleCapture&) = delete;
  SdfConsoleCapture& operator=(const SdfConsoleCapture&) = delete;

  // The captured messages, one per entry, colour codes removed.
  std::vector<std::string> messages() const {
    const std::string text = std::regex_replace(buffer_.str(), std::regex("\x1b\\[[0-9;]*m"), "");
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string line;
    while (std::getline(ss, line)) {
      if (line.find_first_not_of(" \t") != std::string::npos) out.push_back(line);
    }
    return out;
  }

 private:
  std::ostream* previous_;
  std::ostringstream buffer_;
};

std::string Location(const std::string& fallback_file, const std::optional<std::string>& file,
                     const std::optional<int>& line) {
  std::string where = file.value_or(fallback_file);
  if (line) where += ":" + std::to_string(*line);
  return where;
}

// The text of a console message after its "Error [file.cc:N] " prefix.
std::string MessageBody(const std::string& message) {
  const std::size_t body = message.find("] ");
  return body == std::string::npos ? message : message.substr(body + 2);
}

// The first error (sdformat lists the innermost element first, then every enclosing one) with
// the cause sdformat printed on its console, e.g. "Unable to set value [1 1 ] for key[size]".
std::string FormatSdfErrors(const std::string& world_path, const sdf::Errors& errors,
                            const std::vector<std::string>& console) {
  const bool any_line = std::any_of(errors.begin(), errors.end(),
                                    [](const sdf::Error& e) { return e.LineNumber().has_value(); });
  if (!any_line) {
    // XML syntax errors: the line is only in tinyxml2's text on sdformat's console.
    static const std::regex kXmlLine("Line number=([0-9]+)");
    for (const std::string& message : console) {
      std::smatch m;
      if (std::regex_search(message, m, kXmlLine)) {
        return world_path + ":" + m[1].str() + ": " + MessageBody(message);
      }
    }
  }
  const sdf::Error& first = errors.front();
  std::string out =
      Location(world_path, first.FilePath(), first.LineNumber()) + ": " + first.Message();
  for (const std::string& message : console) {
    // sdformat's global find callback is never used here (ParserConfig's is): not the cause.
    if (message.find("the callback is empty") != std::string::npos) continue;
    if (message.rfind("Error", 0) == 0) {
      out += " (" + MessageBody(message) + ")";
      break;
    }
  }
  if (errors.size() > 1) out += "; " + std::to_string(errors.size() - 1) + " more errors";
  return out;
}

// The first of the names a rule matches decides; else the map's default (false: skip).
bool ClassifyModel(const ClassMap& map, const std::vector<std::string>& names, ClassId* id) {
  for (const std::string& name : names) {
    if (map.matchRule(name, id)) return true;
  }
  if (map.defaultSkip()) return false;
  *id = map.defaultClass();
  return true;
}

// The largest |coordinate| of the parts' bounds; infinite when a bound is not finite.
double MaxAbsCoordinate(const std::vector<Part>& parts) {
  double reach_m = 0.0;
  for (const Part& p : parts) {
    const Eigen::AlignedBox3d box = PartBounds(p);
    if (!box.min().allFinite() || !box.max().allFinite()) {
      return std::numeric_limits<double>::infinity();
    }
    if (box.isEmpty()) continue;
    reach_m = std::max({reach_m, box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff()});
  }
  return reach_m;
}

std::size_t CountTriangles(const std::vector<Part>& parts) {
  std::size_t n = 0;
  for (const Part& p : parts) n += p.mesh ? p.mesh->triangles.size() : 0;
  return n;
}

// "file:line" of a DOM element (the file it came from: an included model's own), else the world.
std::string ElementLocation(const std::string& world_path, const sdf::ElementConstPtr& e) {
  if (!e) return world_path;
  return Location(e->FilePath().empty() ? world_path : e->FilePath(), std::nullopt,
                  e->LineNumber());
}

// The moments of an <inertia> that the file does not give (sdformat then uses its defaults).
std::string MomentsNotGiven(const sdf::ElementConstPtr& inertial) {
  const sdf::ElementConstPtr inertia = inertial ? inertial->FindElement("inertia") : nullptr;
  std::string missing;
  for (const char* moment : {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}) {
    const sdf::ElementConstPtr m = inertia ? inertia->FindElement(moment) : nullptr;
    if (m && m->GetExplicitlySetInFile()) continue;
    missing += (missing.empty() ? "" : " ") + std::string(moment);
  }
  return missing;
}

// One report line per link whose inertia sdformat rejects (it says only "A link named X has
// invalid inertia"), found in the DOM with its file and line. The link still loads: only its
// visuals (and collisions) are used, its mass and inertia never.
void ReportInvalidInertia(const std::string& world_path, const sdf::Model& model,
                          const std::string& scope, std::vector<std::string>* lines) {
  for (uint64_t i = 0; i < model.LinkCount(); ++i) {
    const sdf::Link& link = *model.LinkByIndex(i);
    const ignition::math::MassMatrix3d& m = link.Inertial().MassMatrix();
    if (m.IsValid()) continue;
    const sdf::ElementConstPtr element = link.Element();
    const sdf::ElementConstPtr inertial = element ? element->FindElement("inertial") : nullptr;
    std::ostringstream line;
    line << ElementLocation(world_path, inertial ? inertial : element) << ": " << scope << "/"
         << link.Name() << ": invalid inertia (mass " << m.Mass() << ", moments "
         << m.DiagonalMoments() << ")";
    const std::string missing = MomentsNotGiven(inertial);
    if (!missing.empty()) line << ", not given: " << missing;
    line << "; ignored, only the geometry is used";
    lines->push_back(line.str());
  }
  for (uint64_t i = 0; i < model.ModelCount(); ++i) {
    const sdf::Model& nested = *model.ModelByIndex(i);
    ReportInvalidInertia(world_path, nested, scope + "/" + nested.Name(), lines);
  }
}

// Models (at any depth) that hold neither a link nor a model, which sdformat reports only as
// "A model must have at least one link", e.g. an outer model whose one include was not found.
void ReportModelsWithoutLinks(const std::string& world_path, const sdf::Model& model,
                              const std::string& scope, std::vector<std::string>* lines) {
  if (model.LinkCount() == 0 && model.ModelCount() == 0) {
    lines->push_back(ElementLocation(world_path, model.Element()) + ": " + scope +
                     ": a model without links or models (sdformat: A model must have at least "
                     "one link)");
  }
  for (uint64_t i = 0; i < model.ModelCount(); ++i) {
    const sdf::Model& nested = *model.ModelByIndex(i);
    ReportModelsWithoutLinks(world_path, nested, scope + "/" + nested.Name(), lines);
  }
}

// Why a model:// include was not found: the folders that were searched.
std::string NotFoundIn(const std::vector<std::string>& dirs) {
  if (dirs.empty()) {
    return "not found (no model folder: neither the world's ../models nor $GAZEBO_MODEL_PATH "
           "exists)";
  }
  std::string out = "not found in ";
  for (std::size_t i = 0; i < dirs.size(); ++i) out += (i ? ", " : "") + dirs[i];
  return out;
}

// Sorts sdformat's errors for a world it did build. The file parsed, so none is fatal: a model
// it could not find becomes a skipped include, the rest warnings naming file:line.
void ReportNonFatalSdfErrors(const std::string& world_path, const sdf::Errors& errors,
                             const sdf::World& world, const world::ResourcePaths& paths,
                             WorldLoadReport* report) {
  static const std::regex kUri("uri\\[([^\\]]*)\\]");
  std::vector<std::string> inertia_messages, linkless_messages;
  for (const sdf::Error& e : errors) {
    const std::string where = Location(world_path, e.FilePath(), e.LineNumber());
    switch (e.Code()) {
      case sdf::ErrorCode::LINK_INERTIA_INVALID:
        inertia_messages.push_back(where + ": " + e.Message());
        break;
      case sdf::ErrorCode::MODEL_WITHOUT_LINK:
        linkless_messages.push_back("sdformat: " + where + ": " + e.Message());
        break;
      case sdf::ErrorCode::URI_LOOKUP: {
        // "Unable to find uri[model://X]" (no such model folder) or "Unable to resolve
        // uri[model://X] to model path [...] since it does not contain a model.config file."
        std::smatch m;
        const std::string& message = e.Message();
        const std::string uri = std::regex_search(message, m, kUri) ? m[1].str() : "?";
        const std::string why = message.rfind("Unable to find uri", 0) == 0
                                    ? NotFoundIn(paths.model_dirs)
                                    : message;
        report->skipped.push_back("include " + uri + " (" + where + "): " + why);
        break;
      }
      default:
        // World::Load's summary of the errors above; it names nothing.
        if (e.Code() == sdf::ErrorCode::ELEMENT_INVALID && !e.FilePath() && !e.LineNumber() &&
            e.Message() == "Failed to load a world.") {
          break;
        }
        report->warnings.push_back("sdformat: " + where + ": " + e.Message());
    }
  }
  // sdformat names neither the file nor the line of these two: the DOM does.
  std::vector<std::string> inertia, linkless;
  for (uint64_t i = 0; i < world.ModelCount(); ++i) {
    const sdf::Model& model = *world.ModelByIndex(i);
    if (!inertia_messages.empty()) ReportInvalidInertia(world_path, model, model.Name(), &inertia);
    if (!linkless_messages.empty()) {
      ReportModelsWithoutLinks(world_path, model, model.Name(), &linkless);
    }
  }
  for (const std::vector<std::string>* lines :
       {inertia.empty() ? &inertia_messages : &inertia,
        linkless.empty() ? &linkless_messages : &linkless}) {
    report->warnings.insert(report->warnings.end(), lines->begin(), lines->end());
  }
  // sdformat repeats some errors (once per pass over the model); one line each is enough.
  std::vector<std::string> unique;
  for (const std::string& w : report->warnings) {
    if (std::find(unique.begin(), unique.end(), w) == unique.end()) unique.push_back(w);
  }
  report->warnings = std::move(unique);
}

}  // namespace

Status WorldLoadOptions::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(robot_radius_m)) return Status::Error("robot_radius_m must be > 0");
  if (!positive(robot_height_m)) return Status::Error("robot_height_m must be > 0");
  if (!positive(layout_cell_m) || layout_cell_m > 1.0) {
    return Status::Error("layout_cell_m must be in (0, 1] m");
  }
  if (!positive(max_coordinate_m)) return Status::Error("max_coordinate_m must be > 0");
  for (const std::string& p : model_paths) {
    if (p.empty()) return Status::Error("model_paths holds an empty path");
  }
  return Status::Ok();
}

Status LoadGazeboWorld(const std::string& world_path, const ClassMap& class_map,
                       const WorldLoadOptions& options, Scene* scene, WorldLoadReport* report) {
  Status s = options.validate();
  if (!s) return Status::Error("world load options: " + s.message());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(world_path, ec)) {
    return Status::Error(world_path + ": world file not found");
  }
  const world::ResourcePaths paths = world::MakeResourcePaths(world_path, options.model_paths);

  sdf::ParserConfig config;
  config.SetFindCallback(
      [&paths](const std::string& uri) { return world::FindModelDir(paths, uri); });
  sdf::Root root;
  sdf::Errors errors;
  std::vector<std::string> console;
  try {
    SdfConsoleCapture capture;
    errors = root.Load(world_path, config);
    console = capture.messages();
  } catch (const std::exception& e) {
    return Status::Error(world_path + ": sdformat failed: " + e.what());
  }
  // Fatal is only what leaves sdformat without a world: a file (the world's or an included
  // model's) that is not XML or breaks the SDF schema. Whatever it reports for a world it did
  // build (invalid inertia, an include it cannot find, a duplicate name, ...) Gazebo loads past,
  // and so does this: those become skipped entries and warnings.
  const sdf::World* world = root.WorldByIndex(0);
  if (world == nullptr) {
    if (!errors.empty()) return Status::Error(FormatSdfErrors(world_path, errors, console));
    return Status::Error(world_path + ": no <world> in the file");
  }

  WorldLoadReport out;
  for (const std::string& message : console) out.warnings.push_back("sdformat: " + message);
  ReportNonFatalSdfErrors(world_path, errors, *world, paths, &out);
  if (world->ModelCount() == 0) {
    std::string why;
    if (!out.skipped.empty()) {
      why = " (skipped: " + out.skipped.front();
      if (out.skipped.size() > 1) why += "; " + std::to_string(out.skipped.size() - 1) + " more";
      why += ")";
    }
    *report = std::move(out);
    return Status::Error(world_path + ": world '" + world->Name() + "' has no models" + why);
  }
  Scene loaded;
  loaded.name = world->Name();
  loaded.source = world_path;
  world::MeshCache meshes;
  world::GeometryContext context;
  context.paths = &paths;
  context.meshes = &meshes;
  context.skip_planes = options.skip_ground_plane;

  for (uint64_t i = 0; i < world->ModelCount(); ++i) {
    const sdf::Model& model = *world->ModelByIndex(i);
    ignition::math::Pose3d pose;
    const sdf::Errors pose_errors = model.SemanticPose().Resolve(pose);
    if (!pose_errors.empty()) {
      out.skipped.push_back(model.Name() + ": pose not resolved (" + pose_errors.front().Message() +
                            ")");
      continue;
    }
    world::ModelImporter importer(context, &out);
    importer.addUriName(model);
    importer.importModel(model, world::ToIsometry(pose), model.Name());
    if (importer.parts().empty()) {
      out.skipped.push_back(model.Name() + ": no loadable geometry");
      continue;
    }
    const double reach_m = MaxAbsCoordinate(importer.parts());
    if (!(reach_m <= options.max_coordinate_m)) {
      std::ostringstream why;
      why << model.Name() << ": geometry reaches " << reach_m
          << " m from the origin (max_coordinate_m " << options.max_coordinate_m << ")";
      out.skipped.push_back(why.str());
      continue;
    }
    std::vector<std::string> names = {model.Name()};
    for (const std::string& n : importer.classNames()) names.push_back(n);
    ClassId class_id = 0;
    if (!ClassifyModel(class_map, names, &class_id)) {
      out.skipped.push_back(model.Name() + ": no class rule matches and the default is skip");
      continue;
    }
    if (loaded.objects.size() >= std::numeric_limits<InstanceId>::max()) {
      out.skipped.push_back(model.Name() + ": more models than instance ids");
      continue;
    }
    SceneObject object;
    object.instance_id = static_cast<InstanceId>(loaded.objects.size() + 1);
    object.class_id = class_id;
    object.name = model.Name();
    object.parts = std::move(importer.parts());
    out.parts_loaded += static_cast<int>(object.parts.size());
    out.triangles += CountTriangles(object.parts);
    out.loaded.push_back(object.name + " -> " + ClassName(class_id) + " (" +
                         std::to_string(object.parts.size()) + " parts)");
    loaded.objects.push_back(std::move(object));
  }
  out.models_loaded = static_cast<int>(loaded.objects.size());
  out.mesh_files_read = meshes.filesRead();
  for (const auto& [file, textures] : meshes.missingTextures()) {
    std::string names;
    std::size_t listed = 0;
    for (const std::string& t : textures) {
      if (listed++ < 3) names += (names.empty() ? "" : ", ") + t;
    }
    if (textures.size() > 3) names += " and " + std::to_string(textures.size() - 3) + " more";
    out.warnings.push_back("mesh " + file + ": texture file" + (textures.size() > 1 ? "s" : "") +
                           " missing: " + names + " (textures are not used; geometry loaded)");
  }
  if (loaded.objects.empty()) {
    const std::string why = out.skipped.empty() ? "" : " (first: " + out.skipped.front() + ")";
    *report = std::move(out);
    return Status::Error(world_path + ": no model of world '" + world->Name() +
                         "' could be loaded" + why);
  }

  world::LayoutConfig layout_config;
  layout_config.cell_size_m = options.layout_cell_m;
  layout_config.robot_radius_m = options.robot_radius_m;
  layout_config.robot_height_m = options.robot_height_m;
  const world::Layout layout = world::ComputeLayout(loaded, layout_config);
  if (layout.has_walls) loaded.wall_height_m = layout.wall_height_m;
  loaded.floor_area_m2 = layout.floor_area_m2;
  loaded.start_pose = layout.start_pose;
  out.free_floor_area_m2 = layout.free_floor_area_m2;
  out.start_pose_free = layout.start_found;
  if (!layout.start_found) {
    out.warnings.push_back("no free start spot found; start pose is the floor centre");
  }
  loaded.skipped = out.skipped;

  *scene = std::move(loaded);
  *report = std::move(out);
  return Status::Ok();
}

}  // namespace asu::sim
