// The coupled step's energy budget: the cumulative work (J/m, since t = 0) of
// each force that crosses between the water, the structures and the table.
// CoupledModel::step accounts it between its phases, never inside them:
// add_contact_step after the invader blocks are solved (before the water is
// corrected), add_wall_load after the water's wall load is transferred.
#pragma once

#include <vector>

#include "seiche/core/model.h"
#include "seiche/core/types.h"
#include "seiche/coupler/detection.h"
#include "seiche/coupler/interfaces.h"

namespace seiche::coupling {

class EnergyBudget {
 public:
  double work_gravity_fluid = 0.0;      ///< of gravity on the water
  double work_table_fluid = 0.0;        ///< of the table's inertial force on the water
  double work_contact_fluid = 0.0;      ///< of the contact forces on the water
  double work_contact_structures = 0.0; ///< of the contact loads on the structures
  double work_pressure_structures = 0.0;///< of the water's pressure (wall-image) loads on the structures

  /// The step's work of gravity and of the table's inertial force on the water
  /// (over its move from positions_old to the trial position plus the
  /// invader's correction dx), and of the contact forces lambda n on both
  /// sides. `a_table` is the table's mean acceleration over the step.
  void add_contact_step(const ParticleSystem& fluid, const std::vector<Contact>& contacts,
                        const std::vector<double>& lambda, const std::vector<Vec2>& dx,
                        const std::vector<const Structure*>& structures,
                        const std::vector<std::vector<NodalLoad>>& contact_loads, const Vec2& gravity,
                        double a_table, double dt);
  /// The step's work of the water's wall-image loads on the structures.
  void add_wall_load(const std::vector<const Structure*>& structures,
                     const std::vector<std::vector<NodalLoad>>& wall_loads);
  /// The budget's time series; `kinetic_energy_fluid` is the water's now.
  void record(TimeSeriesSink& out, double kinetic_energy_fluid) const;
};

}  // namespace seiche::coupling
