// The deck and read_data file of one LAMMPS run: the family's recipe
// (lammps_family_input.cpp) with LAMMPS's own parts (lammps_deck_*.cpp).
#include "lammps_input.hpp"

#include "lammps_deck.hpp"

namespace dembench::lammps {

Deck make_deck(const Case& c, const State& state, const RunOptions& options) {
  static constexpr lammps_family::DeckWriter writer{
      .assign_types = &deck::assign_types,
      .type_list = &deck::type_list,
      .head = &deck::head,
      .data_file = &deck::data_file,
      .collision_fixes = &deck::collision_fixes,
      .dumps = &deck::dumps,
      .thermo = &deck::thermo,
      .shear_groups = &deck::shear_groups,
      .shear_fixes = &deck::shear_fixes,
      .shear_stages = &deck::shear_stages,
  };
  return lammps_family::make_deck(c, state, options, writer);
}

}  // namespace dembench::lammps
