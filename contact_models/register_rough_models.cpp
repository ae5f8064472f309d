// Registers the rough-surface models in LIGGGHTS' run-time factories when this library is loaded
// (linked into liggghts-rough, or LD_PRELOADed into the stock liggghts).
//
// 1. Names: `model rough`, `model rough/cavarretta`, `tangential rough` -> ids (docs/model_ids.md).
// 2. Compiled combinations for `pair_style gran` and `fix wall/gran` (the list in
// supported_combinations.h).
// 3. Every other combination that involves a rough model gets a creator that stops with an error
//    naming the combination, instead of LIGGGHTS' generic fallback (which does not know these
//    models).
#include "granular_styles.h"
#include "rough_models_registry.h"

#include <set>
#include <sstream>

using namespace LAMMPS_NS;
using namespace LIGGGHTS;
using namespace LIGGGHTS::ContactModels;

namespace {

struct Named {
  int id;
  const char *name;
};

// Every model id this build knows, from the (generated) style headers: stock and rough.
const std::vector<Named> &normal_ids() {
  static const std::vector<Named> v = {
#define NORMAL_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_normal_model.h"
#undef NORMAL_MODEL
      {NORMAL_OFF, "off"}};
  return v;
}
const std::vector<Named> &tangential_ids() {
  static const std::vector<Named> v = {
#define TANGENTIAL_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_tangential_model.h"
#undef TANGENTIAL_MODEL
      {TANGENTIAL_OFF, "off"}};
  return v;
}
const std::vector<Named> &cohesion_ids() {
  static const std::vector<Named> v = {
#define COHESION_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_cohesion_model.h"
#undef COHESION_MODEL
      {COHESION_OFF, "off"}};
  return v;
}
const std::vector<Named> &rolling_ids() {
  static const std::vector<Named> v = {
#define ROLLING_MODEL(IDENT, NAME, ID) {ID, #NAME},
#include "style_rolling_model.h"
#undef ROLLING_MODEL
      {ROLLING_OFF, "off"}};
  return v;
}
const std::vector<Named> &surface_ids() {
  static const std::vector<Named> v = {
#define SURFACE_MODEL(IDENT, NAME, ID) {ID, #NAME},
#define SURFACE_MODEL_DUMMY(IDENT, MSG)
#include "style_surface_model.h"
#undef SURFACE_MODEL
#undef SURFACE_MODEL_DUMMY
  };
  return v;
}

std::string name_of(const std::vector<Named> &table, int id) {
  for (const Named &n : table)
    if (n.id == id) return n.name;
  return "id " + std::to_string(id);
}

bool is_rough_normal(int id) {
  return id == ROUGH || id == ROUGH_CAVARRETTA;
}

std::string describe(int64_t hash) {
  const int m = hash & 63, t = (hash >> 6) & 63, c = (hash >> 12) & 63, r = (hash >> 18) & 63,
            s = (hash >> 24) & 63;
  std::ostringstream out;
  out << "model " << name_of(normal_ids(), m) << " tangential " << name_of(tangential_ids(), t)
      << " cohesion " << name_of(cohesion_ids(), c) << " rolling_friction "
      << name_of(rolling_ids(), r) << " surface " << name_of(surface_ids(), s);
  return out.str();
}

std::string refusal_message(int64_t hash) {
  const int m = hash & 63, t = (hash >> 6) & 63;
  std::ostringstream msg;
  msg << "liggghts-rough: contact model combination '" << describe(hash) << "' is not available. ";
  if (t == TANGENTIAL_ROUGH && !is_rough_normal(m))
    msg << "Tangential model 'rough' needs the tangent normal stiffness k_N = dN/d(delta), which "
           "only normal models "
           "'rough' and 'rough/cavarretta' provide (stock normal models pass a secant stiffness). ";
  msg << "Registered rough combinations: " << liggghts_rough::supported_combinations_text("; ");
  return msg.str();
}

template <typename Interface, typename Parent>
Interface *refuse(LAMMPS *lmp, Parent *, int64_t hash) {
  lmp->error->all(FLERR, refusal_message(hash).c_str());
  return NULL;
}

template <int M, int T>
void register_combination(PairStyles::Factory &pairs, Walls::Factory &walls) {
  typedef GranStyle<M, T, COHESION_OFF, ROLLING_OFF, SURFACE_DEFAULT> Style;
  typedef ContactModel<Style> Model;
  pairs.addStyle(
      "gran", Style::HASHCODE,
      [](LAMMPS *lmp, PairGran *parent, int64_t hash) -> PairStyles::IGranularPairStyle * {
        return new PairStyles::Granular<Model>(lmp, parent, hash);
      });
  walls.addStyle("gran", Style::HASHCODE,
                 [](LAMMPS *lmp, FixWallGran *parent, int64_t hash) -> Walls::IGranularWall * {
                   return new Walls::Granular<Model>(lmp, parent, hash);
                 });
}

struct RegisterRoughModels {
  RegisterRoughModels() {
    Factory &names = Factory::instance();
    names.addNormalModel("rough", ROUGH);
    names.addNormalModel("rough/cavarretta", ROUGH_CAVARRETTA);
    names.addTangentialModel("rough", TANGENTIAL_ROUGH);

    PairStyles::Factory &pairs = PairStyles::Factory::instance();
    Walls::Factory &walls = Walls::Factory::instance();
    std::set<int64_t> supported;
#define ROUGH_COMBINATION(M, T)             \
  register_combination<M, T>(pairs, walls); \
  supported.insert(int64_t(GranStyle<M, T>::HASHCODE));
#include "supported_combinations.h"
#undef ROUGH_COMBINATION

    for (const Named &m : normal_ids())
      for (const Named &t : tangential_ids()) {
        if (!is_rough_normal(m.id) && t.id != TANGENTIAL_ROUGH) continue;
        for (const Named &c : cohesion_ids())
          for (const Named &r : rolling_ids())
            for (const Named &s : surface_ids()) {
              const int64_t hash = Utils::generate_gran_hashcode(m.id, t.id, c.id, r.id, s.id);
              if (supported.count(hash)) continue;
              pairs.addStyle("gran", hash, &refuse<PairStyles::IGranularPairStyle, PairGran>);
              walls.addStyle("gran", hash, &refuse<Walls::IGranularWall, FixWallGran>);
            }
      }
  }
};

const RegisterRoughModels register_rough_models_at_load;

}  // namespace

namespace liggghts_rough {

std::string supported_combinations_text(const std::string &separator) {
  std::ostringstream out;
  bool first = true;
#define ROUGH_COMBINATION(M, T)                                           \
  out << (first ? "" : separator) << describe(GranStyle<M, T>::HASHCODE); \
  first = false;
#include "supported_combinations.h"
#undef ROUGH_COMBINATION
  return out.str();
}

std::string model_names_text() {
  return "normal: rough, rough/cavarretta; tangential: rough";
}

}  // namespace liggghts_rough
