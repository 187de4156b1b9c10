#include "asu_sim/model_library_loader.h"

#include <sdf/Console.hh>
#include <sdf/Error.hh>
#include <sdf/Model.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Root.hh>
#include <sdf/parser.hh>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <sstream>

#include "asu_sim/world_loader.h"
#include "geometry_import.h"
#include "mesh_import.h"
#include "model_import.h"
#include "resource_paths.h"

namespace asu::sim {

namespace fs = std::filesystem;

namespace {

// sdformat prints deprecation notes and errors on its process-wide console; while a library
// loads they go to a buffer instead (the errors come back through sdf::Errors).
class QuietSdfConsole {
 public:
  QuietSdfConsole() : previous_(sdf::Console::Instance()->GetMsgStream().GetStream()) {
    sdf::Console::Instance()->GetMsgStream().SetStream(&buffer_);
  }
  ~QuietSdfConsole() { sdf::Console::Instance()->GetMsgStream().SetStream(previous_); }
  QuietSdfConsole(const QuietSdfConsole&) = delete;
  QuietSdfConsole& operator=(const QuietSdfConsole&) = delete;

 private:
  std::ostream* previous_;
  std::ostringstream buffer_;
};

bool MatchesAny(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return GlobMatch(p, name); });
}

// The model's SDF file: the one model.config names (sdformat's choice of the best version),
// else model.sdf; empty when the folder is no Gazebo model.
std::string ModelSdfPath(const fs::path& folder) {
  std::error_code ec;
  if (fs::is_regular_file(folder / "model.config", ec)) {
    std::string path;
    {
      QuietSdfConsole quiet;  // it warns about <sdf> tags without a version
      path = sdf::getModelFilePath(folder.string());
    }
    if (!path.empty() && fs::is_regular_file(path, ec)) return path;
  }
  if (fs::is_regular_file(folder / "model.sdf", ec)) return (folder / "model.sdf").string();
  return "";
}

std::string FirstError(const sdf::Errors& errors) {
  const sdf::Error& e = errors.front();
  std::string out = e.Message();
  if (e.LineNumber()) out = "line " + std::to_string(*e.LineNumber()) + ": " + out;
  return out;
}

// Loads one model folder; false (with *why) when it is skipped.
bool LoadOne(const fs::path& folder, const std::string& sdf_path, const ClassMap& map,
             const world::ResourcePaths& paths, const LibraryModelOptions& model_options,
             LibraryModel* out, std::vector<std::string>* notes, std::string* why) {
  const std::string name = folder.filename().string();
  sdf::ParserConfig config;
  config.SetFindCallback(
      [&paths](const std::string& uri) { return world::FindModelDir(paths, uri); });
  sdf::Root root;
  sdf::Errors errors;
  try {
    QuietSdfConsole quiet;
    errors = root.Load(sdf_path, config);
  } catch (const std::exception& e) {
    *why = sdf_path + ": sdformat failed: " + e.what();
    return false;
  }
  // Zero inertia (common in static furniture models) is an error to sdformat but harmless
  // here: only the geometry is used.
  sdf::Errors fatal;
  for (const sdf::Error& e : errors) {
    if (e.Code() == sdf::ErrorCode::LINK_INERTIA_INVALID) {
      notes->push_back("ignored: " + e.Message());
    } else {
      fatal.push_back(e);
    }
  }
  if (!fatal.empty()) {
    *why = sdf_path + ": " + FirstError(fatal);
    return false;
  }
  const sdf::Model* model = root.Model();
  if (model == nullptr) {
    *why = sdf_path + ": no <model> in the file";
    return false;
  }
  world::MeshCache meshes;
  world::GeometryContext context;
  context.paths = &paths;
  context.meshes = &meshes;
  WorldLoadReport report;
  world::ModelImporter importer(context, &report);
  importer.importModel(*model, Isometry3d::Identity(), name);
  for (const std::string& s : report.skipped) notes->push_back(s);
  for (const std::string& s : report.fallbacks) notes->push_back(s);
  for (const std::string& s : report.warnings) notes->push_back(s);
  if (importer.parts().empty()) {
    *why = "no loadable geometry";
    return false;
  }
  std::vector<std::string> names = {name, model->Name()};
  for (const std::string& n : importer.classNames()) names.push_back(n);
  ClassId class_id = 0;
  bool matched = false;
  for (const std::string& n : names) {
    if ((matched = map.matchRule(n, &class_id))) break;
  }
  if (!matched) {
    if (map.defaultSkip()) {
      *why = "no class rule matches the name and the default is skip";
      return false;
    }
    class_id = map.defaultClass();
  }
  if (!IsFurnitureClass(class_id)) {
    *why = std::string("class ") + ClassName(class_id) + " is not a furniture class";
    return false;
  }
  const Status made = MakeLibraryModel(name, class_id, importer.parts(), model_options, out);
  if (!made.ok()) {
    *why = made.message();
    return false;
  }
  return true;
}

}  // namespace

Status ModelLibraryOptions::validate() const {
  for (const std::string& p : include) {
    if (p.empty()) return Status::Error("ModelLibraryOptions.include holds an empty pattern");
  }
  for (const std::string& p : exclude) {
    if (p.empty()) return Status::Error("ModelLibraryOptions.exclude holds an empty pattern");
  }
  return model.validate();
}

ClassMap DefaultLibraryClassMap() {
  ClassMap map;
  auto add = [&map](const char* pattern, SemanticClass c) { map.addRule(pattern, ToId(c)); };
  // PAL furniture names the generic words below would misread or miss.
  add("arm_chair", SemanticClass::kSofa);
  add("bench", SemanticClass::kChair);
  add("closet", SemanticClass::kCabinet);
  add("wardrobe", SemanticClass::kCabinet);
  add("sideboard", SemanticClass::kCabinet);
  add("tv", SemanticClass::kTelevision);
  // The generic furniture words of config/class_map.yaml, in its order.
  add("*night*stand*", SemanticClass::kNightStand);
  add("*bedside*", SemanticClass::kNightStand);
  add("*sofa*", SemanticClass::kSofa);
  add("*couch*", SemanticClass::kSofa);
  add("*armchair*", SemanticClass::kSofa);
  add("*chair*", SemanticClass::kChair);
  add("*stool*", SemanticClass::kChair);
  add("*bed*", SemanticClass::kBed);
  add("*desk*", SemanticClass::kDesk);
  add("*table*", SemanticClass::kTable);
  add("*counter*", SemanticClass::kCabinet);
  add("*bookcase*", SemanticClass::kBookshelf);
  add("*shel*", SemanticClass::kBookshelf);
  add("*cabinet*", SemanticClass::kCabinet);
  add("*cupboard*", SemanticClass::kCabinet);
  add("*dresser*", SemanticClass::kCabinet);
  add("*drawer*", SemanticClass::kCabinet);
  add("*wardrobe*", SemanticClass::kCabinet);
  add("*closet*", SemanticClass::kCabinet);
  add("*sideboard*", SemanticClass::kCabinet);
  add("*lamp*", SemanticClass::kLamp);
  add("*light*", SemanticClass::kLamp);
  add("*plant*", SemanticClass::kPlant);
  add("*flower*", SemanticClass::kPlant);
  add("*television*", SemanticClass::kTelevision);
  add("*monitor*", SemanticClass::kTelevision);
  add("*screen*", SemanticClass::kTelevision);
  add("*tv*", SemanticClass::kTelevision);
  map.setDefault(true, ToId(SemanticClass::kOtherFurniture));
  return map;
}

Status LoadModelLibrary(const std::string& dir, const ModelLibraryOptions& options,
                        ModelLibrary* out, std::vector<std::string>* warnings) {
  if (out == nullptr) return Status::Error("LoadModelLibrary: no output library");
  if (Status s = options.validate(); !s.ok()) {
    return Status::Error("model library options: " + s.message());
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::Error(dir + ": model library folder not found");
  ClassMap map = DefaultLibraryClassMap();
  if (!options.class_map_path.empty()) {
    if (Status s = ClassMap::Load(options.class_map_path, &map); !s.ok()) return s;
  }
  const fs::path root = fs::absolute(dir).lexically_normal();
  std::vector<fs::path> folders;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    if (e.is_directory(ec)) folders.push_back(e.path());
  }
  std::sort(folders.begin(), folders.end());  // library order does not depend on the file system
  world::ResourcePaths paths;
  paths.model_dirs = {root.string()};
  paths.world_dir = root.string();

  ModelLibrary library;
  std::vector<std::string> notes;
  for (const fs::path& folder : folders) {
    const std::string name = folder.filename().string();
    if (!options.include.empty() && !MatchesAny(options.include, name)) continue;
    if (MatchesAny(options.exclude, name)) continue;
    const std::string sdf_path = ModelSdfPath(folder);
    if (sdf_path.empty()) {
      notes.push_back(folder.string() + ": skipped: no model.config or model.sdf");
      continue;
    }
    LibraryModel model;
    std::vector<std::string> model_notes;
    std::string why;
    const bool ok =
        LoadOne(folder, sdf_path, map, paths, options.model, &model, &model_notes, &why);
    for (const std::string& n : model_notes) notes.push_back(folder.string() + ": " + n);
    if (!ok) {
      notes.push_back(folder.string() + ": skipped: " + why);
      continue;
    }
    library.models.push_back(std::move(model));
  }
  if (library.models.empty()) {
    const std::string first = notes.empty() ? "" : " (first: " + notes.front() + ")";
    if (warnings) *warnings = std::move(notes);
    return Status::Error(dir + ": no usable model in the library folder" + first);
  }
  if (warnings) *warnings = std::move(notes);
  *out = std::move(library);
  return Status::Ok();
}

}  // namespace asu::sim
