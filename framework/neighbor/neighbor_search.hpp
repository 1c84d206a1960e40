#pragma once
// Neighbour search behind one shape: each search keeps a half list of candidate pairs (i < j) in
// compressed rows, which the contact loop walks the same way whichever search built it.
//  - AllPairs:   every pair, rebuilt every step: the reference, for tiny N;
//  - CellList:   linked cells of size >= the largest contact distance, rebuilt every step;
//  - VerletList: cells with a skin, pairs within r_i + r_j + skin, rebuilt as soon as any
//                particle has moved more than half the skin since the last build, so no contact
//                is ever missed (two particles close by at most one skin between builds).
#include "base/parallel.hpp"
#include "base/particles.hpp"
#include "neighbor/periodic_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vdem {

// Candidate pairs (i, j > i): the j of row i are neighbors[offsets[i] .. offsets[i+1]).
// With periodic boundaries, shift[k] is pair k's image shift: x_i - x_j - shift[k] joins the
// nearest images (empty without periodic boundaries).
struct HalfList {
  std::vector<std::uint32_t> offsets; // size n + 1
  std::vector<std::uint32_t> neighbors;
  std::vector<Vec3> shift;
  std::size_t pair_count() const { return neighbors.size(); }
};

// Particles binned into cells (counting sort); the grid spans the particles' bounding box, and
// along a periodic axis the box, its cells wrapping round.
class CellGrid {
public:
  void build(const Particles& p, double cell_size, const PeriodicBox& box = {});
  // Calls f(j) for every particle j in the 27 cells around position x (fewer, each once, where a
  // periodic axis has fewer than three cells).
  template <class F> void for_each_near(const Vec3& x, F&& f) const;

private:
  Vec3 origin_ = Vec3::Zero();
  Vec3 inv_size_ = Vec3::Ones();
  std::array<bool, 3> wraps_{false, false, false};
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_; // size cells + 1
  std::vector<std::uint32_t> members_;
  int coord(double x, int axis) const;
};

// The list of pairs closer than r_i + r_j + skin (their nearest images, with the box's periodic
// axes), built with a cell grid.
void build_half_list(const Particles& p, double skin, CellGrid& grid, HalfList& list,
                     const PeriodicBox& box = {});
// The same by testing every pair: for tiny N, and as the reference the others are tested against.
void build_half_list_all_pairs(const Particles& p, double skin, HalfList& list,
                               const PeriodicBox& box = {});

enum class NeighborMethod { None, AllPairs, CellList, VerletList };

// The names scene files and `vdem bench` use, one table for both.
std::optional<NeighborMethod> neighbor_method_from_string(const std::string& name);
const char* to_string(NeighborMethod method);
std::string neighbor_method_names(); // "none, all_pairs, cell_list, verlet_list"

// A neighbour search, chosen once per run: the contact loop asks it once per force evaluation
// to bring its list up to date, then walks the list itself. Whether to rebuild is decided
// inline (a search with a skin rebuilds once any particle has moved more than half of it; one
// without rebuilds at every step); only a rebuild is a virtual call.
class NeighborSearch {
public:
  virtual ~NeighborSearch() = default;
  virtual NeighborMethod method() const = 0;
  const char* name() const { return to_string(method()); }
  // Brings the list up to date for these positions; true when it was rebuilt. Loops over the
  // particles run on `threads` threads.
  bool update(const Particles& p, int threads) {
    if (skin_ > 0.0 && !stale_ && built_at_.size() == p.size() && !moved_past_half_skin(p, threads))
      return false;
    build(p, list_);
    if (skin_ > 0.0)
      built_at_ = p.position;
    ++builds_;
    stale_ = false;
    return true;
  }
  // Pairs may come within this distance of touching before the list is rebuilt, m.
  double skin() const { return skin_; }
  const HalfList& pairs() const { return list_; }
  long builds() const { return builds_; }
  // The next update rebuilds, whatever the particles moved (after a restored state).
  void invalidate() { stale_ = true; }
  // update() with periodic boundaries: where the list is rebuilt, the particles are first
  // wrapped back into the box (the shifts of the list before no longer matter then).
  bool update_wrapping(Particles& p, int threads) {
    if (!due(p, threads))
      return false;
    box_.wrap_all(p);
    stale_ = true;
    return update(p, threads);
  }
  // Whether the next update would rebuild the list at these positions.
  bool due(const Particles& p, int threads) const {
    return skin_ <= 0.0 || stale_ || built_at_.size() != p.size() ||
           moved_past_half_skin(p, threads);
  }
  // The positions the list was last built at (a search with a skin).
  const std::vector<Vec3>& built_at() const { return built_at_; }
  // The list as it was built at positions `at` (a restored run): the same pairs and shifts,
  // and the next rebuild comes when it would have.
  void rebuild_at(const Particles& p, const std::vector<Vec3>& at) {
    Particles q = p;
    q.position = at;
    build(q, list_);
    built_at_ = at;
    ++builds_;
    stale_ = false;
  }
  // Periodic boundaries: pairs are found through the box's faces, each with its image shift.
  void set_periodic(const PeriodicBox& box) { box_ = box; }
  const PeriodicBox& periodic() const { return box_; }

protected:
  explicit NeighborSearch(double skin) : skin_(skin) {}
  PeriodicBox box_;
  // The list of pairs closer than r_i + r_j + skin at these positions.
  virtual void build(const Particles& p, HalfList& list) = 0;

private:
  bool moved_past_half_skin(const Particles& p, int threads) const {
    double worst = 0.0; // largest squared displacement since the last build
    const std::size_t n = p.size();
    if (runs_parallel(n, threads)) {
#pragma omp parallel for schedule(static) reduction(max : worst) num_threads(threads)
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, (p.position[i] - built_at_[i]).squaredNorm());
    } else {
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, (p.position[i] - built_at_[i]).squaredNorm());
    }
    return worst > 0.25 * skin_ * skin_;
  }

  double skin_;
  HalfList list_;
  std::vector<Vec3> built_at_;
  long builds_ = 0;
  bool stale_ = true; // the next update rebuilds: nothing built yet, or invalidated
};

// Every pair, rebuilt every step: the reference, for tiny N.
class AllPairsSearch final : public NeighborSearch {
public:
  AllPairsSearch() : NeighborSearch(0.0) {}
  NeighborMethod method() const override { return NeighborMethod::AllPairs; }

private:
  void build(const Particles& p, HalfList& list) override;
};

// Linked cells, rebuilt every step without a skin.
class CellListSearch final : public NeighborSearch {
public:
  CellListSearch() : NeighborSearch(0.0) {}
  NeighborMethod method() const override { return NeighborMethod::CellList; }

private:
  void build(const Particles& p, HalfList& list) override;
  CellGrid grid_;
};

// Cells with a skin, rebuilt as soon as any particle has moved more than half the skin (so no
// contact is missed: two particles close by at most one skin between builds).
class VerletListSearch final : public NeighborSearch {
public:
  explicit VerletListSearch(double skin) : NeighborSearch(skin) {}
  NeighborMethod method() const override { return NeighborMethod::VerletList; }

private:
  void build(const Particles& p, HalfList& list) override;
  CellGrid grid_;
};

// The search for a method (null for None: no pair contacts); skin is the Verlet list's.
std::unique_ptr<NeighborSearch> make_neighbor_search(NeighborMethod method, double skin);

// ---- inline ----

inline int CellGrid::coord(double x, int axis) const {
  // Clamped as a double, so that no value outside int (nor a NaN) is converted.
  const double c = (x - origin_[axis]) * inv_size_[axis];
  if (wraps_[static_cast<std::size_t>(axis)]) {
    // Along a periodic axis, a particle standing outside the box (up to half a skin between
    // rebuilds) belongs to the cell of its image inside.
    if (!(std::abs(c) < 1e9))
      return 0;
    const long d = dims_[axis];
    const long k = static_cast<long>(std::floor(c)) % d;
    return static_cast<int>(k < 0 ? k + d : k);
  }
  if (!(c >= 0.0))
    return 0;
  const int last = dims_[axis] - 1;
  return c >= static_cast<double>(last) ? last : static_cast<int>(c);
}

template <class F> void CellGrid::for_each_near(const Vec3& x, F&& f) const {
  // The neighbouring cell coordinates along each axis: clamped at the grid's ends, wrapped round
  // along a periodic axis, and each cell once.
  int near[3][3], count[3];
  for (int a = 0; a < 3; ++a) {
    const int c = coord(x[a], a), d = dims_[a];
    count[a] = 0;
    for (int o = -1; o <= 1; ++o) {
      int k = c + o;
      if (wraps_[static_cast<std::size_t>(a)])
        k = (k + d) % d;
      else if (k < 0 || k >= d)
        continue;
      bool seen = false;
      for (int m = 0; m < count[a]; ++m)
        seen = seen || near[a][m] == k;
      if (!seen)
        near[a][count[a]++] = k;
    }
  }
  for (int iz = 0; iz < count[2]; ++iz)
    for (int iy = 0; iy < count[1]; ++iy)
      for (int ix = 0; ix < count[0]; ++ix) {
        const std::size_t c = (static_cast<std::size_t>(near[2][iz]) * dims_[1] +
                               static_cast<std::size_t>(near[1][iy])) *
                                  dims_[0] +
                              static_cast<std::size_t>(near[0][ix]);
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
          f(members_[k]);
      }
}

} // namespace vdem
