// Tait equation of state for weakly-compressible water (Monaghan 1994; seed
// paper Eq. 8 with docs/physics.md section 3):
//   P = B [ (rho/rho0)^gamma - 1 ],   B = rho0 c0^2 / gamma
// Sound speed c(rho) = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2).
// Internal energy per unit mass e(rho) = int_{rho0}^{rho} P/rho'^2 drho' (J/kg),
// the energy the compressed fluid stores (part of the mechanical energy).
#pragma once

#include <cmath>

namespace seiche::fluid {

struct TaitEos {
  double rho0 = 1000.0;  ///< reference density (kg/m^3)
  double c0 = 10.0;      ///< reference sound speed (m/s)
  double gamma = 7.0;    ///< exponent (1)

  TaitEos() = default;
  TaitEos(double rho0_, double c0_, double gamma_) : rho0(rho0_), c0(c0_), gamma(gamma_) {}

  double stiffness() const { return rho0 * c0 * c0 / gamma; }  ///< B (Pa)

  /// Pressure (Pa) from density (kg/m^3).
  double pressure(double rho) const {
    const double ratio = rho / rho0;
    // gamma = 7 is the common case: avoid pow() on the hot path.
    if (gamma == 7.0) {
      const double r2 = ratio * ratio;
      return stiffness() * (r2 * r2 * r2 * ratio - 1.0);
    }
    return stiffness() * (std::pow(ratio, gamma) - 1.0);
  }

  /// Density (kg/m^3) from pressure (Pa); the inverse of pressure(). Requires P > -B.
  double density(double p) const { return rho0 * std::pow(1.0 + p / stiffness(), 1.0 / gamma); }

  /// Local sound speed (m/s).
  double sound_speed(double rho) const {
    const double ratio = rho / rho0;
    if (gamma == 7.0) return c0 * ratio * ratio * ratio;  // hot path: no pow()
    return c0 * std::pow(ratio, 0.5 * (gamma - 1.0));
  }

  /// e(rho) = B [((rho/rho0)^(gamma-1) - 1) / ((gamma-1) rho0) + 1/rho - 1/rho0] (J/kg), e(rho0) = 0:
  /// the work of P against the specific volume from rho0. Its limit at
  /// gamma = 1 is B [ln(rho/rho0) / rho0 + 1/rho - 1/rho0].
  double internal_energy(double rho) const {
    const double g1 = gamma - 1.0;
    const double l = std::log(rho / rho0);
    const double term = g1 == 0.0 ? l : std::expm1(g1 * l) / g1;
    return stiffness() * (term / rho0 + 1.0 / rho - 1.0 / rho0);
  }
};

}  // namespace seiche::fluid
