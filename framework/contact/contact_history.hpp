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
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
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

// A history table as plain data, for a checkpoint: each entry's key and touching flag, and its
// state as doubles_per_state raw doubles. A State is a struct of Vec3 and double fields (Eigen's
// fixed vectors are plain arrays of doubles but declare copy constructors, so
// std::is_trivially_copyable says no: standard layout and a size in whole doubles are checked
// instead). state_type names the type, so a table is never read into another State.
struct HistoryTable {
  std::string name; // which table: "pair" or "wall"
  std::string state_type;
  std::size_t doubles_per_state = 0;
  std::vector<std::uint64_t> keys;
  std::vector<std::uint8_t> touching;
  std::vector<double> states; // keys.size() x doubles_per_state
};

template <class State> class ContactHistory {
  static constexpr bool kStoredAsDoubles =
      std::is_standard_layout_v<State> && std::is_trivially_destructible_v<State> &&
      sizeof(State) % sizeof(double) == 0 && alignof(State) <= alignof(double);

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
  // The contact of entry `from` goes on as entry `to` (a mesh contact moving onto a neighbouring
  // triangle): `to` takes its state, `from` ends.
  void hand_over(std::size_t from, std::size_t to) {
    state_[to] = state_[from];
    touching_[to] = 1;
    touching_[from] = 0;
  }

  std::size_t size() const { return key_.size(); }
  bool touching(std::size_t k) const { return touching_[k] != 0; }
  const State& state(std::size_t k) const { return state_[k]; }
  std::uint64_t key(std::size_t k) const { return key_[k]; }
  std::size_t active_contacts() const {
    return static_cast<std::size_t>(std::count(touching_.begin(), touching_.end(), 1));
  }

  static std::string state_type() { return typeid(State).name(); }

  // The whole table, and back: load() restores exactly what save() took (entries, keys,
  // touching flags, states), so a rebind after it carries the states as before.
  HistoryTable save(const std::string& name) const {
    static_assert(kStoredAsDoubles, "a contact State must be made of Vec3 and double fields");
    HistoryTable t{name, state_type(), sizeof(State) / sizeof(double), key_, touching_, {}};
    t.states.resize(state_.size() * t.doubles_per_state);
    if (!state_.empty())
      std::memcpy(t.states.data(), state_.data(), state_.size() * sizeof(State));
    return t;
  }
  void load(const HistoryTable& t) {
    static_assert(kStoredAsDoubles, "a contact State must be made of Vec3 and double fields");
    if (t.state_type != state_type() || t.doubles_per_state != sizeof(State) / sizeof(double) ||
        t.touching.size() != t.keys.size() ||
        t.states.size() != t.keys.size() * t.doubles_per_state)
      throw std::invalid_argument("contact history table '" + t.name + "' holds states of type " +
                                  t.state_type + " (" + std::to_string(t.doubles_per_state) +
                                  " doubles), not of " + state_type());
    key_ = t.keys;
    touching_ = t.touching;
    state_.assign(t.keys.size(), State{});
    if (!state_.empty())
      std::memcpy(static_cast<void*>(state_.data()), t.states.data(),
                  state_.size() * sizeof(State));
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
