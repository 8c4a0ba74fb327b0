// EnergyBudget: the work of the forces that cross between the coupled parts.
#include "seiche/coupler/energy_budget.h"

namespace seiche::coupling {

void EnergyBudget::add_contact_step(const ParticleSystem& fluid, const std::vector<Contact>& contacts,
                                    const std::vector<double>& lambda, const std::vector<Vec2>& dx,
                                    const std::vector<const Structure*>& structures,
                                    const std::vector<std::vector<NodalLoad>>& contact_loads,
                                    const Vec2& gravity, double a_table, double dt) {
  const auto& x0 = fluid.positions_old();
  const auto& x_trial = fluid.positions();
  const auto& masses = fluid.masses();
  std::vector<Vec2> shift(x_trial.size(), Vec2::Zero());
  for (std::size_t j = 0; j < contacts.size(); ++j) shift[contacts[j].particle] = dx[j];
  double w_g = 0.0, w_table = 0.0;
  for (std::size_t i = 0; i < x_trial.size(); ++i) {
    const Vec2 d = x_trial[i] + shift[i] - x0[i];
    w_g += masses[i] * gravity.dot(d);
    w_table += -masses[i] * a_table * d.x();
  }
  work_gravity_fluid += w_g;
  work_table_fluid += w_table;
  // Work of a force held over a leap-frog step: f . v_{n+1/2} dt, with the
  // half-step velocity after the correction (not the displacement, which
  // also holds the fluid's XSPH shift that the kinetic energy does not see).
  const auto& v_half = fluid.velocities();
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    if (lambda[j] == 0.0) continue;
    const std::size_t i = contacts[j].particle;
    work_contact_fluid += lambda[j] * dt * contacts[j].normal.dot(v_half[i] + dx[j] / dt);
  }
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& s = *structures[k];
    for (const NodalLoad& l : contact_loads[k])
      work_contact_structures += l.force.dot(s.position(l.node) - s.position_old(l.node));
  }
}

void EnergyBudget::add_wall_load(const std::vector<const Structure*>& structures,
                                 const std::vector<std::vector<NodalLoad>>& wall_loads) {
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& s = *structures[k];
    for (const NodalLoad& l : wall_loads[k])
      work_pressure_structures += l.force.dot(s.position(l.node) - s.position_old(l.node));
  }
}

void EnergyBudget::record(TimeSeriesSink& out, double kinetic_energy_fluid) const {
  out.put("kinetic_energy_fluid", "J/m", kinetic_energy_fluid);
  out.put("work_gravity_fluid", "J/m", work_gravity_fluid);
  out.put("work_table_fluid", "J/m", work_table_fluid);
  out.put("work_contact_fluid", "J/m", work_contact_fluid);
  out.put("work_contact_structures", "J/m", work_contact_structures);
  out.put("work_pressure_structures", "J/m", work_pressure_structures);
  // The contact removes the normal relative velocity of an invader: it is
  // inelastic and this is what it dissipates.
  out.put("contact_dissipation", "J/m", -(work_contact_fluid + work_contact_structures));
}

}  // namespace seiche::coupling
