// mesh_paths.cpp -- resolving a URDF's mesh file names (package://, file://, relative) to files.
#include "mesh_paths.hpp"

#include <filesystem>
#include <system_error>

namespace cxb {

namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string &text, const char *prefix) {
  return text.rfind(prefix, 0) == 0;
}

std::string absolute_normal(const fs::path &path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  return (error ? path : absolute).lexically_normal().string();
}

void try_candidate(MeshLookup &lookup, const fs::path &path) {
  if (lookup.found) return;
  std::string candidate = absolute_normal(path);
  lookup.candidates.push_back(candidate);
  std::error_code error;
  if (fs::is_regular_file(candidate, error)) {
    lookup.found = true;
    lookup.file = candidate;
  }
}

// The directory's own name, ignoring a trailing separator.
std::string directory_name(const fs::path &directory) {
  fs::path normal = directory.lexically_normal();
  if (!normal.has_filename()) normal = normal.parent_path();
  return normal.filename().string();
}

}  // namespace

std::vector<std::string> split_search_path(const char *search_path) {
  std::vector<std::string> directories;
  if (!search_path) return directories;
  std::string text(search_path);
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(':', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) directories.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return directories;
}

MeshLookup resolve_mesh_path(const std::string &uri, const std::string &base_directory,
                             const std::vector<std::string> &search_path) {
  MeshLookup lookup;
  fs::path base = base_directory.empty() ? fs::path(".") : fs::path(base_directory);
  if (starts_with(uri, "package://")) {
    std::string rest = uri.substr(10);
    size_t slash = rest.find('/');
    std::string package = rest.substr(0, slash);
    std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    for (const std::string &directory : search_path) {
      try_candidate(lookup, fs::path(directory) / package / inside);
      if (directory_name(directory) == package) try_candidate(lookup, fs::path(directory) / inside);
    }
    for (fs::path ancestor = fs::path(absolute_normal(base)); !ancestor.empty();
         ancestor = ancestor.parent_path()) {
      if (directory_name(ancestor) == package) try_candidate(lookup, ancestor / inside);
      if (ancestor == ancestor.parent_path()) break;
    }
  } else if (starts_with(uri, "file://")) {
    try_candidate(lookup, fs::path(uri.substr(7)));
  } else if (fs::path(uri).is_absolute()) {
    try_candidate(lookup, fs::path(uri));
  } else {
    try_candidate(lookup, base / uri);
    for (const std::string &directory : search_path) try_candidate(lookup, fs::path(directory) / uri);
  }
  if (!lookup.found && !lookup.candidates.empty()) lookup.file = lookup.candidates.front();
  return lookup;
}

}  // namespace cxb
