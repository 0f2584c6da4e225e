#pragma once
// Henyey-Greenstein phase functions, the scattering of paper fibres.

#include <cmath>
#include <numbers>

namespace cf::render {

/// Henyey-Greenstein phase function (per steradian, integrates to 1 over the
/// sphere) at the cosine between the propagation directions before and after
/// scattering; g in (-1, 1), g > 0 scatters forward.
inline double henyey_greenstein(double cos_theta, double g) {
  const double denom = 1 + g * g - 2 * g * cos_theta;
  return (1 - g * g) / (4 * std::numbers::pi * denom * std::sqrt(denom));
}

/// Mixture of a forward and a backward Henyey-Greenstein lobe:
/// w p(g_forward) + (1 - w) p(g_backward).
inline double henyey_greenstein_two_lobe(double cos_theta, double g_forward, double g_backward,
                                         double forward_weight) {
  return forward_weight * henyey_greenstein(cos_theta, g_forward) +
         (1 - forward_weight) * henyey_greenstein(cos_theta, g_backward);
}

/// Mean cosine of the two-lobe mixture, the g of the similarity relation
/// σs' = σs (1 - g) used by diffusion.
inline double henyey_greenstein_two_lobe_mean(double g_forward, double g_backward, double forward_weight) {
  return forward_weight * g_forward + (1 - forward_weight) * g_backward;
}

}  // namespace cf::render
