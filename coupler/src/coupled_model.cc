// CoupledModel: the coupled step, its dt limit, time series and energy budget.
#include "seiche/coupler/coupled_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "seiche/core/errors.h"
#include "seiche/core/state.h"
#include "seiche/coupler/geometry.h"

namespace seiche::coupling {

double boundary_thickness(const Structure& s) {
  const std::size_t n = s.n_boundary_nodes();
  const auto& edges = s.boundary_edges();
  std::vector<Vec2> x(n), node_normal(n, Vec2::Zero());
  for (std::size_t k = 0; k < n; ++k) x[k] = s.position(static_cast<int>(k));
  std::vector<Vec2> edge_n(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    edge_n[e] = edge_normal(x[edges[e].a], x[edges[e].b]);
    node_normal[edges[e].a] += edge_n[e];
    node_normal[edges[e].b] += edge_n[e];
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const double len = node_normal[k].norm();
    if (len == 0.0) continue;
    const Vec2 nk = node_normal[k] / len;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const int a = edges[e].a, b = edges[e].b;
      if (a == static_cast<int>(k) || b == static_cast<int>(k)) continue;
      // Facing: normals more than 120 degrees apart (opposite faces of a wall).
      if (nk.dot(edge_n[e]) >= -0.5) continue;
      best = std::min(best, point_edge_projection(x[k], x[a], x[b]).distance);
    }
  }
  return best;
}

CoupledModel::CoupledModel(FluidPart fluid, std::vector<StructurePart> structures,
                           CouplingParams params, BodyForce body_force)
    : fluid_(std::move(fluid)),
      structures_(std::move(structures)),
      params_(std::move(params)),
      body_force_(std::move(body_force)) {
  SEICHE_CHECK(fluid_.particles != nullptr, "CoupledModel needs a particle system");
  rigid_.assign(structures_.size(), nullptr);
  for (const auto& w : params_.rigid_walls) {
    auto wall = std::make_shared<RigidWall>(w.name, w.vertices, w.motion, w.edge_length);
    rigid_.push_back(wall.get());
    structures_.push_back({nullptr, std::move(wall)});
  }
  for (const auto& p : structures_) {
    SEICHE_CHECK(p.structure != nullptr, "CoupledModel: a structure part without a structure");
    structure_ptrs_.push_back(p.structure.get());
    thickness_.push_back(boundary_thickness(*p.structure));
  }
  loads_.assign(structures_.size(), {});
  pressure_loads_.assign(structures_.size(), {});
  pressure_now_.assign(structures_.size(), {});
  pressure_prev_.assign(structures_.size(), {});
  report_.force.assign(structures_.size(), Vec2::Zero());
  report_.pressure_force.assign(structures_.size(), Vec2::Zero());
  report_.moment.assign(structures_.size(), 0.0);
  report_.pressure_moment.assign(structures_.size(), 0.0);
  const double settle = fluid_.particles->settle_time();
  SEICHE_CHECK(!params_.bend_in || settle > 0.0, "coupling.bend_in needs a particle system that settles");
  if (settle > 0.0) {
    // While the water settles the structures are held (coupling.bend_in:
    // bent in over the first half of it), in its walls and in its contact.
    for (const Structure* s : structure_ptrs_) held_.emplace_back(*s, params_.bend_in ? 0.5 * settle : 0.0);
    for (const HeldStructure& h : held_) held_ptrs_.push_back(&h);
    fluid_.particles->set_settling_step([this](double t, double dt) { settling_step(t, dt); });
  }
  set_barriers(held_.empty() ? structure_ptrs_ : held_ptrs_);
}

void CoupledModel::start() {
  for (auto& p : structures_)
    if (p.model) p.model->start();
  if (fluid_.model) fluid_.model->start();  // after set_barriers (constructor): the water sees the structures
  if (held_.empty()) return;
  release_held();
  set_barriers(structure_ptrs_);  // the settling's last: where they start, at rest
}

void CoupledModel::set_start_progress(StartProgress progress) {
  if (fluid_.model) fluid_.model->set_start_progress(std::move(progress));
}

CoupledModel::~CoupledModel() { release_held(); }

// After the settling, or instead of it (a resumed run), or when the model goes.
void CoupledModel::release_held() {
  if (held_.empty()) return;
  fluid_.particles->set_settling_step({});
  held_ptrs_.clear();
  held_.clear();
}

namespace {

// The contacts of structure k (an invader touches one structure only), and
// where each is in `all`.
std::vector<Contact> contacts_of(const std::vector<Contact>& all, std::size_t k, std::vector<std::size_t>& ids) {
  std::vector<Contact> mine;
  ids.clear();
  for (std::size_t j = 0; j < all.size(); ++j)
    if (all[j].structure == static_cast<int>(k)) {
      ids.push_back(j);
      mine.push_back(all[j]);
    }
  return mine;
}

// The contact's correction of invader j (Eq. 14's dx and lambda n): the
// particle is moved out, and the multiplier enters its final kick.
void correct_invader(ParticleSystem& fluid, const Contact& c, double lambda, const Vec2& dx, double dt) {
  fluid.correct(c.particle, dx, dx / dt);
  fluid.add_force(c.particle, lambda * c.normal);
}

}  // namespace

// One step of the water's settling (fluid.settle_time), between its drift and
// its force pass: the held structures move to the step's end, the particles
// that crossed them are put back (the invader block against a structure that
// does not answer: dx = g n), and the force pass sees them there.
void CoupledModel::settling_step(double t, double dt) {
  for (HeldStructure& h : held_) h.solve_step(t, dt, {});
  detector_.detect(held_ptrs_, *fluid_.particles, found_);
  ParticleSystem& fluid = *fluid_.particles;
  const BlockOptions opts = block_options();
  std::vector<std::size_t> ids;
  for (std::size_t k = 0; k < held_.size() && !found_.empty(); ++k) {
    const std::vector<Contact> mine = contacts_of(found_, k, ids);
    if (mine.empty()) continue;
    const BlockSolution sol = solve_invader_block(mine, fluid.masses(), dt, held_[k], {}, opts);
    for (std::size_t q = 0; q < mine.size(); ++q)
      if (sol.lambda[q] != 0.0) correct_invader(fluid, mine[q], sol.lambda[q], sol.particle_dx[q], dt);
  }
  set_barriers(held_ptrs_);
  for (HeldStructure& h : held_) h.accept_step();
}

void CoupledModel::set_barriers(const std::vector<const Structure*>& structures) {
  // The water's wall images move with the edge, at the structure's velocity
  // of the trial state.
  std::vector<Barrier> barriers;
  barrier_owner_.clear();
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure* s = structures[k];
    for (const auto& e : s->boundary_edges()) {
      Barrier b;
      b.a = s->position(e.a);
      b.b = s->position(e.b);
      b.va = s->velocity(e.a);
      b.vb = s->velocity(e.b);
      b.aa = s->prescribed_acceleration(e.a);
      b.ab = s->prescribed_acceleration(e.b);
      b.structure = static_cast<int>(k);
      barriers.push_back(b);
      barrier_owner_.push_back({static_cast<int>(k), e.a, e.b});
    }
  }
  fluid_.particles->set_barriers(barriers);
}

void CoupledModel::collect_pressure_loads() {
  const auto& bl = fluid_.particles->barrier_loads();
  for (auto& l : pressure_now_) l.clear();
  if (bl.empty()) return;
  SEICHE_CHECK(bl.size() == barrier_owner_.size(), "barrier_loads() must give one load per barrier");
  for (std::size_t q = 0; q < bl.size(); ++q) {
    const BarrierOwner& o = barrier_owner_[q];
    auto& list = pressure_now_[o.structure];
    list.push_back({o.node_a, bl[q].fa});
    list.push_back({o.node_b, bl[q].fb});
  }
}

void CoupledModel::sample_pressure(std::size_t k, double wa, const std::vector<NodalLoad>& a, double wb,
                                   const std::vector<NodalLoad>& b) {
  auto& out = pressure_loads_[k];
  out.clear();
  if (wa != 0.0)
    for (const NodalLoad& l : a) out.push_back({l.node, wa * l.force});
  if (wb != 0.0)
    for (const NodalLoad& l : b) out.push_back({l.node, wb * l.force});
}

std::vector<NodalLoad> CoupledModel::with_pressure(std::size_t k, const std::vector<NodalLoad>& contact) const {
  if (pressure_loads_[k].empty()) return contact;
  std::vector<NodalLoad> all = pressure_loads_[k];
  all.insert(all.end(), contact.begin(), contact.end());
  return all;
}

double CoupledModel::coupler_dt_limit() const {
  // Why a limit although the swept test cannot miss a crossing: the moving
  // edge is linearised over the step and the invader block is linear in the
  // overlap; keeping every relative displacement below a fraction of the wall
  // thickness keeps an invader nearer the face it entered than the opposite
  // one, so the "inside" fallback and the linearisation stay right.
  // No structure (a coupling section beside water alone): no limit.
  if (thickness_.empty()) return std::numeric_limits<double>::infinity();
  const double thin = *std::min_element(thickness_.begin(), thickness_.end());
  if (!std::isfinite(thin)) return std::numeric_limits<double>::infinity();
  double v_fluid = 0.0;
  for (const Vec2& v : fluid_.particles->velocities()) v_fluid = std::max(v_fluid, v.squaredNorm());
  double v_struct = 0.0;
  for (const Structure* s : structure_ptrs_)
    for (std::size_t k = 0; k < s->n_boundary_nodes(); ++k)
      v_struct = std::max(v_struct, s->velocity(static_cast<int>(k)).squaredNorm());
  const double v = std::sqrt(v_fluid) + std::sqrt(v_struct);
  if (v == 0.0) return std::numeric_limits<double>::infinity();
  return params_.tunnelling_fraction * thin / v;
}

double CoupledModel::stable_dt() const {
  if (structures_.empty()) return fluid_.particles->stable_dt();
  double dt = std::min(fluid_.particles->stable_dt(), coupler_dt_limit());
  if (fluid_.model) dt = std::min(dt, fluid_.model->stable_dt());
  for (const auto& p : structures_)
    if (p.model) dt = std::min(dt, p.model->stable_dt());
  return dt;
}

double CoupledModel::kinetic_energy_fluid() const {
  const auto& v = fluid_.particles->velocities();
  const auto& m = fluid_.particles->masses();
  double e = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) e += 0.5 * m[i] * v[i].squaredNorm();
  return e;
}

BlockOptions CoupledModel::block_options() const {
  BlockOptions opts;
  opts.max_active_set_iterations = params_.active_set_max_iterations;
  return opts;
}

double CoupledModel::solve_blocks(double t, double dt) {
  const std::vector<double>& masses = fluid_.particles->masses();
  lambda_.assign(contacts_.size(), 0.0);
  corrections_.assign(contacts_.size(), Vec2::Zero());
  report_.n_active = 0;
  double moved = 0.0;  // largest change of a boundary node by the re-solve (m)
  // One block per structure: an invader touches one structure only, so the
  // structures' blocks do not couple.
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    report_.force[k] = Vec2::Zero();
    std::vector<std::size_t> ids;
    const std::vector<Contact> mine = contacts_of(contacts_, k, ids);
    if (mine.empty() && loads_[k].empty()) continue;
    Structure& s = *structures_[k].structure;
    const BlockOptions opts = block_options();
    BlockSolution sol;
    try {
      sol = StepTiming::time(timing_.block, [&] { return solve_invader_block(mine, masses, dt, s, loads_[k], opts); });
    } catch (const RunError& e) {
      throw RunError(e.what(), "coupler, structure " + s.name(), t);
    }
    report_.active_set_iterations += sol.active_set_iterations;
    report_.n_active += sol.n_active;
    for (std::size_t q = 0; q < ids.size(); ++q) {
      lambda_[ids[q]] = sol.lambda[q];
      corrections_[ids[q]] = sol.particle_dx[q];
    }
    std::vector<Vec2> before(s.n_boundary_nodes());
    for (std::size_t n = 0; n < before.size(); ++n) before[n] = s.position(static_cast<int>(n));
    StepTiming::time(timing_.structure, [&] { s.solve_step(t, dt, with_pressure(k, sol.loads)); });
    for (std::size_t n = 0; n < before.size(); ++n)
      moved = std::max(moved, (s.position(static_cast<int>(n)) - before[n]).norm());
    for (const NodalLoad& l : sol.loads) report_.force[k] += l.force;
    loads_[k] = std::move(sol.loads);
  }
  return moved;
}

bool CoupledModel::merge_contacts(const std::vector<Contact>& found, const std::vector<Vec2>& x) {
  // Contacts already in the set are refreshed against the structures' new
  // trial state (their depth may now be negative: the block may release them).
  std::vector<int> where(x.size(), -1);
  for (std::size_t j = 0; j < contacts_.size(); ++j) {
    Contact& c = contacts_[j];
    where[c.particle] = static_cast<int>(j);
    const Structure& s = *structure_ptrs_[c.structure];
    const Overlap o = overlap(x[c.particle], s.position(c.node_a), s.position(c.node_b));
    c.eta = o.eta;
    c.normal = o.normal;
    c.depth = o.depth;
  }
  bool added = false;
  for (const Contact& f : found) {
    if (where[f.particle] >= 0) {
      contacts_[where[f.particle]] = f;
    } else {
      contacts_.push_back(f);
      added = true;
    }
  }
  return added;
}

// ---------------------------------------------------------------------------
// The coupled step [t, t + dt]. This list is the one statement of the step's
// order: interfaces.h, coupled_model.h and docs/coupler.md refer to it.
void CoupledModel::step(double t, double dt) {
  const StepTiming::Step timed(timing_);
  predict(t, dt);               // trial states: the water drifts; the structures under P(t) and f0
  detect_invaders();            // swept particle-edge tests against the trial states
  solve_invader_blocks(t, dt);  // Eq. 14 per structure, structures re-solved, until no new invader
  measure_residual_overlap();   // what the structures' nonlinear solve left
  if (params_.energy_budget)
    energy_.add_contact_step(*fluid_.particles, contacts_, lambda_, corrections_, structure_ptrs_, loads_,
                             body_force_.gravity,
                             0.5 * (body_force_.excitation->acceleration(t) +
                                    body_force_.excitation->acceleration(t + dt)),
                             dt);
  correct_invaders(dt);         // invaders moved out; lambda n for the final kick
  final_kick(t, dt);            // barriers at the trial states; the water's final kick and P(t + dt)
  transfer_wall_load(t, dt);    // structures re-solved with P sampled by their load_weights
  if (params_.energy_budget) energy_.add_wall_load(structure_ptrs_, pressure_loads_);
  accept();                     // the report; barriers at the final trial states; structures accept
}

void CoupledModel::predict(double t, double dt) {
  StepTiming::time(timing_.fluid, [&] { fluid_.particles->begin_step(t, dt); });
  // The water's wall-image load of the last force pass (at t) is the
  // predictor of the step; the structures' trial state (re-solved by the
  // invader blocks, then seen by the water's final force pass) is solved
  // with it, and with last step's contact
  // loads, so the block only has to find the change. transfer_wall_load
  // re-solves them with the load at t + dt. (Extrapolating the predictor
  // from t - dt and t made the barrier the water sees jitter with the
  // particle noise of the load: the water gained 0.15 J/m in 2 s of the
  // undamped wet free vibration.)
  collect_pressure_loads();
  StepTiming::time(timing_.structure, [&] {
    for (std::size_t k = 0; k < structures_.size(); ++k) {
      pressure_loads_[k] = pressure_now_[k];
      structures_[k].structure->solve_step(t, dt, with_pressure(k, loads_[k]));
    }
  });
}

void CoupledModel::detect_invaders() {
  StepTiming::time(timing_.detection, [&] { detector_.detect(structure_ptrs_, *fluid_.particles, contacts_); });
  report_ = CouplingStepReport{};
  report_.force.assign(structures_.size(), Vec2::Zero());
  report_.pressure_force.assign(structures_.size(), Vec2::Zero());
  report_.moment.assign(structures_.size(), 0.0);
  report_.pressure_moment.assign(structures_.size(), 0.0);
  report_.n_invaders = static_cast<int>(contacts_.size());
  for (const Contact& c : contacts_) report_.max_overlap = std::max(report_.max_overlap, c.depth);
}

void CoupledModel::solve_invader_blocks(double t, double dt) {
  // In passes: the structure re-solved under the block's loads moves, and
  // where loads were removed it can sweep over particles that were not
  // invaders of the predictor state. Detect again against the new trial
  // state and solve the block again with the union, until no new invader
  // appears.
  for (int pass = 0;; ++pass) {
    ++report_.contact_passes;
    const double moved = solve_blocks(t, dt);
    if (pass + 1 >= params_.contact_passes || moved <= detector_.options().tolerance) break;
    StepTiming::time(timing_.detection, [&] { detector_.detect(structure_ptrs_, *fluid_.particles, found_); });
    if (!merge_contacts(found_, fluid_.particles->positions())) break;
  }
  report_.n_invaders = static_cast<int>(contacts_.size());
}

void CoupledModel::measure_residual_overlap() {
  // Against the structures' final trial state (the structure's nonlinear
  // solve differs from its linear compliance).
  const auto& x_trial = fluid_.particles->positions();
  for (std::size_t j = 0; j < contacts_.size(); ++j) {
    if (lambda_[j] == 0.0) continue;
    const Contact& c = contacts_[j];
    const Structure& s = *structure_ptrs_[c.structure];
    const Vec2 xa = s.position(c.node_a), xb = s.position(c.node_b);
    const Vec2 n = edge_normal(xa, xb);
    const Vec2 foot = (1.0 - c.eta) * xa + c.eta * xb;
    report_.max_residual_overlap =
        std::max(report_.max_residual_overlap, -n.dot(x_trial[c.particle] + corrections_[j] - foot));
  }
}

void CoupledModel::correct_invaders(double dt) {
  ParticleSystem& fluid = *fluid_.particles;
  for (std::size_t j = 0; j < contacts_.size(); ++j)
    if (lambda_[j] != 0.0) correct_invader(fluid, contacts_[j], lambda_[j], corrections_[j], dt);
}

void CoupledModel::final_kick(double t, double dt) {
  set_barriers(structure_ptrs_);
  StepTiming::time(timing_.fluid, [&] { fluid_.particles->end_step(t, dt); });
}

void CoupledModel::transfer_wall_load(double t, double dt) {
  // The water's wall-image load at t + dt is now known. Each structure is
  // solved again with the load its time scheme samples, old * P(t) + now *
  // P(t + dt) (Structure::load_weights; Wilson-theta extrapolates to
  // t + theta dt). Any other sampling lags the water's restoring push behind
  // the plate's motion and feeds the plate's stiff modes (docs/coupler.md).
  pressure_prev_.swap(pressure_now_);
  collect_pressure_loads();
  for (int pass = 0;; ++pass) {
    bool loaded = false;  // does the water load any structure through its images?
    StepTiming::time(timing_.structure, [&] {
      for (std::size_t k = 0; k < structures_.size(); ++k) {
        if (pressure_prev_[k].empty() && pressure_now_[k].empty()) continue;
        loaded = true;
        Structure& s = *structures_[k].structure;
        const Structure::LoadWeights w = s.load_weights(dt);
        sample_pressure(k, w.old, pressure_prev_[k], w.now, pressure_now_[k]);
        s.solve_step(t, dt, with_pressure(k, loads_[k]));
      }
    });
    if (pass >= params_.load_iterations || !loaded) break;
    // Load passes (coupling.load_iterations): the water's last force pass
    // redone against the structures' new trial state gives a new load at
    // t + dt, and the structures are solved again with it.
    set_barriers(structure_ptrs_);
    const bool redone = StepTiming::time(timing_.fluid, [&] { return fluid_.particles->redo_final_pass(t, dt); });
    if (!redone) break;
    collect_pressure_loads();
    ++report_.load_passes;
  }
}

void CoupledModel::accept() {
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    Vec2 total = Vec2::Zero();
    for (const NodalLoad& l : pressure_loads_[k]) total += l.force;
    report_.pressure_force[k] = total;
    if (const RigidWall* w = rigid_[k]) {
      const Vec2 pivot = w->pivot();
      auto moment = [&](const std::vector<NodalLoad>& loads) {
        double m = 0.0;
        for (const NodalLoad& l : loads) {
          const Vec2 r = w->position(l.node) - pivot;
          m += r.x() * l.force.y() - r.y() * l.force.x();
        }
        return m;
      };
      report_.pressure_moment[k] = moment(pressure_loads_[k]);
      report_.moment[k] = moment(loads_[k]);
    }
  }
  set_barriers(structure_ptrs_);
  StepTiming::time(timing_.structure, [&] {
    for (auto& p : structures_) p.structure->accept_step();
  });
}

void CoupledModel::save_state(StateArchive& out, const std::string& p) const {
  if (!fluid_.model) throw RunError("a coupled run whose fluid is not a model cannot be checkpointed");
  fluid_.model->save_state(out, p + "fluid.");
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    const std::string q = p + "structure" + std::to_string(k) + ".";
    structures_[k].structure->save_state(out, q);
    std::vector<double> loads;
    for (const NodalLoad& l : loads_[k]) loads.insert(loads.end(), {static_cast<double>(l.node), l.force.x(), l.force.y()});
    out.put(q + "contact_loads", loads);
  }
  const EnergyBudget& e = energy_;
  out.put(p + "energy", std::vector<double>{e.work_gravity_fluid, e.work_table_fluid, e.work_contact_fluid,
                                            e.work_contact_structures, e.work_pressure_structures});
}

void CoupledModel::restore_state(const StateArchive& in, const std::string& p) {
  if (!fluid_.model) throw RunError("a coupled run whose fluid is not a model cannot be restored");
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    const std::string q = p + "structure" + std::to_string(k) + ".";
    structures_[k].structure->restore_state(in, q);
    const std::vector<double>& loads = in.get(q + "contact_loads");
    if (loads.size() % 3 != 0) throw RunError("the checkpoint's '" + q + "contact_loads' is not (node, fx, fy) triples");
    loads_[k].clear();
    for (std::size_t i = 0; i < loads.size(); i += 3)
      loads_[k].push_back({static_cast<int>(loads[i]), Vec2(loads[i + 1], loads[i + 2])});
  }
  fluid_.model->restore_state(in, p + "fluid.");
  const std::vector<double>& e = in.get(p + "energy", 5);
  energy_.work_gravity_fluid = e[0];
  energy_.work_table_fluid = e[1];
  energy_.work_contact_fluid = e[2];
  energy_.work_contact_structures = e[3];
  energy_.work_pressure_structures = e[4];
  release_held();  // a resumed run does not settle again
  set_barriers(structure_ptrs_);  // as accept() left them: the water's walls where the structures now are
}

void CoupledModel::record(TimeSeriesSink& out) const {
  if (fluid_.model) fluid_.model->record(out);
  for (const auto& p : structures_)
    if (p.model) p.model->record(out);
  out.put("n_invaders", "1", report_.n_invaders);
  out.put("n_active_contacts", "1", report_.n_active);
  out.put("max_overlap", "m", report_.max_overlap);
  out.put("max_residual_overlap", "m", report_.max_residual_overlap);
  out.put("active_set_iterations", "1", report_.active_set_iterations);
  if (params_.load_iterations > 0) out.put("load_passes", "1", report_.load_passes);
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    const std::string suffix = series_suffix(k, structure_ptrs_[k]->name());
    out.put("contact_force_x" + suffix, "N/m", report_.force[k].x());
    out.put("contact_force_y" + suffix, "N/m", report_.force[k].y());
    out.put("pressure_force_x" + suffix, "N/m", report_.pressure_force[k].x());
    out.put("pressure_force_y" + suffix, "N/m", report_.pressure_force[k].y());
    if (rigid_[k]) {
      out.put("contact_moment" + suffix, "N m/m", report_.moment[k]);
      out.put("pressure_moment" + suffix, "N m/m", report_.pressure_moment[k]);
    }
  }
  if (params_.energy_budget) energy_.record(out, kinetic_energy_fluid());
}

namespace {

// Nodal loads summed per node of a structure with n nodes, as a point field (N/m).
Field nodal_field(const std::string& name, const std::vector<NodalLoad>& loads, std::size_t n) {
  Field f{name, "N/m", 2, std::vector<double>(2 * n, 0.0)};
  for (const NodalLoad& l : loads) {
    f.data[2 * static_cast<std::size_t>(l.node)] += l.force.x();
    f.data[2 * static_cast<std::size_t>(l.node) + 1] += l.force.y();
  }
  return f;
}

}  // namespace

std::vector<Snapshot> CoupledModel::snapshots() const {
  std::vector<Snapshot> out;
  if (fluid_.model) out = fluid_.model->snapshots();
  for (std::size_t k = 0; k < structures_.size(); ++k) {
    const auto& p = structures_[k];
    if (p.model) {
      auto s = p.model->snapshots();
      out.insert(out.end(), s.begin(), s.end());
    }
    if (p.structure->n_boundary_nodes() > 0 && (!p.model || plate_outlines_)) {
      // The outline's nodes as points (a rigid wall's only picture), with
      // the water's and the contacts' forces lumped at each node (the step's
      // accepted loads, as pressure_force_* and contact_force_* sum them).
      const std::size_t n = p.structure->n_boundary_nodes();
      Snapshot snap;
      snap.name = (p.model ? "outline_" : "wall_") + p.structure->name();
      for (std::size_t a = 0; a < n; ++a) {
        const Vec2 x = p.structure->position(static_cast<int>(a));
        snap.points.push_back({x.x(), x.y()});
      }
      snap.point_fields.push_back(nodal_field("pressure_load", pressure_loads_[k], n));
      snap.point_fields.push_back(nodal_field("contact_load", loads_[k], n));
      out.push_back(std::move(snap));
    }
  }
  return out;
}

void CoupledModel::describe(std::ostream& os) const {
  if (fluid_.model) fluid_.model->describe(os);
  for (const auto& p : structures_)
    if (p.model) p.model->describe(os);
  os << "coupling: " << structures_.size() << " structure(s), active-set cap "
     << params_.active_set_max_iterations << ", tunnelling fraction " << params_.tunnelling_fraction
     << "\n";
  for (std::size_t k = 0; k < structures_.size(); ++k)
    os << "  structure " << structure_ptrs_[k]->name() << ": "
       << structure_ptrs_[k]->boundary_edges().size() << " boundary edges, thickness "
       << thickness_[k] << " m\n";
  os << "  coupler dt limit now: " << coupler_dt_limit() << " s\n";
}

void CoupledModel::finish(MetaSink& meta, const std::vector<double>& time,
                          const std::vector<std::pair<std::string, std::vector<double>>>& series) const {
  if (fluid_.model) fluid_.model->finish(meta, time, series);
  for (const auto& p : structures_)
    if (p.model) p.model->finish(meta, time, series);
  double max_overlap = 0.0, max_residual = 0.0;
  for (const auto& [name, values] : series) {
    if (name == "max_overlap")
      for (double v : values) max_overlap = std::max(max_overlap, v);
    if (name == "max_residual_overlap")
      for (double v : values) max_residual = std::max(max_residual, v);
  }
  meta.put("coupling_max_overlap", max_overlap, "m");
  // Where the coupled step's wall time went (s, since construction).
  meta.put("coupled_time_fluid", timing_.fluid, "s");
  meta.put("coupled_time_structures", timing_.structure, "s");
  meta.put("coupled_time_detection", timing_.detection, "s");
  meta.put("coupled_time_invader_block", timing_.block, "s");
  meta.put("coupled_time_other", timing_.other, "s");
  meta.put("coupling_max_residual_overlap", max_residual, "m");
}

}  // namespace seiche::coupling
