#include "neighbor/neighbor_search.hpp"

#include "base/errors.hpp"
#include "base/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vdem {

void CellGrid::build(const Particles& p, double cell_size, const PeriodicBox& box) {
  const std::size_t n = p.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    // A run that went unstable can get here before the engine's checks after the step: say so
    // rather than build a grid of no finite size.
    if (!p.position[i].allFinite())
      throw InstabilityError(
          fmt::format("unstable run: particle {} reached a non-finite position [{}, {}, {}] m",
                      p.id[i], p.position[i].x(), p.position[i].y(), p.position[i].z()));
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
  }
  if (n == 0)
    lo = hi = Vec3::Zero();
  // Cells no smaller than asked; at most ~2 million of them, so a runaway particle cannot make
  // the grid huge (cells then grow, and the search stays correct, only slower).
  Vec3 extent = hi - lo;
  for (int a = 0; a < 3; ++a)
    if (box.periodic[static_cast<std::size_t>(a)])
      extent[a] = box.length(a);
  if (!extent.allFinite())
    throw InstabilityError(fmt::format("unstable run: the particles spread from [{}, {}, {}] to "
                                       "[{}, {}, {}] m, more than a double can span",
                                       lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()));
  double size = cell_size > 0.0 ? cell_size : std::max(extent.maxCoeff(), 1.0);
  const double max_cells = 2.0e6;
  while ((std::floor(extent.x() / size) + 1) * (std::floor(extent.y() / size) + 1) *
             (std::floor(extent.z() / size) + 1) >
         max_cells)
    size *= 1.26;
  origin_ = lo;
  for (int a = 0; a < 3; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    wraps_[sa] = box.periodic[sa];
    if (wraps_[sa]) {
      // The box, in whole cells no smaller than asked (at least one).
      origin_[a] = box.lo[a];
      // Cells a hair larger than asked: a position that rounds into the next cell at a face is
      // then still farther than a reach from the cells it is not searched against.
      dims_[a] = std::max(1, static_cast<int>(std::floor(box.length(a) / (size * (1.0 + 1e-9)))));
      inv_size_[a] = dims_[a] / box.length(a);
    } else {
      inv_size_[a] = 1.0 / size;
      dims_[a] = static_cast<int>(std::floor(extent[a] * inv_size_[a])) + 1;
    }
  }
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  cell_start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    const std::size_t c = (static_cast<std::size_t>(coord(x.z(), 2)) * dims_[1] +
                           static_cast<std::size_t>(coord(x.y(), 1))) *
                              dims_[0] +
                          static_cast<std::size_t>(coord(x.x(), 0));
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c)
    cell_start_[c + 1] += cell_start_[c];
  members_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    members_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

namespace {
// Pair (i, j)'s image shift and whether its nearest images are within reach.
bool within(const Particles& p, std::size_t i, std::size_t j, double reach, const PeriodicBox& box,
            Vec3& shift) {
  const Vec3 d = p.position[i] - p.position[j];
  shift = box.image_shift(d);
  return (d - shift).squaredNorm() < reach * reach;
}
} // namespace

void build_half_list(const Particles& p, double skin, CellGrid& grid, HalfList& list,
                     const PeriodicBox& box) {
  const std::size_t n = p.size();
  const double r_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  grid.build(p, 2.0 * r_max + skin, box);
  list.offsets.assign(n + 1, 0);
  list.neighbors.clear();
  list.shift.clear();
  const bool periodic = box.any();
  std::vector<std::uint32_t> row;
  std::vector<std::pair<std::uint32_t, Vec3>> prow;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& xi = p.position[i];
    const double ri = p.radius[i];
    if (periodic) {
      prow.clear();
      grid.for_each_near(xi, [&](std::uint32_t j) {
        Vec3 s;
        if (j > i && p.may_touch(i, j) && within(p, i, j, ri + p.radius[j] + skin, box, s))
          prow.emplace_back(j, s);
      });
      std::sort(prow.begin(), prow.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [j, s] : prow) {
        list.neighbors.push_back(j);
        list.shift.push_back(s);
      }
    } else {
      row.clear();
      grid.for_each_near(xi, [&](std::uint32_t j) {
        if (j <= i || !p.may_touch(i, j))
          return;
        const double reach = ri + p.radius[j] + skin;
        if ((xi - p.position[j]).squaredNorm() < reach * reach)
          row.push_back(j);
      });
      std::sort(row.begin(), row.end()); // rows in index order: the same list whatever the grid
      list.neighbors.insert(list.neighbors.end(), row.begin(), row.end());
    }
    list.offsets[i + 1] = static_cast<std::uint32_t>(list.neighbors.size());
  }
}

void build_half_list_all_pairs(const Particles& p, double skin, HalfList& list,
                               const PeriodicBox& box) {
  const std::size_t n = p.size();
  list.offsets.assign(n + 1, 0);
  list.neighbors.clear();
  list.shift.clear();
  const bool periodic = box.any();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!p.may_touch(i, j))
        continue;
      const double reach = p.radius[i] + p.radius[j] + skin;
      Vec3 s;
      if (periodic ? within(p, i, j, reach, box, s)
                   : (p.position[i] - p.position[j]).squaredNorm() < reach * reach) {
        list.neighbors.push_back(static_cast<std::uint32_t>(j));
        if (periodic)
          list.shift.push_back(s);
      }
    }
    list.offsets[i + 1] = static_cast<std::uint32_t>(list.neighbors.size());
  }
}

namespace {
constexpr std::pair<NeighborMethod, const char*> kMethods[] = {
    {NeighborMethod::None, "none"},
    {NeighborMethod::AllPairs, "all_pairs"},
    {NeighborMethod::CellList, "cell_list"},
    {NeighborMethod::VerletList, "verlet_list"},
};
} // namespace

std::optional<NeighborMethod> neighbor_method_from_string(const std::string& name) {
  for (const auto& [method, n] : kMethods)
    if (name == n)
      return method;
  return std::nullopt;
}

const char* to_string(NeighborMethod method) {
  for (const auto& [m, n] : kMethods)
    if (m == method)
      return n;
  return "?";
}

std::string neighbor_method_names() {
  std::string names;
  for (const auto& [method, n] : kMethods)
    names += (names.empty() ? "" : ", ") + std::string(n);
  return names;
}

void AllPairsSearch::build(const Particles& p, HalfList& list) {
  build_half_list_all_pairs(p, 0.0, list, box_);
}

void CellListSearch::build(const Particles& p, HalfList& list) {
  build_half_list(p, 0.0, grid_, list, box_);
}

void VerletListSearch::build(const Particles& p, HalfList& list) {
  build_half_list(p, skin(), grid_, list, box_);
}

std::unique_ptr<NeighborSearch> make_neighbor_search(NeighborMethod method, double skin) {
  switch (method) {
  case NeighborMethod::None:
    return nullptr;
  case NeighborMethod::AllPairs:
    return std::make_unique<AllPairsSearch>();
  case NeighborMethod::CellList:
    return std::make_unique<CellListSearch>();
  case NeighborMethod::VerletList:
    break;
  }
  return std::make_unique<VerletListSearch>(skin);
}

} // namespace vdem
