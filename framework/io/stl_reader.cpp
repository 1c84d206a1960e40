#include "io/stl_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace vdem {
namespace {

std::vector<Vec3> read_binary(std::ifstream& in, const std::string& file, std::uint32_t count) {
  std::vector<Vec3> corners;
  corners.reserve(3 * std::size_t{count});
  in.seekg(84);
  std::array<char, 50> facet;
  for (std::uint32_t f = 0; f < count; ++f) {
    if (!in.read(facet.data(), facet.size()))
      throw StlError(fmt::format("'{}': facet {} of {}: read error", file, f, count));
    for (int c = 0; c < 3; ++c) { // after the 12-byte normal, three corners of three floats
      std::array<float, 3> v;
      std::memcpy(v.data(), facet.data() + 12 + 12 * c, 12);
      corners.emplace_back(v[0], v[1], v[2]);
    }
  }
  return corners;
}

std::vector<Vec3> read_ascii(std::ifstream& in, const std::string& file) {
  std::vector<Vec3> corners;
  std::string line;
  int number = 0;
  enum class Expect { Solid, FacetOrEnd, Loop, Vertex, EndLoop, EndFacet, Done };
  Expect expect = Expect::Solid;
  int in_loop = 0;
  const auto fail = [&](const std::string& what) {
    throw StlError(fmt::format("'{}': line {}: {}", file, number, what));
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > 4096)
      fail("line longer than 4096 characters (not an ASCII STL file?)");
    std::istringstream words(line);
    std::string word;
    if (!(words >> word))
      continue;
    const auto rest_is = [&](std::initializer_list<const char*> expected) {
      for (const char* e : expected) {
        std::string w;
        if (!(words >> w) || w != e)
          return false;
      }
      return true;
    };
    switch (expect) {
    case Expect::Solid:
      if (word != "solid")
        fail(fmt::format("expected 'solid', found '{}'", word));
      expect = Expect::FacetOrEnd;
      break;
    case Expect::FacetOrEnd:
      if (word == "endsolid") {
        expect = Expect::Done;
      } else if (word == "facet") {
        expect = Expect::Loop;
      } else {
        fail(fmt::format("expected 'facet' or 'endsolid', found '{}'", word));
      }
      break;
    case Expect::Loop:
      if (word != "outer" || !rest_is({"loop"}))
        fail("expected 'outer loop'");
      expect = Expect::Vertex;
      in_loop = 0;
      break;
    case Expect::Vertex: {
      if (word != "vertex")
        fail(
            fmt::format("expected 'vertex' ({} of the facet's 3 read), found '{}'", in_loop, word));
      std::array<double, 3> v{};
      for (double& c : v) {
        std::string w;
        if (!(words >> w))
          fail("a vertex needs three coordinates");
        std::size_t used = 0;
        try {
          c = std::stod(w, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != w.size() || !std::isfinite(c))
          fail(fmt::format("'{}' is not a finite number", w));
      }
      corners.emplace_back(v[0], v[1], v[2]);
      if (++in_loop == 3)
        expect = Expect::EndLoop;
      break;
    }
    case Expect::EndLoop:
      if (word != "endloop")
        fail(fmt::format("expected 'endloop' after three vertices, found '{}'", word));
      expect = Expect::EndFacet;
      break;
    case Expect::EndFacet:
      if (word != "endfacet")
        fail(fmt::format("expected 'endfacet', found '{}'", word));
      expect = Expect::FacetOrEnd;
      break;
    case Expect::Done:
      if (word != "solid") // several solids in one file: read them all
        fail(fmt::format("expected nothing or another 'solid' after 'endsolid', found '{}'", word));
      expect = Expect::FacetOrEnd;
      break;
    }
  }
  if (in.bad())
    throw StlError(fmt::format("'{}': read error", file));
  if (expect != Expect::Done)
    throw StlError(fmt::format("'{}': ends before 'endsolid' (line {})", file, number));
  return corners;
}

} // namespace

TriangleMesh read_stl(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw StlError(fmt::format("cannot open '{}'", file));
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
    throw StlError(fmt::format("'{}': {}", file, ec.message()));
  std::array<char, 84> head{};
  in.read(head.data(), head.size());
  const bool full_head = in.gcount() == 84;
  in.clear();
  std::uint32_t count = 0;
  if (full_head) // little-endian, as the format prescribes (and as this machine is)
    std::memcpy(&count, head.data() + 80, 4);
  std::vector<Vec3> corners;
  if (full_head && size == 84 + 50 * std::uintmax_t{count}) {
    corners = read_binary(in, file, count);
  } else {
    in.seekg(0);
    // A NUL byte in the first bytes is no text: a binary file whose size is wrong (cut short, or
    // with bytes after its facets).
    if (full_head && std::find(head.begin(), head.end(), '\0') != head.end())
      throw StlError(fmt::format("'{}' looks like a binary STL file, but its size, {} bytes, is "
                                 "not 84 + 50 x the {} facets its header gives (cut short, or "
                                 "with bytes after its facets?)",
                                 file, size, count));
    if (std::strncmp(head.data(), "solid", 5) != 0)
      throw StlError(fmt::format("'{}' is neither a binary STL file (its size, {} bytes, is not "
                                 "84 + 50 x the {} facets its header gives) nor an ASCII one (it "
                                 "does not begin with 'solid')",
                                 file, size, count));
    corners = read_ascii(in, file);
  }
  if (corners.empty())
    throw StlError(fmt::format("'{}' holds no facets", file));
  for (std::size_t k = 0; k < corners.size(); ++k)
    if (!corners[k].allFinite())
      throw StlError(
          fmt::format("'{}': facet {} has a coordinate that is not finite", file, k / 3));
  TriangleMesh mesh;
  mesh.source = file;
  weld_corners(corners, mesh);
  return mesh;
}

} // namespace vdem
