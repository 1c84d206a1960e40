#pragma once
// STL files (ASCII or binary) as a triangle mesh: the facets' corners, with corners of equal
// coordinates welded into one vertex, so that the mesh knows which triangles meet (the contacts'
// shadowing, walls/triangle_mesh.hpp). The facets' stored normals are ignored: the contacts take
// their normals from the corners.
//
// Written here rather than taken from VTK's vtkSTLReader: that one keeps coordinates in single
// precision (an ASCII file's 0.1 becomes 0.10000000149) and reports a bad file through VTK's
// output window; this one keeps an ASCII file's doubles and names the line that is wrong.
#include "walls/triangle_mesh.hpp"

#include <filesystem>
#include <stdexcept>

namespace vdem {

// Which format a file is: binary if its size is exactly 84 + 50 x the facet count in its header
// (a binary file's header may itself begin with "solid"), else ASCII.
// Throws StlError, whose message names the file (and for ASCII the line) and what is wrong.
struct StlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
TriangleMesh read_stl(const std::filesystem::path& path);

} // namespace vdem
