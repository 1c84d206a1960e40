#pragma once
// Per-contact state that persists for as long as the contact does, keyed by the stable ids of
// its two bodies, so that it survives every rebuild and renumbering of the lists that carry it
// (the way LAMMPS's fix neigh/history keeps tangential history across neighbour-list builds).
//
// The states live in an array aligned with the entries of a list (the half list of candidate
// pairs, or the particle-wall candidates), so the contact loop reads them by entry index. When
// the list is rebuilt, rebind() gathers the state of every contact that was touching under its
// key, and attaches it to the new entry with the same key; entries without one start afresh.
// A contact's state is created when it starts (begin) and dropped when it ends (end).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vdem {

// The key of a contact: a particle pair by its two ids (in either order), or a particle and a
// wall by the particle's id and the wall's index.
inline std::uint64_t pair_contact_key(int id_a, int id_b) {
  const auto lo = static_cast<std::uint32_t>(std::min(id_a, id_b));
  const auto hi = static_cast<std::uint32_t>(std::max(id_a, id_b));
  return (std::uint64_t{lo} << 32) | hi;
}
inline std::uint64_t wall_contact_key(int particle_id, std::size_t wall) {
  return (std::uint64_t{static_cast<std::uint32_t>(particle_id)} << 32) |
         static_cast<std::uint32_t>(wall);
}

template <class State> class ContactHistory {
public:
  // Re-aligns the history with a new list of `entries` entries whose keys key_of(k) gives,
  // carrying over the state of every contact that was touching.
  template <class KeyOf> void rebind(std::size_t entries, KeyOf&& key_of) {
    carried_.clear();
    for (std::size_t k = 0; k < key_.size(); ++k)
      if (touching_[k])
        carried_.push_back({key_[k], state_[k]});
    std::sort(carried_.begin(), carried_.end(),
              [](const Carried& a, const Carried& b) { return a.key < b.key; });
    key_.resize(entries);
    state_.assign(entries, State{});
    touching_.assign(entries, 0);
    for (std::size_t k = 0; k < entries; ++k) {
      key_[k] = key_of(k);
      const auto it =
          std::lower_bound(carried_.begin(), carried_.end(), key_[k],
                           [](const Carried& c, std::uint64_t key) { return c.key < key; });
      if (it != carried_.end() && it->key == key_[k]) {
        state_[k] = it->state;
        touching_[k] = 1;
      }
    }
  }

  // The state of entry k for a contact touching now: a new contact starts from State{}.
  State& begin(std::size_t k) {
    if (!touching_[k]) {
      state_[k] = State{};
      touching_[k] = 1;
    }
    return state_[k];
  }
  // Entry k does not touch now: its contact, if any, has ended.
  void end(std::size_t k) { touching_[k] = 0; }

  std::size_t size() const { return key_.size(); }
  bool touching(std::size_t k) const { return touching_[k] != 0; }
  const State& state(std::size_t k) const { return state_[k]; }
  std::uint64_t key(std::size_t k) const { return key_[k]; }
  std::size_t active_contacts() const {
    return static_cast<std::size_t>(std::count(touching_.begin(), touching_.end(), 1));
  }

private:
  struct Carried {
    std::uint64_t key;
    State state;
  };
  std::vector<std::uint64_t> key_;
  std::vector<State> state_;
  std::vector<std::uint8_t> touching_;
  std::vector<Carried> carried_;
};

} // namespace vdem
