// mesh_paths.hpp -- resolving a URDF's mesh file names (package://, file://, relative) to files.
#ifndef CXB_MESH_PATHS_HPP
#define CXB_MESH_PATHS_HPP

#include <string>
#include <vector>

namespace cxb {

struct MeshLookup {
  bool found = false;
  std::string file;                     // the file found, or the first candidate
  std::vector<std::string> candidates;  // every path tried, in order
};

// The directories of SEARCH_PATH, a ':'-separated list (NULL or "" for none).
std::vector<std::string> split_search_path(const char *search_path);

// Where the mesh named URI (as written in a URDF whose directory is
// BASE_DIRECTORY) is, by the rules of cxb_urdf_load_file.
MeshLookup resolve_mesh_path(const std::string &uri, const std::string &base_directory,
                             const std::vector<std::string> &search_path);

}  // namespace cxb

#endif  // CXB_MESH_PATHS_HPP
