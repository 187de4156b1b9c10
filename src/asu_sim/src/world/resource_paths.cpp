#include "resource_paths.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace asu::sim::world {

namespace fs = std::filesystem;

namespace {

const char kModelScheme[] = "model://";
const char kFileScheme[] = "file://";

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool IsDir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string ToLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The regular file in p's folder whose name equals p's ignoring case (first in sorted order,
// so the choice does not depend on directory iteration order), or empty.
fs::path FindIgnoringCase(const fs::path& p) {
  const fs::path dir = p.parent_path();
  if (!IsDir(dir)) return {};
  const std::string wanted = ToLower(p.filename().string());
  std::vector<fs::path> hits;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (ToLower(e.path().filename().string()) == wanted && IsFile(e.path())) {
      hits.push_back(e.path());
    }
  }
  if (hits.empty()) return {};
  std::sort(hits.begin(), hits.end());
  return hits.front();
}

}  // namespace

ResourcePaths MakeResourcePaths(const std::string& world_path,
                                const std::vector<std::string>& options_model_paths) {
  ResourcePaths paths;
  const fs::path world_dir = fs::absolute(fs::path(world_path)).parent_path();
  paths.world_dir = world_dir.string();
  std::vector<std::string> candidates = options_model_paths;
  if (candidates.empty()) {
    candidates.push_back((world_dir.parent_path() / "models").string());
    if (const char* env = std::getenv("GAZEBO_MODEL_PATH")) {
      std::stringstream ss(env);
      std::string entry;
      while (std::getline(ss, entry, ':')) {
        if (!entry.empty()) candidates.push_back(entry);
      }
    }
  }
  for (const std::string& c : candidates) {
    if (IsDir(c)) paths.model_dirs.push_back(fs::absolute(c).lexically_normal().string());
  }
  return paths;
}

std::string ModelNameOfUri(const std::string& uri) {
  if (!StartsWith(uri, kModelScheme)) return "";
  const std::string rest = uri.substr(sizeof(kModelScheme) - 1);
  return rest.substr(0, rest.find('/'));
}

std::string FindModelDir(const ResourcePaths& paths, const std::string& uri) {
  if (!StartsWith(uri, kModelScheme)) return "";
  const std::string rest = uri.substr(sizeof(kModelScheme) - 1);
  if (rest.empty()) return "";
  for (const std::string& dir : paths.model_dirs) {
    const fs::path candidate = fs::path(dir) / rest;
    if (IsDir(candidate)) return candidate.string();
  }
  return "";
}

ResolvedFile ResolveMeshUri(const ResourcePaths& paths, const std::string& uri,
                            const std::string& sdf_file_path) {
  std::vector<fs::path> candidates;
  if (StartsWith(uri, kModelScheme)) {
    const std::string rest = uri.substr(sizeof(kModelScheme) - 1);
    for (const std::string& dir : paths.model_dirs) candidates.push_back(fs::path(dir) / rest);
  } else {
    const fs::path rel = StartsWith(uri, kFileScheme) ? uri.substr(sizeof(kFileScheme) - 1) : uri;
    if (rel.is_absolute()) {
      candidates.push_back(rel);
    } else {
      if (!sdf_file_path.empty()) candidates.push_back(fs::path(sdf_file_path).parent_path() / rel);
      for (const std::string& dir : paths.model_dirs) {
        candidates.push_back(fs::path(dir) / rel);
        candidates.push_back(fs::path(dir).parent_path() / rel);
      }
      candidates.push_back(fs::path(paths.world_dir) / rel);
      candidates.push_back(fs::path(paths.world_dir).parent_path() / rel);
    }
  }
  ResolvedFile out;
  for (const fs::path& c : candidates) {
    if (IsFile(c)) {
      out.path = c.lexically_normal().string();
      return out;
    }
  }
  for (const fs::path& c : candidates) {
    const fs::path hit = FindIgnoringCase(c);
    if (!hit.empty()) {
      out.path = hit.lexically_normal().string();
      out.case_mismatch = true;
      return out;
    }
  }
  return out;
}

}  // namespace asu::sim::world
