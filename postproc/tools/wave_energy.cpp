// wave-energy: the energy balance of one wave run recorded with energy_dt > 0
// (decks/include/wave_energy_1.liggghts): kinetic + elastic energy of the spheres, less their value
// at the start, less the work of the transmitter wall (wave/energy_balance.h,
// docs/energy_balance.md), as a fraction of the energy the wall put in. The contact forces in the
// record are checked against the rough law at the recorded overlaps, so a record of another
// material, roughness or column layout is refused rather than balanced wrongly.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

#include "common/tool.h"
#include "common/dump_reader.h"
#include "common/keyvalue.h"
#include "common/plot.h"
#include "common/table_reader.h"
#include "material.h"
#include "rough_law.h"
#include "wave/energy_balance.h"
#include "wave/run_files.h"

namespace {

struct Options {
  std::string run, csv;
  bool no_plot = false;
};

// Columns of the local dumps, in LIGGGHTS' fixed order (docs/notes.md): pair/gran/local id
// force_normal force_tangential delta; wall/gran/local id force delta.
constexpr std::size_t pair_columns = 10, wall_columns = 7;

struct Law {
  rough::Stages stages, wall_stages;  // sphere-sphere and sphere-wall contacts
  double E_star = 0, tangential_ratio = 0;
};

// Checks one contact's normal force against the law; returns the tangential stiffness. `where()`
// names the contact, built only for the message.
template <typename Where>
double checked_k_T(const Law &law, const rough::Stages &stages, double R_star, double delta,
                   double F_N, double N_scale, const Where &where) {
  const rough::NormalContact c = rough::normal_contact(stages, law.E_star, R_star, delta);
  if (std::fabs(c.N - F_N) > 1e-6 * std::max(c.N, N_scale)) {
    char text[200];
    std::snprintf(
        text, sizeof text,
        ": normal force %.6g N differs from the rough law's %.6g N at the recorded overlap %.6g m",
        F_N, c.N, delta);
    throw std::runtime_error(where() + text +
                             " (G_p, nu_p or S_q of PREFIX.wave.txt not those of the run, or not a "
                             "wave_energy_1 record)");
  }
  return law.tangential_ratio * c.k_N;
}

int run(const Options &o) {
  const std::string prefix = o.run;
  const wave::RunInfo info = wave::read_info(prefix);
  const keyvalue::File kv(prefix + ".wave.txt");
  if (!kv.has("energy_dt") || !(kv.number("energy_dt") > 0))
    throw std::runtime_error(
        prefix + ".wave.txt: the run has no energy record (run it with wave.sh --energy-dt S)");
  // the material as the deck ran it (PREFIX.wave.txt; records written before the wall roughness and
  // the law's coefficients were recorded: the spheres' roughness and the paper's coefficients)
  rough::Material m;
  m.G_p = kv.number("G_p");
  m.nu_p = kv.number("nu_p");
  m.rho_p = kv.has("rho_p") ? kv.number("rho_p") : 1.0;  // not used by the balance
  m.D = kv.has("D") ? kv.number("D") : 1e-3;             // not used by the balance
  m.S_q = info.S_q;
  m.S_q_wall = kv.has("S_q_wall") ? kv.number("S_q_wall") : info.S_q;
  if (kv.has("delta_1_coefficient")) m.delta_1_coefficient = kv.number("delta_1_coefficient");
  if (kv.has("delta_2_coefficient")) m.delta_2_coefficient = kv.number("delta_2_coefficient");
  if (kv.has("normal_model") && kv.text("normal_model") != "rough") {
    if (kv.text("normal_model") != "rough/cavarretta")
      throw std::runtime_error(prefix + ".wave.txt: normal_model '" + kv.text("normal_model") +
                               "' is neither rough nor rough/cavarretta");
    m.cavarretta = true;
    m.cavarretta_delta_2 = kv.number("cavarretta_delta_2");
  }
  // The tangential account integrates dE = F_T dF_T / k_T, the incremental form's stored energy;
  // the total form's F_T = k_T s also changes with k_T at fixed s and has no such potential
  // (docs/tangential_form.md), so its balance would not close for a reason that is no error.
  // (its law per contact is that of one roughness)
  if (kv.has("roughness_types") && kv.number("roughness_types") != 1)
    throw std::runtime_error(prefix + ".wave.txt: " + kv.text("roughness_types") +
                             " roughness types: the energy balance takes one roughness of the "
                             "spheres (no particles.roughness_cv)");
  if (kv.has("tangential_model") && kv.text("tangential_model") != "rough")
    throw std::runtime_error(prefix + ".wave.txt: tangential_model '" +
                             kv.text("tangential_model") +
                             "': the energy balance is that of the incremental tangential form "
                             "(law.tangential_form = \"incremental\", tangential model rough)");
  try {
    m.check();
  } catch (const std::invalid_argument &e) {
    throw std::runtime_error(prefix + ".wave.txt: " + e.what());
  }
  Law law;
  law.E_star = m.E_star();
  law.stages = m.stages_pair();
  law.wall_stages = m.stages_wall();
  law.tangential_ratio = m.k_T_ratio();

  // work of the transmitter along its motion
  const auto rows = wave::read_wall_rows(info);
  const int c = info.component();
  std::vector<wave::WallRecord> records;
  for (const auto &r : rows) records.push_back({r[0], r[1], r[2 + c]});
  // the records start one interval after the pulse's start (fix print writes after a step), unless
  // a record at t = 0 exists
  const wave::Series work = wave::wall_work(records, records.front().t > 0.5 * info.dt);

  const auto atoms = dump::read(prefix + ".energy_atoms.dump");
  const auto pairs = dump::read(prefix + ".energy_pairs.dump");
  const auto walls = dump::read(prefix + ".energy_walls.dump");
  std::map<long, const dump::Frame *> pair_at, wall_at;
  for (const auto &f : pairs) pair_at.emplace(f.step, &f);
  for (const auto &f : walls) wall_at.emplace(f.step, &f);

  const std::string csv = o.csv.empty() ? prefix + ".energy.csv" : o.csv;
  std::FILE *out = std::fopen(csv.c_str(), "w");
  if (!out) throw std::runtime_error(csv + ": cannot write");
  std::fprintf(out, "t_s,kinetic_J,normal_change_J,tangential_change_J,work_J,balance_J\n");

  // radii by sphere id, from the first record (a wave neither adds nor removes spheres)
  std::map<long, double> radius;
  if (!atoms.empty()) {
    const dump::Frame &f0 = atoms.front();
    const int cid = f0.column("id"), cr = f0.column("radius");
    for (const auto &s : f0.atoms) radius[static_cast<long>(s[cid])] = s[cr];
  }
  const auto radius_of = [&](double id) {
    auto it = radius.find(static_cast<long>(id));
    if (it == radius.end())
      throw std::runtime_error(prefix + ": contact with sphere " +
                               std::to_string(static_cast<long>(id)) + ", which the record lacks");
    return it->second;
  };

  wave::TangentialAccount tangential;
  double K0 = 0, EN0 = 0, ET0 = 0, W_in = 0, largest = 0, t_largest = 0, final_balance = 0;
  long last_step = -1, used = 0;
  for (const auto &f : atoms) {
    if (f.step == last_step) continue;  // a dump written twice at one step (a run's set-up)
    last_step = f.step;
    const double t = (f.step - info.step0) * info.dt;
    if (t < -0.5 * info.dt) continue;  // before the pulse (re-seating)
    auto ip = pair_at.find(f.step), iw = wall_at.find(f.step);
    if (ip == pair_at.end() || iw == wall_at.end())
      throw std::runtime_error(prefix + ": the energy record has spheres but no contacts at step " +
                               std::to_string(f.step) + " (truncated?)");
    const dump::Frame &P = *ip->second, &Wf = *iw->second;
    if ((!P.atoms.empty() && P.atoms[0].size() != pair_columns) ||
        (!Wf.atoms.empty() && Wf.atoms[0].size() != wall_columns))
      throw std::runtime_error(prefix + ": contact records need " + std::to_string(pair_columns) +
                               " and " + std::to_string(wall_columns) +
                               " columns (decks/include/wave_energy_1.liggghts)");
    const int cm = f.column("mass"), cr = f.column("radius"), cv = f.column("vx"),
              cw = f.column("omegax");
    double K = 0;
    for (const auto &s : f.atoms) {
      const double v[3] = {s[cv], s[cv + 1], s[cv + 2]}, w[3] = {s[cw], s[cw + 1], s[cw + 2]};
      K += wave::sphere_kinetic_energy(s[cm], s[cr], v, w);
    }
    // mean normal force: the scale of the law check for nearly open contacts
    double N_sum = 0;
    for (const auto &p : P.atoms) N_sum += std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
    const double N_scale = P.atoms.empty() ? 1.0 : N_sum / P.atoms.size();
    double EN = 0;
    std::vector<wave::TangentialSample> samples;
    samples.reserve(P.atoms.size() + Wf.atoms.size());
    const auto at = [&](const std::string &what) {
      return prefix + " step " + std::to_string(f.step) + " " + what;
    };
    std::unordered_set<std::uint64_t>
        seen;  // with MPI ranks a pair across two ranks is listed by both
    for (const auto &p : P.atoms) {
      const double delta = p[9];
      if (!(delta > 0)) continue;
      const long lo = std::min(long(p[0]), long(p[1])), hi = std::max(long(p[0]), long(p[1]));
      const std::uint64_t key = (std::uint64_t(lo) << 32) | std::uint64_t(hi);
      if (!seen.insert(key).second) continue;
      const double Ri = radius_of(p[0]), Rj = radius_of(p[1]), R_star = Ri * Rj / (Ri + Rj);
      const double F_N = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
      const double k_T = checked_k_T(law, law.stages, R_star, delta, F_N, N_scale, [&] {
        return at("pair " + std::to_string(lo) + "-" + std::to_string(hi));
      });
      EN += rough::elastic_energy(law.stages, law.E_star, R_star, delta);
      samples.push_back({key, p[6] * p[6] + p[7] * p[7] + p[8] * p[8], k_T});
    }
    for (const auto &q : Wf.atoms) {  // horizontal walls: the normal is z
      const double delta = q[6];
      if (!(delta > 0)) continue;
      const std::uint64_t key = (std::uint64_t(1) << 63) | (std::uint64_t(q[0]) << 56) |
                                (std::uint64_t(q[1]) << 40) | std::uint64_t(q[2]);
      if (!seen.insert(key).second) continue;
      const double R_star = radius_of(q[2]);
      const double k_T =
          checked_k_T(law, law.wall_stages, R_star, delta, std::fabs(q[5]), N_scale,
                      [&] { return at("wall contact of sphere " + std::to_string(long(q[2]))); });
      EN += rough::elastic_energy(law.wall_stages, law.E_star, R_star, delta);
      samples.push_back({key, q[3] * q[3] + q[4] * q[4], k_T});
    }
    tangential.advance(samples);
    const double ET = tangential.stored() + tangential.released();
    if (used == 0) {
      K0 = K;
      EN0 = EN;
      ET0 = ET;
    }
    const double w = wave::value_at(work, t);
    W_in = std::max(W_in, w);
    const double balance = (K - K0) + (EN - EN0) + (ET - ET0) - w;
    std::fprintf(out, "%.9g,%.12g,%.12g,%.12g,%.12g,%.6g\n", t, K, EN - EN0, ET - ET0, w, balance);
    if (std::fabs(balance) > largest) {
      largest = std::fabs(balance);
      t_largest = t;
    }
    final_balance = balance;
    ++used;
  }
  std::fclose(out);
  if (used < 2)
    throw std::runtime_error(prefix + ": the energy record holds " + std::to_string(used) +
                             " record(s) from the pulse on, at least 2 needed");
  if (!(W_in > 0))
    throw std::runtime_error(
        prefix + ": the transmitter did no work on the spheres (no pulse in the record?)");
  if (!o.no_plot) {
    const std::string stem = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0
                                 ? csv.substr(0, csv.size() - 4)
                                 : csv;
    char scale[64];
    std::snprintf(scale, sizeof scale, "%.9g", W_in);
    const std::string w = scale;
    plot::png(stem + ".png",
              "set xlabel 't [ms]'\nset ylabel 'energy / W_{in}'\nset y2label 'balance / "
              "W_{in}'\nset y2tics\nset ytics nomirror\n"
              "set title 'Energy balance of the wave (W_{in} = " +
                  w +
                  " J, docs/energy\\_balance.md)'\nset key outside bottom center horizontal\n"
                  "plot " +
                  plot::quoted(csv) + " using ($1*1e3):($2/" + w +
                  ") with lines lw 2 title 'kinetic', "
                  "'' using ($1*1e3):($3/" +
                  w +
                  ") with lines lw 2 title 'normal (change)', "
                  "'' using ($1*1e3):($4/" +
                  w +
                  ") with lines lw 2 title 'tangential (change)', "
                  "'' using ($1*1e3):($5/" +
                  w +
                  ") with lines lw 2 title 'work of the transmitter', "
                  "'' using ($1*1e3):($6/" +
                  w + ") axes x1y2 with lines lw 2 dt 2 title 'balance (right axis)'",
              900, 650);
  }
  std::printf("wave energy %s: %ld records, work of the transmitter W_in = %.6g J\n",
              prefix.c_str(), used, W_in);
  std::printf(
      "balance (kinetic + elastic - work): largest %.4g %% of W_in (t = %.6g s), at the end %.4g "
      "%%\n",
      100 * largest / W_in, t_largest, 100 * final_balance / W_in);
  std::printf(
      "contacts formed %ld, opened %ld (their tangential energy %.4g %% of W_in, kept in the "
      "balance)\n",
      tangential.opened(), tangential.closed(), 100 * tangential.released() / W_in);
  std::printf("%.6g %.6g\n", largest / W_in, final_balance / W_in);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "wave-energy: the energy balance of a wave run with an energy record (wave.sh --energy-dt "
      "S):\n"
      "kinetic + elastic energy - work of the transmitter, per record (docs/energy_balance.md)"};
  app.name("wave-energy");
  Options o;
  app.add_option("--run", o.run, "prefix of the wave run")->required();
  app.add_option("--csv", o.csv, "the balance per record (default PREFIX.energy.csv)");
  app.add_flag("--no-plot", o.no_plot, "no PNG figure");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
