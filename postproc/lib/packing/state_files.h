// Reads a state saved by decks/include/save_state.liggghts (PREFIX.atoms.dump, .contacts.dump, .walls.txt)
// into the plain structs of state_measures.h. Malformed or missing files are errors naming the
// file.
#ifndef LIGGGHTS_ROUGH_STATE_FILES_H
#define LIGGGHTS_ROUGH_STATE_FILES_H

#include <algorithm>
#include <string>
#include <vector>

#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "packing/state_measures.h"

namespace packing {

struct SavedState {
  Box box{};
  std::vector<Particle> particles;
  std::vector<PairContact> pairs;
  std::vector<WallContact> walls;
};

inline SavedState read_saved_state(const std::string &prefix) {
  SavedState st;
  const keyvalue::File walls_txt(prefix + ".walls.txt");
  st.box = Box{walls_txt.number("lx"), walls_txt.number("ly"), walls_txt.number("z_bottom"),
               walls_txt.number("z_top")};

  const dump::Frame atoms = dump::read(prefix + ".atoms.dump").back();
  const int id = atoms.column("id"), x = atoms.column("x"), vx = atoms.column("vx"),
            r = atoms.column("radius"), m = atoms.column("mass");
  for (const auto &row : atoms.atoms)
    st.particles.push_back({static_cast<long>(row[id]),
                            {row[x], row[x + 1], row[x + 2]},
                            {row[vx], row[vx + 1], row[vx + 2]},
                            row[r],
                            row[m]});

  const dump::Frame contacts = dump::read(prefix + ".contacts.dump").back();
  if (contacts.columns.size() != 13)
    throw dump::FormatError(prefix + ".contacts.dump: expected 13 columns (save_state.liggghts)");
  for (const auto &c : contacts.atoms)
    st.pairs.push_back({static_cast<long>(c[6]),
                        static_cast<long>(c[7]),
                        {c[0], c[1], c[2]},
                        {c[3], c[4], c[5]},
                        {c[9], c[10], c[11]},
                        c[12]});

  // Wall contacts: particles with a non-zero stored wall force; overlap from the wall heights.
  const int fw = atoms.column("v_wall_fx");
  for (const auto &row : atoms.atoms) {
    const double f[3] = {row[fw], row[fw + 1], row[fw + 2]};
    if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0) continue;
    const double gap = std::min(row[x + 2] - st.box.z_bottom, st.box.z_top - row[x + 2]);
    st.walls.push_back({static_cast<long>(row[id]), {f[0], f[1], f[2]}, row[r] - gap});
  }
  return st;
}

}  // namespace packing

#endif
