// Reads a state saved by decks/include/save_state.liggghts (PREFIX.atoms.dump, .contacts.dump, .walls.txt)
// into the plain structs of state_measures.h. Malformed or missing files are errors naming the
// file.
#ifndef LIGGGHTS_ROUGH_STATE_FILES_H
#define LIGGGHTS_ROUGH_STATE_FILES_H

#include <algorithm>
#include <cmath>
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
  // a sample of at most a kilometre: anything else is a corrupt file, not a state
  if (!(st.box.lx > 0 && st.box.lx < 1e3 && st.box.ly > 0 && st.box.ly < 1e3 && st.box.z_top > st.box.z_bottom &&
        std::fabs(st.box.z_bottom) < 1e3 && std::fabs(st.box.z_top) < 1e3))
    throw keyvalue::FormatError(prefix + ".walls.txt: box lx, ly in (0, 1e3) m and z_bottom < z_top within 1e3 m needed, got lx " +
                                std::to_string(st.box.lx) + ", ly " + std::to_string(st.box.ly) + ", z " + std::to_string(st.box.z_bottom) +
                                " .. " + std::to_string(st.box.z_top));

  const dump::Frame atoms = dump::read(prefix + ".atoms.dump").back();
  // every column by its name: a dump with the columns in another order reads the same
  const int id = atoms.column("id"), x = atoms.column("x"), y = atoms.column("y"), z = atoms.column("z"),
            vx = atoms.column("vx"), vy = atoms.column("vy"), vz = atoms.column("vz"), r = atoms.column("radius"),
            m = atoms.column("mass");
  const int type_column = atoms.column("type");  // (save_state.liggghts has always written it)
  for (const auto &row : atoms.atoms) {
    const double margin = 2 * row[r];
    if (!(row[z] > st.box.z_bottom - margin && row[z] < st.box.z_top + margin))
      throw dump::FormatError(prefix + ".atoms.dump: sphere " + std::to_string(static_cast<long>(row[id])) + " at z = " +
                              std::to_string(row[z]) + " m lies outside the walls of " + prefix + ".walls.txt");
    if (!(row[r] > 0) || !(row[m] > 0))
      throw dump::FormatError(prefix + ".atoms.dump: sphere " + std::to_string(static_cast<long>(row[id])) +
                              " has radius or mass <= 0");
    const int type = static_cast<int>(row[type_column]);
    if (!(row[type_column] >= 1 && row[type_column] <= 1000 && row[type_column] == type))
      throw dump::FormatError(prefix + ".atoms.dump: sphere " + std::to_string(static_cast<long>(row[id])) +
                              " has type " + std::to_string(row[type_column]) + ", not an integer in [1, 1000]");
    st.particles.push_back({static_cast<long>(row[id]), {row[x], row[y], row[z]}, {row[vx], row[vy], row[vz]}, row[r], row[m], type});
  }

  const dump::Frame contacts = dump::read(prefix + ".contacts.dump").back();
  // c_save_contacts[k], LIGGGHTS' order of `pair/gran/local id pos force delta`: x1 y1 z1 x2 y2 z2 id1 id2
  // periodic fx fy fz delta (force on the first)
  int k[13];
  for (int i = 0; i < 13; ++i) k[i] = contacts.column("c_save_contacts[" + std::to_string(i + 1) + "]");
  if (contacts.columns.size() != 13)
    throw dump::FormatError(prefix + ".contacts.dump: expected the 13 columns of save_state.liggghts");
  for (const auto &c : contacts.atoms) {
    if (c[k[0]] == c[k[3]] && c[k[1]] == c[k[4]] && c[k[2]] == c[k[5]])
      throw dump::FormatError(prefix + ".contacts.dump: contact " + std::to_string(static_cast<long>(c[k[6]])) + "-" +
                              std::to_string(static_cast<long>(c[k[7]])) + " has coincident centres (no contact normal)");
    st.pairs.push_back({static_cast<long>(c[k[6]]), static_cast<long>(c[k[7]]), {c[k[0]], c[k[1]], c[k[2]]},
                        {c[k[3]], c[k[4]], c[k[5]]}, {c[k[9]], c[k[10]], c[k[11]]}, c[k[12]]});
  }

  // Wall contacts: particles with a non-zero stored wall force; overlap from the wall heights.
  const int fx = atoms.column("v_wall_fx"), fy = atoms.column("v_wall_fy"), fz = atoms.column("v_wall_fz");
  for (const auto &row : atoms.atoms) {
    const double f[3] = {row[fx], row[fy], row[fz]};
    if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0) continue;
    const double gap = std::min(row[z] - st.box.z_bottom, st.box.z_top - row[z]);
    st.walls.push_back({static_cast<long>(row[id]), {f[0], f[1], f[2]}, row[r] - gap});
  }
  return st;
}

}  // namespace packing

#endif
